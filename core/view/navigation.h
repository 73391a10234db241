// Mouse navigation maths shared by the explorer's views: arcball, orbit, zoom, pan, slice moves.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/view/camera.h"
#include "core/view/slice.h"

namespace vs {

// Shoemake's arcball: a point of a w x h view (row 0 at the top) on the unit sphere in view
// space (x right, y up, z toward the viewer); points outside the ball go to its rim.
glm::dvec3 arcball_point(glm::dvec2 p, double w, double h);

// The view-space rotation that carries the ball point under `from` to the one under `to`.
glm::dquat arcball_rotation(glm::dvec2 from, glm::dvec2 to, double w, double h);

// A view-space rotation expressed in world space for a view with this basis.
glm::dquat view_to_world(const glm::dquat& q, glm::dvec3 right, glm::dvec3 up, glm::dvec3 forward);

// Orbits the camera about its target so that the volume turns as the arcball drag says.
// `settings` is resolved (resolve_camera) and returned with a re-orthonormalised basis.
CameraSettings orbit_camera(const CameraSettings& settings, glm::dvec2 from, glm::dvec2 to, int w, int h);

// Zooms by `factor` (> 1 magnifies): view height (orthographic) or eye distance (perspective).
CameraSettings zoom_camera(const CameraSettings& settings, double factor);

// Moves the target so that the content follows a drag of `delta` pixels of an image h tall.
CameraSettings pan_camera(const CameraSettings& settings, glm::dvec2 delta, int h);

// Turns the slice plane about its centre as the arcball drag says.
SlicePlane rotate_slice(const SlicePlane& plane, glm::dvec2 from, glm::dvec2 to, int w, int h);

// Moves the slice centre in its plane so that the content follows a drag of `delta` pixels
// of a slice image h tall.
SlicePlane pan_slice(const SlicePlane& plane, glm::dvec2 delta, int h);

// Moves the plane by `distance` world units along its normal (away from the viewer).
SlicePlane push_slice(const SlicePlane& plane, double distance);

}  // namespace vs
