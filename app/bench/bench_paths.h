// The interactive paths of one scene at one image size: what each edit costs, as medians.
#pragma once

#include <string>
#include <vector>

#include "bench_scenes.h"
#include "bench_timing.h"

namespace vs::bench {

struct PathRow {
    std::string scene;
    int width = 0, height = 0;
    std::string measure;  // cold, fresh, drag_uncached, first_level, recomposite_opacity, recomposite_colour, recomposite_lighting, overlay, reveal, reveal_after_idle
    RenderPath path = RenderPath::fresh;  // the renderer's path, as asserted
    Summary ms;   // wall time of render(); for first_level, of RenderStats.levels[0].ms
    Summary cpu;  // process CPU time of render() (for first_level: of the whole render)
    std::size_t cache_bytes = 0;
    std::uint64_t pixels = 0;  // pixels recomputed by the last counted render
    std::uint64_t samples = 0;  // samples the last counted render took fresh (the lazy cache's work)
    std::uint64_t visited = 0;  // samples the last counted render composited (fresh or from the cache)
};

// The measures in the order they run, with the renderer path each must take.
struct MeasureSpec {
    const char* measure;
    RenderPath path;
    const char* what;  // a phrase for tables
};
const std::vector<MeasureSpec>& measure_specs();

// Runs every measure on `b` at size x size with one RenderCaches (the cold measure clears it
// before each render, so it includes building the gradient volume). A non-empty `only` keeps
// just those measures, and "fresh", which fills the cache the edits after it need.
std::vector<PathRow> measure_paths(const BenchScene& b, int size, const Repeats& repeats,
                                   const std::vector<std::string>& only = {});

}  // namespace vs::bench
