// The slicer's seed handles: where each seed's marker and circle are on the slice, which one a
// press lands on, and the seed a marker or circle drag makes. No ImGui or GL here.
//
// Gestures (the help overlay lists them): a press within kMarkerGrabPx of a seed's centre grabs
// its marker (drag: move the seed in the plane); a press within kCircleGrabPx of its circle
// grabs the circle (drag: set r so the circle follows the cursor). Anything else turns the plane.
#pragma once

#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/view/slice.h"

namespace vs::ui {

inline constexpr double kMarkerGrabPx = 8.0;
inline constexpr double kCircleGrabPx = 5.0;

enum class HandlePart { none, marker, circle };

struct HandleHit {
    int seed = -1;
    HandlePart part = HandlePart::none;
};

// Seed i on a w x h slice image: its projection's pixel coordinates and the radius in pixels
// of the circle where its sphere meets the plane (0: they do not meet; infinite radius: 0).
struct SeedOnSlice {
    glm::dvec2 centre;
    double circle_px = 0.0;
};
std::vector<SeedOnSlice> seeds_on_slice(const SlicePlane& plane, const std::vector<Seed>& seeds, int w, int h);

// The handle under `cursor`: markers before circles, the selected seed before others, then the
// nearest.
HandleHit hit_seed_handle(const std::vector<SeedOnSlice>& seeds, glm::dvec2 cursor, int selected);

// The seed moved by a marker drag from slice pixel `from` to `to`: shifted in the plane by the
// same world offset, keeping its distance from the plane.
glm::dvec3 dragged_seed_position(const SlicePlane& plane, glm::dvec3 seed, glm::dvec2 from, glm::dvec2 to, int w, int h);

// The radius whose sphere meets the plane in a circle through slice pixel `at`.
double radius_through(const SlicePlane& plane, glm::dvec3 seed, glm::dvec2 at, int w, int h);

}  // namespace vs::ui
