// A seed's own maps end to end under Xvfb: a seed planted where the global maps are transparent
// shows what lies there, its opacity map is edited in the Maps panel and undone and redone, and
// the seed list's toggle gives the global maps back.
#include <functional>

#include <gtest/gtest.h>

#include "core/maps/transfer_function.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/image_io.h"
#include "core/volume/trilinear.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

// Plants a seed with a click at the slicer's centre (the phantom's brain, in the middle axial
// slice) on a small head scene without seeds; `more` adds events after the planted screenshot.
ExplorerRun plant_in_brain(const std::string& dir, json& layout, const std::function<void(json&, const json&)>& more = {}) {
    write_small_scene(dir + "/small.vseeds.json", 0.2, false);
    const ExplorerRun first = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(first.exit_code, 0) << first.log;
    layout = first.state;
    json events = {{{"type", "wait_idle"}}};
    settle_and_shoot(events, dir, "before");
    click(events, centre_of(layout, "slicer"));
    settle_and_shoot(events, dir, "planted");
    if (more) more(events, layout);
    return run_explorer(dir, {dir + "/small.vseeds.json"}, events);
}

// The global opacity at the value under seed i of a state's scene.
double global_opacity_under_seed(const json& state, int i) {
    const Scene s = scene_from_json(state.at("scene"));
    const VolumePtr v = load_scene_volume(s);
    const glm::dvec3 q = v->physical_space().grid_from_world(s.matte.seeds.at(std::size_t(i)).position) / v->spacing();
    return OpacityFunction(s.opacity_map, v->range())(double(sample_trilinear(*v, q)));
}

TEST(ExplorerSeedMaps, ASeedPlantedWhereTheGlobalMapsAreTransparentShowsWhatLiesThere) {
    const std::string dir = test_folder("seed_maps_brain");
    json layout;
    const ExplorerRun r = plant_in_brain(dir, layout);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json");
    ASSERT_EQ(planted["seeds"].size(), 1u) << r.log;
    ASSERT_EQ(global_opacity_under_seed(planted, 0), 0.0) << "the click must land where the global maps show nothing";
    EXPECT_EQ(planted["maps_target"], 0) << "the Maps panel edits the new seed's maps";
    // The same scene with the seed on the global maps: what the matte alone would show.
    json global = planted["scene"];
    global["matte"]["seeds"][0].erase("opacity_map");
    global["matte"]["seeds"][0].erase("colour_map");
    save_scene_file(scene_from_json(global), dir + "/global.vseeds.json");
    const ExplorerRun g = run_explorer(dir, {dir + "/global.vseeds.json", "--screenshot", dir + "/global.png"});
    ASSERT_EQ(g.exit_code, 0) << g.log;
    const Disc seed = seed_on_screen(planted, 0);
    const RegionDiff d = diff_in_rect(read_image(dir + "/planted.png"), read_image(dir + "/global.png"),
                                      rect_of(planted, "render"), {seed});
    EXPECT_GT(d.in_disc[0], 0.1 * 3.14159 * seed.r * seed.r) << "the seed's own maps show nothing new inside it";
    EXPECT_LT(d.outside, d.total / 100 + 1) << "outside the seed's sphere only the global maps classify";
}

TEST(ExplorerSeedMaps, EditingASeedsOpacityMapIsUndoneAndRedoneWithIdenticalRenders) {
    const std::string dir = test_folder("seed_maps_undo");
    json layout;
    const ExplorerRun r = plant_in_brain(dir, layout, [&dir](json& events, const json& state) {
        // The Maps panel edits the new seed's band: a point high over the middle of the value
        // range makes everything above the band opaque inside the seed's sphere.
        const auto m = rect_of(state, "opacity_map");
        click(events, {m[0] + 0.5f * (m[2] - m[0]), m[1] + 40.0f});
        settle_and_shoot(events, dir, "edited");
        events.push_back(key("Z", true));
        settle_and_shoot(events, dir, "undone");
        events.push_back(key("Y", true));
        settle_and_shoot(events, dir, "redone");
    });
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json"), edited = read_json(dir + "/edited.json");
    const json seed_map = planted["scene"]["matte"]["seeds"][0]["opacity_map"];
    ASSERT_TRUE(seed_map.is_object()) << "planting gives the seed its own opacity map";
    EXPECT_NE(edited["scene"]["matte"]["seeds"][0]["opacity_map"], seed_map) << "the click edits the seed's map";
    EXPECT_EQ(edited["scene"]["opacity_map"], planted["scene"]["opacity_map"]) << "the global map stays";
    EXPECT_EQ(read_json(dir + "/undone.json")["scene"], planted["scene"]);
    EXPECT_EQ(read_json(dir + "/redone.json")["scene"], edited["scene"]);
    const auto view = rect_of(planted, "render");
    const Image a = read_image(dir + "/planted.png"), b = read_image(dir + "/edited.png");
    EXPECT_GT(diff_in_rect(a, b, view).total, 100) << "the edit did not change the render";
    EXPECT_EQ(diff_in_rect(a, read_image(dir + "/undone.png"), view).total, 0) << "undo";
    EXPECT_EQ(diff_in_rect(b, read_image(dir + "/redone.png"), view).total, 0) << "redo";
}

TEST(ExplorerSeedMaps, TheSeedListTogglesASeedBetweenItsOwnMapsAndTheGlobalOnes) {
    const std::string dir = test_folder("seed_maps_toggle");
    json layout;
    const ExplorerRun r = plant_in_brain(dir, layout);  // for where the seed list's buttons are
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json");
    // "Use global maps" and, in its place once pressed, "Own maps".
    const auto b = rect_of(planted, "seed_use_global_maps");
    const std::array<float, 2> button{b[0] + 10.0f, 0.5f * (b[1] + b[3])};
    json events = {{{"type", "wait_idle"}}};
    click(events, centre_of(layout, "slicer"));
    settle_and_shoot(events, dir, "planted");
    click(events, button);
    settle_and_shoot(events, dir, "global");
    click(events, button);
    settle_and_shoot(events, dir, "own");
    const ExplorerRun t = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(t.exit_code, 0) << t.log;
    const json global = read_json(dir + "/global.json"), own = read_json(dir + "/own.json");
    const json seed = read_json(dir + "/planted.json")["scene"]["matte"]["seeds"][0];
    EXPECT_FALSE(global["scene"]["matte"]["seeds"][0]["opacity_map"].is_object()) << "the global maps";
    EXPECT_FALSE(global["scene"]["matte"]["seeds"][0]["colour_map"].is_object());
    EXPECT_EQ(global["maps_target"], -1) << "the Maps panel is back on the global maps";
    EXPECT_EQ(own["scene"]["matte"]["seeds"][0], seed) << "Own maps gives the seed its focus maps again";
    EXPECT_EQ(own["maps_target"], 0);
    const auto view = rect_of(planted, "render");
    EXPECT_GT(diff_in_rect(read_image(dir + "/planted.png"), read_image(dir + "/global.png"), view).total, 0);
    EXPECT_EQ(diff_in_rect(read_image(dir + "/planted.png"), read_image(dir + "/own.png"), view).total, 0);
}

TEST(ExplorerSeedMaps, TheEditingSelectorSwitchesTheMapsPanelBackToTheGlobalMaps) {
    const std::string dir = test_folder("seed_maps_selector");
    json layout;
    const ExplorerRun r = plant_in_brain(dir, layout, [](json& events, const json& state) {
        const auto combo = rect_of(state, "maps_target");
        click(events, centre_of(state, "maps_target"));
        events.push_back({{"type", "wait"}, {"frames", 2}});
        // The combo's list opens under it: "Global maps" first.
        click(events, {combo[0] + 20.0f, combo[3] + 0.5f * (combo[3] - combo[1]) + 4.0f});
        events.push_back({{"type", "wait"}, {"frames", 2}});
        const auto m = rect_of(state, "opacity_map");
        click(events, {m[0] + 0.2f * (m[2] - m[0]), m[1] + 40.0f});
        events.push_back({{"type", "wait"}, {"frames", 2}});
    });
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json planted = read_json(dir + "/planted.json");
    EXPECT_EQ(planted["maps_target"], 0);
    EXPECT_EQ(r.state["maps_target"], -1) << "the selector chose the global maps";
    EXPECT_EQ(r.state["scene"]["matte"]["seeds"][0], planted["scene"]["matte"]["seeds"][0]) << "the seed's maps stay";
    EXPECT_EQ(r.state["scene"]["opacity_map"]["points"].size(), planted["scene"]["opacity_map"]["points"].size() + 1)
        << "the click added a point to the global opacity map";
}

}  // namespace
}  // namespace vs::testing
