// What a render reports: its image, its statistics and each progressive level as it finishes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "core/labels/label_look.h"
#include "core/util/image.h"

namespace vs {

// Composites (fresh or cached; never the reference or a cache fill) may stop once transmittance
// falls below this: the pixel then differs from the untruncated sum by at most
// 2^-12 (max S + |background|), under 1/16 of a display level.
constexpr double kCompositeErt = 1.0 / 4096.0;

struct LevelReport {
    int stride = 1;     // 4, 2, 1: the progressive level just finished
    double ms = 0.0;    // time since the render started
    Rect dirty;         // the part of the image that changed
};

// Which way a render went: the paper's three cases, and two more.
enum class RenderPath {
    fresh,        // sampled from the volume (filling the sample cache where it may)
    recomposite,  // every pixel composited again from the sample cache
    overlay,      // only the pixels a seed edit touches, composited over the previous image
    unchanged,    // the previous image: nothing it depends on changed
    reference,    // the double-precision reference mode
};

// The names the CLI's stats and the explorer's state write; nothing inside the renderer uses them.
inline constexpr std::array<std::pair<RenderPath, std::string_view>, 5> kRenderPathNames{{
    {RenderPath::fresh, "fresh"},
    {RenderPath::recomposite, "recomposite"},
    {RenderPath::overlay, "overlay"},
    {RenderPath::unchanged, "unchanged"},
    {RenderPath::reference, "reference"},
}};

constexpr const char* to_string(RenderPath path) {
    for (const auto& [p, name] : kRenderPathNames)
        if (p == path) return name.data();
    return "";
}

// The path a name stands for; nullopt for any other string.
constexpr std::optional<RenderPath> parse_render_path(std::string_view name) {
    for (const auto& [p, n] : kRenderPathNames)
        if (n == name) return p;
    return std::nullopt;
}

struct RenderStats {
    RenderPath path = RenderPath::fresh;
    double ms = 0.0;
    std::uint64_t rays = 0;         // rays that met the volume
    std::uint64_t samples = 0;      // samples taken fresh (trilinear + shading)
    std::uint64_t samples_visited = 0;  // samples composited (fresh or from the cache)
    std::uint64_t pixels_recomputed = 0;
    std::size_t cache_bytes = 0;
    std::uint64_t samples_cached = 0;  // samples the sample cache holds after it, in whole chunks
    int cache_stride = 0;           // 0 no cache, 1 full, 4 base level only (over budget)
    std::vector<LevelReport> levels;
};

struct RenderResult {
    Image image;
    RenderStats stats;
};

// Called after each progressive level with the image so far (owned by the renderer: copy what
// you keep) and what changed.
using LevelCallback = std::function<void(const Image&, const LevelReport&)>;

// How a render may run, apart from what it shows. The explorer renders camera drags with
// `use_cache` off: a drag's frames are thrown away at once, so filling a cache for them would
// only slow them down (even lazy, a fill costs 1.1-1.9x the uncached render of the same view:
// vseeds-bench `fresh` against `drag_uncached`). Off means the same as the scene's render.cache off.
struct RenderPolicy {
    bool use_cache = true;
    // Off: fresh samples are shaded in float from their gradients instead of through the shade
    // table over normal codes, and nothing is cached (the cache holds codes). No user setting:
    // the tests measure the table's error against it (core/README.md, Shading).
    bool table_shading = true;
    // A label map drawn with the volume (core/README.md, Labels), or none. Loaded data beside
    // the volume, as the volume is beside the scene: its map must be on the volume's grid.
    std::shared_ptr<const LabelLayer> labels;
};

}  // namespace vs
