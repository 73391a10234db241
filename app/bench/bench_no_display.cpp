// The display stage of vseeds-bench --remote where the explorer is not built: never available.
#include "bench_display.h"

namespace vs::bench {

struct DisplayTimer::Context {};

DisplayTimer::DisplayTimer() : why_not_("this build has no explorer (VSEEDS_BUILD_UI off), so no GL to upload into") {}
DisplayTimer::~DisplayTimer() = default;
double DisplayTimer::upload(const Image&, const Rect&) { return 0.0; }

}  // namespace vs::bench
