// Render statistics as JSON: path, time, work done, cache state and each progressive level.
#include "render_stats_json.h"

#include "core/util/escaped_text.h"

namespace vs {

using nlohmann::json;

json stats_json(const RenderStats& s, const std::string& out) {
    json levels = json::array();
    for (const LevelReport& l : s.levels) levels.push_back({{"stride", l.stride}, {"ms", l.ms}});
    return {{"path", to_string(s.path)},
            {"ms", s.ms},
            {"rays", s.rays},
            {"samples", s.samples},
            {"samples_visited", s.samples_visited},
            {"pixels_recomputed", s.pixels_recomputed},
            {"cache_bytes", s.cache_bytes},
            {"samples_cached", s.samples_cached},
            {"cache_level", s.cache_stride == 0 ? "none" : (s.cache_stride == 1 ? "full" : "base")},
            {"levels", levels},
            {"out", escape_invalid_utf8(out)}};  // JSON holds only UTF-8; a path may be any bytes
}

}  // namespace vs
