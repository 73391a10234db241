// A human-readable summary of a loaded volume, printed by `vseeds --info PATH`.
#pragma once

#include <string>

#include "core/volume/volume.h"

namespace vs {

// Several lines: name, dimensions, source type, spacing and extent, origin, directions,
// orientation code and modality, value range, non-finite
// count, value percentiles and a coarse 16-bin histogram bar.
std::string describe_volume(const Volume& volume);

}  // namespace vs
