// Corrections of where the open volume sits in physical space (scene keys volume.spacing,
// volume.origin, volume.orientation), made from the information pane: the volume settings to
// reload with, and the scene carried over to the corrected grid.
#pragma once

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "ui/session/explorer_state.h"

namespace vs::ui {

// The open volume's settings with the orientation override flipped along one anatomical pair
// (0: L-R, 1: P-A, 2: S-I): the grid axis pointing along that pair points the other way.
VolumeSettings with_flipped_axis(const VolumeSettings& open, const Volume& volume, int pair);

// The flips as the menus, the message bar and the information pane name them, and what each does.
struct Flip {
    const char* name;  // "Flip S-I"
    const char* help;
};
extern const Flip kFlips[3];  // by pair: L-R, A-P, S-I

// Asks for the open file to be read again flipped along `pair` (files.requested_volume; the
// explorer reloads it, and the reload is one undoable edit).
void request_flip(const EditedScene& scene, FileSession& files, int pair);

// Carries `scene` (seeds, cut normal) from `old`, the volume it was made for, onto `reloaded`,
// the same grid read with other geometry, so every seed stays on the same voxels; then shows the new
// volume from its default view (anterior, superior up once it is anatomically oriented).
// Returns whether the geometry changed at all.
bool carry_scene_to_geometry(Scene& scene, const Volume& old, const Volume& reloaded);

}  // namespace vs::ui
