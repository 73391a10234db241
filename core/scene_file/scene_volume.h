// Loads the volume a scene names (a file through the loaders, or a built-in phantom).
#pragma once

#include "core/io/load_volume.h"
#include "core/scene/scene.h"
#include "core/scene_file/scene_labels.h"

namespace vs {

// A scene, the volume its settings name and its label map (null when it names none), as a
// load hands them over.
struct LoadedScene {
    Scene scene;
    VolumePtr volume;
    SceneLabelsPtr labels;
};

// The volume scene.volume names. Throws VolumeLoadError (file problems, a box outside the grid)
// or SceneError (bad phantom). `options.box_of` reads only a box of it: a file as load_volume
// reads one, a phantom evaluated only at the box's voxels (make_phantom_box).
VolumePtr load_scene_volume(const Scene& scene, const LoadOptions& options = {});

// The volume and then the label map `scene` names (load_scene_volume, load_scene_labels): what
// the explorer opens and what a render needs. Throws as both do.
LoadedScene load_scene(const Scene& scene, const LoadOptions& options = {});

// The scene the CLI and the explorer open with no arguments: the head phantom with maps that
// show translucent skin over the skull and the vessels.
Scene default_scene();

}  // namespace vs
