// Ray generation (core/README.md, Coordinates) and slab clipping against the data box.
#include "camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace vs {

Box data_box(const Volume& v) { return data_box(v.dims(), v.spacing()); }

Box data_box(glm::ivec3 n, glm::dvec3 spacing) {
    Box b{glm::dvec3(0.0), glm::dvec3(n - 1) * spacing};
    for (int a = 0; a < 3; ++a) {
        if (n[a] == 1) {
            b.lo[a] = -0.5 * spacing[a];
            b.hi[a] = 0.5 * spacing[a];
        }
    }
    return b;
}

Box world_box(const Volume& v) { return world_box(data_box(v), v.physical_space()); }

Box world_box(const Box& grid, const PhysicalSpace& space) {
    Box b{glm::dvec3(std::numeric_limits<double>::infinity()),
          glm::dvec3(-std::numeric_limits<double>::infinity())};
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 g{(corner & 1) ? grid.hi.x : grid.lo.x, (corner & 2) ? grid.hi.y : grid.lo.y,
                           (corner & 4) ? grid.hi.z : grid.lo.z};
        const glm::dvec3 w = space.world_from_grid(g);
        b.lo = glm::min(b.lo, w);
        b.hi = glm::max(b.hi, w);
    }
    return b;
}

bool clip_ray(const Ray& ray, const Box& box, double& t0, double& t1) {
    t0 = ray.t_min;
    t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (ray.dir[a] == 0.0) {
            if (ray.origin[a] < box.lo[a] || ray.origin[a] > box.hi[a]) return false;
            continue;
        }
        const double inv = 1.0 / ray.dir[a];
        double ta = (box.lo[a] - ray.origin[a]) * inv;
        double tb = (box.hi[a] - ray.origin[a]) * inv;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t1 > t0;
}

CameraSettings resolve_camera(const CameraSettings& s, const Box& box) {
    CameraSettings r = s;
    const double diagonal = std::max(2.0 * box.bounding_radius(), 1e-6);
    if (!r.target) r.target = box.centre();
    if (!r.height) r.height = diagonal * 1.05;
    if (!r.distance) r.distance = 2.0 * diagonal;
    return r;
}

Camera::Camera(const CameraSettings& settings, int width, int height, const Box& box)
    : width_(width), height_(height) {
    const CameraSettings s = resolve_camera(settings, box);
    target_ = *s.target;
    forward_ = -glm::normalize(s.eye_dir);
    right_ = glm::normalize(glm::cross(forward_, s.up));
    up_ = glm::cross(right_, forward_);
    perspective_ = s.projection == Projection::perspective;
    eye_ = target_ - forward_ * *s.distance;
    if (perspective_)
        scale_ = 2.0 * std::tan(s.fov_y_deg * std::numbers::pi / 360.0) / height;
    else
        scale_ = *s.height / height;
}

Camera world_camera(const CameraSettings& settings, int width, int height, const Volume& volume) {
    return Camera(settings, width, height, world_box(volume));
}

Camera Camera::in_grid_space(const PhysicalSpace& space) const {
    Camera c = *this;
    if (space.is_identity()) return c;  // bit-identical to the camera it was
    c.target_ = space.grid_from_world(target_);
    c.eye_ = space.grid_from_world(eye_);
    c.forward_ = space.grid_direction(forward_);
    c.right_ = space.grid_direction(right_);
    c.up_ = space.grid_direction(up_);
    return c;
}

glm::dvec3 Camera::to_world(glm::dvec3 c) const { return right_ * c.x + up_ * c.y - forward_ * c.z; }

Ray Camera::pixel_ray(double x, double y) const {
    const double ox = ((x + 0.5) - width_ * 0.5) * scale_;
    const double oy = ((y + 0.5) - height_ * 0.5) * scale_;
    if (perspective_)
        return {eye_, glm::normalize(forward_ + right_ * ox - up_ * oy), 0.0};
    return {target_ + right_ * ox - up_ * oy, forward_, -std::numeric_limits<double>::infinity()};
}

bool Camera::project(glm::dvec3 p, double& x, double& y) const {
    double ox, oy;
    if (perspective_) {
        const glm::dvec3 d = p - eye_;
        const double z = glm::dot(d, forward_);
        if (z <= 1e-12) return false;
        ox = glm::dot(d, right_) / z;
        oy = glm::dot(d, up_) / z;
    } else {
        const glm::dvec3 d = p - target_;
        ox = glm::dot(d, right_);
        oy = glm::dot(d, up_);
    }
    x = ox / scale_ + width_ * 0.5 - 0.5;
    y = -oy / scale_ + height_ * 0.5 - 0.5;
    return true;
}

double Camera::pixel_size_at(glm::dvec3 p) const {
    if (!perspective_) return scale_;
    return std::max(glm::dot(p - eye_, forward_), 1e-12) * scale_;
}

}  // namespace vs
