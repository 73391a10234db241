// Label map fixtures: grids placed in world space, a labelled ball on them, scans in memory.
#include "label_fixture_helpers.h"

#include <cmath>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "core/labels/label_volume.h"

namespace vs::test {

StoredGrid placed_grid(glm::ivec3 dims, glm::dvec3 spacing, glm::dmat3 directions, glm::dvec3 origin) {
    StoredGrid g;
    g.dims = dims;
    g.spacing = spacing;
    g.space.directions = directions;
    g.space.origin = origin;
    g.space.anatomical = true;
    g.values.assign(std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z), 0.0f);
    return g;
}

bool Ball::contains(glm::dvec3 p) const { return glm::length(p - centre) <= radius; }

glm::dvec3 voxel_world(const StoredGrid& g, glm::ivec3 index) {
    return g.space.world_from_grid(glm::dvec3(index) * g.spacing);
}

StoredGrid with_ball(StoredGrid g, const Ball& ball, float label) {
    std::size_t n = 0;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i, ++n) g.values[n] = ball.contains(voxel_world(g, {i, j, k})) ? label : 0.0f;
    return g;
}

VolumePtr scan_volume(const StoredGrid& g) {
    auto volume = std::make_shared<Volume>(g.dims.x, g.dims.y, g.dims.z, g.spacing, g.values, ScalarType::f32, "scan");
    volume->set_physical_space(g.space);
    return volume;
}

void expect_label_error(const std::function<void()>& action, const std::vector<std::string>& parts) {
    try {
        action();
        ADD_FAILURE() << "no LabelError";
    } catch (const LabelError& e) {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "'" << part << "' not in: " << e.what();
    }
}

glm::dmat3 rotation(glm::dvec3 axis, double degrees) {
    const glm::dvec3 u = glm::normalize(axis);
    const double a = degrees * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
    // Rodrigues' formula, column by column (glm is column-major).
    glm::dmat3 r;
    for (int col = 0; col < 3; ++col) {
        glm::dvec3 e(0.0);
        e[col] = 1.0;
        r[col] = e * c + glm::cross(u, e) * s + u * glm::dot(u, e) * (1.0 - c);
    }
    return r;
}

StoredGrid label_scan_grid() {
    glm::dmat3 d(1.0);
    d[0] = {-1.0, 0.0, 0.0};
    StoredGrid g = placed_grid({40, 36, 30}, {1.0, 1.2, 0.9}, d, {49.0, -5.0, 3.0});
    for (std::size_t n = 0; n < g.values.size(); ++n) g.values[n] = float(n % 1000);
    return g;
}

}  // namespace vs::test
