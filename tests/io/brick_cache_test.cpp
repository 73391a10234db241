// The brick cache file: built once and reused, rebuilt when the source changes or the file is corrupt, never fatal when it cannot be written.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include <sys/stat.h>

#include "core/io/brick_cache.h"
#include "core/io/load_volume.h"
#include "core/io/mapped_voxels.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

constexpr int kN = VoxelBricks::kBrick + 3;  // bricks cut at the far borders

// A u16 raw file of kN^3 voxels, loaded mapped.
VolumePtr mapped_volume(const std::string& path, double shift = 0.0) {
    test::Grid grid;
    grid.nx = grid.ny = grid.nz = kN;
    std::vector<double> values = grid.values(shift);
    test::write_file(path, test::encode_samples(values, ScalarType::u16, false));
    LoadOptions options;
    RawLayout layout;
    layout.nx = layout.ny = layout.nz = kN;
    layout.type = ScalarType::u16;
    options.raw = layout;
    VolumePtr v = load_volume(path, options);
    EXPECT_TRUE(io::mapped_file_of(*v)) << "the test needs a mapped volume";
    return v;
}

// The bricks equal freshly built in-memory ones, element for element.
void expect_same_bricks(const VoxelBricks& got, const Volume& v) {
    const VoxelBricks want = VoxelBricks::build(v.voxels(), v.dims());
    ASSERT_EQ(got.bytes(), want.bytes());
    EXPECT_EQ(std::memcmp(got.data(), want.data(), want.bytes()), 0);
}

std::vector<fs::path> files_in(const fs::path& folder) {
    std::vector<fs::path> out;
    if (fs::exists(folder))
        for (const auto& e : fs::directory_iterator(folder)) out.push_back(e.path());
    return out;
}

TEST(BrickCache, BuiltOnceThenReused) {
    TempDir dir;
    const std::string cache = dir.file("cache");
    const VolumePtr v = mapped_volume(dir.file("v.raw"));
    const io::CachedBricks first = io::cached_bricks(*v, cache);
    EXPECT_TRUE(first.mapped);
    EXPECT_FALSE(first.reused);
    EXPECT_TRUE(first.note.empty()) << first.note;
    EXPECT_TRUE(first.bricks.is_borrowed());
    expect_same_bricks(first.bricks, *v);
    ASSERT_EQ(files_in(cache).size(), 1u) << "one cache file, no temporaries left";
    const io::CachedBricks second = io::cached_bricks(*v, cache);
    EXPECT_TRUE(second.reused);
    expect_same_bricks(second.bricks, *v);
}

TEST(BrickCache, RebuiltWhenTheSourceChanges) {
    TempDir dir;
    const std::string cache = dir.file("cache"), source = dir.file("v.raw");
    {
        const VolumePtr v = mapped_volume(source);
        io::cached_bricks(*v, cache);
    }
    // Rewritten with other values (a new mtime, and an new inode since write_file replaces it).
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const VolumePtr changed = mapped_volume(source, 3.0);
    const io::CachedBricks again = io::cached_bricks(*changed, cache);
    EXPECT_FALSE(again.reused);
    EXPECT_TRUE(again.mapped);
    expect_same_bricks(again.bricks, *changed);
    EXPECT_EQ(files_in(cache).size(), 1u);
}

TEST(BrickCache, ACorruptCacheFileIsRebuilt) {
    TempDir dir;
    const std::string cache = dir.file("cache");
    const VolumePtr v = mapped_volume(dir.file("v.raw"));
    io::cached_bricks(*v, cache);
    const std::vector<fs::path> files = files_in(cache);
    ASSERT_EQ(files.size(), 1u);
    for (const std::string& bytes : {std::string("garbage"), std::string(5000, '\0')}) {
        test::write_file(files[0].string(), bytes);
        const io::CachedBricks again = io::cached_bricks(*v, cache);
        EXPECT_FALSE(again.reused);
        EXPECT_TRUE(again.mapped);
        expect_same_bricks(again.bricks, *v);
    }
    // A cache file cut short (a crash while it was copied elsewhere, say) is refused too.
    fs::resize_file(files[0], fs::file_size(files[0]) - 1);
    const io::CachedBricks cut = io::cached_bricks(*v, cache);
    EXPECT_FALSE(cut.reused);
    expect_same_bricks(cut.bricks, *v);
}

// A folder under /proc cannot be created, not even by root (who writes into read-only folders,
// so a chmod-ed folder would test nothing when the tests run as root, as in CI).
TEST(BrickCache, AnUnwritableFolderFallsBackToMemoryWithANote) {
    TempDir dir;
    const std::string cache = "/proc/vseeds_bricks_locked";
    const VolumePtr v = mapped_volume(dir.file("v.raw"));
    const io::CachedBricks b = io::cached_bricks(*v, cache);
    EXPECT_FALSE(b.mapped);
    EXPECT_FALSE(b.bricks.is_borrowed());
    EXPECT_NE(b.note.find("in memory"), std::string::npos) << b.note;
    EXPECT_NE(b.note.find("vseeds_bricks_locked"), std::string::npos) << b.note;
    expect_same_bricks(b.bricks, *v);
}

TEST(BrickCache, AFileWhereTheFolderShouldBeFallsBackToMemory) {
    TempDir dir;
    const std::string cache = dir.file("not_a_folder");
    test::write_file(cache, std::string("x"));
    const VolumePtr v = mapped_volume(dir.file("v.raw"));
    const io::CachedBricks b = io::cached_bricks(*v, cache);
    EXPECT_FALSE(b.mapped);
    EXPECT_FALSE(b.note.empty());
    expect_same_bricks(b.bricks, *v);
}

TEST(BrickCache, VolumesInMemoryGetInMemoryBricks) {
    TempDir dir;
    const Volume v(kN, kN, 2, {1, 1, 1}, std::vector<float>(std::size_t(kN) * kN * 2, 1.0f), ScalarType::f32, "ones");
    const io::CachedBricks b = io::cached_bricks(v, dir.file("cache"));
    EXPECT_FALSE(b.mapped);
    EXPECT_TRUE(b.note.empty());
    EXPECT_TRUE(files_in(dir.file("cache")).empty());
    expect_same_bricks(b.bricks, v);
}

TEST(BrickCache, TheFolderFollowsTheEnvironment) {
    const char* old_own = std::getenv("VSEEDS_BRICK_CACHE");
    const char* old_xdg = std::getenv("XDG_CACHE_HOME");
    const std::string keep_own = old_own ? old_own : "", keep_xdg = old_xdg ? old_xdg : "";
    ::unsetenv("VSEEDS_BRICK_CACHE");
    ::setenv("XDG_CACHE_HOME", "/somewhere", 1);
    EXPECT_EQ(io::brick_cache_folder(), "/somewhere/vseeds/bricks");
    ::setenv("VSEEDS_BRICK_CACHE", "/elsewhere", 1);
    EXPECT_EQ(io::brick_cache_folder(), "/elsewhere");
    if (old_own) ::setenv("VSEEDS_BRICK_CACHE", keep_own.c_str(), 1); else ::unsetenv("VSEEDS_BRICK_CACHE");
    if (old_xdg) ::setenv("XDG_CACHE_HOME", keep_xdg.c_str(), 1); else ::unsetenv("XDG_CACHE_HOME");
    EXPECT_NE(io::brick_cache_path("/c", "/data/a.raw", 0), io::brick_cache_path("/c", "/data/b.raw", 0));
    EXPECT_NE(io::brick_cache_path("/c", "/data/a.raw", 0), io::brick_cache_path("/c", "/data/a.raw", 352));
}

}  // namespace
}  // namespace vs
