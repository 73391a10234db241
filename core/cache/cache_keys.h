// What each cached result was built from, as values: equal keys mean the result can be reused.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/labels/label_look.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs {

// Everything a sample cache's samples depend on: the volume, the rays (image size and camera),
// where along them and how finely they are sampled. Not the lighting: a sample stores its
// normal code, which a composite shades (core/README.md, Shading). sampling.preintegrated is
// left false here: it changes how samples composite, not the samples.
// Here, below the renderer, because the sample cache keeps the key it was filled under.
struct SampleKey {
    // Every Volume gets a new id when it is built, so a file re-loaded after it changed on disk
    // (or a phantom made again) never meets the samples of the old one.
    std::uint64_t volume_id = 0;
    int width = 0, height = 0;
    CameraSettings camera;
    SamplingSettings sampling;
    bool reference = false;
    // The label map whose labels the samples carry (LabelVolume::id), 0 for none.
    std::uint64_t labels_id = 0;
    bool operator==(const SampleKey&) const = default;
};

// Everything a composite of cached samples depends on beyond the samples, except the seeds
// (an overlay re-composites what they change). The maps are held as the keys and points they
// resolve to over the volume's range, not as their source: a ParaView file edited on disk and
// read again under the same name, or a template with new parameters, is a new key.
struct CompositeKey {
    std::vector<ColourKey> colour_keys;
    ColourSpace colour_space = ColourSpace::rgb;
    std::vector<OpacityPoint> opacity_points;
    OpacityInterpolation interpolation = OpacityInterpolation::monotone_cubic;
    MatteSettings matte;  // its seeds left empty
    CutSettings cut;
    glm::dvec3 background{0.0};
    double ert = 0.0;
    bool preintegrated = false;  // sampling.preintegrated, off in the reference mode
    LightingSettings lighting;   // the shade table the cached normal codes are shaded through
    std::optional<LabelLookup> labels;  // how the samples' labels are drawn, when they are
    bool operator==(const CompositeKey&) const = default;
};

// What the interior composite tables (core/march/composite_tables.h) are built for: the
// composite, and the segment length and value range they tabulate (the tables themselves
// ignore the composite's lighting). Here because the sample cache records under which tables,
// and lighting, its chunk composites were made.
struct CompositeTablesKey {
    CompositeKey composite;
    double step = 0.0;        // world units
    double voxel_step = 0.0;  // dt0, world units
    ValueRange range;
    bool operator==(const CompositeTablesKey&) const = default;
};

// `labels`: the label map drawn with the volume, or null.
SampleKey sample_key(const Scene& scene, const Volume& volume, const LabelLayer* labels = nullptr);
// Presets and templates resolve against the volume's range.
CompositeKey composite_key(const Scene& scene, const Volume& volume, const LabelLayer* labels = nullptr);

}  // namespace vs
