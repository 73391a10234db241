// Spacing and orthonormal directions from a header's axis vectors, with sheared grids refused.
#include "core/io/file_geometry.h"

#include "core/volume/volume_box.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace vs::io {

namespace {

constexpr double kPerpendicularTolerance = 1e-4;  // as PhysicalSpace::problem() accepts

// A unit vector perpendicular to `a` (for completing a basis from one known direction).
glm::dvec3 any_perpendicular(glm::dvec3 a) {
    const glm::dvec3 helper = std::abs(a.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

}  // namespace

FileGeometry geometry_from_axes(const LoadContext& ctx, const glm::dmat3& axes, glm::dvec3 origin,
                                bool anatomical, glm::dvec3 fallback_spacing, const AxisSource& source) {
    FileGeometry g;
    glm::dmat3 d(1.0);
    bool known[3];
    std::string degenerate;
    for (int a = 0; a < 3; ++a) {
        for (int r = 0; r < 3; ++r)
            if (!std::isfinite(axes[a][r])) ctx.fail("the axis directions in the header are not finite numbers");
        const double length = glm::length(axes[a]);
        known[a] = length > 0.0;
        g.spacing[a] = known[a] ? length : fallback_spacing[a];
        if (known[a]) d[a] = axes[a] / length;
        if (!known[a] && (source.given >> a & 1u) && degenerate.empty())
            degenerate = "grid axis " + std::to_string(a) + " has a zero direction";
    }
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(origin[a])) ctx.fail("the origin in the header is not a finite point");
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b)
            if (known[a] && known[b] && std::abs(glm::dot(d[a], d[b])) > 1.0 - 1e-9 && degenerate.empty())
                degenerate = "grid axes " + std::to_string(a) + " and " + std::to_string(b) + " are parallel";
    if (!degenerate.empty()) {
        ctx.note(std::string(source.field) + " is degenerate (" + degenerate +
                 "), so it says nothing about the patient: the grid is placed unrotated at its origin, "
                 "as for a file that states no orientation");
        g.space.origin = origin;
        return g;
    }
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            const double cosine = glm::dot(d[a], d[b]);
            if (known[a] && known[b] && std::abs(cosine) > kPerpendicularTolerance) {
                std::ostringstream m;
                m << "grid axes " << a << " and " << b << " are at "
                  << std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi
                  << " degrees, not 90: a sheared grid (e.g. a tilted CT gantry) would need "
                     "resampling, which is not supported; resample it to an orthogonal grid first";
                ctx.fail(m.str());
            }
        }
    // Complete missing axes into a right-handed basis with the known ones (d0 = d1 x d2 cyclically).
    const int known_count = int(known[0]) + int(known[1]) + int(known[2]);
    for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        if (known_count == 2 && !known[a]) d[a] = glm::normalize(glm::cross(d[b], d[c]));
        if (known_count == 1 && known[a]) {
            d[b] = any_perpendicular(d[a]);
            d[c] = glm::cross(d[a], d[b]);
        }
    }
    // Gram-Schmidt removes the rounding left within the tolerance (a float header's matrix), so
    // the transpose is the inverse to double precision. Exact for signed permutations.
    d[1] = glm::normalize(d[1] - glm::dot(d[1], d[0]) * d[0]);
    const glm::dvec3 third = glm::normalize(glm::cross(d[0], d[1]));
    d[2] = glm::dot(third, d[2]) >= 0.0 ? third : -third;
    g.space.origin = origin;
    g.space.directions = d;
    g.space.anatomical = anatomical;
    return g;
}

namespace {

std::string vec3_text(glm::dvec3 v) {
    std::ostringstream s;
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
}

}  // namespace

FileGeometry overridden_geometry(const FileGeometry& file, const LoadOptions& options, const std::string& source,
                                 std::vector<std::string>& notes) {
    FileGeometry g = file;
    auto note = [&](const char* key, glm::dvec3 from, glm::dvec3 to) {
        if (from != to) notes.push_back(source + ": " + key + " " + vec3_text(to) + " overrides the stored " + vec3_text(from));
    };
    if (options.spacing) {
        note("volume.spacing", file.spacing, *options.spacing);
        g.spacing = *options.spacing;
    }
    if (options.origin) {
        note("volume.origin", file.space.origin, *options.origin);
        g.space.origin = *options.origin;
    }
    if (!options.orientation.empty()) {
        std::string problem;
        const auto directions = directions_from_code(options.orientation, &problem);
        if (!directions || options.orientation.size() != 3) {
            throw std::invalid_argument("volume.orientation: " +
                                        (directions ? "orientation \"" + options.orientation + "\" needs three letters" : problem));
        }
        g.space.directions = *directions;
        g.space.anatomical = true;
        const std::string stored = orientation_code(file.space) + (file.space.anatomical ? "" : " (assumed; the file states none)");
        if (g.space.directions != file.space.directions || !file.space.anatomical)
            notes.push_back(source + ": volume.orientation " + orientation_code(g.space) + " overrides the stored " + stored);
    }
    return g;
}

VolumePtr make_volume(const LoadContext& ctx, int nx, int ny, int nz, glm::dvec3 spacing,
                      VoxelStorage voxels, ScalarType source_type) {
    return make_volume(ctx, nx, ny, nz, FileGeometry{spacing, PhysicalSpace{}}, std::move(voxels), source_type);
}

VolumePtr make_volume(const LoadContext& ctx, int nx, int ny, int nz, const FileGeometry& file_geometry,
                      VoxelStorage voxels, ScalarType source_type, std::string modality,
                      ValueCalibration calibration) {
    std::vector<std::string> notes = ctx.notes();
    try {
        const FileGeometry geometry = overridden_geometry(file_geometry, ctx.options(), ctx.path(), notes);
        // A box read (LoadContext::read_box) holds the box, placed where copy_box would put it.
        const GridBox box = ctx.box().value_or(GridBox{{0, 0, 0}, {nx, ny, nz}});
        const glm::ivec3 n = box.size();
        auto volume = std::make_shared<Volume>(n.x, n.y, n.z, geometry.spacing, std::move(voxels), source_type,
                                               display_name(ctx.path()));
        volume->set_physical_space(box_space(geometry.space, geometry.spacing, box.lo));
        volume->set_modality(std::move(modality));
        volume->set_value_calibration(std::move(calibration));
        for (std::string& note : notes) volume->add_note(std::move(note));
        volume->set_frame_count(ctx.frames());
        return volume;
    } catch (const std::invalid_argument& e) {
        ctx.fail(e.what());
    }
}

}  // namespace vs::io
