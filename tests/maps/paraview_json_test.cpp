// ParaView colour/opacity map JSON: import, export round trips, and bad files refused clearly.
#include <gtest/gtest.h>

#include "core/maps/paraview_json.h"
#include "maps_test_support.h"

namespace vs {
namespace {

using testing::fresh_dir;
using testing::write_text;

TEST(ParaViewJson, ReadsAListOrASingleObject) {
    const std::string dir = fresh_dir("pv_read");
    const std::string list = write_text(dir + "/list.json", R"([{"Name": "Two", "ColorSpace": "RGB",
        "RGBPoints": [0, 0, 0, 0,  10, 1, 0.5, 0.25], "NanColor": [1, 1, 0], "Creator": "test"},
        {"Name": "Ignored", "RGBPoints": [0, 1, 1, 1]}])");
    const NamedColourMap a = read_paraview_colour_map(list);
    EXPECT_EQ(a.name, "Two");
    EXPECT_EQ(a.space, ColourSpace::rgb);
    ASSERT_EQ(a.keys.size(), 2u);
    EXPECT_EQ(a.keys[1].value, 10.0);
    EXPECT_EQ(a.keys[1].rgb, glm::dvec3(1, 0.5, 0.25));
    const std::string single = write_text(dir + "/single.json",
                                          R"({"ColorSpace": "Diverging", "RGBPoints": [-1, 0, 0, 1, 1, 1, 0, 0]})");
    const NamedColourMap b = read_paraview_colour_map(single);
    EXPECT_EQ(b.name, "single");  // no Name: the file's stem
    EXPECT_EQ(b.space, ColourSpace::oklab);
    EXPECT_EQ(b.keys.front().value, -1.0);
}

TEST(ParaViewJson, ColourMapsRoundTrip) {
    const std::string path = fresh_dir("pv_colour") + "/map.json";
    const NamedColourMap map{"Mine", ColourSpace::oklab, {{-2.5, {0, 0.1, 0.2}}, {7, {1, 0.9, 0.8}}}};
    write_paraview_colour_map(map, path);
    const NamedColourMap back = read_paraview_colour_map(path);
    EXPECT_EQ(back.name, "Mine");
    EXPECT_EQ(back.space, ColourSpace::oklab);
    ASSERT_EQ(back.keys.size(), 2u);
    EXPECT_EQ(back.keys[0].value, -2.5);
    EXPECT_EQ(back.keys[1].rgb, glm::dvec3(1, 0.9, 0.8));
    EXPECT_EQ(paraview_colour_map_json(map)[0]["ColorSpace"], "Lab");
}

TEST(ParaViewJson, OpacityMapsRoundTripInParaViewPoints) {
    const std::string path = fresh_dir("pv_opacity") + "/opacity.json";
    const NamedOpacityMap map{"Skin", OpacityInterpolation::monotone_cubic, {{0, 0}, {500, 0.25}, {3272, 1}}};
    write_paraview_opacity_map(map, path);
    const auto j = paraview_opacity_map_json(map);
    EXPECT_EQ(j[0]["Points"], nlohmann::json::parse("[0, 0, 0.5, 0, 500, 0.25, 0.5, 0, 3272, 1, 0.5, 0]"));
    const NamedOpacityMap back = read_paraview_opacity_map(path);
    EXPECT_EQ(back.interpolation, OpacityInterpolation::monotone_cubic);
    ASSERT_EQ(back.points.size(), 3u);
    EXPECT_EQ(back.points[1].value, 500.0);
    EXPECT_EQ(back.points[1].alpha, 0.25);
    // ParaView's own files have no Interpolation key: its segments are linear.
    const std::string plain = write_text(fresh_dir("pv_plain") + "/p.json", R"([{"Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}])");
    EXPECT_EQ(read_paraview_opacity_map(plain).interpolation, OpacityInterpolation::linear);
}

// Each bad file is refused with a message that names the file and contains `problem`.
void expect_refused(const std::string& name, const std::string& text, const std::string& problem, bool opacity = false) {
    const std::string path = write_text(fresh_dir("pv_bad") + "/" + name, text);
    try {
        if (opacity)
            read_paraview_opacity_map(path);
        else
            read_paraview_colour_map(path);
        ADD_FAILURE() << name << " was accepted";
    } catch (const MapFileError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find(problem), std::string::npos) << message;
    }
}

TEST(ParaViewJson, BadFilesAreRefusedWithAMessage) {
    expect_refused("syntax.json", "[{\"RGBPoints\": [0, 0, 0", "is not valid JSON");
    expect_refused("number.json", "42", "must be a map object or a list");
    expect_refused("empty.json", "[]", "list of maps is empty");
    expect_refused("nested.json", "[[0, 0, 0, 0]]", "first entry must be an object");
    expect_refused("missing.json", R"([{"Name": "x"}])", "has no \"RGBPoints\"");
    expect_refused("string.json", R"([{"RGBPoints": "0 0 0 0"}])", "must be an array of numbers");
    expect_refused("count.json", R"([{"RGBPoints": [0, 0, 0, 0, 1, 1, 1]}])", "groups of 4 numbers, got 7");
    expect_refused("nonumber.json", R"([{"RGBPoints": [0, 0, "red", 0]}])", "\"RGBPoints\"[2] must be a finite number");
    expect_refused("colour.json", R"([{"RGBPoints": [0, 0, 0, 0, 1, 255, 0, 0]}])", "colour component 255");
    expect_refused("order.json", R"([{"RGBPoints": [5, 0, 0, 0, 1, 1, 1, 1]}])", "positions must not decrease");
    expect_refused("space.json", R"([{"ColorSpace": "HSV", "RGBPoints": [0, 0, 0, 0]}])", "\"HSV\" is not supported");
    expect_refused("name.json", R"([{"Name": 3, "RGBPoints": [0, 0, 0, 0]}])", "\"Name\" must be a string");
    expect_refused("midpoint.json", R"([{"Points": [0, 0, 0.3, 0, 1, 1, 0.5, 0]}])", "midpoint/sharpness", true);
    expect_refused("alpha.json", R"([{"Points": [0, 2, 0.5, 0]}])", "opacity 2", true);
    expect_refused("interp.json", R"([{"Interpolation": "cubic", "Points": [0, 0, 0.5, 0]}])", "\"cubic\"", true);
    try {
        read_paraview_colour_map("/nonexistent/map.json");
        ADD_FAILURE() << "a missing file was accepted";
    } catch (const MapFileError& e) {
        EXPECT_NE(std::string(e.what()).find("\"/nonexistent/map.json\": does not exist"), std::string::npos);
    }
}

}  // namespace
}  // namespace vs
