// The seed count a scene may hold is bounded, with an error naming the key and the limit.
#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"

namespace vs {
namespace {

using nlohmann::json;

json scene_with_seeds(std::size_t count) {
    json seeds = json::array();
    for (std::size_t n = 0; n < count; ++n) seeds.push_back({{"position", {0.0, 0.0, double(n)}}, {"radius", 1e30}});
    return {{"matte", {{"enabled", true}, {"seeds", seeds}}}};
}

TEST(SceneSeeds, AtMost1024SeedsAreRead) {
    EXPECT_EQ(scene_from_json(scene_with_seeds(1024)).matte.seeds.size(), 1024u);
    std::string message = "no error";
    try {
        scene_from_json(scene_with_seeds(20000));
    } catch (const SceneError& e) {
        message = e.what();
    }
    for (const char* part : {"matte.seeds", "20000 seeds", "1024"})
        EXPECT_NE(message.find(part), std::string::npos) << message;
}

}  // namespace
}  // namespace vs
