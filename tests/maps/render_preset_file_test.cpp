// A ParaView preset file named by a scene colours a uniform phantom as expected, end to end
// through vseeds-render: file -> scene -> classification -> image on disk.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/util/image_io.h"
#include "core/maps/transfer_function.h"
#include "maps_test_support.h"

namespace vs {
namespace {

const std::string kRender = std::string(VSEEDS_BINARY_DIR) + "/app/vseeds-render";

// Renders a uniform phantom of `value` with the colour map file `map_text` and full opacity
// under ambient-only light, and returns the centre pixel (there the pixel is the map's colour).
glm::vec3 render_centre(const std::string& dir, const std::string& map_text, double value) {
    testing::write_text(dir + "/preset.json", map_text);
    testing::write_text(dir + "/scene.vseeds.json", R"({
        "volume": {"phantom": "uniform", "size": [8, 8, 8], "value": )" + std::to_string(value) + R"(},
        "image": {"width": 16, "height": 16},
        "colour_map": {"file": "preset.json"},
        "opacity_map": {"points": [[-100, 1], [100, 1]], "interpolation": "linear"},
        "lighting": {"ka": 1, "kd": 0, "ks": 0, "depth_cue": {"enabled": false}}})");
    const std::string out = dir + "/out.exr";
    const std::string command = kRender + " " + dir + "/scene.vseeds.json -o " + out + " 2> " + dir + "/err.txt";
    const int status = std::system(command.c_str());
    std::ifstream err(dir + "/err.txt");
    const std::string message((std::istreambuf_iterator<char>(err)), {});
    if (status != 0) throw std::runtime_error("vseeds-render failed: " + message);
    const Image im = read_image(out);
    return im.at(im.width / 2, im.height / 2);
}

TEST(RenderPresetFile, UniformPhantomTakesTheMapsColourInRgb) {
    // Halfway between red at 0 and blue at 10.
    const glm::vec3 c = render_centre(testing::fresh_dir("render_rgb"),
                                      R"([{"Name": "RedBlue", "ColorSpace": "RGB", "RGBPoints": [0, 1, 0, 0, 10, 0, 0, 1]}])", 5);
    EXPECT_NEAR(c.x, 0.5, 1e-3);
    EXPECT_NEAR(c.y, 0.0, 1e-3);
    EXPECT_NEAR(c.z, 0.5, 1e-3);
}

TEST(RenderPresetFile, UniformPhantomTakesTheMapsColourAtAKey) {
    const glm::vec3 c = render_centre(testing::fresh_dir("render_key"),
                                      R"({"RGBPoints": [0, 0, 0, 0, 2, 0.2, 0.7, 0.4, 10, 1, 1, 1]})", 2);
    EXPECT_NEAR(c.x, 0.2, 1e-3);
    EXPECT_NEAR(c.y, 0.7, 1e-3);
    EXPECT_NEAR(c.z, 0.4, 1e-3);
}

TEST(RenderPresetFile, LabFilesInterpolateInOklab) {
    const glm::vec3 c = render_centre(testing::fresh_dir("render_lab"),
                                      R"([{"ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 0, 10, 1, 1, 1]}])", 5);
    // Oklab's midpoint grey is sRGB 0.3895, well away from RGB's 0.5.
    const glm::dvec3 want = ColourFunction({ColourKeys{{0, {0, 0, 0}}, {10, {1, 1, 1}}}, ColourSpace::oklab}, {0, 10})(5);
    EXPECT_NEAR(want.x, 0.3895, 1e-3);
    EXPECT_NEAR(c.x, want.x, 1e-3);
    EXPECT_NEAR(c.y, want.y, 1e-3);
    EXPECT_NEAR(c.z, want.z, 1e-3);
}

TEST(RenderPresetFile, ABadFileIsOneClearLine) {
    const std::string dir = testing::fresh_dir("render_bad");
    EXPECT_THROW(
        {
            try {
                render_centre(dir, R"([{"RGBPoints": [0, 1, 0]}])", 5);
            } catch (const std::runtime_error& e) {
                const std::string m = e.what();
                EXPECT_NE(m.find("preset.json"), std::string::npos) << m;
                EXPECT_NE(m.find("groups of 4 numbers, got 3"), std::string::npos) << m;
                throw;
            }
        },
        std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(dir + "/out.exr"));
}

}  // namespace
}  // namespace vs
