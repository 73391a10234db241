// Pixel rays of the orthographic and perspective cameras (core/README.md, Coordinates); box clipping.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs {

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 dir;  // unit length
    double t_min;    // rays start here: -inf for orthographic, 0 (the eye) for perspective
};

// Grid-space axis-aligned box of the data: [0, n-1] * spacing, widened to one voxel on any
// axis with a single voxel so that 1xN and 1x1xN volumes remain visible.
struct Box {
    glm::dvec3 lo, hi;
    glm::dvec3 centre() const { return 0.5 * (lo + hi); }
    // Inline: every ray's depth cue reads it (called out of line, 1.7% of a re-composite).
    double bounding_radius() const { return 0.5 * glm::length(hi - lo); }
};

Box data_box(const Volume& volume);
// The same for a grid of `dims` voxels (a part's whole grid).
Box data_box(glm::ivec3 dims, glm::dvec3 spacing);
// The axis-aligned box in world (physical) space around the data box's eight corners; equal to
// data_box() when the volume's physical space is the identity.
Box world_box(const Volume& volume);
Box world_box(const Box& grid_box, const PhysicalSpace& space);

// Clips a ray to the box: returns false when it misses, else [t0, t1] with t0 >= ray.t_min.
bool clip_ray(const Ray& ray, const Box& box, double& t0, double& t1);

// A camera resolved against a volume: defaults filled in, basis orthonormalised.
class Camera {
public:
    Camera(const CameraSettings& settings, int width, int height, const Box& box);

    Ray pixel_ray(double x, double y) const;  // pixel centres at (x + 0.5, y + 0.5)
    glm::dvec3 forward() const { return forward_; }
    glm::dvec3 right() const { return right_; }
    glm::dvec3 up() const { return up_; }
    glm::dvec3 eye_dir() const { return -forward_; }
    glm::dvec3 eye() const { return eye_; }
    bool perspective() const { return perspective_; }
    // A camera-space vector (x right, y up, z toward the viewer) in world space.
    glm::dvec3 to_world(glm::dvec3 camera_space) const;
    // Projects a world point to continuous pixel coordinates; false when behind the eye.
    bool project(glm::dvec3 p, double& x, double& y) const;
    // World length covered by one pixel at point p (for screen-space bounds of spheres).
    double pixel_size_at(glm::dvec3 p) const;

    // This camera with its eye, target and basis carried into the volume's grid space by the
    // rigid map (core/README.md, Coordinates): its rays are the same rays, in grid coordinates,
    // so step lengths and pixel sizes are unchanged. The basis may become left-handed (a
    // flipped axis); nothing recomputes it, so that is harmless. A copy for the identity.
    Camera in_grid_space(const PhysicalSpace& space) const;

private:
    glm::dvec3 target_, forward_, right_, up_, eye_;
    double scale_;  // world units per pixel (ortho) or tangent units per pixel (perspective)
    int width_, height_;
    bool perspective_;
};

// Camera defaults resolved for a box: target at its centre, view height its diagonal,
// perspective distance two diagonals.
CameraSettings resolve_camera(const CameraSettings& settings, const Box& box);

// The scene's camera in world space, its defaults resolved against the volume's world_box.
Camera world_camera(const CameraSettings& settings, int width, int height, const Volume& volume);

}  // namespace vs
