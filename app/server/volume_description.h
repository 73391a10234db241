// The information pane's facts as the protocol carries them, from a volume's header and the explorer's VolumeFacts (both backends answer volume_facts through this).
#pragma once

#include "core/volume/volume.h"
#include "ui/remote/query_messages.h"
#include "ui/session/volume_facts.h"

namespace vs::server {

// `volume`'s facts: its header (name, dims, spacing, physical space, type, modality, frames,
// range, calibration), `facts` (units, percentiles, bytes) and its kStatsBins histogram. A
// data-parallel server passes the whole volume described (Volume::described) and the facts
// worked out over it, their bytes the whole grid's.
VolumeDescription describe_volume(const Volume& volume, const ui::VolumeFacts& facts);

}  // namespace vs::server
