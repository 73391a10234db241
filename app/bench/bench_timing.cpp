// Timing loop of vseeds-bench: wall-clock medians over counted renders, paths asserted.
#include "bench_timing.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>

#include "core/util/elapsed.h"

namespace vs::bench {

Summary summarize(std::vector<double> v) {
    Summary s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    s.min = v.front();
    s.max = v.back();
    s.n = int(n);
    return s;
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

namespace {

double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

}  // namespace

Timing time_renders(const std::string& what, Scene& scene, const VolumePtr& volume, RenderCaches& caches,
                    const Edit& edit, RenderPath expected_path, const Repeats& repeats, const Observe& observe,
                    const PolicyOf& policy_of) {
    using Clock = std::chrono::steady_clock;
    const CancelToken never;
    Timing t;
    double counted_ms = 0.0;
    for (int run = 0;; ++run) {
        const bool warmup = run < repeats.warmup;
        const int counted = int(t.ms.size());
        if (!warmup && counted >= repeats.max_runs) break;
        if (!warmup && counted >= repeats.min_runs && counted_ms >= repeats.max_seconds * 1000.0) break;
        edit(scene);
        const double cpu_start = process_cpu_ms();
        const auto start = Clock::now();
        const RenderPolicy policy = policy_of ? policy_of(scene) : RenderPolicy{};
        RenderResult r = render(scene, volume, caches, never, {}, policy);
        const double ms = ms_since(start);
        const double cpu = process_cpu_ms() - cpu_start;
        if (r.stats.path != expected_path)
            throw PathMismatch(what + ": expected the \"" + to_string(expected_path) + "\" path, the renderer took \"" +
                               to_string(r.stats.path) + "\"");
        if (observe) observe(scene, r);
        if (warmup) continue;
        t.ms.push_back(ms);
        t.cpu_ms.push_back(cpu);
        counted_ms += ms;
        if (!r.stats.levels.empty()) t.first_level_ms.push_back(r.stats.levels.front().ms);
        t.last_stats = r.stats;
    }
    return t;
}

}  // namespace vs::bench
