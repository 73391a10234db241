// The explorer's stand-in for the server's volume: a Volume described, not held
// (Volume::described), made from the welcome's summary and the volume_facts answer, so the panes
// show the same facts, maps and geometry as for a local volume while the server holds the voxels.
#pragma once

#include <nlohmann/json.hpp>

#include "core/volume/volume.h"
#include "ui/remote/query_messages.h"

namespace vs::ui {

// `summary`: the welcome's "volume" (name, dims, spacing, range, 256-bin histogram). Throws
// std::runtime_error naming what does not fit (dims that differ between the two, an unknown
// source type, a histogram of the wrong size).
VolumePtr described_volume(const nlohmann::json& summary, const server::VolumeDescription& facts);

}  // namespace vs::ui
