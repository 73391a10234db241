// Runs the path measures in sequence on one RenderCaches so the renderer picks each path itself.
#include "bench_paths.h"

#include <algorithm>

#include "core/labels/label_table.h"
#include "core/render/cache_completion.h"
#include "core/scene_file/scene_labels.h"
#include "core/render/renderer.h"

namespace vs::bench {

const std::vector<MeasureSpec>& measure_specs() {
    static const std::vector<MeasureSpec> specs = {
        {"cold", RenderPath::fresh, "first render, empty caches (gradients built)"},
        {"fresh", RenderPath::fresh, "fresh render after a camera move"},
        {"drag_uncached", RenderPath::fresh, "fresh render after a camera move with the cache off (as explorer drags)"},
        {"first_level", RenderPath::fresh, "first progressive level (stride 4) after a camera move"},
        {"recomposite_opacity", RenderPath::recomposite, "re-composite after an opacity edit"},
        {"recomposite_colour", RenderPath::recomposite, "re-composite after a colour edit"},
        {"recomposite_lighting", RenderPath::recomposite,
         "re-composite after a lighting edit (light turned 10 degrees: the shade table is rebuilt)"},
        {"overlay", RenderPath::overlay, "overlay after a seed move"},
        {"reveal", RenderPath::recomposite,
         "re-composite right after a camera move's fill, skin made transparent to show bone (samples what it newly reaches)"},
        {"reveal_after_idle", RenderPath::recomposite,
         "the same reveal after the fill's cache was completed while idle (complete_sample_cache, untimed: the "
         "explorer does it while the user looks)"},
        {"labels_opacity", RenderPath::recomposite,
         "re-composite after an opacity edit with a label map drawn (cubes of 32 voxels, 100 labels)"},
        {"labels_edit", RenderPath::recomposite, "re-composite after a label edit (label 2 hidden or shown again)"},
    };
    return specs;
}

namespace {

// A label map of cubes 32 voxels on a side, labelled 1-100 in turn, on the scene's grid: a ray
// crosses a boundary about every 16 voxels, more often than in an atlas of a brain.
SceneLabelsPtr cube_labels(const Volume& volume) {
    VoxelStorage storage = VoxelStorage::allocate(StorageType::u8, volume.voxel_count());
    std::uint8_t* out = storage.mutable_as<std::uint8_t>();
    for (int k = 0; k < volume.nz(); ++k)
        for (int j = 0; j < volume.ny(); ++j)
            for (int i = 0; i < volume.nx(); ++i)
                out[volume.index(i, j, k)] = std::uint8_t(1 + (i / 32 + (j / 32) * 8 + (k / 32) * 64) % 100);
    LabelVolume map(volume.dims(), std::move(storage), "cubes");
    LabelTable table = complete_label_table(LabelTable{}, map);
    return std::make_shared<SceneLabels>(SceneLabels{"bench-cubes", "", volume.id(), std::move(map), std::move(table), {}});
}

}  // namespace

std::vector<PathRow> measure_paths(const BenchScene& b, int size, const Repeats& repeats,
                                   const std::vector<std::string>& only) {
    Scene base = b.scene;
    set_image_size(base, size, size);
    Scene scene = base;
    RenderCaches caches;
    std::vector<PathRow> rows;
    SceneLabelsPtr labels;  // made for the label measures, once
    const PolicyOf with_labels = [&labels](const Scene& s) {
        RenderPolicy p;
        p.labels = label_layer(labels, s);
        return p;
    };
    for (const MeasureSpec& m : measure_specs()) {
        const std::string measure = m.measure;
        if (!only.empty() && measure != "fresh" && std::find(only.begin(), only.end(), measure) == only.end()) continue;
        Edit edit;
        if (measure == "cold") edit = [&](Scene&) { caches.clear(); };
        else if (measure == "fresh" || measure == "drag_uncached" || measure == "first_level") edit = [&](Scene& s) { toggle_camera(s, base); };
        else if (measure == "recomposite_opacity") edit = [&](Scene& s) { toggle_opacity(s, base); };
        else if (measure == "recomposite_colour") edit = [&](Scene& s) { toggle_colour(s, base); };
        else if (measure == "recomposite_lighting") edit = [&](Scene& s) { toggle_lighting(s, base); };
        else if (measure == "overlay") edit = [&](Scene& s) { toggle_seed(s, base); };
        else if (measure == "labels_opacity" || measure == "labels_edit") {
            if (!labels) labels = cube_labels(*b.volume);
            edit = [&, hide = measure == "labels_edit"](Scene& s) {
                if (s.labels.path.empty()) {  // the map's fill, untimed
                    s.labels.path = labels->path;
                    const CancelToken never;
                    render(s, b.volume, caches, never, {}, with_labels(s));
                }
                if (!hide) return toggle_opacity(s, base);
                const bool shown = s.labels.items.empty();
                s.labels.items = shown ? std::vector<LabelItem>{{2, {}, {}, {}, false}} : std::vector<LabelItem>{};
            };
        }
        else edit = [&, after_idle = measure == "reveal_after_idle"](Scene& s) {
            // Each reveal follows a fill of a new view (untimed), so it finds the tails behind
            // the skin unsampled, as after a real camera move.
            toggle_camera(s, base);
            s.opacity_map.explicit_points() = *base.opacity_map.points();
            const CancelToken never;
            render(s, b.volume, caches, never);
            if (after_idle) complete_sample_cache(s, b.volume, caches, never);
            reveal_bone(s, base, *b.volume);
        };
        scene.render.progressive = measure == "first_level";
        scene.render.cache = measure != "drag_uncached";
        const std::string what = b.name + " " + std::to_string(size) + "^2 " + measure;
        const bool labelled = measure.rfind("labels_", 0) == 0;
        if (!labelled) scene.labels = LabelSettings{};
        const Timing t = time_renders(what, scene, b.volume, caches, edit, m.path, repeats, {},
                                      labelled ? with_labels : PolicyOf{});
        PathRow row{b.name, size, size, measure, m.path};
        row.ms = summarize(measure == "first_level" ? t.first_level_ms : t.ms);
        row.cpu = summarize(t.cpu_ms);
        row.cache_bytes = t.last_stats.cache_bytes;
        row.pixels = t.last_stats.pixels_recomputed;
        row.samples = t.last_stats.samples;
        row.visited = t.last_stats.samples_visited;
        rows.push_back(row);
    }
    return rows;
}

}  // namespace vs::bench
