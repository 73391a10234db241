// The colour preset table. Kept in C++ rather than read from assets so the core needs no files
// at run time and no build step to embed them; a test checks the exported JSON stays equal.
#include "colour_presets.h"

namespace vs {

const std::vector<ColourPreset>& colour_presets() {
    static const std::vector<ColourPreset> presets = {
        {"grayscale", ColourSpace::rgb, true, {{0, {0, 0, 0}}, {1, {1, 1, 1}}}},
        // matplotlib "bone": piecewise linear in RGB with breaks at 0.365 and 0.746.
        {"bone", ColourSpace::rgb, true,
         {{0, {0, 0, 0}},
          {0.365079, {0.319444, 0.319444, 0.444444}},
          {0.746032, {0.652778, 0.777778, 0.777778}},
          {1, {1, 1, 1}}}},
        // matplotlib "hot": black, red, yellow, white.
        {"hot", ColourSpace::rgb, true,
         {{0, {0.0416, 0, 0}}, {0.365079, {1, 0, 0}}, {0.746032, {1, 1, 0}}, {1, {1, 1, 1}}}},
        // Moreland's diverging map as ParaView ships it ("Cool to Warm"); ParaView interpolates it
        // in its "Diverging" space, for which Oklab is the nearest perceptual space we have.
        {"cool-warm", ColourSpace::oklab, true,
         {{0, {0.231373, 0.298039, 0.752941}}, {0.5, {0.865, 0.865, 0.865}}, {1, {0.705882, 0.015686, 0.149020}}}},
        // matplotlib "viridis" at nine evenly spaced stops; RGB between stops this close is
        // within a few 8-bit levels of the full table.
        {"viridis", ColourSpace::rgb, true,
         {{0.000, {0.267004, 0.004874, 0.329415}},
          {0.125, {0.278826, 0.175490, 0.483397}},
          {0.250, {0.229739, 0.322361, 0.545706}},
          {0.375, {0.172719, 0.448791, 0.557885}},
          {0.500, {0.127568, 0.566949, 0.550556}},
          {0.625, {0.157851, 0.683765, 0.501686}},
          {0.750, {0.369214, 0.788888, 0.382914}},
          {0.875, {0.678489, 0.863742, 0.189503}},
          {1.000, {0.993248, 0.906157, 0.143936}}}},
        // CThead units: air below 300, soft tissue about 1000..1100, bone 1500..2600.
        {"ct-skin-bone", ColourSpace::rgb, false,
         {{0, {0, 0, 0}},
          {500, {0.55, 0.25, 0.15}},
          {900, {0.93, 0.70, 0.58}},
          {1150, {0.93, 0.70, 0.58}},
          {1400, {0.90, 0.82, 0.66}},
          {2000, {1.00, 0.96, 0.88}},
          {3272, {1, 1, 1}}}},
        {"ct-bone", ColourSpace::rgb, false,
         {{0, {0, 0, 0}}, {1400, {0.55, 0.42, 0.30}}, {2000, {0.90, 0.84, 0.72}}, {3272, {1, 1, 1}}}},
        // The two CT maps above in Hounsfield units (CThead numbers are about HU + 1024), for CT
        // whose rescale has been applied.
        {"ct-hu-skin-bone", ColourSpace::rgb, false,
         {{-1024, {0, 0, 0}},
          {-524, {0.55, 0.25, 0.15}},
          {-124, {0.93, 0.70, 0.58}},
          {126, {0.93, 0.70, 0.58}},
          {376, {0.90, 0.82, 0.66}},
          {976, {1.00, 0.96, 0.88}},
          {2248, {1, 1, 1}}}},
        {"ct-hu-bone", ColourSpace::rgb, false,
         {{-1024, {0, 0, 0}}, {376, {0.55, 0.42, 0.30}}, {976, {0.90, 0.84, 0.72}}, {2248, {1, 1, 1}}}},
        // After 3D Slicer's "MR-Default": dark reds through tan to white for T1 intensities.
        {"mri-warm", ColourSpace::rgb, true,
         {{0, {0, 0, 0}},
          {0.08, {0.17, 0.0, 0.0}},
          {0.25, {0.40, 0.15, 0.08}},
          {0.55, {0.78, 0.61, 0.38}},
          {0.85, {0.85, 0.84, 0.79}},
          {1, {1, 1, 1}}}},
        // Cool blues for MRI, perceptually even in Oklab.
        {"mri-cool", ColourSpace::oklab, true,
         {{0, {0, 0, 0}}, {0.3, {0.10, 0.25, 0.50}}, {0.7, {0.60, 0.80, 0.90}}, {1, {1, 1, 1}}}},
    };
    return presets;
}

const ColourPreset* find_colour_preset(std::string_view name) {
    for (const ColourPreset& p : colour_presets())
        if (p.name == name) return &p;
    return nullptr;
}

std::string colour_preset_names() {
    std::string names;
    for (const ColourPreset& p : colour_presets()) names += (names.empty() ? "" : ", ") + p.name;
    return names;
}

}  // namespace vs
