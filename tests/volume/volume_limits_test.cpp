// Volumes the float kernels cannot render are refused when built, with a message naming why:
// spacings that overflow positions or make rays endless, and value ranges that overflow gradients.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/io/load_volume.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

// The message of the std::invalid_argument a volume of this spacing and these values gets.
std::string refusal(glm::dvec3 spacing, std::vector<float> values = std::vector<float>(8, 1.0f)) {
    try {
        Volume(2, 2, 2, spacing, std::move(values), ScalarType::f32, "test");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(VolumeLimits, RefusesSpacingsThatOverflowOrMakeEndlessRays) {
    const double inf = std::numeric_limits<double>::infinity();
    const glm::dvec3 bad[] = {{1e300, 1, 1}, {1e39, 1e39, 1e39}, {1e7, 1e7, 1e7}, {1e-7, 1, 1},
                              {1, 1, 1e-300}, {0, 1, 1}, {-1, 1, 1}, {inf, 1, 1},
                              {std::numeric_limits<double>::quiet_NaN(), 1, 1}, {1, 1, 2e4}, {1e-3, 1, 1e2}};
    for (const glm::dvec3& sp : bad) {
        const std::string m = refusal(sp);
        EXPECT_NE(m.find("voxel spacing"), std::string::npos) << sp.x << " " << sp.y << " " << sp.z << ": " << m;
    }
}

TEST(VolumeLimits, AcceptsTheSpacingsPeopleUse) {
    for (const glm::dvec3& sp : {glm::dvec3(1, 1, 2), glm::dvec3(0.4883, 0.4883, 5), glm::dvec3(1e-4, 1e-4, 1e-3),
                                 glm::dvec3(0.01, 1, 50), glm::dvec3(1e3, 1e3, 1e3)})
        EXPECT_EQ(refusal(sp), "") << sp.x << " " << sp.y << " " << sp.z;
}

TEST(VolumeLimits, RefusesValueRangesWiderThanFloatCanDifference) {
    const float big = 2.8e38f;
    for (const std::vector<float>& v : {std::vector<float>{-big, big, 0, 0, 0, 0, 0, 0},
                                        std::vector<float>{0, 1e30f, 0, 0, 0, 0, 0, 0},
                                        std::vector<float>{-3e38f, -1e37f, 0, 0, 0, 0, 0, 0}}) {
        const std::string m = refusal({1, 1, 1}, v);
        EXPECT_NE(m.find("value range"), std::string::npos) << v[0] << " .. " << v[1] << ": " << m;
        EXPECT_NE(m.find("rescale"), std::string::npos) << m;
    }
    // Wide but renderable: astrophysical densities, large offsets with small differences.
    EXPECT_EQ(refusal({1, 1, 1}, {0, 1e15f, 0, 0, 0, 0, 0, 0}), "");
    EXPECT_EQ(refusal({1, 1, 1}, {1e20f, 1e20f, 1e20f, 1e20f, 1e20f, 1e20f, 1e20f, 1e20f}), "");
}

// Through a loader: the file is named and the problem said, whatever the format.
TEST(VolumeLimits, LoadersNameTheFileAndTheProblem) {
    const auto dir = std::filesystem::temp_directory_path() / ("vseeds-limits-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto raw = dir / "ramp.raw";
    {
        std::vector<float> v(32 * 32 * 32);
        for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(-2.8e38 + 5.6e38 * (double(i) / double(v.size() - 1)));
        std::ofstream(raw, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * 4));
    }
    const std::pair<const char*, const char*> cases[] = {{"32,32,32:float32:le:1,1,1", "value range"},
                                                         {"32,32,32:float32:le:1e300,1,1", "voxel spacing"}};
    for (const auto& [layout, problem] : cases) {
        LoadOptions o;
        o.raw = parse_raw_layout(layout);
        try {
            load_volume(raw.string(), o);
            ADD_FAILURE() << layout << " loaded";
        } catch (const std::exception& e) {
            EXPECT_NE(std::string(e.what()).find("ramp.raw"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
        }
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vs
