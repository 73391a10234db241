// Oblique slices: plane geometry and parallel trilinear sampling.
#include "slice.h"

#include <cmath>

#include <glm/geometric.hpp>

#include "core/util/parallel_for.h"
#include "core/volume/trilinear.h"

namespace vs {

SlicePlane default_slice_plane(const Camera& camera, const Box& box) {
    SlicePlane p;
    p.centre = box.centre();
    p.normal = camera.forward();
    p.u = camera.right();
    p.v = camera.up();
    p.height = 2.0 * box.bounding_radius();
    return p;
}

SlicePlane orthonormalised(const SlicePlane& plane) {
    SlicePlane p = plane;
    p.normal = glm::normalize(p.normal);
    p.u = glm::normalize(p.u - p.normal * glm::dot(p.u, p.normal));
    p.v = glm::cross(p.u, p.normal);
    return p;
}

glm::dvec3 slice_point(const SlicePlane& plane, double x, double y, int w, int h) {
    const double s = plane.height / double(h);
    return plane.centre + plane.u * ((x - 0.5 * w) * s) - plane.v * ((y - 0.5 * h) * s);
}

glm::dvec2 slice_project(const SlicePlane& plane, glm::dvec3 p, int w, int h, double* depth) {
    const glm::dvec3 d = p - plane.centre;
    if (depth) *depth = glm::dot(d, plane.normal);
    const double s = plane.height / double(h);
    return {0.5 * w + glm::dot(d, plane.u) / s, 0.5 * h - glm::dot(d, plane.v) / s};
}

bool inside_box(const Box& box, glm::dvec3 p) {
    return p.x >= box.lo.x && p.y >= box.lo.y && p.z >= box.lo.z && p.x <= box.hi.x && p.y <= box.hi.y &&
           p.z <= box.hi.z;
}

bool inside_volume(const Volume& volume, glm::dvec3 p) {
    return inside_box(data_box(volume), volume.physical_space().grid_from_world(p));
}

SliceImage sample_slice(const Volume& volume, const SlicePlane& plane, int w, int h) {
    volume.require_voxels("slicing");
    SliceImage img;
    img.width = w;
    img.height = h;
    img.value.assign(std::size_t(w) * h, 0.0f);
    img.inside.assign(std::size_t(w) * h, 0.0f);
    const ValueRange range = volume.range();
    const double inv_span = range.span() > 0 ? 1.0 / range.span() : 0.0;
    const glm::dvec3 spacing = volume.spacing();
    // A part of a data-parallel volume answers in the whole grid's space and box, and only the
    // pixels whose point it owns (their trilinear corners lie in its ghost); subtracting its
    // integral voxel offset is exact, so each owned pixel is the one-process value.
    const VolumePart* part = volume.part() ? &*volume.part() : nullptr;
    const Box box = part ? data_box(part->whole_dims, spacing) : data_box(volume);
    const PhysicalSpace& space = part ? part->whole_space : volume.physical_space();
    const glm::dvec3 offset = part ? glm::dvec3(part->held.lo) : glm::dvec3(0.0);
    parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) {
            const glm::dvec3 p = space.grid_from_world(slice_point(plane, x + 0.5, y + 0.5, w, h));
            if (!inside_box(box, p)) continue;
            const glm::dvec3 q = p / spacing;
            if (part && !part->owns(q)) continue;
            const std::size_t i = std::size_t(y) * w + x;
            img.inside[i] = 1.0f;
            img.value[i] = float((sample_trilinear(volume, q - offset) - range.min) * inv_span);
        }
    });
    return img;
}

double sphere_slice_radius(const SlicePlane& plane, glm::dvec3 centre, double radius) {
    const double d = std::abs(glm::dot(centre - plane.centre, plane.normal));
    if (std::isinf(radius)) return radius;
    return d < radius ? std::sqrt(radius * radius - d * d) : 0.0;
}

}  // namespace vs
