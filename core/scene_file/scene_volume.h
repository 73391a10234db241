// Loads the volume a scene names (a file through the loaders, or a built-in phantom).
#pragma once

#include "core/io/load_volume.h"
#include "core/scene/scene.h"

namespace vs {

// Fills scene.volume.data. Throws VolumeLoadError (file problems) or SceneError (bad phantom).
void load_scene_volume(Scene& scene, const LoadOptions& options = {});

// The scene the CLI and the explorer open with no arguments: the head phantom with maps that
// show translucent skin over the skull and the vessels.
Scene default_scene();

}  // namespace vs
