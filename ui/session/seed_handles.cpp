// Seed handle geometry on the slice.
#include "seed_handles.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace vs::ui {

std::vector<SeedOnSlice> seeds_on_slice(const SlicePlane& plane, const std::vector<Seed>& seeds, int w, int h) {
    std::vector<SeedOnSlice> out;
    const double px_per_unit = h / plane.height;
    for (const Seed& s : seeds) {
        const double r = sphere_slice_radius(plane, s.position, s.radius);
        out.push_back({slice_project(plane, s.position, w, h), std::isfinite(r) ? r * px_per_unit : 0.0});
    }
    return out;
}

HandleHit hit_seed_handle(const std::vector<SeedOnSlice>& seeds, glm::dvec2 cursor, int selected) {
    HandleHit best;
    double best_score = 1e300;
    for (const HandlePart part : {HandlePart::marker, HandlePart::circle}) {
        for (int i = 0; i < int(seeds.size()); ++i) {
            const double d = glm::length(cursor - seeds[std::size_t(i)].centre);
            const double off = part == HandlePart::marker ? d : std::abs(d - seeds[std::size_t(i)].circle_px);
            const double reach = part == HandlePart::marker ? kMarkerGrabPx : kCircleGrabPx;
            if (off > reach || (part == HandlePart::circle && seeds[std::size_t(i)].circle_px <= 0.0)) continue;
            const double score = off - (i == selected ? 1e6 : 0.0);
            if (score < best_score) {
                best_score = score;
                best = {i, part};
            }
        }
        if (best.seed >= 0) return best;
    }
    return best;
}

glm::dvec3 dragged_seed_position(const SlicePlane& plane, glm::dvec3 seed, glm::dvec2 from, glm::dvec2 to, int w, int h) {
    return seed + slice_point(plane, to.x, to.y, w, h) - slice_point(plane, from.x, from.y, w, h);
}

double radius_through(const SlicePlane& plane, glm::dvec3 seed, glm::dvec2 at, int w, int h) {
    double depth = 0.0;
    const glm::dvec2 c = slice_project(plane, seed, w, h, &depth);
    const double in_plane = glm::length(at - c) * plane.height / h;
    return std::hypot(in_plane, depth);
}

}  // namespace vs::ui
