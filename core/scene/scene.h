// The scene: every parameter of a rendering, as plain data shared by the CLI, explorer and tests.
// It describes the volume and never holds it: the loaded volume travels beside the scene. The
// maps', labels' and seeds' vocabularies live in their own folders; the scene composes them.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "core/maps/label_settings.h"
#include "core/maps/map_settings.h"
#include "core/seeds/seed_settings.h"

namespace vs {

struct VolumeSettings {
    std::string path;                 // a file or folder; resolved against the scene's folder
    std::string phantom = "head";     // used when path is empty: uniform, sphere, marschner-lobb, head
    std::optional<glm::ivec3> size;   // phantom size; each phantom has its own default
    double value = 1.0;               // the uniform phantom's value
    std::string raw;                  // explicit raw layout, "NX,NY,NZ:type[:le|be[:SX,SY,SZ]]"
    int frame = 0;                    // index along a 4-D file's fourth axis (time or component)
    // Overrides of what the file says (core/README.md, Coordinates), for formats without
    // geometry (TIFF stacks, image folders) or headers that are wrong: mm per voxel, and the
    // world (LPS) position of the first voxel's centre. null: the file's own.
    std::optional<glm::dvec3> spacing;
    std::optional<glm::dvec3> origin;
    // The grid axes' anatomical directions, "LPS", "LPI", "RAS"... ("to" letters, as --info
    // prints them), for files that state none or state it wrongly; "": the file's own.
    std::string orientation;
    // What the values measure, correcting what the file states (or, stating nothing, what its
    // range suggests); it chooses the maps and windows a volume opens with (core/maps/map_choice.h)
    // and changes no voxel.
    UnitsSetting units = UnitsSetting::automatic;
    bool operator==(const VolumeSettings&) const = default;
};

// Two settings that name the same voxels in the same place (they may differ in units, which no
// loader reads): a volume loaded for one serves the other.
inline bool same_voxels(VolumeSettings a, const VolumeSettings& b) {
    a.units = b.units;
    return a == b;
}

struct ImageSettings {
    int width = 512;
    int height = 512;
    glm::dvec3 background{0.0, 0.0, 0.0};
};

enum class Projection { orthographic, perspective };

struct CameraSettings {
    Projection projection = Projection::orthographic;
    std::optional<glm::dvec3> target;   // world space; default: the centre of the world box
    glm::dvec3 eye_dir{0.0, -1.0, 0.0};
    glm::dvec3 up{0.0, 0.0, 1.0};
    std::optional<double> height;       // orthographic view height; default: the world box diagonal
    double fov_y_deg = 30.0;
    std::optional<double> distance;     // perspective eye distance; default: 2 box diagonals
    bool operator==(const CameraSettings&) const = default;
};

enum class GradientMethod { central, sobel };
// Where the float path's gradients come from (core/README.md, Sampling): compact cells built
// once, or the voxels themselves at every sample; automatic keeps cells when they fit.
enum class GradientStorage { automatic, cells, on_the_fly };

struct SamplingSettings {
    double step = 0.5;  // in voxel steps dt0
    int value_bits = 16;
    GradientMethod gradient = GradientMethod::central;
    bool preintegrated = false;  // classify segments by their end values (core/README.md, Classification)
    GradientStorage gradient_storage = GradientStorage::automatic;
    // After a final image, sample while idle what it did not need (complete_sample_cache), so
    // reveals re-composite; the explorer's scenes turn it on, vseeds-render's default is off.
    bool complete_when_idle = false;
    bool operator==(const SamplingSettings&) const = default;
};

struct LightingSettings {
    double ka = 0.1, kd = 0.7, ks = 0.2, m = 10.0;
    glm::dvec3 light_dir{0.0, 0.0, 1.0};  // camera space: x right, y up, z toward the viewer
    bool two_sided = true;
    bool depth_cue = true;
    double k = 1.0;
    bool operator==(const LightingSettings&) const = default;
};

struct RenderSettings {
    bool cache = true;
    // Overlay machinery: seed edits re-composite only the pixels they touch, and each chunk's
    // seed-independent composite is kept for reuse. Off: every render composites every pixel
    // from its samples (the brute-force reference for the overlay, and a little less memory).
    bool overlay = true;
    bool progressive = true;
    double ert = 0.0;            // early ray termination threshold on transmittance; 0 = off
    // Over it only the progressive base level is cached; null: half of the memory available
    // (default_cache_budget).
    std::optional<double> cache_budget_mb;
    bool reference = false;      // double precision, 1/16 voxel step, no cache, no ERT
};

struct Scene {
    VolumeSettings volume;
    ImageSettings image;
    CameraSettings camera;
    SamplingSettings sampling;
    LightingSettings lighting;
    ColourMapSettings colour_map;
    OpacityMapSettings opacity_map;
    MatteSettings matte;
    CutSettings cut;
    LabelSettings labels;
    RenderSettings render;
};

// Limits that make absurd requests a clear error rather than an allocation crash.
inline constexpr int kMaxImageSide = 8192;
inline constexpr double kMinStep = 1.0 / 256.0;
inline constexpr double kMaxStep = 1.0e4;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace vs
