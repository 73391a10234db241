// The cut-away in the explorer: C removes what lies in front of the seed on a plane facing the
// viewer, the render view shows that plane, and "slicer plane" gives each seed its own plane.
#include <algorithm>
#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/image_io.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

const json kPark = {{"type", "move"}, {"x", 20}, {"y", 700}, {"shift", false}, {"ctrl", false}};
const json kSettle = {{"type", "wait"}, {"frames", 3}};

json shot(const std::string& path) { return {{"type", "screenshot"}, {"path", path}}; }

// The small head phantom with one seed at the head's centre, big enough to take in the front of
// the head, and mn = mx = 1: the paper's cut (the front falls to mn) changes no pixel, so only a
// cut that removes can change the image.
void write_cut_scene(const std::string& path) {
    Scene s = default_scene();
    s.volume.size = glm::ivec3(96, 96, 48);
    s.image.width = s.image.height = 96;
    s.camera.height.reset();
    s.matte.enabled = true;
    s.matte.mn = s.matte.mx = 1.0;
    s.matte.seeds = {{{128.0, 128.0, 130.0}, 250.0}};
    save_scene_file(s, path);
}

// Pixels in `rect` that `over` tints red against `under` (the cut plane's colour; the slicer's
// plane is orange, which raises green nearly as much).
int reddened_pixels(const Image& under, const Image& over, const std::array<float, 4>& rect) {
    int n = 0;
    for (int y = int(rect[1]); y < int(rect[3]); ++y)
        for (int x = int(rect[0]); x < int(rect[2]); ++x) {
            const glm::vec3 d = over.at(x, y) - under.at(x, y);
            if (d.x > 0.03f && d.x > 2.0f * d.y && d.x > 2.0f * d.z) ++n;
        }
    return n;
}

TEST(ExplorerCut, CTakesAwayWhatLiesInFrontOfTheSeedOnAPlaneFacingTheViewer) {
    const std::string dir = test_folder("cut_removes");
    write_cut_scene(dir + "/cut.vseeds.json");
    const json events = {{{"type", "wait_idle"}}, kPark, key("P"), kSettle, shot(dir + "/uncut.png"),
                         key("C"), kSettle, {{"type", "wait_idle"}}, shot(dir + "/cut.png"),
                         key("P"), kSettle, shot(dir + "/cut_plane.png")};
    const ExplorerRun r = run_explorer(dir, {dir + "/cut.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const json& cut = r.state["scene"]["cut"];
    EXPECT_TRUE(cut["enabled"].get<bool>());
    EXPECT_EQ(cut["floor"], 0.0) << "the explorer's cut removes";
    EXPECT_EQ(cut["facing"], "viewer");

    const Image uncut = read_image(dir + "/uncut.png"), cut_image = read_image(dir + "/cut.png");
    const auto rect = rect_of(r.state, "render");
    const Disc seed = seed_on_screen(r.state, 0);
    // Around the seed's centre the front is gone: nearly every pixel changes...
    const Disc inner{seed.x, seed.y, 0.25 * (rect[3] - rect[1]) * 0.5};
    const int area = int(std::acos(-1.0) * inner.r * inner.r);
    const RegionDiff d = diff_in_rect(uncut, cut_image, rect, {inner});
    EXPECT_GT(d.in_disc[0], area * 8 / 10) << "the pixels in front of the seed were not removed";
    // ...and what lies behind the plane shows there, not the background.
    const glm::vec3 centre = cut_image.at(int(seed.x), int(seed.y));
    EXPECT_GT(std::max({centre.x, centre.y, centre.z}), 0.05f) << "nothing behind the plane shows";

    // With the plane overlay on, the render view shows the seed's cut plane in red.
    const Image with_plane = read_image(dir + "/cut_plane.png");
    EXPECT_GT(reddened_pixels(cut_image, with_plane, rect), 300) << "no cut plane drawn";
}

TEST(ExplorerCut, TurningTheCutOnIsOneStepThatUndoes) {
    const std::string dir = test_folder("cut_undo");
    write_cut_scene(dir + "/cut.vseeds.json");
    const json events = {{{"type", "wait_idle"}}, kPark, key("C"), kSettle, {{"type", "wait_idle"}},
                         {{"type", "state"}, {"path", dir + "/on.json"}},
                         {{"type", "key"}, {"key", "Z"}, {"ctrl", true}}, kSettle, {{"type", "wait_idle"}}};
    const ExplorerRun r = run_explorer(dir, {dir + "/cut.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    std::ifstream on_file(dir + "/on.json");
    const json on = json::parse(on_file, nullptr, false);
    ASSERT_FALSE(on.is_discarded());
    EXPECT_EQ(on["scene"]["cut"]["floor"], 0.0);
    EXPECT_EQ(on["scene"]["cut"]["facing"], "viewer");
    const json& cut = r.state["scene"]["cut"];
    EXPECT_FALSE(cut["enabled"].get<bool>());
    EXPECT_TRUE(cut["floor"].is_null()) << "the undo restores the cut as it was: " << cut;
    EXPECT_EQ(cut["facing"], "normal");
}

TEST(ExplorerCut, SlicerPlaneGivesTheSelectedSeedTheSlicersNormalAndEachSeedKeepsItsOwn) {
    const std::string dir = test_folder("cut_slicer_plane");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const auto combo = rect_of(layout.state, "cut_plane");
    const auto slicer = rect_of(layout.state, "slicer");
    json events = {{{"type", "wait_idle"}}, kPark, key("C"), kSettle};
    // The combo's list opens under it; "slicer plane" is its first entry.
    click(events, centre_of(layout.state, "cut_plane"));
    events.push_back(kSettle);
    click(events, {0.5f * (combo[0] + combo[2]), combo[3] + 0.5f * (combo[3] - combo[1]) + 4.0f});
    events.push_back(kSettle);
    events.push_back({{"type", "state"}, {"path", dir + "/chosen.json"}});
    // A seed planted on the axial slice, then the slicer turned to coronal.
    const auto c = centre_of(layout.state, "slicer");
    click(events, {c[0], c[1] - 0.2f * (slicer[3] - slicer[1])}, {{"shift", true}});
    events.push_back(kPark);
    events.push_back(kSettle);
    click(events, centre_of(layout.state, "slicer Coronal"));
    events.push_back(kPark);
    events.push_back(kSettle);
    events.push_back({{"type", "wait_idle"}});
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    std::ifstream chosen_file(dir + "/chosen.json");
    const json chosen = json::parse(chosen_file, nullptr, false);
    ASSERT_FALSE(chosen.is_discarded());
    EXPECT_EQ(chosen["scene"]["cut"]["facing"], "normal") << "slicer plane was not chosen";
    const json axial = layout.state["slice"]["normal"];
    // Turned away from the viewer: the default camera looks along +y and down a little (-z), so
    // the axial normal's z is negative.
    auto away = [&](const json& n) {
        const glm::dvec3 v(n[0].get<double>(), n[1].get<double>(), n[2].get<double>());
        const Scene s = scene_from_json(r.state["scene"]);
        return glm::dot(v, -s.camera.eye_dir) >= 0.0 ? v : -v;
    };
    auto near = [](const json& a, glm::dvec3 b) {
        return a.is_array() && glm::length(glm::dvec3(a[0].get<double>(), a[1].get<double>(), a[2].get<double>()) - b) < 1e-6;
    };
    EXPECT_TRUE(near(chosen["scene"]["matte"]["seeds"][0]["cut_normal"], away(axial)))
        << "choosing slicer plane gives the selected seed the slicer's normal: " << chosen["scene"]["matte"]["seeds"][0];
    const json& seeds = r.state["scene"]["matte"]["seeds"];
    ASSERT_EQ(seeds.size(), 2u);
    EXPECT_EQ(r.state["selected"], 1);
    EXPECT_TRUE(near(seeds[0]["cut_normal"], away(axial))) << "the first seed keeps its plane: " << seeds[0];
    EXPECT_TRUE(near(seeds[1]["cut_normal"], away(r.state["slice"]["normal"])))
        << "the selected seed takes the turned slicer's normal: " << seeds[1] << " slice " << r.state["slice"];
    EXPECT_FALSE(near(seeds[1]["cut_normal"], away(axial)));
}

}  // namespace
}  // namespace vs::testing
