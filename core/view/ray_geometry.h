// Where a pixel's ray meets the data box, on the sampling grid that all rays of a frame share.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/view/camera.h"

namespace vs {

// Where a pixel's ray meets the data box. Segment boundaries lie on one grid of planes
// (orthographic) or spheres about the eye (perspective), t = k * step, shared by all rays, so
// neighbouring rays sample a surface at the same depth and no wood-grain rings appear where
// their entry points differ. The first and last segments are cut by the box; every sample sits
// at its segment's midpoint and its opacity is corrected by that segment's actual length, so a
// uniform slab integrates exactly whatever the step.
//
// A rank of a data-parallel render samples only a run of a ray's samples (part_ray_geometry in
// core/march/render_setup.h): its geometry then starts at the run's first sample, or one sample
// earlier (`lead`: that sample is taken for its value and shade, which the first owned segment
// reads, and composited with zero length), and ends with the run (`open_back`: the last sample
// is not the ray's last, so its segment is a full one).
struct RayGeometry {
    float t_in = 0.0f, t_out = 0.0f;
    float t_grid = 0.0f;  // the grid plane at or before t_in: segment i starts at t_grid + i step
    std::uint32_t n = 0;
    bool lead = false, open_back = false;  // a part's run of the ray, see above
};

inline RayGeometry ray_geometry(const Ray& ray, const Box& box, double step) {
    double t0, t1;
    if (!clip_ray(ray, box, t0, t1)) return {};
    const double k0 = std::floor(t0 / step);
    const double count = std::ceil(t1 / step) - k0;
    const std::uint32_t n = std::uint32_t(std::clamp(count, 1.0, 1.0e8));
    return {float(t0), float(t1), float(k0 * step), n};
}

}  // namespace vs
