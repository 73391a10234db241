// Matte settings for the first seed of a scene, chosen so that its region clearly stands out in
// the current view. No ImGui or GL here.
//
// The rule: r is 12% of the height the render view shows (the sphere's outline spans about a
// quarter of the view), never below 3 voxel steps nor above a quarter of the box diagonal;
// mn = 0.1 keeps the rest as faint context (a tenth of its opacity), mx = 1.5 with opacity
// enhancement makes the seed's region denser than the unmatted data. Measured on the head
// phantom (tests/explorer_session/first_seed_test.cpp): the mean luminance of the render inside
// the seed's screen footprint is several times the mean outside it.
#pragma once

#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "ui/session/seed_edits.h"

namespace vs::ui {

inline constexpr double kFirstSeedViewFraction = 0.12;
inline constexpr double kFirstSeedMn = 0.1;
inline constexpr double kFirstSeedMx = 1.5;

// The world height the scene's camera shows at its target.
double view_height(const Scene& scene, const Volume& volume);

// When the scene has no seeds yet: sets mn, mx, opacity enhancement and the radius new seeds get
// by the rule above. Returns false (nothing changes) when there already is a seed.
bool apply_first_seed_defaults(Scene& scene, const Volume& volume, SeedTool& tool);

}  // namespace vs::ui
