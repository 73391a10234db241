// Log-scaled histogram heights for plotting behind the opacity curve.
#pragma once

#include <cstdint>
#include <vector>

namespace vs {

// log(1 + count) / log(1 + max count) per bin, in [0, 1]: the one huge air or background bin
// would otherwise flatten every tissue peak. All zeros for an empty histogram. The counts
// come from Volume::histogram, which caches them; this transform of a few hundred bins is
// cheap enough to redo every frame.
std::vector<float> log_histogram(const std::vector<std::uint64_t>& counts);

}  // namespace vs
