// JSON nested too deep for the recursive parser is refused, naming the file, by every reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/maps/paraview_json.h"
#include "core/scene_file/scene_json.h"
#include "core/util/json_depth.h"

namespace vs {
namespace {

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

std::string write_deep(const std::string& name) {
    const std::string path = ::testing::TempDir() + "/vseeds_deep_" + name;
    std::ofstream(path) << nested(100000);
    return path;
}

template <class F>
void expect_refused(F read, const std::string& path) {
    try {
        read(path);
        ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("nested deeper than 64 levels"), std::string::npos) << what;
        EXPECT_NE(what.find(path), std::string::npos) << what;
    }
}

TEST(JsonDepth, CountsBracketsOutsideStringsOnly) {
    EXPECT_FALSE(json_depth_problem(nested(64)));
    EXPECT_TRUE(json_depth_problem(nested(65)));
    EXPECT_TRUE(json_depth_problem("{\"a\": " + nested(65) + "}", 65));
    EXPECT_FALSE(json_depth_problem("{\"a\": \"" + std::string(1000, '[') + "\\\"[[\"}"));
}

TEST(JsonDepth, SceneAndMapFilesRefuseDeepNesting) {
    expect_refused([](const std::string& p) { load_scene_file(p); }, write_deep("scene.json"));
    expect_refused([](const std::string& p) { read_paraview_colour_map(p); }, write_deep("colour.json"));
    expect_refused([](const std::string& p) { read_paraview_opacity_map(p); }, write_deep("opacity.json"));
}

}  // namespace
}  // namespace vs
