// One-entry cache of per-volume facts for the panes.
#include "volume_facts.h"

#include "core/io/mapped_voxels.h"
#include "core/march/gradient_volume.h"
#include "core/volume/value_stats.h"

namespace vs::ui {

const VolumeFacts& VolumeFactsCache::of(const Volume& v, UnitsSetting units) {
    VolumeFacts& facts = facts_;
    if (facts.volume_id == v.id() && facts.setting == units) return facts;
    facts.setting = units;
    facts.decision = decide_value_units(v, units);
    facts.units = facts.decision.units;
    if (facts.volume_id == v.id()) return facts;
    facts.volume_id = v.id();
    const auto bins = v.histogram(kStatsBins);
    facts.p1 = histogram_percentile(bins, 0.01, v.range());
    facts.p50 = histogram_percentile(bins, 0.5, v.range());
    facts.p99 = histogram_percentile(bins, 0.99, v.range());
    facts.bytes = std::uint64_t(v.voxels().bytes());
    facts.mapped = io::mapped_file_of(v) != nullptr;
    facts.auto_keeps_cells =
        GradientVolume::resolve_storage(GradientStorage::automatic, v.voxel_count()) == GradientStorage::cells;
    return facts;
}

}  // namespace vs::ui
