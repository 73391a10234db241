// The maps a newly planted seed starts with: an opacity band around the value under it and a
// colour of its own, so the structure that was clicked shows at once (core/README.md, "Seeds
// with their own maps").
#pragma once

#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/maps/map_settings.h"
#include "core/volume/volume.h"

namespace vs {

struct FocusMaps {
    OpacityMapSettings opacity;  // a "trapezoid" template: editable by its parameters
    ColourMapSettings colour;    // explicit keys over the band, in the seed's palette colour
    double centre = 0.0;         // the value under the seed (trilinear)
    double half_width = 0.0;     // half the band's plateau, from the spread around the seed
};

// The peak opacity of a focus band, per voxel step: 0.4 makes a structure a few voxels thick a
// solid, shaded surface (five steps hold 92%), while one that fills the seed's sphere reads as
// a body thinning toward the sphere's edge (where the matte blends back to the global maps)
// rather than an opaque wall at its front. The band's half-width stays within these fractions
// of the value range: wide enough to hold the structure's noise, narrow enough to leave its
// neighbours out.
inline constexpr double kFocusOpacity = 0.4;
inline constexpr double kFocusMinHalfWidth = 0.01, kFocusMaxHalfWidth = 0.1;
// How far around the seed, in voxel steps, the spread is measured (the seed's radius if smaller):
// the structure under the click, not everything the seed's sphere holds, and a bounded read
// (at most 7^3 voxels) however large the radius.
inline constexpr double kFocusSpreadSteps = 3.0;

// The focus maps for seed number `seed_index` (0-based; the palette repeats) at world position
// `position` (world space, as the scene's seeds) with radius `radius` (any value, infinite or 0
// included: the spread is read within min(radius, kFocusSpreadSteps voxel steps), or that many
// steps when the radius is not positive and finite). Deterministic and finite for any input: a
// position outside the box reads the nearest border values, a non-finite coordinate is taken as 0.
FocusMaps seed_focus_maps(const Volume& volume, glm::dvec3 position, double radius, int seed_index);

// What seed_focus_maps reads of the voxels: the value under the seed (trilinear), the voxels
// whose centres lie within the spread's reach (in no particular order: only their quartiles
// count) and the voxel nearest the seed (which stands in when the reach holds no centre).
struct FocusReading {
    std::optional<double> centre;
    std::vector<float> around;
    std::optional<float> nearest;
};

// The reading of `volume`. A part of a data-parallel volume (Volume::part) reads in the whole
// grid's space and keeps only what it owns (VolumePart::owns: the centre's point, the voxels'
// centres), so the parts' readings joined are the whole volume's, exactly.
FocusReading read_focus(const Volume& volume, glm::dvec3 position, double radius);

// The maps of a whole reading over the whole volume's value range; throws std::invalid_argument
// when the reading lacks the centre (or, with no voxel around, the nearest voxel).
FocusMaps focus_maps_from(const FocusReading& reading, ValueRange range, int seed_index);

// The seed palette's colour for a seed number (linear RGB in [0, 1]; distinct for the first
// kSeedPaletteSize seeds, then repeating).
inline constexpr int kSeedPaletteSize = 8;
glm::dvec3 seed_palette_colour(int seed_index);

}  // namespace vs
