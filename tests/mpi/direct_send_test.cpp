// Direct-send compositing of synthetic partial images equals compositing them front to back in one process.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include <glm/vec2.hpp>

#include "core/parallel/partial_images.h"
#include "direct_send.h"
#include "mpi_test_helpers.h"

namespace vs {
namespace {

using mpi_test::world_rank;
using mpi_test::world_size;

// Part p's partial image: a different translucent colour per part and pixel, some pixels empty.
Image synthetic_partial(int p, int width, int height, float shift = 0.0f) {
    Image image = empty_partial(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            const float alpha = float((x * 7 + y * 3 + p * 5) % 11) / 12.0f + shift;
            const glm::vec3 colour{float(p + 1) / 5.0f, float(x % 5) / 4.0f, float(y % 3) / 2.0f};
            image.pixels[i] = colour * alpha;
            image.transmittance[i] = 1.0f - alpha;
        }
    return image;
}

// Every rank's image, composited front to back in `order` in this process.
Image serial_composite(const std::vector<int>& order, int width, int height, float shift = 0.0f) {
    Image all = empty_partial(width, height);
    for (int p : order) composite_behind(all, synthetic_partial(p, width, height, shift));
    return all;
}

std::vector<int> back_to_front_order(int n) {
    std::vector<int> order(static_cast<std::size_t>(n));
    std::iota(order.rbegin(), order.rend(), 0);
    std::rotate(order.begin(), order.begin() + n / 2, order.end());  // not the rank order
    return order;
}

void expect_equal(const Image& a, const Image& b) {
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
        ASSERT_EQ(a.transmittance[i], b.transmittance[i]) << "pixel " << i;
    }
}

TEST(DirectSend, WholeFrameEqualsTheSerialComposite) {
    const int n = world_size();
    const std::vector<int> order = back_to_front_order(n);
    // 37 rows: strips of unequal height, and more ranks than rows in the 3-row case.
    for (const glm::ivec2 size : {glm::ivec2{29, 37}, glm::ivec2{5, 3}}) {
        const Image mine = synthetic_partial(world_rank(), size.x, size.y);
        Image composite = empty_partial(size.x, size.y);
        const std::size_t sent = direct_send(mine, mine.bounds(), order, MPI_COMM_WORLD, &composite);
        if (n == 1) {
            EXPECT_EQ(sent, 0u);
        }
        if (world_rank() == 0) expect_equal(composite, serial_composite(order, size.x, size.y));
    }
}

TEST(DirectSend, ADirtyRectangleChangesOnlyItsPixels) {
    const int n = world_size();
    const std::vector<int> order = back_to_front_order(n);
    const int w = 31, h = 23;
    Image composite = empty_partial(w, h);
    direct_send(synthetic_partial(world_rank(), w, h), Rect{0, 0, w, h}, order, MPI_COMM_WORLD, &composite);
    // The overlay: new images, of which only the rectangle is sent.
    const Rect dirty{4, 6, 19, 17};
    const std::size_t sent =
        direct_send(synthetic_partial(world_rank(), w, h, 0.04f), dirty, order, MPI_COMM_WORLD, &composite);
    // The bytes: four floats a pixel of every other rank's strip (the rectangle's rows cut in
    // n), and the rank's own strip to rank 0 unless it is rank 0.
    std::size_t expected_bytes = 0;
    for (int r = 0; r < n; ++r) {
        const Rect s = composite_strip(dirty, r, n);
        const std::size_t bytes = std::size_t(std::max(s.width(), 0) * std::max(s.height(), 0)) * 16;
        if (r != world_rank()) expected_bytes += bytes;
        else if (r != 0) expected_bytes += bytes;
    }
    EXPECT_EQ(sent, expected_bytes);
    if (world_rank() != 0) return;
    const Image before = serial_composite(order, w, h), after = serial_composite(order, w, h, 0.04f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool inside = x >= dirty.x0 && x < dirty.x1 && y >= dirty.y0 && y < dirty.y1;
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const Image& want = inside ? after : before;
            ASSERT_EQ(composite.pixels[i], want.pixels[i]) << x << ", " << y;
            ASSERT_EQ(composite.transmittance[i], want.transmittance[i]) << x << ", " << y;
        }
}

TEST(DirectSend, StripsCoverTheRectangleOnce) {
    const Rect r{3, 5, 11, 42};
    for (int n = 1; n <= 9; ++n) {
        int next = r.y0;
        for (int k = 0; k < n; ++k) {
            const Rect s = composite_strip(r, k, n);
            EXPECT_EQ(s.y0, next);
            EXPECT_EQ(s.x0, r.x0);
            EXPECT_EQ(s.x1, r.x1);
            next = s.y1;
        }
        EXPECT_EQ(next, r.y1);
    }
}

}  // namespace
}  // namespace vs
