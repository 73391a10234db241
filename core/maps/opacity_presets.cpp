// The opacity preset table; values per voxel step, so thin shells need high opacities.
#include "opacity_presets.h"

namespace vs {

const std::vector<OpacityPreset>& opacity_presets() {
    using I = OpacityInterpolation;
    // CThead: air 0..300, soft tissue 1000..1100, bone 1500..2600. Values between air and
    // tissue occur only at the skin (partial volume), so a band there shows the skin surface.
    static const std::vector<OpacityPreset> presets = {
        {"ct-skin", I::monotone_cubic, false, {{0, 0}, {500, 0}, {900, 0.5}, {3272, 0.5}}},
        {"ct-bone", I::monotone_cubic, false, {{0, 0}, {1400, 0}, {2000, 0.4}, {2600, 0.8}, {3272, 0.8}}},
        {"ct-skin-bone", I::monotone_cubic, false,
         {{0, 0}, {500, 0}, {800, 0.1}, {1000, 0}, {1400, 0}, {2000, 0.4}, {2600, 0.8}, {3272, 0.8}}},
        // The same three in Hounsfield units (CThead numbers are about HU + 1024).
        {"ct-hu-skin", I::monotone_cubic, false, {{-1024, 0}, {-524, 0}, {-124, 0.5}, {2248, 0.5}}},
        {"ct-hu-bone", I::monotone_cubic, false, {{-1024, 0}, {376, 0}, {976, 0.4}, {1576, 0.8}, {2248, 0.8}}},
        {"ct-hu-skin-bone", I::monotone_cubic, false,
         {{-1024, 0}, {-524, 0}, {-224, 0.1}, {-24, 0}, {376, 0}, {976, 0.4}, {1576, 0.8}, {2248, 0.8}}},
        // T1 MRI: background and CSF dark, tissue bright; intensities have no fixed units.
        {"mri-brain", I::monotone_cubic, true, {{0, 0}, {0.1, 0}, {0.3, 0.05}, {0.6, 0.2}, {1, 0.5}}},
        {"mri-surface", I::monotone_cubic, true, {{0, 0}, {0.08, 0}, {0.2, 0.6}, {1, 0.6}}},
        // The sphere phantom is 1 - distance / radius: its surface is the value 0.
        {"sphere-shell", I::linear, false, {{-0.05, 0}, {0, 0.8}, {0.05, 0}}},
        {"sphere-solid", I::linear, false, {{-0.02, 0}, {0, 0.2}, {1, 0.2}}},
        // Marschner-Lobb's test surface is its 0.5 isovalue.
        {"marschner-lobb", I::monotone_cubic, false, {{0.45, 0}, {0.5, 0.8}, {0.55, 0}}},
        {"linear-ramp", I::linear, true, {{0, 0}, {1, 1}}},
    };
    return presets;
}

const OpacityPreset* find_opacity_preset(std::string_view name) {
    for (const OpacityPreset& p : opacity_presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::string opacity_preset_names() {
    std::string names;
    for (const OpacityPreset& p : opacity_presets()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
}

}  // namespace vs
