// The field table's promises: every composite row has its reader, every field has an example,
// and a change of each field makes the renderer redo what its "invalidates" column says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "core/render/renderer.h"
#include "core/scene/scene_fields.h"
#include "core/scene_file/scene_composite.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "own_temp_folder.h"

namespace vs {
namespace {

using nlohmann::json;

// The one place that reads a render's path, so a change of RenderStats::path's type touches
// one line.
std::string path_name(const RenderStats& stats) { return to_string(stats.path); }

// The render path a change of a field must lead to. A reference render never uses the caches,
// so a field that asks for one shows as "reference" rather than "fresh".
std::string expected_path(Invalidates what, const Scene& changed) {
    switch (what) {
        case Invalidates::samples: return changed.render.reference ? "reference" : "fresh";
        case Invalidates::composite: return "recomposite";
        case Invalidates::seeds: return "overlay";
        case Invalidates::none: return "unchanged";
    }
    return "?";
}

// A tiny scene with the cache, the matte with a seed and an opacity template on, so changes of
// seeds overlay and a template's params have a template to belong to.
// It draws a label map, so that the label keys have one to change.
const char* kBase = R"({"volume": {"phantom": "sphere", "size": [16, 16, 16]},
    "image": {"width": 16, "height": 16}, "opacity_map": {"template": "ramp"},
    "matte": {"enabled": true, "seeds": [{"position": [8, 8, 8], "radius": 4}]}, "render": {"cache": true},
    "labels": {"path": "base_labels.nrrd"}})";

// A 16^3 uint8 NRRD label map on the sphere phantom's grid, label `left` for x < 8 and `right` beyond.
void write_label_map(const std::filesystem::path& path, char left, char right) {
    std::string voxels;
    for (int i = 0; i < 16 * 16 * 16; ++i) voxels += i % 16 < 8 ? left : right;
    std::ofstream(path, std::ios::binary) << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 16 16 16\nencoding: raw\n\n"
                                          << voxels;
}

// The files the table's examples name, in the folder the scene is read against.
std::string example_dir() {
    const auto dir = testing::own_temp_folder("vseeds_scene_fields");
    std::ofstream(dir / "v_16x16x16_uint8.raw", std::ios::binary) << std::string(16 * 16 * 16, '\x40');
    std::ofstream(dir / "map.json") << R"([{"Name": "m", "ColorSpace": "RGB", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1]}])";
    write_label_map(dir / "base_labels.nrrd", 1, 2);
    write_label_map(dir / "labels.nrrd", 3, 4);
    std::ofstream(dir / "labels.txt") << "1 255 0 0 1 1 1 \"one\"\n2 0 0 255 0.5 1 1 \"two\"\n";
    return dir.string();
}

Scene ready(const json& j, const std::string& dir) {
    Scene s = scene_from_json(j, dir);
    validate_scene(s);
    return s;
}

TEST(SceneFields, CompositeRowsHaveReadersAndEveryFieldAnExample) {
    for (const SceneField& f : scene_fields()) {
        if (std::holds_alternative<Composite>(f.access)) {
            EXPECT_NO_THROW(composite_field(f.key)) << f.key;
        }
        const bool single_valued = std::string(f.key) == "format" || std::string(f.key) == "version";
        EXPECT_EQ(f.example == nullptr, single_valued) << f.key << ": give an example value";
        EXPECT_NE(*f.doc, '\0') << f.key << ": give a doc line";
    }
}

// What a render of `scene` draws of its label map, loaded as the CLI and the explorer load it:
// again only when the scene names another or the scan changed (`loaded` keeps it). A key that
// moves the scan (its origin, orientation, spacing or file) can take it off the label map: then
// it renders without, and the move redoes the samples either way.
RenderPolicy label_policy(const Scene& scene, const VolumePtr& volume, SceneLabelsPtr& loaded) {
    RenderPolicy p;
    try {
        if (!loaded || !loaded->loaded_for(scene.labels) || loaded->scan != volume->id())
            loaded = load_scene_labels(scene, *volume);
        p.labels = label_layer(loaded, scene);
    } catch (const SceneError&) {
    }
    return p;
}

TEST(SceneFields, EachChangeRedoesWhatTheTableSays) {
    const std::string dir = example_dir();
    const json base = json::parse(kBase);
    for (const SceneField& f : scene_fields()) {
        if (!f.example) continue;
        SCOPED_TRACE(f.key);
        Scene before = ready(base, dir);
        const VolumePtr before_volume = load_scene_volume(before);
        json changed_json = base;
        apply_override(changed_json, std::string(f.key) + "=" + f.example);
        Scene after = ready(changed_json, dir);
        ASSERT_NE(scene_to_json(after), scene_to_json(before)) << "the example changes nothing";
        // volume.units reads no voxel: the loaded volume serves the changed scene.
        const VolumePtr after_volume = same_voxels(after.volume, before.volume) ? before_volume : load_scene_volume(after);
        RenderCaches caches;
        CancelToken never;
        SceneLabelsPtr labels;
        ASSERT_EQ(path_name(render(before, before_volume, caches, never, {}, label_policy(before, before_volume, labels)).stats),
                  "fresh");
        const std::string expected = expected_path(f.invalidates, after);
        EXPECT_EQ(path_name(render(after, after_volume, caches, never, {}, label_policy(after, after_volume, labels)).stats),
                  expected)
            << f.key << " is declared to invalidate " << invalidates_name(f.invalidates);
    }
}

TEST(SceneFields, OverridingOneMapSourceReplacesTheOthers) {
    const std::string dir = example_dir();
    json j = scene_to_json(ready(json::parse(kBase), dir));
    apply_override(j, "colour_map.preset=grayscale");
    EXPECT_EQ(std::get<ColourPresetSource>(ready(j, dir).colour_map.source).name, "grayscale");
    apply_override(j, "colour_map.file=map.json");
    Scene s = ready(j, dir);
    EXPECT_EQ(std::get<ColourFileSource>(s.colour_map.source).path, dir + "/map.json");
    apply_override(j, "colour_map.keys=[[0, 0, 0, 0]]");
    EXPECT_EQ(ready(j, dir).colour_map.keys()->size(), 1u);
    apply_override(j, "opacity_map.params={\"opacity\": 0.5}");  // a template's params keep it
    EXPECT_EQ(std::get<OpacityTemplateSource>(ready(j, dir).opacity_map.source).name, "ramp");
    apply_override(j, "opacity_map.preset=ct-bone");  // drops the template and its params
    s = ready(j, dir);
    EXPECT_EQ(std::get<OpacityPresetSource>(s.opacity_map.source).name, "ct-bone");
    apply_override(j, "opacity_map.template=tent");
    EXPECT_EQ(std::get<OpacityTemplateSource>(ready(j, dir).opacity_map.source).name, "tent");
    // Within one file two sources still clash.
    EXPECT_THROW(scene_from_json(json::parse(R"({"colour_map": {"preset": "hot", "keys": []}})")), SceneError);
}

}  // namespace
}  // namespace vs
