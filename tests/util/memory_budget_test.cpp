// Memory estimates: the message when something would not fit, and volumes refused before allocation.
#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

#include "core/io/loader_support.h"
#include "core/io/phantoms.h"
#include "core/util/memory_budget.h"

namespace vs {
namespace {

TEST(MemoryBudget, ShortfallNamesNeededAndAvailable) {
    EXPECT_FALSE(memory_shortfall(1000, 1000, "x"));
    const auto m = memory_shortfall(43'000'000'000ULL, 22'500'000'000ULL, "a 2048x2048x512 volume");
    ASSERT_TRUE(m);
    EXPECT_EQ(*m, "a 2048x2048x512 volume needs about 43 GB of memory, but only 22 GB is available");
}

TEST(MemoryBudget, FormatsSizesReadably) {
    EXPECT_EQ(format_bytes(512), "512 bytes");
    EXPECT_EQ(format_bytes(1'500'000), "1.5 MB");
    EXPECT_EQ(format_bytes(340'000'000), "340 MB");
}

TEST(MemoryBudget, AvailableMemoryIsReadOnLinux) {
    const auto available = available_memory_bytes();
    ASSERT_TRUE(available) << "/proc/meminfo has no MemAvailable";
    EXPECT_GT(*available, 0u);
}

TEST(MemoryBudget, TheDefaultCacheBudgetIsHalfOfWhatIsAvailableCountingTheCacheItself) {
    const std::uint64_t gib = std::uint64_t(1) << 30;
    EXPECT_EQ(default_cache_budget(8 * gib, 0), 4 * gib);
    // A cache of 1 GiB already held: 7 GiB left available gives the same budget as before.
    EXPECT_EQ(default_cache_budget(7 * gib, gib), 4 * gib);
    EXPECT_EQ(default_cache_budget(std::nullopt, 0), 2 * gib);
    EXPECT_EQ(default_cache_budget(0, 0), 0u);
}

TEST(MemoryBudget, BadAllocBecomesASentence) {
    const std::string m = error_message(std::bad_alloc());
    EXPECT_EQ(m.find("std::bad_alloc"), std::string::npos) << m;
    EXPECT_NE(m.find("out of memory"), std::string::npos) << m;
    EXPECT_EQ(error_message(std::runtime_error("plain")), "plain");
}

// The largest float volume the voxel limit lets through, 4096x4096x1024 (2^34 voxels), holds 4
// bytes per voxel, 64 GiB; its cells (128 GiB) are beyond what gradient_cells_fit keeps.
TEST(MemoryBudget, VolumesBeyondAvailableMemoryAreRefusedBeforeAllocating) {
    const auto available = available_memory_bytes();
    ASSERT_TRUE(available);
    const std::uint64_t needed = (std::uint64_t(1) << 34) * 4;
    if (*available >= needed) GTEST_SKIP() << "this machine has room for a 2^34-voxel float volume";
    const auto m = io::volume_memory_shortfall(4096, 4096, 1024);
    ASSERT_TRUE(m);
    EXPECT_NE(m->find("4096x4096x1024"), std::string::npos) << *m;
    EXPECT_NE(m->find("4 bytes per voxel"), std::string::npos) << *m;
    EXPECT_NE(m->find("available"), std::string::npos) << *m;
    try {
        make_phantom("uniform", {4096, 4096, 1024}, 1.0f);
        ADD_FAILURE() << "a 2^34-voxel phantom was built";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("needs about"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vs
