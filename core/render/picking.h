// Picking in the rendered view: the first visible surface under a pixel.
#pragma once

#include <optional>

#include <glm/vec3.hpp>

#include "core/labels/label_look.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs {

// The defaults of the picks below: half the opacity a ray ends with, and 2% of opacity to be
// anything at all.
inline constexpr double kPickThreshold = 0.5, kPickFraction = 0.5, kPickMinAlpha = 0.02;

// The first sample along the ray of image pixel coordinates (x, y) (continuous: the centre of
// pixel (i, j) is (i + 0.5, j + 0.5)) where the accumulated opacity reaches `threshold`, with the
// scene's maps and matte exactly as the renderer composites them; nullopt when the ray leaves
// the volume first. The point is in world space (core/README.md, Coordinates). The scene must
// be valid and `volume` the one its settings name; `labels`, the label map the render draws (a
// hidden label is not picked), or null.
std::optional<glm::dvec3> pick_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                        double threshold = kPickThreshold, const LabelLayer* labels = nullptr);

// The surface the pixel displays: the first sample where the accumulated opacity reaches
// `fraction` of the opacity the ray ends with, so a surface the matte dims (mn small) is still
// found; nullopt when the pixel's final opacity is below `min_alpha` (nothing visible there).
std::optional<glm::dvec3> pick_displayed_surface(const Scene& scene, const VolumePtr& volume, double x, double y,
                                                 double fraction = kPickFraction, double min_alpha = kPickMinAlpha,
                                                 const LabelLayer* labels = nullptr);

}  // namespace vs
