// The frame's setup, its tallies, and the composite tables and skip grid it prepares on demand.
#include "frame.h"

#include "core/march/chunk_lanes.h"
#include "core/march/seed_span_chunk.h"

namespace vs {

void Counters::report(RenderStats& st) const {
    for (const Tally& t : local_) {
        st.rays += t.rays;
        st.samples += t.samples;
        st.samples_visited += t.visited;
        st.pixels_recomputed += t.pixels;
    }
}

Frame::Frame(const Scene& s, const VolumePtr& v, RenderCachesImpl& c, const CancelToken& cancel_token,
             const LevelCallback& level, const RenderPolicy& policy)
    : scene(s), volume(*v), caches(c), cancel(cancel_token), on_level(level),
      use_cache(s.render.cache && policy.use_cache && policy.table_shading), start(RenderClock::now()),
      setup(make_render_setup(s, v, &c.seed_maps, policy.labels.get())),
      grad(c.gradient(*v, s.sampling.gradient, s.sampling.gradient_storage)),
      background(setup->background) {
    // Built only when the lighting or the view direction changed since the last frame.
    if (policy.table_shading) {
        c.shade_table.prepare(setup->shader, setup->camera);
        setup->shade_table = &c.shade_table;
    }
}

void Frame::prepare_skip_grid() {
    skip = std::make_unique<SkipGrid>(caches.block_ranges(volume), setup->table, setup->spacing,
                                      glm::dvec3(setup->voxel_offset) * setup->spacing);
}

void Frame::prepare_cached_walks() {
    ranges = &caches.block_ranges(volume);
    // Only with the matte on can a later render be an overlay, which is what the prefixes serve.
    if (setup->matte.active && scene.render.overlay) caches.samples.keep_ray_prefixes();
    if (caches.samples.stride != 1) prepare_skip_grid();
}

namespace {

// Builds `t` for `s` and the composite unless it holds them already; returns their key with
// the lighting (which the tables do not depend on: a lighting edit keeps them).
CompositeTablesKey refresh_tables(const RenderSetup& s, CompositeTables& t, const CompositeKey& composite) {
    const CompositeTablesKey lit = composite_tables_key(s, composite);
    CompositeTablesKey key = lit;
    key.composite.lighting = {};
    if (t.key != key) {
        build_composite_tables(s, t);
        t.key = key;
    }
    return lit;
}

}  // namespace

void Frame::prepare_tables(const CompositeKey& composite) {
    // The chunk composites and ray prefixes were shaded with the lighting; the tables classify
    // and correct opacity only.
    chunk_composites_key = refresh_tables(*setup, caches.tables, composite);
    tables = &caches.tables;
#if defined(__AVX2__) && defined(__FMA__)
    interior_in_one_pass = chunks_in_one_pass(*setup, *tables);
    seed_span_in_one_pass = vs::seed_span_in_one_pass(*setup, *tables);
    if (interior_in_one_pass) {
        shade_entries = setup->shade_table->entries();
        depth_cued = setup->shade_table->depth_cue();
    }
#endif
    bind_chunk_composites();
}

void Frame::prepare_preview() {
    if (!scene.render.progressive) return;
    PreviewLevel* level = caches.preview_level(volume, scene.sampling.gradient, scene.sampling.gradient_storage);
    preview = preview_setup(*setup, level);
    if (!preview) return;
    refresh_tables(*preview, level->tables, chunk_composites_key.composite);
    preview_level = level;
    preview_skip = std::make_unique<SkipGrid>(*level->ranges, preview->table, preview->spacing,
                                              glm::dvec3(preview->voxel_offset) * preview->spacing);
}

void Frame::bind_chunk_composites() {
    SampleCache& cache = caches.samples;
    if (cache.composites_key() != chunk_composites_key) cache.invalidate_chunk_composites(chunk_composites_key);
}

}  // namespace vs
