// The focus maps: the value under a seed, the robust spread around it, and the seed palette.
#include "focus_maps.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/volume/trilinear.h"

namespace vs {
namespace {

// Where a volume's voxels sit in the grid it reads for: its own, or for a part of a
// data-parallel volume the whole grid (whose map, dims and ownership the part knows).
struct GridFrame {
    const VolumePart* part = nullptr;
    glm::ivec3 n{0};     // the whole grid's dims
    glm::ivec3 offset{0};  // the whole-grid index of the volume's first voxel
    const PhysicalSpace* space = nullptr;
    explicit GridFrame(const Volume& v)
        : part(v.part() ? &*v.part() : nullptr), n(part ? part->whole_dims : v.dims()),
          offset(part ? part->held.lo : glm::ivec3(0)), space(part ? &part->whole_space : &v.physical_space()) {}
    bool owns(glm::ivec3 voxel) const { return !part || part->owns(glm::dvec3(voxel)); }
};

// Appends the values of the voxels whose centres lie within `reach` (world units) of
// whole-grid voxel point q and that `volume` owns. The reach is at most kFocusSpreadSteps voxel
// steps, so this reads at most 7^3 voxels, whatever the seed's radius.
void neighbourhood(const Volume& v, const GridFrame& grid, glm::dvec3 q, double reach, std::vector<float>& values) {
    const glm::ivec3 n = grid.n;
    const glm::dvec3 sp = v.spacing();
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
        const double c = std::clamp(q[a], 0.0, double(n[a] - 1));
        const double r = reach / sp[a];
        lo[a] = std::clamp(int(std::ceil(c - r)), 0, n[a] - 1);
        hi[a] = std::clamp(int(std::floor(c + r)), 0, n[a] - 1);
        lo[a] = std::min(lo[a], int(std::lround(c)));
        hi[a] = std::max(hi[a], int(std::lround(c)));
    }
    const double reach2 = reach * reach;
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i) {
                const glm::dvec3 d = (glm::dvec3(i, j, k) - q) * sp;
                if (d.x * d.x + d.y * d.y + d.z * d.z > reach2 || !grid.owns({i, j, k})) continue;
                const glm::ivec3 l = glm::ivec3(i, j, k) - grid.offset;
                values.push_back(v.at(l.x, l.y, l.z));
            }
}

// The interquartile range of `values` (nearest-rank quartiles; reorders them).
double interquartile_range(std::vector<float>& values) {
    const auto rank = [&](double f) {
        const std::size_t i = std::min(values.size() - 1, std::size_t(f * double(values.size() - 1) + 0.5));
        std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(i), values.end());
        return double(values[i]);
    };
    const double q1 = rank(0.25);
    const double q3 = rank(0.75);
    return std::max(q3 - q1, 0.0);
}

}  // namespace

glm::dvec3 seed_palette_colour(int seed_index) {
    // Okabe and Ito's colour-blind-safe palette (without black), then white-ish grey: hues a
    // viewer tells apart on the grey and bone of the default CT maps.
    static constexpr std::array<glm::dvec3, kSeedPaletteSize> palette = {{
        {0.90, 0.62, 0.00},  // orange
        {0.34, 0.71, 0.91},  // sky blue
        {0.00, 0.62, 0.45},  // bluish green
        {0.94, 0.89, 0.26},  // yellow
        {0.00, 0.45, 0.70},  // blue
        {0.84, 0.37, 0.00},  // vermilion
        {0.80, 0.47, 0.65},  // reddish purple
        {0.60, 0.60, 0.60},  // grey
    }};
    const int k = ((seed_index % kSeedPaletteSize) + kSeedPaletteSize) % kSeedPaletteSize;
    return palette[std::size_t(k)];
}

FocusReading read_focus(const Volume& volume, glm::dvec3 position, double radius) {
    volume.require_voxels("a seed's focus maps");
    const GridFrame grid(volume);
    FocusReading out;
    glm::dvec3 q = grid.space->grid_from_world(position) / volume.spacing();
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(q[a])) q[a] = 0.0;
    // The value under the seed, clamped to the whole box, read by the part that owns the point
    // (clamping first changes nothing: the trilinear fetch clamps the same way).
    const glm::dvec3 c = glm::clamp(q, glm::dvec3(0.0), glm::dvec3(grid.n - 1));
    if (!grid.part || grid.part->owns(c)) out.centre = double(sample_trilinear(volume, c - glm::dvec3(grid.offset)));
    const double step = volume.voxel_step();
    const double r = std::isfinite(radius) && radius > 0.0 ? radius : kFocusSpreadSteps * step;
    neighbourhood(volume, grid, q, std::min(r, kFocusSpreadSteps * step), out.around);
    // The voxel nearest the seed, which stands in when no voxel centre lies within the reach.
    glm::ivec3 nearest;
    for (int a = 0; a < 3; ++a) nearest[a] = std::clamp(int(std::lround(q[a])), 0, grid.n[a] - 1);
    if (grid.owns(nearest)) {
        const glm::ivec3 l = nearest - grid.offset;
        out.nearest = volume.at(l.x, l.y, l.z);
    }
    return out;
}

FocusMaps seed_focus_maps(const Volume& volume, glm::dvec3 position, double radius, int seed_index) {
    return focus_maps_from(read_focus(volume, position, radius), volume.range(), seed_index);
}

FocusMaps focus_maps_from(const FocusReading& reading, ValueRange range, int seed_index) {
    if (!reading.centre) throw std::invalid_argument("a seed's focus maps: no value under the seed was read");
    std::vector<float> values = reading.around;
    if (values.empty()) {
        if (!reading.nearest) throw std::invalid_argument("a seed's focus maps: the voxel nearest the seed was not read");
        values.push_back(*reading.nearest);
    }
    FocusMaps out;
    const double span = double(range.span());
    const double centre = *reading.centre;
    // A constant volume has no span to take fractions of: a band one unit wide still marks it.
    const double unit = span > 0.0 ? span : std::max(1.0, std::abs(centre));
    const double half = std::clamp(interquartile_range(values), kFocusMinHalfWidth * unit,
                                   kFocusMaxHalfWidth * unit);
    out.centre = centre;
    out.half_width = half;
    // A plateau over the spread (the structure's own values at full peak) with soft edges of the
    // same width, so a neighbouring tissue a little outside the band fades in rather than jumps.
    out.opacity.source = OpacityTemplateSource{
        "trapezoid", {{"lo", centre - half}, {"hi", centre + half}, {"edge", half}, {"opacity", kFocusOpacity}}};
    out.opacity.interpolation = OpacityInterpolation::linear;
    // The palette colour at the centre, darker below and lighter above, so shading is not the
    // only cue to the values inside the band.
    const glm::dvec3 c = seed_palette_colour(seed_index);
    out.colour.source = ColourKeys{
        {centre - 2.0 * half, c * 0.6}, {centre, c}, {centre + 2.0 * half, c + (glm::dvec3(1.0) - c) * 0.4}};
    out.colour.space = ColourSpace::oklab;
    return out;
}

}  // namespace vs

