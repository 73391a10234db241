// The passes that sample every pixel fresh without caching: the reference mode and cache-off frames.
#include "core/render/fresh_pixels.h"
#include "core/render/render_passes.h"

namespace vs {

void reference_pass(Frame& f, Image& image, RenderStats& st) {
    run_levels(image, f.full(), false, f.cancel, f.start, st, f.on_level,
               [&](int x, int y) { return reference_pixel(f, x, y); });
}

void uncached_pass(Frame& f, Image& image, RenderStats& st) {
    f.prepare_skip_grid();
    f.prepare_preview();
    auto pixel = [&](int x, int y) { return fresh_pixel(f, x, y); };
    // With a preview level its first level is the coarse preview, whose pixels the next level
    // computes again; without, the first level's pixels are already the final ones.
    if (f.preview) f.run(image, f.full(), st, pixel, [&](int x, int y) { return preview_pixel(f, x, y); });
    else f.run(image, f.full(), st, pixel);
}

}  // namespace vs
