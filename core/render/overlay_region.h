// The overlay region: pixels whose cached ray segment passes within a changed seed's radius.
#pragma once

#include <vector>

#include "core/render/pixel_scheduler.h"
#include "core/march/render_setup.h"
#include "core/cache/sample_cache.h"

namespace vs {

// Outside this mask B(p) is the same before and after the change for every cached sample, so
// re-compositing just the mask over the previous image equals a full re-composite.
PixelMask overlay_mask(const RenderSetup& setup, const SampleCache& cache, const std::vector<Seed>& changed);

// The screen rectangle (clipped to the image) that a sphere can project into; the whole image
// when the sphere is infinite or reaches behind a perspective eye.
Rect sphere_screen_bounds(const Camera& camera, glm::dvec3 centre, double radius, int width, int height);

}  // namespace vs
