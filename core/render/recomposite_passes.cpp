// The passes that composite from a complete sample cache (sampling what they newly need): every pixel, or an overlay's region.
#include "core/render/cached_pixels.h"
#include "core/render/overlay_region.h"
#include "core/render/render_passes.h"

namespace vs {
namespace {

// The seeds in one list and not the other (as a multiset: a seed given twice counts twice).
std::vector<Seed> changed_seeds(const std::vector<Seed>& before, const std::vector<Seed>& after) {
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

}  // namespace

void recomposite_pass(Frame& f, Image& image, RenderStats& st) {
    f.prepare_cached_walks();
    f.run(image, f.full(), st, [&](int x, int y) { return cached_pixel(f, x, y); });
}

void overlay_pass(Frame& f, Image& last, const std::vector<Seed>& last_seeds, RenderStats& st) {
    f.prepare_cached_walks();
    f.overlay_pass = true;
    const PixelMask mask = overlay_mask(*f.setup, f.caches.samples, changed_seeds(last_seeds, f.scene.matte.seeds));
    f.run(last, mask, st, [&](int x, int y) { return cached_pixel(f, x, y); });
}

}  // namespace vs
