// run_levels: the order of a progressive render's levels, its preview and what it readies between them.
#include <atomic>

#include <gtest/gtest.h>

#include "core/render/pixel_scheduler.h"

namespace vs {
namespace {

struct Counts {
    int preview = 0, shade_before_ready = 0, shade = 0;
    int ready = 0;
    int preview_at_ready = -1;
};

// A 64x64 image, progressive or not, with a preview and a before_shade step.
Counts run(bool progressive, std::vector<int>* strides = nullptr) {
    Image image(64, 64);
    PixelMask mask;
    mask.bounds = {0, 0, 64, 64};
    mask.width = 64;
    CancelToken never;
    RenderStats stats;
    std::atomic<int> preview{0}, shade_before_ready{0}, shade{0};
    std::atomic<bool> ready{false};
    Counts c;
    run_levels(
        image, mask, progressive, never, RenderClock::now(), stats,
        [&](const Image&, const LevelReport& level) {
            if (strides) strides->push_back(level.stride);
        },
        [&](int, int) {
            (ready ? shade : shade_before_ready) += 1;
            return glm::vec4(1.0f);
        },
        [&](int, int) {
            preview += 1;
            return glm::vec4(0.5f);
        },
        [&] {
            ++c.ready;
            c.preview_at_ready = preview;
            ready = true;
        });
    c.preview = preview;
    c.shade_before_ready = shade_before_ready;
    c.shade = shade;
    return c;
}

TEST(RunLevels, BeforeShadeRunsOnceAfterThePreviewAndBeforeAnyShade) {
    std::vector<int> strides;
    const Counts c = run(true, &strides);
    EXPECT_EQ(strides, (std::vector<int>{4, 2, 1}));
    EXPECT_EQ(c.ready, 1);
    EXPECT_EQ(c.preview_at_ready, 16 * 16);  // the whole stride-4 level was drawn first
    EXPECT_EQ(c.preview, 16 * 16);
    EXPECT_EQ(c.shade_before_ready, 0);
    EXPECT_EQ(c.shade, 64 * 64);  // the preview's pixels are shaded again at stride 2
}

TEST(RunLevels, WithoutProgressBeforeShadeRunsFirstAndThereIsNoPreview) {
    const Counts c = run(false);
    EXPECT_EQ(c.ready, 1);
    EXPECT_EQ(c.preview_at_ready, 0);
    EXPECT_EQ(c.preview, 0);
    EXPECT_EQ(c.shade_before_ready, 0);
    EXPECT_EQ(c.shade, 64 * 64);
}

}  // namespace
}  // namespace vs
