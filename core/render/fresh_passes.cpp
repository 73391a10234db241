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
    f.run(image, f.full(), st, [&](int x, int y) { return fresh_pixel(f, x, y); });
}

}  // namespace vs
