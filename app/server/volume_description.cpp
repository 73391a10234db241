// The volume_facts answer assembled from a volume and its facts.
#include "volume_description.h"

#include "core/volume/value_stats.h"

namespace vs::server {

VolumeDescription describe_volume(const Volume& v, const ui::VolumeFacts& f) {
    return {v.name(),   v.dims(),  v.spacing(), v.physical_space(), scalar_type_name(v.source_type()),
            v.modality(), v.frame_count(), v.range(), f.p1, f.p50, f.p99, f.bytes,
            value_units_name(f.units), f.decision.why, v.value_calibration(), v.histogram(kStatsBins)};
}

}  // namespace vs::server
