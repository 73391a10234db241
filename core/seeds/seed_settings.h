// The vocabulary of seeds as a scene states them: the seeds, the matte they make and the cut.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace vs {

struct Seed {
    glm::dvec3 position{0.0};
    double radius = 20.0;  // world units; may be +infinity
    bool operator==(const Seed&) const = default;
};

struct MatteSettings {
    // Off unless a scene asks: with the matte on and no seeds, gamma = mn fades everything.
    bool enabled = false;
    double mn = 0.2;
    double mx = 1.0;
    bool enhance_opacity = true;
    bool desaturate = false;
    std::vector<Seed> seeds;
    bool operator==(const MatteSettings&) const = default;
};

struct CutSettings {
    bool enabled = false;
    glm::dvec3 normal{0.0, 1.0, 0.0};  // points away from the viewer
    std::optional<double> r_cut;       // world units; default 2 voxel steps
    std::optional<std::array<double, 2>> values;  // selective cut: only V in [lo, hi]
    bool operator==(const CutSettings&) const = default;
};

}  // namespace vs
