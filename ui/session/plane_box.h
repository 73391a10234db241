// Where the slicer's plane cuts the volume box, for drawing it in the render view. No ImGui or GL here.
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/view/camera.h"
#include "core/view/slice.h"

namespace vs::ui {

// The polygon where the plane meets the box, in order around it; empty when they do not meet.
std::vector<glm::dvec3> plane_box_polygon(const SlicePlane& plane, const Box& box);

}  // namespace vs::ui
