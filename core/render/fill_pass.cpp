// The fresh pass that fills the sample cache and composites each pixel from what it stored.
#include "core/march/cache_fill.h"
#include "core/render/cached_pixels.h"
#include "core/render/render_passes.h"

namespace vs {
namespace {

std::vector<RayGeometry> frame_rays(const Frame& f) {
    const int w = f.width(), h = f.height();
    std::vector<RayGeometry> rays(std::size_t(w) * h);
    const RenderSetup& s = *f.setup;
    parallel_for(0, h, [&](int y) {
        for (int x = 0; x < w; ++x) rays[std::size_t(y) * w + x] = ray_geometry(s.camera.pixel_ray(x, y), s.box, s.step);
    });
    return rays;
}

// The finest cache the budget holds: 1 (every pixel), 4 (the progressive base level) or 0 (none).
int cache_stride(const Frame& f, const std::vector<RayGeometry>& rays) {
    const double budget = f.scene.render.cache_budget_mb * 1024.0 * 1024.0;
    const int bits = f.scene.sampling.value_bits;
    if (double(SampleCache::bytes_needed(rays, f.width(), 1, bits)) <= budget) return 1;
    if (double(SampleCache::bytes_needed(rays, f.width(), 4, bits)) <= budget) return 4;
    return 0;
}

// Builds the composite of every chunk of a freshly filled ray that the composite did not
// reach (it stopped where the ray became opaque), while the samples are still in the core's
// cache: a later overlay whose cut-away lets the ray run deeper then finds them ready
// instead of reading and compositing them itself.
void complete_chunk_composites(Frame& f, std::uint64_t offset, std::uint32_t n) {
    with_samples(f.caches.samples, [&](const auto* samples) {
        ChunkLanes lanes;
        std::uint64_t visited = 0;
        for (std::uint32_t c0 = SampleCache::kChunk; c0 + SampleCache::kChunk < n; c0 += SampleCache::kChunk)
            plain_chunk(f, samples, offset + c0, int(SampleCache::kChunk), true, lanes, visited);
    });
}

}  // namespace

void fill_pass(Frame& f, Image& image, RenderStats& st, const SampleKey& key) {
    const int w = f.width();
    const std::vector<RayGeometry> rays = frame_rays(f);
    const int stride = cache_stride(f, rays);
    SampleCache& cache = f.caches.samples;
    // Invalid until the fill completes; allocate() below reuses the arrays' memory.
    cache.complete = false;
    cache.key = {};
    f.prepare_skip_grid();  // for pixels sampled without caching
    auto uncached = [&](int x, int y) { return fresh_ray(f, f.setup->camera.pixel_ray(x, y), rays[std::size_t(y) * w + x]); };
    if (stride == 0) {
        cache = SampleCache{};
        f.run(image, f.full(), st, uncached);
        return;
    }
    cache.allocate(rays, w, f.height(), stride, f.scene.sampling.value_bits, f.scene.volume.data->range(),
                   f.setup->shader.max_shade());
    f.bind_chunk_composites();
    auto fill = [&](int x, int y) {
        const Ray ray = f.setup->camera.pixel_ray(x, y);
        const RayGeometry& g = rays[std::size_t(y) * w + x];
        if (!cache.has_pixel(x, y)) return fresh_ray(f, ray, g);
        if (g.n == 0) return f.background;
        // Sampling to the end of the ray (no early termination) so later opacity edits
        // can reveal anything; then the pixel is composited from what was stored, exactly
        // as every later re-composite will do it.
        const std::uint64_t offset = cache.offset(x, y);
        fill_ray(*f.setup, f.grad, ray, g, cache, offset);
        const glm::vec3 c = composite_cached(f, ray, g, offset, g.n);
        if (f.scene.render.overlay) complete_chunk_composites(f, offset, g.n);
        return c;
    };
    // The first level uncached (early termination and skipping: a few times less work per ray
    // than a fill); those pixels are filled at the next level.
    f.run(image, f.full(), st, fill, uncached);
    cache.key = key;
    cache.complete = true;
}

}  // namespace vs
