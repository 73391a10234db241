// The fresh pass that fills the lazy sample cache and composites each pixel from what it stored.
#include "core/render/cached_pixels.h"
#include "core/render/render_passes.h"
#include "core/util/memory_budget.h"

namespace vs {
namespace {

std::vector<RayGeometry> frame_rays(const Frame& f) {
    const int w = f.width(), h = f.height();
    std::vector<RayGeometry> rays(std::size_t(w) * h);
    const RenderSetup& s = *f.setup;
    parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) rays[std::size_t(y) * w + x] = s.ray_geometry(s.camera.pixel_ray(x, y));
    });
    return rays;
}

// The finest cache the budget holds: 1 (every pixel), 4 (the progressive base level) or 0 (none).
int cache_stride(const Frame& f, const std::vector<RayGeometry>& rays) {
    const auto& mb = f.scene.render.cache_budget_mb;
    const double budget =
        mb ? *mb * 1024.0 * 1024.0 : double(default_cache_budget(available_memory_bytes(), f.caches.samples.bytes()));
    const int bits = f.scene.sampling.value_bits;
    const bool labelled = f.setup->labels != nullptr;
    if (double(SampleCache::bytes_needed(rays, f.width(), 1, bits, labelled)) <= budget) return 1;
    if (double(SampleCache::bytes_needed(rays, f.width(), 4, bits, labelled)) <= budget) return 4;
    return 0;
}

}  // namespace

void fill_pass(Frame& f, Image& image, RenderStats& st, const SampleKey& key) {
    const int w = f.width();
    const RenderSetup& setup = *f.setup;
    SampleCache& cache = f.caches.samples;
    // Invalid until the fill completes; allocate() below reuses the pool's blocks.
    cache.complete = false;
    cache.key = {};
    f.prepare_skip_grid();  // for pixels sampled without caching
    f.prepare_preview();
    // The preview (the first progressive level, uncached, from the preview level where there
    // is one) finds its rays' geometry on its own: it is drawn before the frame's rays and the
    // cache are laid out (lay_out), which took a fifth of its time at 512^2.
    auto preview = [&](int x, int y) { return preview_pixel(f, x, y); };
    std::vector<RayGeometry> rays;
    int stride = 0;
    auto lay_out = [&] {
        rays = frame_rays(f);
        stride = cache_stride(f, rays);
        if (stride == 0) {
            cache.clear();
            return;
        }
        cache.allocate(rays, w, f.height(), stride, f.scene.sampling.value_bits, f.volume.range(),
                       f.setup->labels != nullptr);
        f.bind_chunk_composites();
        f.prepare_cached_walks();
    };
    // A fill is the cached walk on empty rays: it samples what this scene shows (early
    // termination and skipping, as an uncached render), stores it, and composites each pixel
    // from what it stored, exactly as every later re-composite will. Pixels off the cache's
    // grid (or every pixel, when no cache fits the budget) are sampled without caching.
    auto fill = [&](int x, int y) {
        if (stride == 0 || !cache.has_pixel(x, y))
            return fresh_ray(f, setup.camera.pixel_ray(x, y), rays[std::size_t(y) * w + x]);
        return cached_pixel(f, x, y);
    };
    // The first level uncached (nothing quantised or stored, so a little sooner); those
    // pixels are filled at the next level.
    f.run(image, f.full(), st, fill, preview, lay_out);
    if (stride == 0) return;
    cache.key = key;
    cache.complete = true;
    // The last view's idle-time completion may have taken far more blocks than this view needs.
    cache.trim();
}

}  // namespace vs
