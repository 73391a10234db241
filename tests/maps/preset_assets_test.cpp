// assets/colour_maps/*.json are exports of the compiled-in presets; this keeps them equal.
// Regenerate them with VSEEDS_UPDATE_ASSETS=1 vseeds_maps_tests --gtest_filter='PresetAssets.*'.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "core/maps/colour_presets.h"
#include "core/maps/paraview_json.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = fs::path(VSEEDS_SOURCE_DIR) / "assets" / "colour_maps";

TEST(PresetAssets, EveryPresetHasAnEqualParaViewFile) {
    const bool update = std::getenv("VSEEDS_UPDATE_ASSETS") != nullptr;
    for (const ColourPreset& p : colour_presets()) {
        SCOPED_TRACE(p.name);
        const fs::path path = kAssets / (p.name + ".json");
        const NamedColourMap map{p.name, p.space, p.keys};
        if (update) write_paraview_colour_map(map, path.string());
        ASSERT_TRUE(fs::exists(path)) << path << " is missing";
        const NamedColourMap file = read_paraview_colour_map(path.string());
        EXPECT_EQ(file.name, p.name);
        EXPECT_EQ(file.space, p.space);
        ASSERT_EQ(file.keys.size(), p.keys.size());
        for (std::size_t i = 0; i < p.keys.size(); ++i) {
            EXPECT_EQ(file.keys[i].value, p.keys[i].value);
            EXPECT_EQ(file.keys[i].rgb, p.keys[i].rgb);
        }
    }
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(kAssets)) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        EXPECT_NE(find_colour_preset(entry.path().stem().string()), nullptr)
            << entry.path() << " has no compiled-in preset";
    }
    EXPECT_EQ(files, colour_presets().size());
}

}  // namespace
}  // namespace vs
