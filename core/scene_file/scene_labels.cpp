// Label map, table and statistics for a scene, with errors that name the scene key.
#include "core/scene_file/scene_labels.h"

#include <algorithm>
#include <filesystem>

#include "core/labels/label_load.h"
#include "core/labels/label_table_load.h"
#include "core/scene/scene_validation.h"

namespace vs {
const LabelStatistics* SceneLabels::statistics_of(std::uint16_t value) const {
    const auto it = std::lower_bound(statistics.begin(), statistics.end(), value,
                                     [](const LabelStatistics& s, std::uint16_t v) { return s.value < v; });
    return it != statistics.end() && it->value == value ? &*it : nullptr;
}

std::string companion_label_table(const std::string& path) {
    if (path.ends_with(".seg.nrrd")) return path;
    // MRIcron keeps an atlas's colours and names beside it, named after the uncompressed image.
    const std::string image = path.ends_with(".gz") ? path.substr(0, path.size() - 3) : path;
    for (const char* extension : {".lut", ".txt"}) {
        std::error_code error;
        if (std::filesystem::is_regular_file(image + extension, error)) return image + extension;
    }
    return "";
}

SceneLabelsPtr load_scene_labels(const Scene& scene, const Volume& scan, const LoadOptions& options) {
    const LabelSettings& settings = scene.labels;
    if (settings.path.empty()) return nullptr;
    LoadOptions o;
    o.cancel = options.cancel;
    const char* key = "labels.path";
    try {
        LabelVolume map = load_label_volume(settings.path, scan, o);
        key = "labels.table";
        const std::string table_file = settings.table.empty() ? companion_label_table(settings.path) : settings.table;
        LabelTable table = table_file.empty() ? LabelTable{} : load_label_table(table_file);
        if (table_file.empty()) table.add_note("No label table: every label has a generated colour.");
        else if (settings.table.empty()) table.add_note("The table " + table_file + " was found beside the label map.");
        key = "labels.path";
        std::vector<LabelStatistics> statistics = label_statistics(map, scan);
        LabelTable complete = complete_label_table(table, map);
        return std::make_shared<const SceneLabels>(SceneLabels{settings.path, settings.table, scan.id(), std::move(map),
                                                               std::move(complete), std::move(statistics)});
    } catch (const LabelError& e) {
        throw SceneError("scene key \"" + std::string(key) + "\": " + e.what());
    } catch (const std::invalid_argument& e) {
        throw SceneError("scene key \"" + std::string(key) + "\": " + e.what());
    }
}

std::shared_ptr<const LabelLayer> label_layer(const SceneLabelsPtr& labels, const Scene& scene) {
    if (!labels || !labels->loaded_for(scene.labels)) return nullptr;
    auto layer = std::make_shared<LabelLayer>();
    layer->map = std::shared_ptr<const LabelVolume>(labels, &labels->map);
    layer->look = resolve_label_lookup(scene.labels, labels->table);
    return layer;
}

RenderPolicy label_policy(const SceneLabelsPtr& labels, const Scene& scene) {
    RenderPolicy policy;
    policy.labels = label_layer(labels, scene);
    return policy;
}

}  // namespace vs
