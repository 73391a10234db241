// Runs a per-pixel function over an image region in parallel tiles, coarse to fine (4, 2, 1).
#pragma once

#include <chrono>
#include <cstddef>
#include <type_traits>
#include <vector>

#include <glm/vec4.hpp>

#include "core/util/cancel.h"
#include "core/util/elapsed.h"
#include "core/util/image.h"
#include "core/util/parallel_for.h"
#include "core/render/render_types.h"

namespace vs {

// Which pixels of an image a render touches (the overlay region); empty bits = all of bounds.
struct PixelMask {
    Rect bounds;
    int width = 0;
    std::vector<std::uint8_t> bits;  // width x height, or empty for "every pixel of bounds"
    bool contains(int x, int y) const {
        return bits.empty() || bits[std::size_t(y) * width + x] != 0;
    }
    bool any_in(int x0, int y0, int x1, int y1) const {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                if (contains(x, y)) return true;
        return false;
    }
};

using RenderClock = SteadyClock;

// Work is split into tiles of kRenderTile x kRenderTile pixels on an absolute grid, each run by
// one thread: the pixels of a tile's row are shaded in order by the same thread.
inline constexpr int kRenderTile = 32;

// `shade(x, y)` gives the pixel's colour and transmittance (kept where the image is partial).
// At stride s every pixel on the s-grid (absolute image coordinates) not computed at a coarser
// level is computed and its value fills the s x s block it heads, inside the mask; stride 1
// computes each remaining pixel once, so the final image does not depend on progressiveness.
// With a `preview(x, y)` the first level (stride 4) is drawn with it instead, and its pixels
// are computed with `shade` again at stride 2: for a filling render, a preview that neither
// samples to the end of the ray nor stores shows the new view sooner, and the cache is
// filled behind it. `before_shade()`, where given, runs once on this thread before the first
// level that calls `shade` (after the preview, or first of all): what only `shade` needs is made
// ready there, so the preview does not wait for it.
template <class Shade, class Preview = std::nullptr_t, class BeforeShade = std::nullptr_t>
void run_levels(Image& image, const PixelMask& mask, bool progressive, const CancelToken& cancel,
                RenderClock::time_point start, RenderStats& stats, const LevelCallback& on_level,
                Shade&& shade, Preview&& preview = nullptr, BeforeShade&& before_shade = nullptr) {
    constexpr bool has_preview = !std::is_same_v<std::decay_t<Preview>, std::nullptr_t>;
    constexpr bool has_before_shade = !std::is_same_v<std::decay_t<BeforeShade>, std::nullptr_t>;
    [[maybe_unused]] bool shade_ready = false;
    const Rect r = mask.bounds;
    if (r.empty()) return;
    // Tiles sit on an absolute 32-pixel grid, so no progressive block straddles two tiles and
    // no pixel is computed (or its cache slot written) twice.
    constexpr int kTile = kRenderTile;
    const int first_x = r.x0 / kTile, first_y = r.y0 / kTile;
    const int tiles_x = (r.x1 + kTile - 1) / kTile - first_x;
    const int tiles_y = (r.y1 + kTile - 1) / kTile - first_y;
    const std::vector<int> strides = progressive ? std::vector<int>{4, 2, 1} : std::vector<int>{1};
    const bool partial = image.partial();  // a part's image keeps each pixel's transmittance
    for (const int s : strides) {
        [[maybe_unused]] const bool previewing = has_preview && progressive && s == 4;
        if constexpr (has_before_shade)
            if (!previewing && !shade_ready) {
                before_shade();
                shade_ready = true;
            }
        // Pixels computed at a coarser level are skipped, unless that level was the preview.
        const bool skip_coarser = progressive && s < 4 && !(has_preview && s == 2);
        parallel_for_range(IndexRange(0, tiles_x * tiles_y), [&](const IndexRange& range) {
            for (int t = range.begin(); t != range.end(); ++t) {
                if (cancel.cancelled()) return;
                const int ax = (first_x + t % tiles_x) * kTile, ay = (first_y + t / tiles_x) * kTile;
                const int tx0 = std::max(ax, r.x0), ty0 = std::max(ay, r.y0);
                const int tx1 = std::min(ax + kTile, r.x1), ty1 = std::min(ay + kTile, r.y1);
                // Grid pixels whose block meets this tile; the block is clipped to the tile so
                // that no two tiles write one pixel.
                for (int gy = ty0 - ty0 % s; gy < ty1; gy += s) {
                    for (int gx = tx0 - tx0 % s; gx < tx1; gx += s) {
                        if (skip_coarser && gx % (2 * s) == 0 && gy % (2 * s) == 0) continue;
                        const int bx0 = std::max(gx, tx0), by0 = std::max(gy, ty0);
                        const int bx1 = std::min(gx + s, tx1), by1 = std::min(gy + s, ty1);
                        if (!mask.any_in(bx0, by0, bx1, by1)) continue;
                        glm::vec4 c;
                        if constexpr (has_preview)
                            c = previewing ? preview(gx, gy) : shade(gx, gy);
                        else
                            c = shade(gx, gy);
                        for (int y = by0; y < by1; ++y)
                            for (int x = bx0; x < bx1; ++x)
                                if (mask.contains(x, y)) {
                                    image.at(x, y) = glm::vec3(c);
                                    if (partial) image.transmittance[std::size_t(y) * image.width + x] = c.w;
                                }
                    }
                }
            }
        });
        if (cancel.cancelled()) throw RenderCancelled{};
        const LevelReport level{s, ms_since(start), r};
        stats.levels.push_back(level);
        if (on_level) on_level(image, level);
    }
}

}  // namespace vs
