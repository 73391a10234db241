// The frame's setup, its tallies, and the composite tables and skip grid it prepares on demand.
#include "frame.h"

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

void Frame::prepare_tables(const CompositeKey& composite) {
    CompositeTables& t = caches.tables;
    CompositeTablesKey key = composite_tables_key(*setup, composite);
    // The chunk composites and ray prefixes were shaded with the lighting; the tables classify
    // and correct opacity only, so a lighting edit keeps them.
    chunk_composites_key = key;
    key.composite.lighting = {};
    if (t.key != key) {
        build_composite_tables(*setup, t);
        t.key = key;
    }
    tables = &t;
    bind_chunk_composites();
}

void Frame::bind_chunk_composites() {
    SampleCache& cache = caches.samples;
    if (cache.composites_key() != chunk_composites_key) cache.invalidate_chunk_composites(chunk_composites_key);
}

}  // namespace vs
