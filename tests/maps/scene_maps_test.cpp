// The scene file's map forms: keys/points, preset, file, template; errors; saving round trips.
#include <gtest/gtest.h>

#include "core/maps/colour_presets.h"
#include "core/scene_file/scene_json.h"
#include "core/maps/transfer_function.h"
#include "maps_test_support.h"

namespace vs {
namespace {

using nlohmann::json;

Scene parse(const std::string& text, const std::string& base_dir = "") {
    return scene_from_json(json::parse(text), base_dir);
}

std::string refusal(const std::string& text, const std::string& base_dir = "") {
    try {
        parse(text, base_dir);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "accepted";
}

Scene reloaded(const Scene& s) { return scene_from_json(scene_to_json(s)); }

TEST(SceneMaps, KeysAndPointsWorkAsBefore) {
    const Scene s = parse(R"({"colour_map": {"keys": [[0, 0, 0, 0], [10, 1, 0.5, 0]], "space": "oklab"},
                              "opacity_map": {"points": [[0, 0], [10, 0.5]], "interpolation": "linear"}})");
    ASSERT_EQ(s.colour_map.keys()->size(), 2u);
    EXPECT_EQ(s.colour_map.space, ColourSpace::oklab);
    EXPECT_TRUE(std::holds_alternative<ColourKeys>(s.colour_map.source));
    EXPECT_EQ((*s.opacity_map.points())[1].alpha, 0.5);
    const json j = scene_to_json(s);
    EXPECT_EQ(j["colour_map"], json::parse(R"({"keys": [[0, 0, 0, 0], [10, 1, 0.5, 0]], "space": "oklab"})"));
    EXPECT_EQ(j["opacity_map"], json::parse(R"({"points": [[0, 0], [10, 0.5]], "interpolation": "linear"})"));
    EXPECT_EQ(scene_to_json(reloaded(s)), j);
}

TEST(SceneMaps, PresetStaysAPresetAndTakesItsSpace) {
    const Scene s = parse(R"({"colour_map": {"preset": "cool-warm"}, "opacity_map": {"preset": "sphere-shell"}})");
    EXPECT_EQ(std::get<ColourPresetSource>(s.colour_map.source).name, "cool-warm");
    EXPECT_EQ(s.colour_map.space, ColourSpace::oklab);  // the preset's own space
    EXPECT_EQ(s.opacity_map.interpolation, OpacityInterpolation::linear);
    const json j = scene_to_json(s);
    EXPECT_EQ(j["colour_map"], json::parse(R"({"preset": "cool-warm", "space": "oklab"})"));
    EXPECT_EQ(j["opacity_map"], json::parse(R"({"preset": "sphere-shell", "interpolation": "linear"})"));
    const Scene back = reloaded(s);
    EXPECT_EQ(std::get<ColourPresetSource>(back.colour_map.source).name, "cool-warm");
    EXPECT_EQ(std::get<OpacityPresetSource>(back.opacity_map.source).name, "sphere-shell");
    // An explicit space wins over the preset's.
    EXPECT_EQ(parse(R"({"colour_map": {"space": "rgb", "preset": "cool-warm"}})").colour_map.space, ColourSpace::rgb);
}

TEST(SceneMaps, TemplateKeepsItsParameters) {
    const Scene s = parse(R"({"opacity_map": {"template": "tent", "params": {"centre": 1200, "width": 300}}})");
    const auto& shape = std::get<OpacityTemplateSource>(s.opacity_map.source);
    EXPECT_EQ(shape.name, "tent");
    EXPECT_EQ(shape.params.at("centre"), 1200.0);
    EXPECT_EQ(shape.params.count("opacity"), 0u);  // defaults when evaluated
    const OpacityFunction f(s.opacity_map, {0, 3272});
    EXPECT_EQ(f(1050), 0.0);
    EXPECT_DOUBLE_EQ(f(1200), 0.8);
    const Scene back = reloaded(s);
    EXPECT_EQ(std::get<OpacityTemplateSource>(back.opacity_map.source).name, "tent");
    EXPECT_EQ(std::get<OpacityTemplateSource>(back.opacity_map.source).params, shape.params);
    // A template given without params round-trips too.
    EXPECT_EQ(std::get<OpacityTemplateSource>(reloaded(parse(R"({"opacity_map": {"template": "ramp"}})")).opacity_map.source).name,
              "ramp");
}

TEST(SceneMaps, FileIsReadRelativeToTheSceneAndSavedAsAReference) {
    const std::string dir = testing::fresh_dir("scene_file");
    testing::write_text(dir + "/map.json", R"([{"Name": "m", "ColorSpace": "Lab", "RGBPoints": [0, 1, 0, 0, 4, 0, 0, 1]}])");
    const Scene s = parse(R"({"colour_map": {"file": "map.json"}})", dir);
    EXPECT_EQ(std::get<ColourFileSource>(s.colour_map.source).path, dir + "/map.json");
    ASSERT_EQ(s.colour_map.keys()->size(), 2u);
    EXPECT_EQ((*s.colour_map.keys())[1].rgb, glm::dvec3(0, 0, 1));
    EXPECT_EQ(s.colour_map.space, ColourSpace::oklab);
    const Scene back = reloaded(s);
    EXPECT_EQ(std::get<ColourFileSource>(back.colour_map.source).path, dir + "/map.json");
    EXPECT_EQ(back.colour_map.keys()->size(), 2u);
}

TEST(SceneMaps, BadMapSourcesAreNamed) {
    EXPECT_NE(refusal(R"({"colour_map": {"preset": "nope"}})").find("\"nope\" is not one of " + colour_preset_names()),
              std::string::npos);
    EXPECT_NE(refusal(R"({"colour_map": {"preset": "hot", "keys": []}})").find("only one of keys, preset or file"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"opacity_map": {"preset": "ct-bone", "template": "tent"}})").find("only one of"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"opacity_map": {"template": "tent", "params": {"width": -1}}})")
                  .find("\"opacity_map.params.width\": must be > 0"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"opacity_map": {"template": "tent", "params": {"sigma": 1}}})").find("\"sigma\" is not a parameter"),
              std::string::npos);
    EXPECT_NE(refusal(R"({"opacity_map": {"params": {"width": 1}}})").find("needs a \"template\""), std::string::npos);
    EXPECT_NE(refusal(R"({"opacity_map": {"template": "spiral"}})").find("is not one of"), std::string::npos);
    const std::string missing = refusal(R"({"colour_map": {"file": "absent.json"}})", "/tmp/nowhere");
    EXPECT_NE(missing.find("colour_map.file"), std::string::npos) << missing;
    EXPECT_NE(missing.find("/tmp/nowhere/absent.json"), std::string::npos) << missing;
    EXPECT_NE(refusal(R"({"colour_map": {"colour": 1}})").find("unknown scene key \"colour_map.colour\""), std::string::npos);
}

}  // namespace
}  // namespace vs
