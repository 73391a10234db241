// The key/value pairs ("key:=value") of a NRRD header, for readers of what a file says beside its voxels.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace vs::io {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// The header's key/value pairs in file order, read through teem (header only: the data is not
// decoded). Throws VolumeLoadError naming the file when it is not a readable NRRD header. The
// pairs are what 3D Slicer's .seg.nrrd keeps its segments in (core/labels/segment_table.h).
KeyValues read_nrrd_key_values(const std::string& path);

}  // namespace vs::io
