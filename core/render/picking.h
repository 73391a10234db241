// Picking in the rendered view: the first visible surface under a pixel.
#pragma once

#include <optional>
#include <vector>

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

// A pick over a volume held in parts (a data-parallel server's ranks, core/README.md,
// Data-parallel rendering): each part gives the values of the samples along the pixel's ray
// that it owns, 0 at the others (one per sample of the whole ray, at the positions one
// process samples), so the parts' values summed are the one-process ray's; the picks below
// then composite those values as pick_surface and pick_displayed_surface do, and find the
// same point. A whole volume's pick_ray_values are the whole ray's. No label map is drawn
// (a data-parallel render draws none).
std::vector<float> pick_ray_values(const Scene& scene, const VolumePtr& volume, double x, double y);
std::optional<glm::dvec3> pick_surface_along(const Scene& scene, const VolumePtr& volume, double x, double y,
                                              const std::vector<float>& values, double threshold = kPickThreshold);
std::optional<glm::dvec3> pick_displayed_surface_along(const Scene& scene, const VolumePtr& volume, double x, double y,
                                                       const std::vector<float>& values,
                                                       double fraction = kPickFraction,
                                                       double min_alpha = kPickMinAlpha);

}  // namespace vs
