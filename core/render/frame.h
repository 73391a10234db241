// One frame in flight: what every render path reads, and how a path runs its progressive levels.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>

#include <tbb/enumerable_thread_specific.h>

#include "core/march/composite_tables.h"
#include "core/march/gradient_volume.h"
#include "core/march/render_setup.h"
#include "core/march/skip_grid.h"
#include "core/render/pixel_scheduler.h"
#include "core/render/preview_level.h"
#include "core/render/render_caches.h"
#include "core/render/render_types.h"
#include "core/util/cancel.h"

namespace vs {


// Per-thread tallies, summed once at the end: shared atomics bounced one cache line between
// the cores on every pixel.
class Counters {
public:
    void add(std::uint64_t r, std::uint64_t s, std::uint64_t v) {
        Tally& t = local_.local();
        t.rays += r;
        t.samples += s;
        t.visited += v;
        t.pixels += 1;
    }
    void report(RenderStats& st) const;

private:
    struct Tally {
        std::uint64_t rays = 0, samples = 0, visited = 0, pixels = 0;
    };
    tbb::enumerable_thread_specific<Tally> local_;
};

struct Frame {
    // Builds the render setup, and the gradient volume if the caches do not hold it yet.
    Frame(const Scene& scene, const VolumePtr& volume, RenderCachesImpl& caches, const CancelToken& cancel,
          const LevelCallback& on_level, const RenderPolicy& policy);

    const Scene& scene;
    const Volume& volume;
    RenderCachesImpl& caches;
    const CancelToken& cancel;
    const LevelCallback& on_level;
    const bool use_cache;  // the scene's render.cache and the policy's
    const RenderClock::time_point start;
    const std::unique_ptr<RenderSetup> setup;
    const GradientVolume& grad;
    const glm::vec3 background;  // none for a part (RenderSetup::background)
    Counters counters;
    const CompositeTables* tables = nullptr;  // set by prepare_tables
    // Whether the cached walks composite a whole plain chunk of 16-bit samples without labels
    // in one pass (interior_chunk_composite): with AVX2 and FMA, no pre-integration, and shades
    // that are the shade table's entries, with the depth cue where it is on (set by
    // prepare_tables).
    bool interior_in_one_pass = false;
    // For those: the shade table's entries, and whether the depth cue divides them, read once a
    // frame instead of through the setup's table for every chunk (set by prepare_tables).
    const float* shade_entries = nullptr;
    bool depth_cued = false;
    // Whether they composite a whole chunk inside a ray's seed span in one pass
    // (seed_span_chunk_composite) where its ray's matte has a form on eight lanes (set by
    // prepare_tables).
    bool seed_span_in_one_pass = false;
    // What this frame's chunk composites are made under: the tables' key with the lighting
    // (set by prepare_tables).
    CompositeTablesKey chunk_composites_key;
    std::unique_ptr<SkipGrid> skip;           // set by prepare_skip_grid
    // The progressive preview's setup, level and skip grid (set by prepare_preview
    // where the frame can use a preview level; else the preview samples the volume itself).
    std::optional<RenderSetup> preview;
    const PreviewLevel* preview_level = nullptr;  // its gradients and tables
    std::unique_ptr<SkipGrid> preview_skip;
    const BlockRanges* ranges = nullptr;      // set by prepare_cached_walks
    // Set by the overlay pass: its walks store the chunk composites that later overlays reuse.
    bool overlay_pass = false;

    // A pixel whose ray misses the volume (or, for a part, holds none of its samples).
    glm::vec4 empty_pixel() const { return glm::vec4(background, 1.0f); }
    // A new image for this frame: partial (with transmittance) for a part.
    Image new_image() const {
        Image image(width(), height());
        if (setup->part) image.transmittance.assign(image.pixels.size(), 1.0f);
        return image;
    }

    int width() const { return scene.image.width; }
    int height() const { return scene.image.height; }
    PixelMask full() const { return {{0, 0, width(), height()}, 0, {}}; }
    float composite_ert() const { return float(std::max(setup->ert, kCompositeErt)); }

    // Empty-space skipping for fresh samples that are composited but not cached.
    void prepare_skip_grid();
    // What walks of the lazy sample cache need besides the tables: the block value ranges
    // (built on the volume's first use, so not inside the parallel walk), and the skip grid
    // for pixels off a base-level cache.
    void prepare_cached_walks();
    // Points `tables` at tables for the current maps, building them only when they changed.
    void prepare_tables(const CompositeKey& composite);
    // For a progressive frame, the preview's level (core/README.md, Progressive refinement),
    // after prepare_tables.
    void prepare_preview();
    // Chunk composites built under other tables or lighting (or by another fill) are forgotten.
    void bind_chunk_composites();

    // shade(x, y) over `mask` of `image`, coarse to fine when the scene is progressive; see
    // run_levels for `preview` and `before_shade`.
    template <class Shade, class Preview = std::nullptr_t, class BeforeShade = std::nullptr_t>
    void run(Image& image, const PixelMask& mask, RenderStats& st, Shade&& shade, Preview&& preview = nullptr,
             BeforeShade&& before_shade = nullptr) {
        run_levels(image, mask, scene.render.progressive, cancel, start, st, on_level, std::forward<Shade>(shade),
                   std::forward<Preview>(preview), std::forward<BeforeShade>(before_shade));
    }
};

}  // namespace vs
