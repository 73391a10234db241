// The front-to-back order of a split's parts for a scene's camera.
#pragma once

#include <vector>

#include "core/scene/scene.h"
#include "core/volume/grid_split.h"
#include "core/volume/volume.h"

namespace vs {

// visibility_order for the camera `scene` has over `volume` (the whole volume, or any part of
// it: a part's camera is the whole grid's).
std::vector<int> scene_visibility_order(const GridSplit& split, const Scene& scene, const VolumePtr& volume);

}  // namespace vs
