// The rigid map between grid space and physical (world) space, and its validity check.
#include "physical_space.h"

#include <cctype>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace vs {

bool PhysicalSpace::is_identity() const {
    return origin == glm::dvec3(0.0) && directions == glm::dmat3(1.0);
}

// The directions are orthonormal (problem() is checked when a volume takes them), so the
// inverse is the transpose.
glm::dvec3 PhysicalSpace::grid_from_world(glm::dvec3 p) const {
    return glm::transpose(directions) * (p - origin);
}

glm::dvec3 PhysicalSpace::grid_direction(glm::dvec3 world_dir) const {
    return glm::transpose(directions) * world_dir;
}

std::string orientation_code(const PhysicalSpace& space) {
    // LPS world: +x points to the patient's left, +y posterior, +z superior.
    static constexpr char kPositive[] = {'L', 'P', 'S'}, kNegative[] = {'R', 'A', 'I'};
    std::string code;
    for (int a = 0; a < 3; ++a) {
        const glm::dvec3 d = space.directions[a];
        int major = 0;
        for (int r = 1; r < 3; ++r)
            if (std::abs(d[r]) > std::abs(d[major])) major = r;
        code += d[major] >= 0.0 ? kPositive[major] : kNegative[major];
    }
    return code;
}

std::optional<glm::dmat3> directions_from_code(std::string_view code, std::string* problem) {
    auto refuse = [&](const std::string& why) -> std::optional<glm::dmat3> {
        if (problem) *problem = "orientation \"" + std::string(code) + "\" " + why;
        return std::nullopt;
    };
    if (code.empty() || code.size() > 3) return refuse("needs one letter per grid axis, such as LPS or RAS");
    // Letter pairs in LPS world order: +x / -x, +y / -y, +z / -z.
    static constexpr std::string_view kLetters = "LRPASI";
    glm::dmat3 d(1.0);
    bool used[3] = {false, false, false};
    for (std::size_t a = 0; a < code.size(); ++a) {
        const auto n = kLetters.find(char(std::toupper(static_cast<unsigned char>(code[a]))));
        if (n == std::string_view::npos) return refuse("has a letter that is not one of L, R, P, A, S, I");
        if (used[n / 2]) return refuse("names the " + std::string(n / 2 == 0 ? "L-R" : n / 2 == 1 ? "P-A" : "S-I") + " axis twice");
        used[n / 2] = true;
        d[int(a)] = glm::dvec3(0.0);
        d[int(a)][int(n / 2)] = n % 2 == 0 ? 1.0 : -1.0;
    }
    return d;
}

const char* PhysicalSpace::problem() const {
    for (int a = 0; a < 3; ++a) {
        if (!std::isfinite(origin[a])) return "the origin is not finite";
        for (int b = 0; b < 3; ++b)
            if (!std::isfinite(directions[a][b])) return "the axis directions are not finite";
    }
    constexpr double kTolerance = 1e-4;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(glm::length(directions[a]) - 1.0) > kTolerance)
            return "an axis direction is not a unit vector";
        for (int b = a + 1; b < 3; ++b)
            if (std::abs(glm::dot(directions[a], directions[b])) > kTolerance)
                return "the axis directions are not perpendicular (a sheared grid is not supported)";
    }
    return nullptr;
}

}  // namespace vs
