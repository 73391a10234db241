// UI frame times, kept apart for frames drawn while the worker was rendering, summarised as
// median and maximum (the explorer's "never blocks on the worker" promise, measured).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace vs::ui {

class FrameTimes {
public:
    void add(double ms, bool while_rendering) { (while_rendering ? busy_ : quiet_).push_back(ms); }
    // {"while_rendering": {"frames", "median_ms", "max_ms"}, "otherwise": {...}}
    nlohmann::json summary() const;

private:
    std::vector<double> busy_, quiet_;
};

}  // namespace vs::ui
