// Standard views and slicer planes as fixed LPS directions, fitted to the world box.
#include "standard_views.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace vs {
namespace {

struct ViewAxes {
    const char* letter;
    const char* name;
    glm::dvec3 eye_dir, up;  // from the target toward the viewer; screen up
};

// LPS: +x left, +y posterior, +z superior. The viewer of "anterior" stands at -y.
const ViewAxes& axes(StandardView v) {
    static const ViewAxes table[] = {
        {"A", "anterior", {0, -1, 0}, {0, 0, 1}}, {"P", "posterior", {0, 1, 0}, {0, 0, 1}},
        {"L", "left", {1, 0, 0}, {0, 0, 1}},      {"R", "right", {-1, 0, 0}, {0, 0, 1}},
        {"S", "superior", {0, 0, 1}, {0, -1, 0}}, {"I", "inferior", {0, 0, -1}, {0, -1, 0}},
    };
    return table[int(v)];
}

// Half the box's extent along a unit direction (the support of a centred box).
double half_extent(const Box& box, glm::dvec3 dir) {
    const glm::dvec3 h = 0.5 * (box.hi - box.lo);
    return std::abs(dir.x) * h.x + std::abs(dir.y) * h.y + std::abs(dir.z) * h.z;
}

constexpr double kMargin = 1.08;  // a little air around the data

}  // namespace

const char* standard_view_letter(StandardView v) { return axes(v).letter; }
const char* standard_view_name(StandardView v) { return axes(v).name; }

CameraSettings standard_view(StandardView v, const Box& box, double aspect, const CameraSettings& current) {
    const ViewAxes& a = axes(v);
    CameraSettings c = current;
    c.eye_dir = a.eye_dir;
    c.up = a.up;
    c.target = box.centre();
    const glm::dvec3 right = glm::cross(-a.eye_dir, a.up);
    const double half_h = std::max(half_extent(box, a.up), half_extent(box, right) / std::max(aspect, 1e-6));
    const double height = std::max(2.0 * half_h * kMargin, 1e-6);
    c.height = height;
    // Perspective: the eye far enough that the box's front face fits the field of view.
    const double tan_half = std::tan(c.fov_y_deg * std::numbers::pi / 360.0);
    c.distance = 0.5 * height / std::max(tan_half, 1e-6) + half_extent(box, a.eye_dir);
    return c;
}

CameraSettings default_view(const Volume& volume, double aspect, const CameraSettings& current) {
    // Without anatomy the grid's axes are all there is: +z up, seen from -y, which is the same
    // camera as the anterior view of an LPS volume.
    return standard_view(StandardView::anterior, world_box(volume), aspect, current);
}

SlicePlane standard_slice_plane(SliceOrientation o, const Box& box) {
    SlicePlane p;
    p.centre = box.centre();
    switch (o) {
        case SliceOrientation::axial: p.u = {1, 0, 0}; p.v = {0, -1, 0}; break;
        case SliceOrientation::coronal: p.u = {1, 0, 0}; p.v = {0, 0, 1}; break;
        case SliceOrientation::sagittal: p.u = {0, 1, 0}; p.v = {0, 0, 1}; break;
    }
    p.normal = glm::cross(p.v, p.u);
    p.height = std::max(2.0 * std::max(half_extent(box, p.u), half_extent(box, p.v)) * kMargin, 1e-6);
    return p;
}

const char* slice_orientation_name(SliceOrientation o) {
    switch (o) {
        case SliceOrientation::axial: return "axial";
        case SliceOrientation::coronal: return "coronal";
        case SliceOrientation::sagittal: return "sagittal";
    }
    return "?";
}

std::string direction_label(glm::dvec3 dir, bool anatomical) {
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (std::abs(dir[a]) > std::abs(dir[axis])) axis = a;
    const bool positive = dir[axis] >= 0.0;
    if (anatomical) {
        static const char* letters[3][2] = {{"R", "L"}, {"A", "P"}, {"I", "S"}};
        return letters[axis][positive ? 1 : 0];
    }
    return std::string(positive ? "+" : "-") + char('x' + axis);
}

}  // namespace vs
