// The renderer's paths: fresh (filling the sample cache), re-composite, overlay and reference.
#include "renderer.h"

#include <tbb/enumerable_thread_specific.h>

#include "core/march/cache_fill.h"
#include "core/march/chunk_lanes.h"
#include "core/march/fresh_march.h"
#include "core/render/overlay_region.h"
#include "core/render/pixel_scheduler.h"
#include "core/march/ray_march.h"
#include "core/render/render_caches.h"
#include "core/scene/scene_validation.h"

namespace vs {
namespace {

// Composites (fresh or cached; never the reference or a cache fill) may stop once transmittance
// falls below this: the pixel then differs from the untruncated sum by at most
// 2^-12 (max S + |background|), under 1/16 of a display level.
constexpr double kCompositeErt = 1.0 / 4096.0;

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
    void report(RenderStats& st) const {
        for (const Tally& t : local_) {
            st.rays += t.rays;
            st.samples += t.samples;
            st.samples_visited += t.visited;
            st.pixels_recomputed += t.pixels;
        }
    }

private:
    struct Tally {
        std::uint64_t rays = 0, samples = 0, visited = 0, pixels = 0;
    };
    tbb::enumerable_thread_specific<Tally> local_;
};

// One frame in flight: the setup, the caches and the per-pixel functions of every path.
class Frame {
public:
    Frame(const Scene& scene, RenderCachesImpl& caches, const CancelToken& cancel,
          const LevelCallback& on_level, const RenderPolicy& policy)
        : scene_(scene), caches_(caches), cancel_(cancel), on_level_(on_level),
          use_cache_(scene.render.cache && policy.use_cache),
          start_(RenderClock::now()), setup_(make_render_setup(scene)),
          grad_(caches.gradient(*scene.volume.data, scene.sampling.gradient)),
          background_(scene.image.background) {}

    RenderResult run() {
        RenderResult result;
        RenderStats& st = result.stats;
        const int w = scene_.image.width, h = scene_.image.height;
        auto& last = caches_.last;
        if (setup_->reference) {
            caches_.last.valid = false;
            st.path = RenderPath::reference;
            result.image = Image(w, h);
            run_levels(result.image, full(), false, cancel_, start_, st, on_level_,
                       [&](int x, int y) { return reference_pixel(x, y); });
        } else if (!use_cache_) {
            caches_.samples = SampleCache{};
            caches_.last.valid = false;
            st.path = RenderPath::fresh;
            result.image = Image(w, h);
            prepare_skip_grid();
            prepare_tables(composite_key(scene_));
            run_levels(result.image, full(), scene_.render.progressive, cancel_, start_, st, on_level_,
                       [&](int x, int y) { return fresh_pixel(x, y); });
        } else {
            const SampleKey key = sample_key(scene_);
            const CompositeKey ckey = composite_key(scene_);
            SampleCache& cache = caches_.samples;
            prepare_tables(ckey);
            bool image_is_last = false;  // result.image is already a copy of last.image
            if (cache.complete && cache.key == key) {
                if (cache.stride != 1) prepare_skip_grid();  // pixels off the cached base level
                const bool same_composite = last.valid && last.sample_key == key && last.composite_key == ckey;
                if (same_composite && last.seeds == scene_.matte.seeds) {
                    st.path = RenderPath::unchanged;
                    result.image = last.image;
                    image_is_last = true;
                } else if (same_composite && scene_.render.overlay && scene_.matte.enabled) {
                    // Painted over the previous image in place, then copied out once (a cancel
                    // leaves it half painted, and render() then marks it invalid).
                    st.path = RenderPath::overlay;
                    const PixelMask mask = overlay_mask(*setup_, cache, changed_seeds(last.seeds, scene_.matte.seeds));
                    run_levels(last.image, mask, scene_.render.progressive, cancel_, start_, st, on_level_,
                               [&](int x, int y) { return cached_pixel(x, y); });
                    result.image = last.image;
                    image_is_last = true;
                } else {
                    st.path = RenderPath::recomposite;
                    result.image = Image(w, h);
                    run_levels(result.image, full(), scene_.render.progressive, cancel_, start_, st, on_level_,
                               [&](int x, int y) { return cached_pixel(x, y); });
                }
            } else {
                st.path = RenderPath::fresh;
                result.image = Image(w, h);
                fill_cache_and_render(result.image, st, key);
            }
            last.valid = true;
            last.sample_key = key;
            last.composite_key = ckey;
            last.seeds = scene_.matte.seeds;
            if (!image_is_last) last.image = result.image;
        }
        st.cache_bytes = caches_.samples.complete ? caches_.samples.bytes() : 0;
        st.cache_stride = caches_.samples.complete ? caches_.samples.stride : 0;
        counters_.report(st);
        st.ms = ms_since(start_);
        return result;
    }

private:
    PixelMask full() const { return {{0, 0, scene_.image.width, scene_.image.height}, 0, {}}; }

    static std::vector<Seed> changed_seeds(const std::vector<Seed>& before, const std::vector<Seed>& after) {
        std::vector<Seed> changed;
        auto differ = [](const std::vector<Seed>& a, const std::vector<Seed>& b, std::vector<Seed>& out) {
            std::vector<bool> used(b.size(), false);
            for (const Seed& s : a) {
                bool found = false;
                for (std::size_t i = 0; i < b.size() && !found; ++i)
                    if (!used[i] && b[i] == s) used[i] = found = true;
                if (!found) out.push_back(s);
            }
        };
        differ(before, after, changed);
        differ(after, before, changed);
        return changed;
    }

    glm::vec3 reference_pixel(int x, int y) {
        const Ray ray = setup_->camera.pixel_ray(x, y);
        const RayGeometry g = ray_geometry(ray, setup_->box, setup_->step);
        if (g.n == 0) return background_;
        auto exact = [&](double v) {
            return glm::dvec4(setup_->colour(v), setup_->opacity(v));
        };
        counters_.add(1, g.n, g.n);
        return march_reference<double>(*setup_, grad_, ray, g, exact);
    }

    glm::vec3 fresh_pixel(int x, int y) {
        const Ray ray = setup_->camera.pixel_ray(x, y);
        const RayGeometry g = ray_geometry(ray, setup_->box, setup_->step);
        return fresh_ray(ray, g);
    }

    glm::vec3 fresh_ray(const Ray& ray, const RayGeometry& g) {
        if (g.n == 0) return background_;
        std::uint32_t taken = 0;
        const glm::vec3 c = march_fresh_lanes(*setup_, grad_, ray, g, *tables_,
                                              float(std::max(setup_->ert, kCompositeErt)), skip_.get(), taken);
        counters_.add(1, taken, taken);
        return c;
    }

    // A pixel from the cache, or sampled fresh where the cache holds only the base level.
    glm::vec3 cached_pixel(int x, int y) {
        const SampleCache& cache = caches_.samples;
        if (!cache.has_pixel(x, y)) return fresh_pixel(x, y);
        const RayGeometry& g = cache.geometry(x, y);
        if (g.n == 0) return background_;
        return composite_cached(setup_->camera.pixel_ray(x, y), g, cache.offset(x, y), 0);
    }

    // f(samples) with the cache's sample array of its value width.
    template <class F>
    decltype(auto) with_samples(F&& f) const {
        const SampleCache& cache = caches_.samples;
        return cache.value_bits == 8 ? f(cache.samples8()) : f(cache.samples16());
    }

    glm::vec3 composite_cached(const Ray& ray, const RayGeometry& g, std::uint64_t offset, std::uint64_t sampled) {
        return with_samples([&](const auto* samples) { return composite_cached(samples, ray, g, offset, sampled); });
    }

    // A chunk whose whole value range classifies transparent adds nothing, whatever the matte
    // (gamma multiplies a zero opacity).
    bool transparent(const ChunkRecord& chunk) const {
        const SampleCache& cache = caches_.samples;
        return setup_->table.transparent_between(cache.decode(chunk.min), cache.decode(chunk.max));
    }

    // The B = 0 composite of the plain chunk of n samples at `at`: the stored one, or built
    // from its samples through the interior table (the identity where its range is
    // transparent, which applies exactly as a no-op: c + 0 t, t x 1) and stored when `keep`,
    // so that later walks neither read its samples nor test its range again. Counts the
    // samples it reads into `visited`.
    template <class Sample>
    ChunkComposite plain_chunk(const Sample* samples, std::uint64_t at, int n, bool keep, ChunkLanes& lanes,
                               std::uint64_t& visited) {
        SampleCache& cache = caches_.samples;
        const ChunkRecord& chunk = cache.chunk(at);
        if (keep)
            if (const ChunkComposite* stored = cache.chunk_composite(chunk)) return *stored;
        ChunkComposite cc{glm::vec3(0.0f), 1.0f};
        if (!transparent(chunk)) {
            plain_lanes(cache, samples, at, n, *tables_, lanes);
            cc = lanes.composite();
            visited += std::uint64_t(n);
        }
        if (keep) cache.set_chunk_composite(at, cc);
        return cc;
    }

    // The re-composite inner loop, chunk by chunk (see chunk_lanes.h), with a transparency test
    // on each chunk's value range first. A chunk outside the ray's seed span and away from its
    // cut end segments has B = 0, so it is applied as a unit from its ChunkComposite, built
    // from the interior table the first time and reused by later overlays; other chunks go
    // through the general per-sample matte and opacity correction. Every cached path follows
    // this one rule, so an overlay pixel equals the full re-composite's exactly.
    template <class Sample>
    glm::vec3 composite_cached(const Sample* samples, const Ray& ray, const RayGeometry& g, std::uint64_t offset,
                               std::uint64_t sampled) {
        SampleCache& cache = caches_.samples;
        const CompositeTables& tables = *tables_;
        RayState<float> st = begin_ray<float>(*setup_, ray, g);
        const float ert = float(std::max(setup_->ert, kCompositeErt));
        const int last = int(g.n) - 1;
        const bool reuse = scene_.render.overlay;
        // The samples read one by one: the first chunk, and the seed span.
        cache.prefetch(offset, 0, std::min<std::uint32_t>(g.n, SampleCache::kChunk), g.n);
        if (st.seed_hi > st.seed_lo) cache.prefetch(offset, std::uint32_t(st.seed_lo), std::uint32_t(st.seed_hi), 0);
        std::uint64_t visited = 0;
        ChunkLanes lanes;
        // The running composite in a local: `st` is handed to general_lanes by reference, so
        // its members would be stored and reloaded around every chunk.
        ChunkComposite acc{st.colour, st.trans};
        for (std::uint32_t c0 = 0; c0 < g.n && acc.trans >= ert; c0 += SampleCache::kChunk) {
            const std::uint32_t end = std::min<std::uint32_t>(c0 + SampleCache::kChunk, g.n);
            const int n = int(end - c0);
            const bool plain = c0 > 0 && int(end) <= last && (int(end) <= st.seed_lo || int(c0) >= st.seed_hi);
            // With overlays off, no chunk composite is kept or reused: every pixel is
            // composited from its samples (the same arithmetic, so the same bits).
            if (plain) {
                acc.apply(plain_chunk(samples, offset + c0, n, reuse, lanes, visited));
                continue;
            }
            if (transparent(cache.chunk(offset + c0))) continue;
            general_lanes(*setup_, st, cache, samples, offset, int(c0), n, tables, last, lanes);
            acc.apply(lanes.composite());
            visited += std::uint64_t(n);
        }
        st.colour = acc.colour;
        st.trans = acc.trans;
        counters_.add(sampled > 0 ? 1 : 0, sampled, visited);
        return finish_ray(*setup_, st);
    }

    // Builds the composite of every chunk of a freshly filled ray that the composite did not
    // reach (it stopped where the ray became opaque), while the samples are still in the core's
    // cache: a later overlay whose cut-away lets the ray run deeper then finds them ready
    // instead of reading and compositing them itself.
    void complete_chunk_composites(std::uint64_t offset, std::uint32_t n) {
        with_samples([&](const auto* samples) {
            ChunkLanes lanes;
            std::uint64_t visited = 0;
            for (std::uint32_t c0 = SampleCache::kChunk; c0 + SampleCache::kChunk < n; c0 += SampleCache::kChunk)
                plain_chunk(samples, offset + c0, int(SampleCache::kChunk), true, lanes, visited);
        });
    }

    // Empty-space skipping for fresh samples that are composited but not cached.
    void prepare_skip_grid() {
        skip_ = std::make_unique<SkipGrid>(caches_.block_ranges(*scene_.volume.data), setup_->table, setup_->spacing);
    }

    // Makes tables_ point at tables for the current maps, building them only when they changed.
    void prepare_tables(const CompositeKey& composite) {
        CompositeTables& t = caches_.tables;
        const CompositeTablesKey key = composite_tables_key(*setup_, composite);
        if (t.key != key) {
            build_composite_tables(*setup_, t);
            t.key = key;
        }
        tables_ = &t;
        bind_chunk_composites();
    }

    // Chunk composites built under other tables (or another fill) are forgotten.
    void bind_chunk_composites() {
        SampleCache& cache = caches_.samples;
        if (cache.composites_key() != tables_->key) cache.invalidate_chunk_composites(*tables_->key);
    }

    void fill_cache_and_render(Image& image, RenderStats& st, const SampleKey& key) {
        const int w = scene_.image.width, h = scene_.image.height;
        std::vector<RayGeometry> rays(std::size_t(w) * h);
        parallel_for(0, h, [&](int y) {
            for (int x = 0; x < w; ++x)
                rays[std::size_t(y) * w + x] = ray_geometry(setup_->camera.pixel_ray(x, y), setup_->box, setup_->step);
        });
        const double budget = scene_.render.cache_budget_mb * 1024.0 * 1024.0;
        const int bits = scene_.sampling.value_bits;
        int stride = 0;
        if (double(SampleCache::bytes_needed(rays, w, 1, bits)) <= budget)
            stride = 1;
        else if (double(SampleCache::bytes_needed(rays, w, 4, bits)) <= budget)
            stride = 4;
        SampleCache& cache = caches_.samples;
        // Invalid until the fill completes; allocate() below reuses the arrays' memory.
        cache.complete = false;
        cache.key = {};
        prepare_skip_grid();  // for pixels sampled without caching
        if (stride == 0) {
            cache = SampleCache{};
            run_levels(image, full(), scene_.render.progressive, cancel_, start_, st, on_level_,
                       [&](int x, int y) { return fresh_ray(setup_->camera.pixel_ray(x, y), rays[std::size_t(y) * w + x]); });
            return;
        }
        cache.allocate(rays, w, h, stride, bits, scene_.volume.data->range(), setup_->shader.max_shade());
        bind_chunk_composites();
        run_levels(image, full(), scene_.render.progressive, cancel_, start_, st, on_level_, [&](int x, int y) {
            const Ray ray = setup_->camera.pixel_ray(x, y);
            const RayGeometry& g = rays[std::size_t(y) * w + x];
            if (!cache.has_pixel(x, y)) return fresh_ray(ray, g);
            if (g.n == 0) return background_;
            // Sampling to the end of the ray (no early termination) so later opacity edits
            // can reveal anything; then the pixel is composited from what was stored, exactly
            // as every later re-composite will do it.
            const std::uint64_t offset = cache.offset(x, y);
            fill_ray(*setup_, grad_, ray, g, cache, offset);
            const glm::vec3 c = composite_cached(ray, g, offset, g.n);
            if (scene_.render.overlay) complete_chunk_composites(offset, g.n);
            return c;
        }, [&](int x, int y) {
            // The first level uncached (early termination and skipping: a few times less work
            // per ray than a fill); those pixels are filled at the next level.
            return fresh_ray(setup_->camera.pixel_ray(x, y), rays[std::size_t(y) * w + x]);
        });
        cache.key = key;
        cache.complete = true;
    }

    const Scene& scene_;
    RenderCachesImpl& caches_;
    const CancelToken& cancel_;
    const LevelCallback& on_level_;
    const bool use_cache_;
    RenderClock::time_point start_;
    std::unique_ptr<RenderSetup> setup_;
    const GradientVolume& grad_;
    glm::vec3 background_;
    Counters counters_;
    const CompositeTables* tables_ = nullptr;
    std::unique_ptr<SkipGrid> skip_;
};

}  // namespace

RenderResult render(const Scene& scene, RenderCaches& caches, const CancelToken& cancel,
                    const LevelCallback& on_level, const RenderPolicy& policy) {
    validate_scene(scene);
    if (!scene.volume.data) throw SceneError("scene key \"volume\": no volume is loaded");
    try {
        return Frame(scene, caches.impl(), cancel, on_level, policy).run();
    } catch (...) {
        // Cancelled or failed: the previous image may be half painted by an overlay, and a
        // fill that did not complete is no cache.
        caches.impl().last.valid = false;
        if (!caches.impl().samples.complete) caches.impl().samples = SampleCache{};
        throw;
    }
}

RenderResult render_once(const Scene& scene) {
    RenderCaches caches;
    CancelToken never;
    return render(scene, caches, never);
}

}  // namespace vs
