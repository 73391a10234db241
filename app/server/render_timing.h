// What one render cost the server stage by stage: the "timing" of a done frame's stats.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "core/util/elapsed.h"

namespace vs::server {

// What a session does for one render besides rendering, summed over the render's image frames.
// Kept always: two clock reads per frame next to a zlib pass over its pixels.
struct SessionTiming {
    SteadyClock::time_point start = SteadyClock::now();  // the render taken up (the scene already read)
    double render_call_ms = 0.0;  // the backend's render(), the level callbacks inside it included
    double inside_call_ms = 0.0;  // the session's own work (below) done inside that call
    double encoding_ms = 0.0;     // packing the rectangles (srgb8 or f32) and zlib
    double sending_ms = 0.0;      // writing the image frames to the socket
    double questions_ms = 0.0;    // questions answered between levels
    std::uint64_t payload_bytes = 0, raw_bytes = 0;
    int patches = 0;
    double own_ms() const { return encoding_ms + sending_ms + questions_ms; }
};

// The done stats' "timing" (app/server/README.md, Timing): `stats` is what the backend reported
// (under MPI its per_rank entries hold each rank's render_ms and composite_ms), `t` what the
// session measured, server_ms from the render taken up to its done.
nlohmann::json timing_json(const SessionTiming& t, const nlohmann::json& stats);

}  // namespace vs::server
