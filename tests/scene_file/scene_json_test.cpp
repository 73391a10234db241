// The scene file: round trip, defaults, overrides, and a clear message for each malformed case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/scene_file/scene_json.h"
#include "expect_scene_error.h"
#include "core/scene_file/scene_volume.h"

namespace vs {
namespace {

using nlohmann::json;

TEST(SceneJson, RoundTripLosesNothing) {
    Scene s = default_scene();
    s.matte.seeds = {{{1, 2, 3}, 4.5}, {{7, 8, 9}, kInf}};
    s.cut.values = std::array<double, 2>{100, 900};
    s.cut.r_cut = 3.5;
    s.camera.projection = Projection::perspective;
    s.camera.distance = 123.0;
    s.sampling.gradient = GradientMethod::sobel;
    s.colour_map.space = ColourSpace::oklab;
    s.volume.size = glm::ivec3(10, 20, 30);
    const json j = scene_to_json(s);
    const Scene back = scene_from_json(j);
    EXPECT_EQ(scene_to_json(back), j);
    EXPECT_TRUE(std::isinf(back.matte.seeds[1].radius));
    EXPECT_EQ(back.matte.seeds[0], s.matte.seeds[0]);
}

// A seed's own maps are read and written by the global maps' rules: every source kind survives.
TEST(SceneJson, SeedMapsAndCutKeysRoundTrip) {
    Scene s = default_scene();
    Seed a{{1, 2, 3}, 4.5};
    a.opacity_map = OpacityMapSettings{OpacityPoints{{10, 0}, {20, 0.8}, {30, 0}}, OpacityInterpolation::linear};
    a.colour_map = ColourMapSettings{ColourKeys{{0, {1, 0, 0}}, {40, {1, 1, 0}}}, ColourSpace::oklab};
    a.cut_normal = glm::dvec3(0, 0, 1);
    Seed b{{7, 8, 9}, kInf};
    b.opacity_map = OpacityMapSettings{OpacityTemplateSource{"tent", {{"centre", 15.0}}}, OpacityInterpolation::linear};
    b.colour_map = ColourMapSettings{ColourPresetSource{"viridis"}, ColourSpace::rgb};
    s.matte.seeds = {a, b, Seed{{0, 0, 0}, 2}};
    s.cut.facing = CutFacing::viewer;
    s.cut.floor = 0.0;
    const json j = scene_to_json(s);
    EXPECT_FALSE(j["matte"]["seeds"][2].contains("opacity_map")) << "a seed without maps writes none";
    const Scene back = scene_from_json(j);
    EXPECT_EQ(scene_to_json(back), j);
    ASSERT_EQ(back.matte.seeds.size(), 3u);
    EXPECT_EQ(back.matte.seeds[0], a);
    EXPECT_EQ(back.matte.seeds[1].opacity_map, b.opacity_map);
    EXPECT_EQ(back.matte.seeds[1].colour_map->source, b.colour_map->source);
    EXPECT_FALSE(back.matte.seeds[2].opacity_map.has_value());
    EXPECT_EQ(back.cut.facing, CutFacing::viewer);
    EXPECT_EQ(back.cut.floor, 0.0);
    EXPECT_FALSE(default_scene().cut.floor.has_value()) << "the paper's cut is the default";
}

TEST(SceneJson, DesignExampleParsesAndMissingKeysTakeDefaults) {
    const json j = json::parse(R"({ "format": "vseeds-scene", "version": 1,
      "volume": { "path": "CThead.nhdr" },
      "image": { "width": 512, "height": 512, "background": [0, 0, 0] },
      "camera": { "projection": "orthographic", "target": [127.5, 127.5, 112], "eye_dir": [0, -1, 0],
                  "up": [0, 0, 1], "height": 300, "fov_y_deg": 30, "distance": 600 },
      "sampling": { "step": 0.5, "value_bits": 16, "gradient": "central" },
      "lighting": { "ka": 0.1, "kd": 0.7, "ks": 0.2, "m": 10, "light_dir": [0, 0, 1], "two_sided": true,
                    "depth_cue": { "enabled": true, "k": 1.0 } },
      "colour_map": { "keys": [[0, 0, 0, 0], [1200, 0.9, 0.6, 0.45], [3272, 1, 1, 1]] },
      "opacity_map": { "points": [[0, 0], [900, 0], [1300, 0.6], [3272, 0.9]], "interpolation": "monotone-cubic" },
      "matte": { "enabled": true, "mn": 0.2, "mx": 1.0, "enhance_opacity": true, "desaturate": false,
                 "seeds": [ { "position": [120, 140, 110], "radius": 40 } ] },
      "cut": { "enabled": false, "normal": [0, 1, 0], "r_cut": 2.0, "values": null },
      "render": { "cache": true, "overlay": true, "progressive": true, "ert": 0.0 } })");
    const Scene s = scene_from_json(j, "/data/scenes");
    EXPECT_EQ(s.volume.path, "/data/scenes/CThead.nhdr");
    EXPECT_EQ(s.colour_map.keys()->size(), 3u);
    EXPECT_EQ(s.matte.seeds[0].radius, 40);
    EXPECT_FALSE(s.render.cache_budget_mb.has_value());  // absent: a share of the memory available
    const Scene empty = scene_from_json(json::object());
    EXPECT_EQ(empty.image.width, 512);
    EXPECT_EQ(empty.volume.phantom, "head");
}

TEST(SceneJson, EachMalformedSceneNamesItsProblem) {
    expect_error(R"({"colour":{}})", "unknown scene key \"colour\"");
    expect_error(R"({"camera":{"heigth":3}})", "unknown scene key \"camera.heigth\"");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"radius":1,"r":2}]}})", "matte.seeds[0].r");
    expect_error(R"({"image":{"width":"big"}})", "image.width\": must be a number");
    expect_error(R"({"image":{"width":-5}})", "image.width");
    expect_error(R"({"image":{"width":100000,"height":100000}})", "image.width\": must be between 1 and 8192");
    expect_error(R"({"lighting":{"depth_cue":{"k":0}}})", "lighting.depth_cue.k\": must be between 0.01 and 1e6");
    expect_error(R"({"lighting":{"depth_cue":{"k":-1}}})", "lighting.depth_cue.k");
    expect_error(R"({"sampling":{"step":0}})", "sampling.step");
    // Extreme values: each refused by name, with the value it got written readably.
    expect_error(R"({"lighting":{"ka":1e39}})", "ka, kd and ks must be between 0 and 1000");
    expect_error(R"({"lighting":{"ks":1e4}})", "ka, kd and ks must be between 0 and 1000");
    expect_error(R"({"lighting":{"depth_cue":{"k":1e-6}}})", "lighting.depth_cue.k\": must be between 0.01");
    expect_error(R"({"lighting":{"depth_cue":{"k":1e-45}}})", "got 1e-45");
    expect_error(R"({"image":{"background":[1e300,0,0]}})", "image.background");
    expect_error(R"({"image":{"background":[0,-1,0]}})", "image.background");
    expect_error(R"({"image":{"width":1e10}})", "image.width\": must be an integer between");
    expect_error(R"({"sampling":{"step":1e-7}})", "got 1e-07");
    expect_error(R"({"sampling":{"value_bits":12}})", "sampling.value_bits\": must be 8 or 16");
    expect_error(R"({"sampling":{"gradient":"fancy"}})", "\"fancy\" is not one of central, sobel");
    expect_error(R"({"camera":{"eye_dir":[0,0,1],"up":[0,0,2]}})", "camera.up");
    expect_error(R"({"camera":{"target":[1,2]}})", "camera.target\": must be an array of 3 numbers");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"radius":"huge"}]}})", "must be a number or \"inf\"");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"radius":-1}]}})", "radius must be >= 0");
    expect_error(R"({"volume":{"size":[64,-64,64]}})", "volume.size");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"opacity_map":{"pts":[]}}]}})",
                 "unknown scene key \"matte.seeds[0].opacity_map.pts\"");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"opacity_map":{"points":[[0,2]]}}]}})",
                 "matte.seeds[0].opacity_map.points\": opacities must be in [0, 1]");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"colour_map":{"preset":"nope"}}]}})",
                 "matte.seeds[0].colour_map.preset");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"opacity_map":{"points":[],"preset":"ct-bone"}}]}})",
                 "matte.seeds[0].opacity_map\": give only one of points, preset or template");
    expect_error(R"({"matte":{"seeds":[{"position":[1,2,3],"cut_normal":[0,0,0]}]}})",
                 "matte.seeds[0].cut_normal\": must not be zero");
    expect_error(R"({"cut":{"floor":-1}})", "cut.floor");
    expect_error(R"({"cut":{"facing":"up"}})", "\"up\" is not one of normal, viewer");
    expect_error(R"({"opacity_map":{"points":[[0,2]]}})", "opacities must be in [0, 1]");
    expect_error(R"({"render":{"ert":1.5}})", "render.ert");
    expect_error(R"({"version":2})", "version 2 is not supported");
    expect_error(R"([1,2])", "must be an object");
}

// A direction whose length overflows or underflows is refused on its own key: [1e300, 1e300, 0]
// once normalised to zero and blamed camera.up.
TEST(SceneJson, ADirectionTooLongOrTooShortIsBlamedOnItsOwnKey) {
    expect_error(R"({"camera":{"eye_dir":[1e300,1e300,0]}})", "\"camera.eye_dir\": is too long");
    expect_error(R"({"camera":{"eye_dir":[1e-200,0,0]}})", "\"camera.eye_dir\": is too short");
    expect_error(R"({"camera":{"up":[0,1e300,1e300]}})", "\"camera.up\": is too long");
    expect_error(R"({"lighting":{"light_dir":[1e300,1e300,1e300]}})", "\"lighting.light_dir\": is too long");
    expect_error(R"({"cut":{"normal":[1e300,0,1e300]}})", "\"cut.normal\": is too long");
    expect_error(R"({"camera":{"eye_dir":[0,0,0]}})", "\"camera.eye_dir\": must not be zero");
}

TEST(SceneJson, RetiredKeyIsIgnoredWithANote) {
    testing::internal::CaptureStderr();
    const Scene s = scene_from_json(json::parse(R"({"sampling":{"bricks":"on","step":0.25}})"));
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(s.sampling.step, 0.25);
    Scene expected;
    expected.sampling.step = 0.25;
    EXPECT_EQ(s.sampling, expected.sampling);
    EXPECT_NE(err.find("\"sampling.bricks\" is retired and ignored"), std::string::npos) << err;
    expect_error(R"({"sampling":{"brick":"on"}})", "unknown scene key \"sampling.brick\"");
}

TEST(SceneJson, OverridesSetNestedKeysAndCreateSections) {
    json j = json::object();
    apply_override(j, "camera.height=200");
    apply_override(j, R"(matte.seeds=[{"position":[1,2,3],"radius":5}])");
    apply_override(j, "sampling.gradient=sobel");  // not JSON: taken as a string
    const Scene s = scene_from_json(j);
    EXPECT_EQ(*s.camera.height, 200);
    ASSERT_EQ(s.matte.seeds.size(), 1u);
    EXPECT_EQ(s.matte.seeds[0].radius, 5);
    EXPECT_EQ(s.sampling.gradient, GradientMethod::sobel);
    EXPECT_THROW(apply_override(j, "noequals"), SceneError);
    EXPECT_THROW(apply_override(j, "camera.height.x=1"), SceneError);
}

TEST(SceneJson, SaveIsAtomicAndReloads) {
    const std::string dir = ::testing::TempDir() + "/vseeds_scene_save";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/session.vseeds.json";
    Scene s = default_scene();
    s.matte.seeds = {{{10, 20, 30}, 15}};
    save_scene_file(s, path);
    s.image.width = 64;
    save_scene_file(s, path);  // replaces the previous file whole
    const Scene back = load_scene_file(path);
    EXPECT_EQ(back.image.width, 64);
    EXPECT_EQ(back.matte.seeds, s.matte.seeds);
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename(), "session.vseeds.json") << "left behind: " << entry.path();
    EXPECT_THROW(save_scene_file(s, dir + "/no/such/folder/x.json"), SceneError);
    EXPECT_THROW(load_scene_file(dir + "/missing.json"), SceneError);
    std::ofstream(dir + "/broken.json") << "{ not json";
    EXPECT_THROW(load_scene_file(dir + "/broken.json"), SceneError);
}

}  // namespace
}  // namespace vs
