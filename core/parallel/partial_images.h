// Sort-last compositing of partial images: premultiplied colour and transmittance, front to back, then the background.
#pragma once

#include <glm/vec3.hpp>

#include "core/util/image.h"

namespace vs {

// A partial image of `width` x `height`: no colour, everything let through.
Image empty_partial(int width, int height);

// Puts `behind` behind `front` over `rect` (clipped to the images, which must be the same
// size and both partial): colour += trans * colour_behind, trans *= trans_behind. The
// "over" operator of premultiplied colour, associative, so the parts may be combined in any
// grouping as long as their front-to-back order is kept (binary swap, direct send).
void composite_behind(Image& front, const Image& behind, const Rect& rect);
inline void composite_behind(Image& front, const Image& behind) { composite_behind(front, behind, front.bounds()); }

// The displayable image: colour + trans * background, without the transmittance plane.
Image over_background(const Image& partial, const glm::vec3& background);

}  // namespace vs
