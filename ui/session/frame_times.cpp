// Median and maximum of recorded frame times.
#include "frame_times.h"

#include <algorithm>

namespace vs::ui {
namespace {

nlohmann::json summarise(std::vector<double> v) {
    if (v.empty()) return {{"frames", 0}};
    std::sort(v.begin(), v.end());
    return {{"frames", v.size()}, {"median_ms", v[v.size() / 2]}, {"max_ms", v.back()}};
}

}  // namespace

nlohmann::json FrameTimes::summary() const {
    return {{"while_rendering", summarise(busy_)}, {"otherwise", summarise(quiet_)}};
}

}  // namespace vs::ui
