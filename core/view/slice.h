// The data slicer's oblique plane (in world space): sampling it from a volume and mapping slice pixels to 3D.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/view/camera.h"
#include "core/volume/volume.h"

namespace vs {

// A plane seen face-on: `centre` sits at the middle of the slice image, `u` points right and
// `v` up on screen, `normal` = cross(v, u) points away from the viewer (the slicer looks along
// it), and `height` is the world length the image spans vertically. u, v, normal orthonormal.
struct SlicePlane {
    glm::dvec3 centre{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};
    glm::dvec3 u{1.0, 0.0, 0.0};
    glm::dvec3 v{0.0, 0.0, 1.0};
    double height = 1.0;
};

// The plane through the box centre facing the camera, framing the whole box.
SlicePlane default_slice_plane(const Camera& camera, const Box& box);

// Re-orthonormalises a plane after incremental rotations (keeps u's direction in the plane).
SlicePlane orthonormalised(const SlicePlane& plane);

// The world point at continuous image coordinates (x, y) of a w x h slice image (the centre of
// pixel (i, j) is at (i + 0.5, j + 0.5), row 0 at the top).
glm::dvec3 slice_point(const SlicePlane& plane, double x, double y, int w, int h);

// The image coordinates of p's orthogonal projection onto the plane; `depth` its signed
// distance along the normal.
glm::dvec2 slice_project(const SlicePlane& plane, glm::dvec3 p, int w, int h, double* depth = nullptr);

// True when p lies in the closed box.
bool inside_box(const Box& box, glm::dvec3 p);

// True when the world point p lies in the volume's data box (which is oriented in world space).
bool inside_volume(const Volume& volume, glm::dvec3 p);

// One slice image: per pixel the value normalised to the volume's range [0, 1] and whether the
// pixel's point lies inside the data box.
struct SliceImage {
    int width = 0, height = 0;
    std::vector<float> value;   // 0..1 over volume.range()
    std::vector<float> inside;  // 1 inside the data box, 0 outside
};

// Samples the world-space plane trilinearly at every pixel centre (in parallel), each point
// carried into grid space by the volume's rigid map (core/README.md, Coordinates). A part of a
// data-parallel volume (Volume::part) samples only the pixels whose point it owns
// (VolumePart::owns), value and inside 0 elsewhere: every point of the whole box is owned by
// exactly one part, so the parts' slices sum to the whole volume's, exactly.
SliceImage sample_slice(const Volume& volume, const SlicePlane& plane, int w, int h);

// The radius of the circle where a sphere meets the plane; 0 when they do not meet.
double sphere_slice_radius(const SlicePlane& plane, glm::dvec3 centre, double radius);

}  // namespace vs
