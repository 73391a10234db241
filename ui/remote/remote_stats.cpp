// Reading app/render_stats_json's fields back (the reverse of stats_json).
#include "remote_stats.h"

namespace vs::server {

RenderStats stats_from_json(const nlohmann::json& j) {
    RenderStats s;
    if (const auto path = parse_render_path(j.value("path", std::string("fresh")))) s.path = *path;
    s.ms = j.value("ms", 0.0);
    s.rays = j.value("rays", std::uint64_t(0));
    s.samples = j.value("samples", std::uint64_t(0));
    s.samples_visited = j.value("samples_visited", std::uint64_t(0));
    s.pixels_recomputed = j.value("pixels_recomputed", std::uint64_t(0));
    s.cache_bytes = j.value("cache_bytes", std::size_t(0));
    s.samples_cached = j.value("samples_cached", std::uint64_t(0));
    const std::string level = j.value("cache_level", std::string("none"));
    s.cache_stride = level == "full" ? 1 : level == "base" ? 4 : 0;
    for (const nlohmann::json& l : j.value("levels", nlohmann::json::array()))
        s.levels.push_back({l.value("stride", 1), l.value("ms", 0.0), Rect{}});
    return s;
}

}  // namespace vs::server
