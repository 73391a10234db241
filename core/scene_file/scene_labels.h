// Loads the label map a scene names (labels.path, labels.table) onto its loaded volume's grid.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/io/load_volume.h"
#include "core/labels/label_look.h"
#include "core/labels/label_statistics.h"
#include "core/labels/label_table.h"
#include "core/labels/label_volume.h"
#include "core/render/render_types.h"
#include "core/scene/scene.h"

namespace vs {

// A loaded label map: the labels on the scan's grid, its table as read and completed for the
// map (the scene's items are laid over it when looked up: apply_label_items,
// resolve_label_lookup), and the scan's statistics per label, measured once at load.
struct SceneLabels {
    std::string path;        // the labels.path and labels.table they were loaded for
    std::string table_path;
    std::uint64_t scan = 0;  // Volume::id() of the scan whose grid they are on
    LabelVolume map;
    LabelTable table;
    std::vector<LabelStatistics> statistics;

    // The statistics of `value`, or nullptr (a label the map does not hold).
    const LabelStatistics* statistics_of(std::uint16_t value) const;
    // Loaded for these settings: the scene still names this map and table.
    bool loaded_for(const LabelSettings& settings) const {
        return settings.path == path && settings.table == table_path;
    }
};
using SceneLabelsPtr = std::shared_ptr<const SceneLabels>;

// The table that goes with label file `path` when labels.table is empty: a .seg.nrrd's own
// header, else MRIcron's tables beside it (aal.nii.gz: aal.nii.lut or aal.nii.txt); empty when
// there is none.
std::string companion_label_table(const std::string& path);

// The label map scene.labels names, on `scan`'s grid; null when labels.path is empty. Throws
// SceneError "scene key "labels.path": ..." (or labels.table) with core/labels' message when a
// file cannot be read, holds no labels or does not overlap the scan; `options.cancel` stops it.
SceneLabelsPtr load_scene_labels(const Scene& scene, const Volume& scan, const LoadOptions& options = {});

// What the renderer draws of `labels` under `scene`'s label settings (RenderPolicy::labels): the
// map and the settings resolved over its table; null without labels, or when they were loaded
// for other settings (a labels.path or labels.table not loaded yet). The layer shares the map.
std::shared_ptr<const LabelLayer> label_layer(const SceneLabelsPtr& labels, const Scene& scene);

// The renderer's policy for `scene` drawn with `labels` (label_layer; nothing else set).
RenderPolicy label_policy(const SceneLabelsPtr& labels, const Scene& scene);

}  // namespace vs
