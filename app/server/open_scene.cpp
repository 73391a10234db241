// Opening the server's scene through the same steps as vseeds-render (app/scene_source.h).
#include "open_scene.h"

#include <algorithm>
#include <filesystem>

#include "app/rank_labels.h"
#include "app/scene_source.h"
#include "core/scene_file/scene_json.h"
#include "core/util/escaped_text.h"

namespace vs::server {

Opened open_scene(const std::string& path, RenderRanks& ranks) {
    namespace fs = std::filesystem;
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    SceneSource source;
    (ext == ".json" ? source.scene_path : source.volume_path) = fs::absolute(path).lexically_normal().string();
    Opened o;
    Scene scene;
    // Every rank reads the same file alike: an error here is everyone's, and names no rank.
    ranks.together(false, [&] {
        nlohmann::json scene_json;
        scene = assemble_scene(source, scene_json, o.scene.base_dir);
    });
    o.volume = ranks.load(scene, std::max(scene.sampling.step, kRankStepAllowance));
    // Under mpirun each rank reads the map onto its own box of the scan.
    o.labels = load_labels_on_ranks(scene, *o.volume, ranks, false);
    for (const std::string& note : o.volume->notes()) o.notes += one_line(note) + "\n";
    if (const std::string why = choose_maps_for_command_line_volume(source, scene, ranks.values(*o.volume)); !why.empty())
        o.notes += one_line(why) + "\n";
    o.scene.json = scene_to_json(scene);
    o.scene.scene = std::move(scene);
    return o;
}

}  // namespace vs::server
