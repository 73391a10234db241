// The renderer: chooses a frame's path from its keys, runs that pass and keeps the last frame.
#include "renderer.h"

#include "core/render/frame.h"
#include "core/render/path_choice.h"
#include "core/render/render_caches.h"
#include "core/render/render_passes.h"
#include "core/scene/scene_validation.h"

namespace vs {
namespace {

// The paths that may use the sample cache; their image becomes the last frame.
void run_cached_path(Frame& f, const FrameKeys& now, RenderResult& result) {
    LastFrame& last = f.caches.last;
    RenderStats& st = result.stats;
    bool image_is_last = false;  // result.image is already a copy of last.image
    switch (st.path) {
    case RenderPath::unchanged:
        result.image = last.image;
        image_is_last = true;
        break;
    case RenderPath::overlay:
        // Painted over the previous image in place, then copied out once (a cancel leaves it
        // half painted, and render() then marks it invalid).
        overlay_pass(f, last.image, last.seeds, st);
        result.image = last.image;
        image_is_last = true;
        break;
    case RenderPath::recomposite:
        result.image = f.new_image();
        recomposite_pass(f, result.image, st);
        break;
    default:  // fresh: sampled, and stored within the budget
        result.image = f.new_image();
        fill_pass(f, result.image, st, now.samples);
        break;
    }
    last.valid = true;
    last.keys = now;
    last.seeds = f.scene.matte.seeds;
    if (!image_is_last) last.image = result.image;
}

RenderResult run_frame(Frame& f) {
    RenderResult result;
    RenderStats& st = result.stats;
    RenderCachesImpl& caches = f.caches;
    const FrameKeys now = frame_keys(f.scene, f.volume, f.setup->labels);
    st.path = choose_path(f.scene, f.use_cache, caches.samples.complete ? &caches.samples.key : nullptr,
                          caches.last, now);
    if (st.path == RenderPath::reference) {
        caches.last.valid = false;
        result.image = f.new_image();
        reference_pass(f, result.image, st);
    } else if (!f.use_cache) {
        caches.samples.clear();
        caches.last.valid = false;
        result.image = f.new_image();
        f.prepare_tables(now.composite);
        uncached_pass(f, result.image, st);
    } else {
        // Before the path's pass: a fill then binds its new chunk composites to these tables.
        f.prepare_tables(now.composite);
        run_cached_path(f, now, result);
    }
    st.cache_bytes = caches.samples.complete ? caches.samples.bytes() : 0;
    st.samples_cached = caches.samples.complete ? caches.samples.samples_stored() : 0;
    st.cache_stride = caches.samples.complete ? caches.samples.stride : 0;
    f.counters.report(st);
    st.ms = ms_since(f.start);
    return result;
}

}  // namespace

RenderResult render(const Scene& scene, const VolumePtr& volume, RenderCaches& caches, const CancelToken& cancel,
                    const LevelCallback& on_level, const RenderPolicy& policy) {
    validate_scene(scene);
    if (!volume) throw SceneError("scene key \"volume\": no volume is loaded");
    volume->require_voxels("rendering");
    RenderCachesImpl& impl = caches.impl();
    try {
        Frame frame(scene, volume, impl, cancel, on_level, policy);
        return run_frame(frame);
    } catch (...) {
        // Cancelled or failed: the previous image may be half painted by an overlay, and a
        // fill that did not complete is no cache.
        impl.last.valid = false;
        if (!impl.samples.complete) impl.samples.clear();
        throw;
    }
}

RenderResult render_once(const Scene& scene, const VolumePtr& volume) {
    RenderCaches caches;
    CancelToken never;
    return render(scene, volume, caches, never);
}

}  // namespace vs
