// Loads the volume a scene names (a file through the loaders, or a built-in phantom).
#pragma once

#include "core/io/load_volume.h"
#include "core/scene/scene.h"

namespace vs {

// A scene and the volume its settings name, as a load hands them over.
struct LoadedScene {
    Scene scene;
    VolumePtr volume;
};

// The volume scene.volume names. Throws VolumeLoadError (file problems, a box outside the grid)
// or SceneError (bad phantom). `options.box_of` reads only a box of it: a file as load_volume
// reads one, a phantom evaluated only at the box's voxels (make_phantom_box).
VolumePtr load_scene_volume(const Scene& scene, const LoadOptions& options = {});

// The scene the CLI and the explorer open with no arguments: the head phantom with maps that
// show translucent skin over the skull and the vessels.
Scene default_scene();

}  // namespace vs
