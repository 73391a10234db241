// The done stats' stage by stage timing, from the session's clocks and the ranks' reports.
#include "render_timing.h"

#include <algorithm>

namespace vs::server {

using nlohmann::json;

json timing_json(const SessionTiming& t, const json& stats) {
    // Rank 0 is the one the client waits for: its time in direct send and gather is the
    // compositing on the way to the client. One process composites nothing.
    double compositing_ms = 0.0;
    // Handing the scene to the ranks (a data-parallel backend's broadcast before they render).
    const double handout_ms = stats.value("handout_ms", 0.0);
    json per_rank = json::array();
    if (const auto ranks = stats.find("per_rank"); ranks != stats.end() && ranks->is_array() && !ranks->empty()) {
        compositing_ms = ranks->front().value("composite_ms", 0.0);
        for (const json& r : *ranks) per_rank.push_back(r.value("render_ms", 0.0));
    }
    // What is left of the render call when the session's own work inside its level callbacks
    // and the compositing are taken out: the rendering, as rank 0 waited for its slowest rank.
    const double render_ms =
        std::max(0.0, t.render_call_ms - t.inside_call_ms - compositing_ms - handout_ms);
    json out = {{"server_ms", ms_since(t.start)},
                {"handout_ms", handout_ms},
                {"render_ms", render_ms},
                {"compositing_ms", compositing_ms},
                {"encoding_ms", t.encoding_ms},
                {"sending_ms", t.sending_ms},
                {"questions_ms", t.questions_ms},
                {"payload_bytes", t.payload_bytes},
                {"raw_bytes", t.raw_bytes},
                {"patches", t.patches}};
    if (!per_rank.empty()) {
        out["render_ms_per_rank"] = per_rank;
        out["render_ms_slowest_rank"] = *std::max_element(per_rank.begin(), per_rank.end());
    }
    return out;
}

}  // namespace vs::server
