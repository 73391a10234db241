// The explorer's edits of the cut-away (core/README.md, "Cut-aways", "Cuts that remove"): turning
// it on as a cut that removes and faces the viewer, giving the selected seed the slicer's plane,
// and the plane a seed cuts with, for drawing it. No ImGui or GL here.
#pragma once

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/view/slice.h"
#include "core/volume/volume.h"
#include "ui/session/seed_edits.h"

namespace vs::ui {

// The slice plane's normal turned away from the scene's viewer (dot with camera forward >= 0).
glm::dvec3 cut_normal_for(const Scene& scene, const SlicePlane& plane);

// Turns the cut on or off. A cut turned on that states nothing of its own (the paper's fade to
// mn, planes along cut.normal, no seed with a plane of its own) becomes the explorer's: it removes
// what lies in front (cut.floor 0) on planes facing the viewer (cut.facing viewer). False when
// nothing changed.
bool set_cut_enabled(Scene& scene, bool on);

// With the cut on planes along normals ("slicer plane"): the selected seed, or without one the cut's
// own normal, takes the slicer plane's normal (turned away from the viewer). False when nothing
// changed (the cut faces the viewer, or the normal is already that).
bool give_slicer_normal(Scene& scene, const SeedTool& tool, const SlicePlane& slicer);

// The plane `seed` cuts with, in world space: through the seed, normal away from the viewer (the
// camera's forward when the cut faces the viewer, else the seed's own normal or the cut's), u and
// v spanning it.
SlicePlane seed_cut_plane(const Scene& scene, const Volume& volume, const Seed& seed);

}  // namespace vs::ui
