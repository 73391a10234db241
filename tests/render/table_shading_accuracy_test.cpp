// Shading through the table over normal codes against float shading, on every golden scene.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/render/renderer.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"

namespace vs {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kGolden = fs::path(VSEEDS_SOURCE_DIR) / "tests/golden";

// "$GOLDEN/..." and "$SHARED/..." as tests/golden/README.md defines them, in every string of v.
json expanded(json v) {
    if (v.is_string()) {
        const std::string s = v.get<std::string>();
        if (s.rfind("$GOLDEN/", 0) == 0) return (kGolden / s.substr(8)).string();
        if (s.rfind("$SHARED/", 0) == 0) return (fs::path(VSEEDS_SHARED_DATA) / s.substr(8)).string();
        return v;
    }
    if (v.is_structured())
        for (auto& item : v) item = expanded(item);
    return v;
}

// The scene of a golden case's final render: its scene file, the defaults' and its own `set`,
// then every step's `set`, as vseeds-render applies them.
Scene final_scene(const json& c, const json& defaults) {
    json scene = json::object();
    std::string base_dir = kGolden.string();
    if (c.contains("scene")) {
        const fs::path file = kGolden / c["scene"].get<std::string>();
        scene = json::parse(std::ifstream(file));
        base_dir = file.parent_path().string();
    }
    auto apply = [&](const json& sets) {
        const json values = expanded(sets);
        for (const auto& item : values.items()) apply_override(scene, item.key() + "=" + item.value().dump());
    };
    apply(defaults);
    apply(c.value("set", json::object()));
    for (const json& step : c.value("steps", json::array())) apply(step.value("set", json::object()));
    return scene_from_json(scene, base_dir);
}

Image uncached(const Scene& s, const VolumePtr& volume, bool table_shading) {
    RenderCaches caches;
    CancelToken never;
    RenderPolicy policy;
    policy.use_cache = false;
    policy.table_shading = table_shading;
    return render(s, volume, caches, never, {}, policy).image;
}

// The accuracy budget of table shading (core/README.md, Shading): image RMSE <= 1e-3 against
// float shading of the same samples. Every case is rendered uncached both ways, so the only
// difference is the normal's 16-bit code (and, for perspective, nothing of the highlight).
TEST(TableShading, WithinRmseOneThousandthOfFloatShadingOnEveryGoldenScene) {
    const json doc = json::parse(std::ifstream(kGolden / "cases.json"));
    const json defaults = doc.value("defaults", json::object()).value("set", json::object());
    int rendered = 0;
    for (const json& c : doc.at("cases")) {
        const std::string name = c.at("name").get<std::string>();
        if (c.contains("requires") && !fs::exists(expanded(c["requires"]).get<std::string>())) {
            std::cout << name << ": skipped, " << expanded(c["requires"]).get<std::string>() << " is absent\n";
            continue;
        }
        const Scene s = final_scene(c, defaults);
        const VolumePtr volume = load_scene_volume(s);
        const ImageError e = compare_images(uncached(s, volume, true), uncached(s, volume, false));
        std::cout << name << ": table against float shading RMSE " << e.rmse << " max abs " << e.max_abs << "\n";
        EXPECT_LE(e.rmse, 1e-3) << name;
        EXPECT_GT(e.rmse, 0.0) << name << ": the two renders should differ by the normals' quantisation";
        ++rendered;
    }
    EXPECT_GE(rendered, 14);
}

}  // namespace
}  // namespace vs
