// The choice between sampling fresh, re-compositing, an overlay and the unchanged last image.
#include "path_choice.h"

namespace vs {

FrameKeys frame_keys(const Scene& scene, const Volume& volume, const LabelLayer* labels) {
    return {sample_key(scene, volume, labels), composite_key(scene, volume, labels)};
}

RenderPath choose_path(const Scene& scene, bool use_cache, const SampleKey* cached, const LastFrame& last,
                       const FrameKeys& now) {
    if (scene.render.reference) return RenderPath::reference;
    if (!use_cache || !cached || !(*cached == now.samples)) return RenderPath::fresh;
    const bool same_composite =
        last.valid && last.keys.samples == now.samples && last.keys.composite == now.composite;
    if (same_composite && last.seeds == scene.matte.seeds) return RenderPath::unchanged;
    // Only the pixels near the seeds that changed differ from the last image.
    if (same_composite && scene.render.overlay && scene.matte.enabled) return RenderPath::overlay;
    return RenderPath::recomposite;
}

}  // namespace vs
