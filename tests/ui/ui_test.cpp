// The explorer end to end under Xvfb: start-up with each kind of argument, seed planting in the
// slicer, orbiting in the render view, load errors in the window, and scene save/reload.
#include <cmath>
#include <cstdint>
#include <functional>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include "core/util/image_io.h"
#include "ui_test_helpers.h"

namespace vs::testing {
namespace {

using nlohmann::json;

// A corner of the controls pane: the cursor parks there so no view shows hover effects.
const json kParkCursor = {{"type", "move"}, {"x", 20}, {"y", 700}, {"shift", false}, {"ctrl", false}};

TEST(Explorer, StartsOnTheHeadPhantomWithNoArgument) {
    const std::string dir = test_folder("no_argument");
    const ExplorerRun r = run_explorer(dir, {"--screenshot", dir + "/shot.png"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["volume"]["dims"], json({256, 256, 128}));
    EXPECT_FALSE(r.state["message"]["error"].get<bool>()) << r.state["message"];
    EXPECT_EQ(render_path(r.state), RenderPath::fresh);
    EXPECT_EQ(r.state["render"]["error"], "");
    const Image shot = read_image(dir + "/shot.png");
    EXPECT_EQ(shot.width, 1100);
    // The head is in the middle of the render view: it is not the background there.
    const auto c = centre_of(r.state, "render");
    EXPECT_GT(shot.at(int(c[0]), int(c[1])).x, 0.05f);
}

TEST(Explorer, OpensARawVolumeNamedOnTheCommandLine) {
    const std::string dir = test_folder("raw_volume");
    const std::string raw = dir + "/x_32x32x32_uint8.raw";
    {
        std::ofstream out(raw, std::ios::binary);
        for (int k = 0; k < 32; ++k)
            for (int j = 0; j < 32; ++j)
                for (int i = 0; i < 32; ++i) {
                    const double d = std::hypot(i - 15.5, j - 15.5, k - 15.5);
                    out.put(char(std::uint8_t(d < 12.0 ? 250.0 - 10.0 * d : 0.0)));
                }
    }
    const ExplorerRun r = run_explorer(dir, {raw, "--screenshot", dir + "/shot.png"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["volume"]["dims"], json({32, 32, 32}));
    EXPECT_NE(r.state["message"]["text"].get<std::string>().find("x_32x32x32_uint8.raw"), std::string::npos);
    EXPECT_FALSE(r.state["message"]["error"].get<bool>());
    EXPECT_EQ(r.state["render"]["error"], "");
    EXPECT_EQ(r.state["scene"]["image"]["width"], 96);  // --render-size for scenes the explorer makes
    const Image shot = read_image(dir + "/shot.png");
    const auto c = centre_of(r.state, "render");
    EXPECT_GT(shot.at(int(c[0]), int(c[1])).x, 0.05f) << "the ball is not visible";
}

TEST(Explorer, OpensASceneFile) {
    const std::string dir = test_folder("scene_file");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/shot.png"});
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["volume"]["dims"], json({96, 96, 48}));
    ASSERT_EQ(r.state["seeds"].size(), 1u);
    EXPECT_EQ(r.state["seeds"][0]["position"], json({0.0, 0.0, 0.0}));
    EXPECT_TRUE(r.state["scene"]["matte"]["enabled"].get<bool>());
    EXPECT_EQ(render_path(r.state), RenderPath::fresh);
}

TEST(Explorer, ABadPathShowsTheErrorInTheWindow) {
    const std::string dir = test_folder("bad_path");
    write_small_scene(dir + "/small.vseeds.json");
    const std::string bad = dir + "/no_such_volume.nrrd";
    // The layout is the same in every run of one window size; a first run tells where things are.
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const json events = {{{"type", "wait_idle"}},
                         at(centre_of(layout.state, "open_field")),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         {{"type", "text"}, {"text", bad}},
                         {{"type", "key"}, {"key", "Enter"}},
                         kParkCursor,
                         {{"type", "wait"}, {"frames", 10}},
                         {{"type", "wait_idle"}},
                         {{"type", "screenshot"}, {"path", dir + "/shot.png"}}};
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_TRUE(r.state["message"]["error"].get<bool>());
    EXPECT_NE(r.state["message"]["text"].get<std::string>().find("no_such_volume.nrrd"), std::string::npos)
        << r.state["message"];
    EXPECT_EQ(r.state["volume"]["dims"], json({96, 96, 48})) << "the open volume must stay open";
    // The message line is drawn in the error colour.
    const Image shot = read_image(dir + "/shot.png");
    const auto m = rect_of(r.state, "message");
    int red = 0;
    for (int y = int(m[1]); y < int(m[3]); ++y)
        for (int x = int(m[0]); x < int(m[2]); ++x)
            if (shot.at(x, y).x > 0.8f && shot.at(x, y).y < 0.6f) ++red;
    EXPECT_GT(red, 50);
}

// A scene file that cannot be used (invalid JSON, or a FIFO that would block a reader) leaves
// the explorer on the head phantom with the error shown, and a --screenshot run still ends.
TEST(Explorer, AnUnusableSceneFileFallsBackToTheHeadPhantomWithTheError) {
    const std::string dir = test_folder("bad_scene");
    const std::string invalid = dir + "/broken.vseeds.json", fifo = dir + "/pipe.vseeds.json";
    std::ofstream(invalid) << "{\"image\": {\"width\": 64,";
    std::filesystem::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& scene : {invalid, fifo}) {
        SCOPED_TRACE(scene);
        const ExplorerRun r = run_explorer(dir, {scene, "--screenshot", dir + "/shot.png"});
        ASSERT_EQ(r.exit_code, 0) << r.log;
        EXPECT_EQ(r.state["volume"]["dims"], json({256, 256, 128}));
        EXPECT_TRUE(r.state["message"]["error"].get<bool>()) << r.state["message"];
        EXPECT_NE(r.state["message"]["text"].get<std::string>().find(scene), std::string::npos) << r.state["message"];
        EXPECT_EQ(r.state["render"]["error"], "");
    }
}

// A 4-D file opens on frame 0 with a frame slider; a click at the slider's end reads the last
// frame, and only the data changes (the maps stay).
TEST(Explorer, TheFrameSliderReadsAnotherFrameOfA4DFile) {
    const std::string dir = test_folder("frames");
    const std::string path = dir + "/series.nrrd";
    {
        std::ofstream out(path, std::ios::binary);
        out << "NRRD0004\ntype: float\ndimension: 4\nsizes: 24 24 24 3\nkinds: domain domain domain time\n"
               "endian: little\nencoding: raw\n\n";
        for (int t = 0; t < 3; ++t)
            for (int k = 0; k < 24; ++k)
                for (int j = 0; j < 24; ++j)
                    for (int i = 0; i < 24; ++i) {
                        const float v = std::hypot(i - 11.5, j - 11.5, k - 11.5) < 8.0 ? 100.0f * float(t + 1) : 0.0f;
                        out.write(reinterpret_cast<const char*>(&v), sizeof v);
                    }
    }
    const ExplorerRun first = run_explorer(dir, {path, "--screenshot", dir + "/first.png"});
    ASSERT_EQ(first.exit_code, 0) << first.log;
    ASSERT_TRUE(first.state["rects"].contains("frame_slider")) << "no frame slider for a 4-D file";
    EXPECT_EQ(first.state["scene"]["volume"]["frame"], 0);
    const auto r = rect_of(first.state, "frame_slider");
    const json events = {{{"type", "wait_idle"}},
                         at({r[2] - 3.0f, 0.5f * (r[1] + r[3])}),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         kParkCursor,
                         {{"type", "wait"}, {"frames", 10}},
                         {{"type", "wait_idle"}}};
    const ExplorerRun r2 = run_explorer(dir, {path}, events);
    ASSERT_EQ(r2.exit_code, 0) << r2.log;
    EXPECT_EQ(r2.state["scene"]["volume"]["frame"], 2) << r2.state["message"];
    EXPECT_NE(r2.state["message"]["text"].get<std::string>().find("Showing frame 2"), std::string::npos)
        << r2.state["message"];
    EXPECT_EQ(r2.state["scene"]["colour_map"], first.state["scene"]["colour_map"]) << "the maps must stay";
}

TEST(Explorer, AClickInTheSlicerPlantsASeedAndTheRenderChangesOnlyAroundIt) {
    const std::string dir = test_folder("plant_seed");
    // mn = 0: only what lies within a seed's sphere is visible, so the new seed must show.
    write_small_scene(dir + "/small.vseeds.json", 0.0);
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    // A quarter of the slicer's height above its centre: on the slice through the head's
    // middle that is inside the skull, whose bone the new seed's sphere takes in.
    const auto slicer = rect_of(layout.state, "slicer");
    const auto c = centre_of(layout.state, "slicer");
    const std::array<float, 2> click{c[0], c[1] - 0.25f * (slicer[3] - slicer[1])};
    const json events = {{{"type", "wait_idle"}},
                         kParkCursor,
                         {{"type", "wait"}, {"frames", 3}},
                         {{"type", "screenshot"}, {"path", dir + "/before.png"}},
                         at(click, {{"shift", true}}),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         kParkCursor,
                         {{"type", "wait_idle"}},
                         {{"type", "screenshot"}, {"path", dir + "/after.png"}}};
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    ASSERT_EQ(r.state["seeds"].size(), 2u) << "shift-click adds a seed";
    EXPECT_EQ(r.state["selected"], 1);
    EXPECT_EQ(render_path(r.state), RenderPath::overlay);
    const Disc seed = seed_on_screen(r.state, 1);
    const Disc old_seed = seed_on_screen(r.state, 0);
    const double k = (rect_of(r.state, "render")[3] - rect_of(r.state, "render")[1]) / 96.0;
    // Both markers change (one appears, the other is no longer selected, losing its outline);
    // they are set apart so that only rendered pixels count for the new sphere, whose edge is
    // widened by a pixel block.
    const RegionDiff d = diff_in_rect(read_image(dir + "/before.png"), read_image(dir + "/after.png"),
                                      rect_of(r.state, "render"),
                                      {{seed.x, seed.y, 8.0}, {old_seed.x, old_seed.y, 8.0}, outline_of(old_seed),
                                       outline_of(seed), {seed.x, seed.y, seed.r + 2.0 * k}});
    EXPECT_GT(d.in_disc[4], 300) << "the rendering must change around the new seed";
    EXPECT_EQ(d.outside, 0) << "and nowhere else";
}

TEST(Explorer, ADragInTheRenderViewOrbitsTheCamera) {
    const std::string dir = test_folder("orbit");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const auto c = centre_of(layout.state, "render");
    json events = {{{"type", "wait_idle"}}, kParkCursor, {{"type", "wait"}, {"frames", 3}},
                   {{"type", "screenshot"}, {"path", dir + "/before.png"}}, at(c), {{"type", "down"}, {"button", 0}}};
    for (int i = 1; i <= 8; ++i) events.push_back(at({c[0] + 8.0f * i, c[1] + 2.0f * i}));
    for (const json& e : json::array({{{"type", "up"}, {"button", 0}}, kParkCursor, {{"type", "wait_idle"}},
                                      {{"type", "screenshot"}, {"path", dir + "/after.png"}}}))
        events.push_back(e);
    const ExplorerRun r = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_NE(r.state["scene"]["camera"]["eye_dir"], layout.state["scene"]["camera"]["eye_dir"]);
    EXPECT_EQ(render_path(r.state), RenderPath::fresh);
    const auto rect = rect_of(r.state, "render");
    const RegionDiff d = diff_in_rect(read_image(dir + "/before.png"), read_image(dir + "/after.png"), rect);
    EXPECT_GT(d.total, int(0.03 * (rect[2] - rect[0]) * (rect[3] - rect[1])));
}

TEST(Explorer, SavingAndReopeningASceneReproducesTheImage) {
    const std::string dir = test_folder("save_reload");
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    ASSERT_EQ(layout.exit_code, 0) << layout.log;
    const std::string saved = dir + "/saved.vseeds.json", exported = dir + "/export.png";
    const json events = {{{"type", "wait_idle"}},
                         at(centre_of(layout.state, "slicer"), {{"shift", true}}),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         kParkCursor,
                         {{"type", "key"}, {"key", "C"}},  // the cut-away, along the slice normal
                         {{"type", "wait_idle"}},
                         at(centre_of(layout.state, "scene_field")),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         {{"type", "key"}, {"key", "A"}, {"ctrl", true}},  // select the old name
                         {{"type", "text"}, {"text", saved}},
                         {{"type", "key"}, {"key", "Enter"}},
                         at(centre_of(layout.state, "export_field")),
                         {{"type", "down"}, {"button", 0}},
                         {{"type", "up"}, {"button", 0}},
                         {{"type", "text"}, {"text", exported}},
                         {{"type", "key"}, {"key", "Enter"}},
                         kParkCursor,
                         {{"type", "wait"}, {"frames", 3}},
                         {{"type", "screenshot"}, {"path", dir + "/first.png"}}};
    const ExplorerRun first = run_explorer(dir, {dir + "/small.vseeds.json"}, events);
    ASSERT_EQ(first.exit_code, 0) << first.log;
    ASSERT_TRUE(std::filesystem::exists(saved)) << first.state["message"];
    EXPECT_TRUE(first.state["scene"]["cut"]["enabled"].get<bool>());
    const Image exported_image = read_image(exported);
    EXPECT_EQ(exported_image.width, 96);

    const ExplorerRun second = run_explorer(dir, {saved, "--screenshot", dir + "/second.png"});
    ASSERT_EQ(second.exit_code, 0) << second.log;
    EXPECT_EQ(second.state["seeds"], first.state["seeds"]);
    EXPECT_EQ(second.state["scene"]["cut"], first.state["scene"]["cut"]);
    // The seed markers differ only in which one is selected; everything else must match.
    std::vector<Disc> markers;
    for (int i = 0; i < 2; ++i) {
        const Disc s = seed_on_screen(second.state, i);
        markers.push_back({s.x, s.y, 8.0});
        markers.push_back(outline_of(s));
    }
    const RegionDiff d = diff_in_rect(read_image(dir + "/first.png"), read_image(dir + "/second.png"),
                                      rect_of(second.state, "render"), markers);
    EXPECT_EQ(d.outside, 0);
}

}  // namespace
}  // namespace vs::testing

namespace vs::testing {
namespace {

// Runs `edit` events between a before and an after screenshot; returns the run.
ExplorerRun run_map_edit(const std::string& dir, const std::function<void(json&, const json&)>& edit, json& layout_state) {
    write_small_scene(dir + "/small.vseeds.json");
    const ExplorerRun layout = run_explorer(dir, {dir + "/small.vseeds.json", "--screenshot", dir + "/layout.png"});
    EXPECT_EQ(layout.exit_code, 0) << layout.log;
    layout_state = layout.state;
    json events = {{{"type", "wait_idle"}}, kParkCursor, {{"type", "wait"}, {"frames", 3}},
                   {{"type", "screenshot"}, {"path", dir + "/before.png"}}};
    edit(events, layout.state);
    for (const json& e : json::array({kParkCursor, {{"type", "wait"}, {"frames", 5}}, {{"type", "wait_idle"}},
                                      {{"type", "screenshot"}, {"path", dir + "/after.png"}}}))
        events.push_back(e);
    return run_explorer(dir, {dir + "/small.vseeds.json"}, events);
}

TEST(ExplorerMaps, AddingAColourKeyAndDraggingItRecoloursTheRender) {
    const std::string dir = test_folder("colour_key");
    json layout;
    const ExplorerRun r = run_map_edit(dir, [](json& events, const json& state) {
        const auto m = rect_of(state, "colour_map");
        // The gradient bar is the editor's first row, below the child window's padding.
        // Between the skin-tone key (1000) and the red one (1250) a click adds a key.
        const float w = m[2] - m[0];
        const std::array<float, 2> add{m[0] + 0.46f * w, m[1] + 20.0f};
        events.push_back(at(add));
        events.push_back({{"type", "down"}, {"button", 0}});
        events.push_back({{"type", "up"}, {"button", 0}});
        events.push_back({{"type", "wait"}, {"frames", 3}});
        // The bone key at 2000 (past the child's 8-pixel padding and the bar's 6-pixel end pad)
        // dragged to ~2350 pulls the bone (2400) toward the red of the vessel keys.
        const float pad = 6.0f, left = m[0] + 8.0f + pad, inner = w - 16.0f - 2 * pad;
        drag(events, {left + inner * (2000.0f / 2400.0f), m[1] + 20.0f}, {left + inner * (2350.0f / 2400.0f), m[1] + 20.0f});
    }, layout);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["scene"]["colour_map"]["keys"].size(), layout["scene"]["colour_map"]["keys"].size() + 1);
    EXPECT_NE(render_path(r.state), RenderPath::fresh) << "a colour edit re-composites";
    const auto rect = rect_of(r.state, "render");
    const RegionDiff d = diff_in_rect(read_image(dir + "/before.png"), read_image(dir + "/after.png"), rect);
    EXPECT_GT(d.total, 100) << "the render did not change";
}

TEST(ExplorerMaps, AddingAndDraggingAnOpacityPointChangesTheRender) {
    const std::string dir = test_folder("opacity_point");
    json layout;
    const ExplorerRun r = run_map_edit(dir, [](json& events, const json& state) {
        const auto m = rect_of(state, "opacity_map");
        // A fifth along the plot is the skin's value band; the point starts high and is dragged.
        const std::array<float, 2> point{m[0] + 0.2f * (m[2] - m[0]), m[1] + 40.0f};
        events.push_back(at(point));
        events.push_back({{"type", "down"}, {"button", 0}});
        events.push_back({{"type", "up"}, {"button", 0}});
        events.push_back({{"type", "wait"}, {"frames", 3}});
        drag(events, point, {point[0], point[1] + 20.0f});  // the plot may be as short as 60 px
    }, layout);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    EXPECT_EQ(r.state["scene"]["opacity_map"]["points"].size(), layout["scene"]["opacity_map"]["points"].size() + 1);
    EXPECT_NE(render_path(r.state), RenderPath::fresh) << "an opacity edit re-composites";
    const auto rect = rect_of(r.state, "render");
    const RegionDiff d = diff_in_rect(read_image(dir + "/before.png"), read_image(dir + "/after.png"), rect);
    EXPECT_GT(d.total, 100) << "the render did not change";
}

}  // namespace
}  // namespace vs::testing
