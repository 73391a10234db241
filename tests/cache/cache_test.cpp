// The sample cache: re-composites match fresh renders, and the renderer picks the right path.
#include <gtest/gtest.h>

#include <random>

#include "core/cache/sample_cache.h"
#include "core/march/render_setup.h"
#include "core/scene_file/scene_json.h"
#include "core/view/ray_geometry.h"
#include "test_support.h"

namespace vs {
namespace {

Scene small_head() { return testing::small_head_scene(48); }
const VolumePtr& head_volume() { return testing::small_head(); }

const VolumePtr& ml_volume() {
    static const VolumePtr ml = make_marschner_lobb_phantom({33, 33, 33});
    return ml;
}
Scene small_ml() {
    Scene s;
    s.image.width = s.image.height = 48;
    s.camera.eye_dir = glm::normalize(glm::dvec3(-0.3, -1, 0.5));
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

// A random edit of the colour and opacity maps across the volume's value range.
void random_maps(Scene& s, const ValueRange& r, std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    s.colour_map.explicit_keys().clear();
    s.opacity_map.explicit_points().clear();
    const int keys = 2 + int(u(rng) * 4), points = 2 + int(u(rng) * 6);
    for (int i = 0; i < keys; ++i) s.colour_map.explicit_keys().push_back({r.min + u(rng) * r.span(), {u(rng), u(rng), u(rng)}});
    for (int i = 0; i < points; ++i) s.opacity_map.explicit_points().push_back({r.min + u(rng) * r.span(), u(rng) * u(rng)});
    s.opacity_map.interpolation = u(rng) < 0.5 ? OpacityInterpolation::linear : OpacityInterpolation::monotone_cubic;
    s.colour_map.space = u(rng) < 0.5 ? ColourSpace::rgb : ColourSpace::oklab;
}

// Max abs difference between re-composites and fresh (uncached) renders over `edits` edits.
double worst_recomposite_error(Scene base, const VolumePtr& volume, int bits, int edits, std::uint32_t seed) {
    std::mt19937 rng(seed);
    base.sampling.value_bits = bits;
    RenderCaches caches;
    CancelToken never;
    EXPECT_EQ(render(base, volume, caches, never).stats.path, RenderPath::fresh);
    double worst = 0.0;
    for (int e = 0; e < edits; ++e) {
        Scene edited = base;
        random_maps(edited, volume->range(), rng);
        const RenderResult cached = render(edited, volume, caches, never);
        EXPECT_EQ(cached.stats.path, RenderPath::recomposite) << "edit " << e;
        Scene fresh = edited;
        fresh.render.cache = false;
        worst = std::max(worst, compare_images(cached.image, render_once(fresh, volume).image).max_abs);
    }
    return worst;
}

// A ray's kept prefix (its walk's composite in front of the seed span) lives exactly as long
// as the chunk composites: valid until the composite tables change (every epoch, including one
// that wraps around) or the cache is filled anew.
TEST(SampleCache, RayPrefixIsKeptOnlyForTheTablesItWasMadeWith) {
    SampleCache cache;
    const std::vector<RayGeometry> rays(4, RayGeometry{0.0f, 40.0f, 0.0f, 80});
    cache.allocate(rays, 2, 2, 1, 16, ValueRange{0.0f, 1.0f});
    EXPECT_FALSE(cache.keeps_ray_prefixes()) << "no room until a walk asks for it";
    cache.keep_ray_prefixes();
    ASSERT_TRUE(cache.keeps_ray_prefixes());
    EXPECT_EQ(cache.ray_prefix(1), nullptr) << "none before a walk keeps one";
    RayPrefix p;
    p.acc = {glm::vec3(0.25f, 0.5f, 0.125f), 0.5f};
    p.chunk = 2;
    p.front_known = true;
    p.front_lo = p.front_hi = 0.75f;
    cache.set_ray_prefix(1, p);
    const RayPrefix* kept = cache.ray_prefix(1);
    ASSERT_NE(kept, nullptr);
    EXPECT_EQ(kept->chunk, 2u);
    EXPECT_EQ(kept->acc.trans, 0.5f);
    EXPECT_EQ(kept->acc.colour, glm::vec3(0.25f, 0.5f, 0.125f));
    EXPECT_EQ(kept->front_lo, 0.75f);
    EXPECT_EQ(cache.ray_prefix(0), nullptr) << "only the ray it was kept for";
    CompositeTablesKey key;
    cache.invalidate_chunk_composites(key);
    EXPECT_EQ(cache.ray_prefix(1), nullptr) << "new tables";
    // Kept again, then 255 more epochs: the 8-bit epoch wraps and must not bring it back.
    cache.set_ray_prefix(1, p);
    for (int i = 0; i < 255; ++i) {
        key.step = double(i + 1);
        cache.invalidate_chunk_composites(key);
        ASSERT_EQ(cache.ray_prefix(1), nullptr) << "after " << i + 1 << " new tables";
    }
    cache.set_ray_prefix(1, p);
    cache.allocate(rays, 2, 2, 1, 16, ValueRange{0.0f, 1.0f});
    EXPECT_FALSE(cache.keeps_ray_prefixes()) << "a new fill";
    cache.keep_ray_prefixes();
    EXPECT_EQ(cache.ray_prefix(1), nullptr) << "a new fill";
}

// Walks look stored chunk composites up only once some were stored under the current tables:
// after new tables or a new fill the flag says none may be valid, as the epoch does.
TEST(SampleCache, ChunkCompositesAreLookedUpOnlyOnceSomeAreStoredUnderTheTables) {
    SampleCache cache;
    const std::vector<RayGeometry> rays(4, RayGeometry{0.0f, 40.0f, 0.0f, 80});
    cache.allocate(rays, 2, 2, 1, 16, ValueRange{0.0f, 1.0f});
    EXPECT_FALSE(cache.has_chunk_composites()) << "a new fill stores none";
    cache.add_unsampled(0, 0.0f, 1.0f);
    SampleCache::QuantisedChunk taken{};
    taken.n = int(SampleCache::kChunk);
    taken.max = 0xFFFF;
    cache.store_chunk(0, 0, taken);
    const ChunkEntry& e = cache.entry(0, 0);
    ASSERT_TRUE(e.sampled());
    EXPECT_EQ(cache.chunk_composite(e), nullptr);
    cache.set_chunk_composite(e, {glm::vec3(0.5f), 0.25f});
    EXPECT_TRUE(cache.has_chunk_composites());
    ASSERT_NE(cache.chunk_composite(e), nullptr);
    EXPECT_EQ(cache.chunk_composite(e)->trans, 0.25f);
    CompositeTablesKey key;
    cache.invalidate_chunk_composites(key);
    EXPECT_FALSE(cache.has_chunk_composites()) << "new tables";
    EXPECT_EQ(cache.chunk_composite(e), nullptr) << "new tables";
    cache.set_chunk_composite(e, {glm::vec3(0.5f), 0.25f});
    EXPECT_TRUE(cache.has_chunk_composites()) << "stored under the new tables";
    cache.allocate(rays, 2, 2, 1, 16, ValueRange{0.0f, 1.0f});
    EXPECT_FALSE(cache.has_chunk_composites()) << "a new fill";
    cache.clear();
    EXPECT_FALSE(cache.has_chunk_composites()) << "cleared";
}

// The prefixes serve overlays, which need the matte: without it a fill keeps none. With a
// matte that changes nothing (mn = mx = 1) the same chunks are sampled, so the two caches
// differ by the prefix table alone, and only the rays whose seed span lies behind the front
// chunks keep one: a small seed takes a small part of a prefix for every ray.
TEST(SampleCache, RayPrefixesTakeMemoryOnlyWhereTheSeedsAre) {
    Scene off = small_head();
    off.render.progressive = false;
    Scene on = off;
    on.matte.enabled = true;
    on.matte.mn = on.matte.mx = 1.0;
    on.matte.seeds = {{{128, 128, 128}, 30}};
    RenderCaches without, with;
    CancelToken never;
    render(off, head_volume(), without, never);
    render(on, head_volume(), with, never);
    const std::size_t rays = std::size_t(off.image.width) * std::size_t(off.image.height);
    const std::size_t table = with.sample_cache_bytes() - without.sample_cache_bytes();
    EXPECT_GT(table, rays / RayPrefixTable::kRun * sizeof(void*)) << "some ray kept one";
    EXPECT_LT(table, RayPrefixTable::bytes_at_most(rays) / 4);
}

// Chunk composites serve overlays alone, so only overlays store them: neither a fill nor a
// full re-composite takes memory for them, an overlay does, and what it stored gives the next
// overlay the full re-composite's bits.
TEST(SampleCache, ChunkCompositesAreStoredByOverlaysOnly) {
    Scene s = small_head();
    s.render.progressive = false;
    s.matte.enabled = true;
    s.matte.seeds = {{{128, 128, 128}, 30}};
    RenderCaches caches;
    CancelToken never;
    render(s, head_volume(), caches, never);
    const std::size_t after_fill = caches.sample_cache_bytes();
    s.colour_map.explicit_keys()[1].rgb = {0.5, 0.9, 0.5};
    ASSERT_EQ(render(s, head_volume(), caches, never).stats.path, RenderPath::recomposite);
    EXPECT_EQ(caches.sample_cache_bytes(), after_fill) << "a full re-composite stores no composites";
    s.matte.seeds[0].position.x += 8;
    ASSERT_EQ(render(s, head_volume(), caches, never).stats.path, RenderPath::overlay);
    const std::size_t after_overlay = caches.sample_cache_bytes();
    EXPECT_GT(after_overlay, after_fill) << "an overlay stores the composites later overlays reuse";
    s.matte.seeds[0].position.x -= 4;
    const RenderResult overlay = render(s, head_volume(), caches, never);
    ASSERT_EQ(overlay.stats.path, RenderPath::overlay);
    RenderCaches other;
    Scene full = s;
    full.render.overlay = false;
    render(full, head_volume(), other, never);
    full.colour_map.explicit_keys()[1].rgb = {0.5, 0.9, 0.6};
    render(full, head_volume(), other, never);
    full.colour_map.explicit_keys()[1].rgb = {0.5, 0.9, 0.5};
    const RenderResult whole = render(full, head_volume(), other, never);
    ASSERT_EQ(whole.stats.path, RenderPath::recomposite);
    EXPECT_EQ(compare_images(overlay.image, whole.image).max_abs, 0.0);
}

TEST(SampleCache, SixteenBitRecompositeMatchesFreshRenderWithinOneLevel) {
    EXPECT_LE(worst_recomposite_error(small_head(), head_volume(), 16, 100, 1), 1.0 / 255);
    EXPECT_LE(worst_recomposite_error(small_ml(), ml_volume(), 16, 100, 2), 1.0 / 255);
}

// The smallest depth-cue k the scene accepts still keeps the cached shade within one display
// level of a fresh render: k = 1e-6 once left every cached shade at 0 (a black image).
TEST(SampleCache, SmallestDepthCueKeepsTheCachedShadeExact) {
    Scene s = testing::small_head_scene(48);
    s.lighting.k = 0.01;
    RenderCaches caches;
    CancelToken never;
    render(s, head_volume(), caches, never);
    s.opacity_map.explicit_points() = {{0, 0}, {500, 0}, {800, 0.2}, {1000, 0}, {1600, 0}, {2400, 0.7}};
    const RenderResult cached = render(s, head_volume(), caches, never);
    ASSERT_EQ(cached.stats.path, RenderPath::recomposite);
    s.render.cache = false;
    const ImageError e = compare_images(cached.image, render_once(s, head_volume()).image);
    EXPECT_LE(e.max_abs, 1.0 / 255);
}

// 8-bit values: a sample's value moves by up to half a quantisation step, span / 510 (4.7 data
// units on the head's 0..2400), so its opacity moves by up to that times the map's steepest
// slope. The random maps here put points as close as ~1% of the span apart, slopes of up to
// ~0.5 per 24 units, so one sample's opacity can move by ~0.1 and a thin band crossed in two
// or three samples by a few display levels. Measured worst over these seeded edits: head
// 15.6/255, Marschner-Lobb 5.4/255 (the head's values sit on a few tissue levels, which
// quantisation shifts as a block). Stated bound: 20/255 max abs for 8 bits. A broken cache
// (wrong sample, wrong ray, wrong scale) shows errors of 100/255 and more.
TEST(SampleCache, EightBitRecompositeErrorIsBounded) {
    const double head = worst_recomposite_error(small_head(), head_volume(), 8, 50, 3);
    const double ml = worst_recomposite_error(small_ml(), ml_volume(), 8, 50, 4);
    std::cout << "8-bit worst max abs: head " << head * 255 << "/255, marschner-lobb " << ml * 255 << "/255\n";
    EXPECT_LE(head, 20.0 / 255);
    EXPECT_LE(ml, 20.0 / 255);
}

// Copies of a base scene, each with one named edit.
class Variants {
public:
    explicit Variants(Scene base) : base_(std::move(base)) {}
    template <class Edit>
    void add(const std::string& name, Edit edit) {
        Scene s = base_;
        edit(s);
        items_.emplace_back(name, std::move(s));
    }
    auto begin() const { return items_.begin(); }
    auto end() const { return items_.end(); }

private:
    Scene base_;
    std::vector<std::pair<std::string, Scene>> items_;
};

// Renders `base` (filling the cache), then `changed`, and returns the second path.
// `changed_volume`: the volume `changed` is rendered over.
RenderPath path_after_change(const Scene& base, const Scene& changed, const VolumePtr& changed_volume = head_volume()) {
    RenderCaches caches;
    CancelToken never;
    render(base, head_volume(), caches, never);
    return render(changed, changed_volume, caches, never).stats.path;
}

TEST(SampleCache, EveryKeyFieldForcesAFreshRender) {
    const Scene base = small_head();
    Variants cases(base);
    // Equal data, another volume.
    EXPECT_EQ(path_after_change(base, base, make_head_phantom({64, 64, 32})), RenderPath::fresh) << "volume";
    cases.add("image.width", [](Scene& s) { s.image.width = 40; });
    cases.add("image.height", [](Scene& s) { s.image.height = 40; });
    cases.add("camera.projection", [](Scene& s) { s.camera.projection = Projection::perspective; });
    cases.add("camera.target", [](Scene& s) { s.camera.target = glm::dvec3(30, 30, 30); });
    cases.add("camera.eye_dir", [](Scene& s) { s.camera.eye_dir = {0, -1, 0}; });
    cases.add("camera.up", [](Scene& s) { s.camera.up = {0, 1, 1}; });
    cases.add("camera.height", [](Scene& s) { s.camera.height = 100.0; });
    cases.add("camera.fov_y_deg", [](Scene& s) { s.camera.fov_y_deg = 20; });
    cases.add("camera.distance", [](Scene& s) { s.camera.distance = 500.0; });
    cases.add("sampling.step", [](Scene& s) { s.sampling.step = 0.7; });
    cases.add("sampling.value_bits", [](Scene& s) { s.sampling.value_bits = 8; });
    cases.add("sampling.gradient", [](Scene& s) { s.sampling.gradient = GradientMethod::sobel; });
    cases.add("render.reference", [](Scene& s) { s.render.reference = true; });
    for (const auto& [name, scene] : cases) {
        const RenderPath path = path_after_change(base, scene);
        EXPECT_TRUE(path == RenderPath::fresh || path == RenderPath::reference) << name << " gave " << to_string(path);
    }
}

TEST(SampleCache, EveryNonKeyFieldReusesTheCache) {
    const Scene base = small_head();
    Variants cases(base);
    cases.add("colour_map.keys", [](Scene& s) { s.colour_map.explicit_keys()[1].rgb = {0, 1, 0}; });
    cases.add("colour_map.space", [](Scene& s) { s.colour_map.space = ColourSpace::oklab; });
    cases.add("opacity_map.points", [](Scene& s) { s.opacity_map.explicit_points()[2].alpha = 0.3; });
    cases.add("opacity_map.interpolation", [](Scene& s) { s.opacity_map.interpolation = OpacityInterpolation::linear; });
    cases.add("matte.enabled", [](Scene& s) { s.matte.enabled = true; });
    cases.add("matte.mn", [](Scene& s) { s.matte.enabled = true; s.matte.mn = 0.5; });
    cases.add("matte.seeds", [](Scene& s) { s.matte.seeds = {{{30, 30, 30}, 10}}; });
    cases.add("matte.desaturate", [](Scene& s) { s.matte.desaturate = true; });
    cases.add("cut.enabled", [](Scene& s) { s.cut.enabled = true; });
    cases.add("image.background", [](Scene& s) { s.image.background = {0.2, 0.2, 0.3}; });
    cases.add("render.ert", [](Scene& s) { s.render.ert = 0.01; });
    cases.add("sampling.preintegrated", [](Scene& s) { s.sampling.preintegrated = true; });
    cases.add("render.progressive", [](Scene& s) { s.render.progressive = true; s.image.background = {0, 0, 1}; });
    // The cache stores normal codes, which the composite shades through the lighting's table.
    cases.add("lighting.ka", [](Scene& s) { s.lighting.ka = 0.3; });
    cases.add("lighting.kd", [](Scene& s) { s.lighting.kd = 0.3; });
    cases.add("lighting.ks", [](Scene& s) { s.lighting.ks = 0.5; });
    cases.add("lighting.m", [](Scene& s) { s.lighting.m = 3; });
    cases.add("lighting.light_dir", [](Scene& s) { s.lighting.light_dir = {1, 0, 1}; });
    cases.add("lighting.two_sided", [](Scene& s) { s.lighting.two_sided = false; });
    cases.add("lighting.depth_cue", [](Scene& s) { s.lighting.depth_cue = false; });
    cases.add("lighting.k", [](Scene& s) { s.lighting.k = 2.0; });
    for (const auto& [name, scene] : cases) {
        const RenderPath path = path_after_change(base, scene);
        EXPECT_TRUE(path == RenderPath::recomposite || path == RenderPath::overlay) << name << " gave " << to_string(path);
    }
}

TEST(SampleCache, UnchangedSceneIsNotRecomputed) {
    EXPECT_EQ(path_after_change(small_head(), small_head()), RenderPath::unchanged);
}

TEST(SampleCache, DisabledCacheRendersFreshEveryTime) {
    Scene s = small_head();
    s.render.cache = false;
    RenderCaches caches;
    CancelToken never;
    for (int i = 0; i < 3; ++i) {
        s.opacity_map.explicit_points()[2].alpha = 0.1 + 0.1 * i;
        const RenderResult r = render(s, head_volume(), caches, never);
        EXPECT_EQ(r.stats.path, RenderPath::fresh);
        EXPECT_EQ(r.stats.cache_bytes, 0u);
    }
}

TEST(SampleCache, OverBudgetKeepsOnlyTheBaseLevelAndStaysCorrect) {
    Scene s = small_head();
    RenderCaches caches;
    CancelToken never;
    const RenderResult full = render(s, head_volume(), caches, never);
    ASSERT_EQ(full.stats.cache_stride, 1);
    // A budget between the base level's worst-case size and the full cache's (the budget is
    // held against the worst case: every chunk of every ray sampled).
    const std::unique_ptr<RenderSetup> setup = make_render_setup(s, head_volume());
    std::vector<RayGeometry> rays;
    for (int y = 0; y < s.image.height; ++y)
        for (int x = 0; x < s.image.width; ++x) rays.push_back(ray_geometry(setup->camera.pixel_ray(x, y), setup->box, setup->step));
    const double worst = double(SampleCache::bytes_needed(rays, s.image.width, 1, s.sampling.value_bits));
    const double worst_base = double(SampleCache::bytes_needed(rays, s.image.width, 4, s.sampling.value_bits));
    EXPECT_LE(double(full.stats.cache_bytes), worst);
    ASSERT_LT(worst_base, worst);
    Scene tight = s;
    tight.render.cache_budget_mb = (worst_base + worst) / 2 / (1024.0 * 1024.0);
    RenderCaches small;
    const RenderResult base = render(tight, head_volume(), small, never);
    EXPECT_EQ(base.stats.cache_stride, 4);
    EXPECT_LE(base.stats.cache_bytes, *tight.render.cache_budget_mb * 1024 * 1024);
    tight.opacity_map.explicit_points()[2].alpha = 0.2;
    const RenderResult edited = render(tight, head_volume(), small, never);
    EXPECT_EQ(edited.stats.path, RenderPath::recomposite);
    Scene fresh = tight;
    fresh.render.cache = false;
    EXPECT_LE(compare_images(edited.image, render_once(fresh, head_volume()).image).max_abs, 1.0 / 255);
    Scene none = s;
    none.render.cache_budget_mb = 0;
    EXPECT_EQ(render_once(none, head_volume()).stats.cache_stride, 0);
}

TEST(SampleCache, CacheOfOneVolumeIsNeverUsedForAnother) {
    const Scene s = small_head();
    const VolumePtr other = make_uniform_phantom({64, 64, 32}, 900.0f);
    RenderCaches caches;
    CancelToken never;
    render(s, head_volume(), caches, never);
    const RenderResult rb = render(s, other, caches, never);
    EXPECT_EQ(rb.stats.path, RenderPath::fresh);
    Scene fresh = s;
    fresh.render.cache = false;
    EXPECT_LE(compare_images(rb.image, render_once(fresh, other).image).max_abs, 1.0 / 255);
}

TEST(SampleCache, CancelledFillLeavesNoHalfCache) {
    Scene s = small_head();
    RenderCaches caches;
    CancelToken cancelled;
    cancelled.cancel();
    EXPECT_THROW(render(s, head_volume(), caches, cancelled), RenderCancelled);
    CancelToken never;
    EXPECT_EQ(render(s, head_volume(), caches, never).stats.path, RenderPath::fresh);
}

}  // namespace
}  // namespace vs
