// How the renderer draws a label map: each label's colour and opacity scale (zero: hidden), and how its colour meets the colour map's.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_volume.h"

namespace vs {

// How a label's colour meets the colour map's (core/README.md, Labels).
enum class LabelColourMode {
    replace,  // the label's colour instead of the colour map's
    tint,     // the colour map's times the label's
    off,      // the colour map's alone: labels only show and hide
};

// One label as the renderer draws it.
struct LabelStyle {
    glm::vec3 colour{1.0f};
    // Scales the sample's opacity, in [0, 1]: 0 hides the label. Never above 1, so that every
    // transparency test the renderer makes from values alone (empty-space skipping, the lazy
    // cache's chunk ranges) still holds with labels drawn.
    float opacity = 1.0f;
    bool operator==(const LabelStyle&) const = default;
};

// Every label's style, resolved from the scene's label settings and the label table: what a
// composite reads per sample, and part of the composite key (a change re-composites).
struct LabelLook {
    LabelColourMode mode = LabelColourMode::replace;
    // Indexed by label value; entry 0 is the unlabelled voxels' (its colour unused: they keep
    // the colour map's). Labels past the end are drawn as unlabelled.
    std::vector<LabelStyle> styles{LabelStyle{}};
    bool operator==(const LabelLook&) const = default;

    const LabelStyle& style(std::uint16_t label) const {
        return label < styles.size() ? styles[label] : styles[0];
    }
};

// A label map drawn with the scan: the map (on the scan's grid) and its look. The renderer
// takes it beside the volume (RenderPolicy::labels); a new map means new samples, a new look
// only a re-composite.
struct LabelLayer {
    std::shared_ptr<const LabelVolume> map;
    LabelLook look;
};

}  // namespace vs
