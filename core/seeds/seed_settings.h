// The vocabulary of seeds as a scene states them: the seeds, the matte they make and the cut.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/maps/map_settings.h"

namespace vs {

struct Seed {
    glm::dvec3 position{0.0};
    double radius = 20.0;  // world units; may be +infinity
    // The seed's own maps, blended with the global ones by the seed's matte weight inside its
    // region (core/README.md, "Seeds with their own maps"); null: the global map (the paper).
    std::optional<OpacityMapSettings> opacity_map;
    std::optional<ColourMapSettings> colour_map;
    // This seed's cut plane normal, pointing away from the viewer; null: the cut's.
    std::optional<glm::dvec3> cut_normal;
    // The label map's label this seed acts on (core/maps/label_settings.h): its matte reaches only
    // that label's voxels; 0: every voxel, labelled or not.
    int label = 0;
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

// Which way the cut planes face: along `normal` (or a seed's own), or toward the viewer (the
// plane through each seed is perpendicular to the camera's viewing direction).
enum class CutFacing { normal, viewer };

struct CutSettings {
    bool enabled = false;
    CutFacing facing = CutFacing::normal;
    glm::dvec3 normal{0.0, 1.0, 0.0};  // points away from the viewer
    std::optional<double> r_cut;       // world units; default 2 voxel steps
    std::optional<std::array<double, 2>> values;  // selective cut: only V in [lo, hi]
    // Selective cut by label, beside the value range (both must hold): only voxels of
    // remove_labels are cut (empty: any label), and voxels of keep_labels never are.
    std::vector<int> remove_labels;
    std::vector<int> keep_labels;
    // What gamma falls to in front of a seed's plane inside its region: 0 removes what lies
    // there; null: the matte's mn, the paper's virtual cut (de-emphasised, not removed).
    std::optional<double> floor;
    bool operator==(const CutSettings&) const = default;
};

}  // namespace vs
