// A sequence step reloads its volume exactly when one of its volume keys changes, for every
// volume key of the field table.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/scene/scene_fields.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_sequence.h"
#include "core/scene_file/scene_volume.h"

namespace vs {
namespace {

using nlohmann::json;

// A tiny phantom scene; its folder holds the raw file the table's volume.path example names.
const char* kScene = R"({"volume": {"phantom": "sphere", "size": [16, 16, 16]}, "image": {"width": 16, "height": 16}})";

std::string example_dir() {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "vseeds_sequence_volumes";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "v_16x16x16_uint8.raw", std::ios::binary) << std::string(16 * 16 * 16, '\x40');
    return dir.string();
}

TEST(SequenceVolumes, EveryVolumeKeyChangedInAStepReloadsAndNothingElseDoes) {
    const std::string dir = example_dir();
    const json scene_json = json::parse(kScene);
    const Scene scene = scene_from_json(scene_json, dir);
    const VolumePtr volume = load_scene_volume(scene);
    int volume_keys = 0;
    for (const SceneField& f : scene_fields()) {
        const std::string key = f.key;
        if (key.rfind("volume.", 0) != 0 || !f.example) continue;
        SCOPED_TRACE(key);
        if (key == "volume.units") {  // what the values measure: no voxel is read again for it
            const json sequence = json::parse(R"([{"set": {"volume.units": )" + std::string(f.example) + "}}]");
            const std::vector<SequenceStep> steps = read_sequence_steps(sequence, scene_json, dir);
            ASSERT_NE(steps[0].scene.volume.units, scene.volume.units);
            EXPECT_EQ(step_volumes(scene, volume, steps, [](const Scene&) -> VolumePtr { return nullptr; })[0], volume);
            continue;
        }
        ++volume_keys;
        // Step 1 changes a key outside the volume; step 2 then changes the volume key.
        const json sequence = json::parse(R"([{"set": {"image.width": 8}}, {"set": {")" + key + R"(": )" +
                                          f.example + "}}]");
        const std::vector<SequenceStep> steps = read_sequence_steps(sequence, scene_json, dir);
        ASSERT_EQ(steps.size(), 2u);
        ASSERT_NE(scene_to_json(steps[1].scene)["volume"], scene_to_json(scene)["volume"])
            << "the example changes nothing";
        std::vector<const Scene*> loaded;
        const std::vector<VolumePtr> volumes = step_volumes(scene, volume, steps, [&](const Scene& s) {
            loaded.push_back(&s);
            return load_scene_volume(s);
        });
        ASSERT_EQ(volumes.size(), 2u);
        EXPECT_EQ(volumes[0], volume) << "a step that changes no volume key keeps the loaded volume";
        ASSERT_EQ(loaded.size(), 1u) << "only the step that changes the volume loads one";
        EXPECT_EQ(loaded[0], &steps[1].scene);
        EXPECT_NE(volumes[1], volume);
        EXPECT_NE(volumes[1]->id(), volume->id());
    }
    EXPECT_GE(volume_keys, 9) << "the table's volume keys";
}

}  // namespace
}  // namespace vs
