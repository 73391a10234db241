// The slicer's view as an image file: the cut plane through the first seed, in the colour map.
#pragma once

#include "core/util/image.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs {

// The plane through the first seed (or the box centre) with the cut normal, framed like the
// camera, coloured with the scene's colour map; seeds' intersection circles drawn in yellow.
Image render_slice_view(const Scene& scene, const Volume& volume);

}  // namespace vs
