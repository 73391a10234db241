// The cache keys follow file contents: a map or volume file changed on disk is a new key.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <vector>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "maps/maps_test_support.h"
#include "test_support.h"

namespace vs {
namespace {

// A uniform phantom fully opaque under ambient-only light: each pixel shows the map's colour.
constexpr const char* kMapScene = R"({
    "volume": {"phantom": "uniform", "size": [8, 8, 8], "value": 5},
    "image": {"width": 16, "height": 16},
    "colour_map": {"file": "map.json"},
    "opacity_map": {"points": [[-100, 1], [100, 1]], "interpolation": "linear"},
    "lighting": {"ka": 1, "kd": 0, "ks": 0, "depth_cue": {"enabled": false}},
    "render": {"progressive": false}})";

std::string paraview_map(glm::dvec3 c) {
    const std::string rgb = std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z);
    return R"([{"Name": "Same", "ColorSpace": "RGB", "RGBPoints": [0, )" + rgb + ", 10, " + rgb + "]}]";
}

glm::vec3 centre(const Image& im) { return im.at(im.width / 2, im.height / 2); }

void expect_colour(glm::vec3 got, glm::dvec3 want) {
    EXPECT_NEAR(got.x, want.x, 1e-3);
    EXPECT_NEAR(got.y, want.y, 1e-3);
    EXPECT_NEAR(got.z, want.z, 1e-3);
}

// The explorer's re-import and a reloaded session both read the file again into the map's
// keys under the same `file`; the volume stays loaded, so the samples stay valid.
TEST(CacheKeys, AColourMapFileChangedOnDiskRecompositesInItsNewColours) {
    const std::string dir = testing::fresh_dir("cache_keys_map_file");
    const std::string scene_path = testing::write_text(dir + "/scene.vseeds.json", kMapScene);
    const glm::dvec3 red(1, 0, 0), blue(0, 0, 1);
    testing::write_text(dir + "/map.json", paraview_map(red));
    Scene first = load_scene_file(scene_path);
    const VolumePtr volume = load_scene_volume(first);
    RenderCaches caches;
    CancelToken never;
    const RenderResult before = render(first, volume, caches, never);
    EXPECT_EQ(before.stats.path, RenderPath::fresh);
    expect_colour(centre(before.image), red);

    testing::write_text(dir + "/map.json", paraview_map(blue));
    Scene again = load_scene_file(scene_path);
    // Re-imported under the same name: only the file's contents differ.
    ASSERT_EQ(std::get<ColourFileSource>(again.colour_map.source).path,
              std::get<ColourFileSource>(first.colour_map.source).path);
    const RenderResult after = render(again, volume, caches, never);
    EXPECT_EQ(after.stats.path, RenderPath::recomposite);
    expect_colour(centre(after.image), blue);
}

// A raw volume whose values rise along x, or fall when `mirrored`.
void write_ramp_volume(const std::string& path, bool mirrored) {
    constexpr int n = 8;
    std::vector<std::uint8_t> bytes;
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) bytes.push_back(std::uint8_t(20 * (mirrored ? n - 1 - x : x)));
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

TEST(CacheKeys, AVolumeFileChangedOnDiskIsSampledAgain) {
    const std::string dir = testing::fresh_dir("cache_keys_volume_file");
    const std::string path = dir + "/ramp_8x8x8_uint8.raw";
    write_ramp_volume(path, false);
    Scene s = testing::ambient_scene(16, 16);
    s.volume.path = path;
    s.colour_map.explicit_keys() = {{0, {0, 0, 0}}, {140, {1, 1, 1}}};
    s.opacity_map = testing::constant_opacity(0.5);
    const VolumePtr first = load_scene_volume(s);
    RenderCaches caches;
    CancelToken never;
    const RenderResult before = render(s, first, caches, never);

    // Same path, same size, same value range: only the contents tell the two apart.
    write_ramp_volume(path, true);
    const VolumePtr again = load_scene_volume(s);
    const RenderResult after = render(s, again, caches, never);
    EXPECT_EQ(after.stats.path, RenderPath::fresh);
    Scene uncached = s;
    uncached.render.cache = false;
    EXPECT_LE(compare_images(after.image, render_once(uncached, again).image).max_abs, 1.0 / 255);
    EXPECT_GT(compare_images(after.image, before.image).max_abs, 0.1);
}

}  // namespace
}  // namespace vs
