// Arcball and pan/zoom maths for the render view's camera and the slicer's plane.
#include "navigation.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace vs {

glm::dvec3 arcball_point(glm::dvec2 p, double w, double h) {
    const double s = std::max(std::min(w, h), 1.0);
    const glm::dvec2 n((2.0 * p.x - w) / s, (h - 2.0 * p.y) / s);
    const double r2 = glm::dot(n, n);
    if (r2 >= 1.0) return glm::dvec3(n / std::sqrt(r2), 0.0);
    return {n, std::sqrt(1.0 - r2)};
}

glm::dquat arcball_rotation(glm::dvec2 from, glm::dvec2 to, double w, double h) {
    const glm::dvec3 a = arcball_point(from, w, h), b = arcball_point(to, w, h);
    const glm::dvec3 axis = glm::cross(a, b);
    const double len = glm::length(axis);
    if (len < 1e-12) return glm::dquat(1, 0, 0, 0);
    const double angle = std::atan2(len, glm::dot(a, b));
    return glm::angleAxis(angle, axis / len);
}

glm::dquat view_to_world(const glm::dquat& q, glm::dvec3 right, glm::dvec3 up, glm::dvec3 forward) {
    const glm::dmat3 basis(right, up, -forward);  // columns: view x, y, z in world space
    return glm::quat_cast(basis * glm::mat3_cast(q) * glm::transpose(basis));
}

CameraSettings orbit_camera(const CameraSettings& settings, glm::dvec2 from, glm::dvec2 to, int w, int h) {
    CameraSettings c = settings;
    const glm::dvec3 f = -glm::normalize(c.eye_dir);
    const glm::dvec3 right = glm::normalize(glm::cross(f, c.up));
    const glm::dvec3 up = glm::cross(right, f);
    // Turning the volume by R is seen as the camera turning by R^-1 about the target.
    const glm::dquat inv = glm::inverse(view_to_world(arcball_rotation(from, to, w, h), right, up, f));
    c.eye_dir = glm::normalize(inv * c.eye_dir);
    c.up = glm::normalize(inv * up);
    return c;
}

CameraSettings zoom_camera(const CameraSettings& settings, double factor) {
    CameraSettings c = settings;
    if (!(factor > 0.0)) return c;
    if (c.projection == Projection::orthographic)
        c.height = c.height.value_or(1.0) / factor;
    else
        c.distance = c.distance.value_or(1.0) / factor;
    return c;
}

CameraSettings pan_camera(const CameraSettings& settings, glm::dvec2 delta, int h) {
    CameraSettings c = settings;
    const glm::dvec3 f = -glm::normalize(c.eye_dir);
    const glm::dvec3 right = glm::normalize(glm::cross(f, c.up));
    const glm::dvec3 up = glm::cross(right, f);
    const double view_height = c.projection == Projection::orthographic
        ? c.height.value_or(1.0)
        : 2.0 * c.distance.value_or(1.0) * std::tan(0.5 * glm::radians(c.fov_y_deg));
    const double s = view_height / std::max(h, 1);
    c.target = c.target.value_or(glm::dvec3(0.0)) - right * (delta.x * s) + up * (delta.y * s);
    return c;
}

SlicePlane rotate_slice(const SlicePlane& plane, glm::dvec2 from, glm::dvec2 to, int w, int h) {
    const glm::dquat r = view_to_world(arcball_rotation(from, to, w, h), plane.u, plane.v, plane.normal);
    SlicePlane p = plane;
    p.normal = r * plane.normal;
    p.u = r * plane.u;
    return orthonormalised(p);
}

SlicePlane pan_slice(const SlicePlane& plane, glm::dvec2 delta, int h) {
    SlicePlane p = plane;
    const double s = plane.height / std::max(h, 1);
    p.centre -= plane.u * (delta.x * s) - plane.v * (delta.y * s);
    return p;
}

SlicePlane push_slice(const SlicePlane& plane, double distance) {
    SlicePlane p = plane;
    p.centre += plane.normal * distance;
    return p;
}

}  // namespace vs
