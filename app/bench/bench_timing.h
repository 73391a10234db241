// Repeated renders with a warm-up, medians, and the check that each render took the intended path.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/render/renderer.h"

namespace vs::bench {

// A render took another path than the one being measured: the numbers would be of the wrong thing.
class PathMismatch : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Repeats {
    int warmup = 1;            // renders run first and not counted
    int min_runs = 3;          // counted renders, at least
    int max_runs = 9;          // and at most
    double max_seconds = 20.0; // stop adding runs past min_runs once the counted ones took this long
};

struct Timing {
    std::vector<double> ms;           // wall time of each counted render()
    // Process CPU time (all threads) of each counted render: on a machine that others load,
    // this still says how much work a render was, where wall time says how long it felt.
    std::vector<double> cpu_ms;
    std::vector<double> first_level_ms;  // RenderStats.levels[0].ms of each counted render
    RenderStats last_stats;
};

struct Summary {
    double median = 0.0, min = 0.0, max = 0.0;
    int n = 0;
};
Summary summarize(std::vector<double> v);

// The machine's load average (/proc/loadavg's three figures): near the core count, other work
// shared the machine and wall times carry it.
std::string load_average();

using Edit = std::function<void(Scene&)>;
// Called after every render (warm-up included) with the scene it rendered and the result.
using Observe = std::function<void(const Scene&, const RenderResult&)>;
// The renderer's policy for a scene (its label map drawn, where it has one).
using PolicyOf = std::function<RenderPolicy(const Scene&)>;

// Applies `edit` then renders `scene` over `volume`, warm-up plus counted runs, all with the same caches. Throws
// PathMismatch naming `what` if any render reports another path than `expected_path`.
Timing time_renders(const std::string& what, Scene& scene, const VolumePtr& volume, RenderCaches& caches,
                    const Edit& edit, RenderPath expected_path, const Repeats& repeats, const Observe& observe = {},
                    const PolicyOf& policy_of = {});

}  // namespace vs::bench
