// What a done frame's stage-by-stage timing must satisfy, whatever the machine's speed: every
// stage there and non-negative, the bytes those the client received, the stages inside the
// server's time and that inside the client's round trip (shared by the one-process and MPI tests).
#pragma once

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ui/remote/client.h"

namespace vs::server_test {

// `u`: one version's frames as the client received them, `here` what the client measured of
// them, `round_trip_ms` from its send to the done, `ranks` 0 for a one-process server.
inline void expect_consistent_timing(const server::RenderUpdate& u, const server::ReceiveTiming& here,
                                     double round_trip_ms, int ranks, const std::string& what) {
    ASSERT_TRUE(u.done.contains("stats")) << what;
    ASSERT_TRUE(u.done["stats"].contains("timing")) << what << ": " << u.done.dump();
    const nlohmann::json& t = u.done["stats"]["timing"];
    for (const char* key :
         {"server_ms", "handout_ms", "render_ms", "compositing_ms", "encoding_ms", "sending_ms", "questions_ms"}) {
        ASSERT_TRUE(t.contains(key) && t[key].is_number()) << what << ": " << key << " in " << t.dump();
        EXPECT_GE(t[key].get<double>(), 0.0) << what << ": " << key;
    }
    // The bytes and rectangles the server counted are those that arrived, frame by frame.
    std::uint64_t payload = 0, raw = 0;
    for (const nlohmann::json& image : u.images()) {
        payload += image["payload_bytes"].get<std::uint64_t>();
        raw += image["raw_bytes"].get<std::uint64_t>();
    }
    EXPECT_EQ(t["payload_bytes"].get<std::uint64_t>(), payload) << what;
    EXPECT_EQ(t["raw_bytes"].get<std::uint64_t>(), raw) << what;
    EXPECT_EQ(t["patches"].get<int>(), int(u.images().size())) << what;
    EXPECT_EQ(here.payload_bytes, payload) << what;
    EXPECT_EQ(here.patches, int(u.images().size())) << what;
    EXPECT_GE(here.transfer_ms, 0.0) << what;
    EXPECT_GE(here.decoding_ms, 0.0) << what;
    if (payload > 0) {
        EXPECT_GT(here.decoding_ms, 0.0) << what << ": a patch that was painted took some time";
    }
    // Nested intervals: the stages lie inside the server's time, which lies inside the round
    // trip (the server starts after the scene arrived and stops before the done is sent).
    const double stages = t["handout_ms"].get<double>() + t["render_ms"].get<double>() + t["compositing_ms"].get<double>() +
                          t["encoding_ms"].get<double>() + t["sending_ms"].get<double>() +
                          t["questions_ms"].get<double>();
    EXPECT_LE(stages, t["server_ms"].get<double>() + 1e-6) << what << ": " << t.dump();
    EXPECT_GE(round_trip_ms, t["server_ms"].get<double>()) << what;
    EXPECT_GE(t["server_ms"].get<double>(), u.done["stats"]["ms"].get<double>() - 1e-6) << what;
    if (ranks == 0) {
        EXPECT_EQ(t["compositing_ms"].get<double>(), 0.0) << what << ": one process composites nothing";
        EXPECT_EQ(t["handout_ms"].get<double>(), 0.0) << what << ": one process hands out nothing";
        EXPECT_FALSE(t.contains("render_ms_per_rank")) << what;
        return;
    }
    ASSERT_TRUE(t.contains("render_ms_per_rank")) << what << ": " << t.dump();
    ASSERT_EQ(t["render_ms_per_rank"].size(), std::size_t(ranks)) << what;
    double slowest = 0.0;
    for (std::size_t r = 0; r < std::size_t(ranks); ++r) {
        const double ms = t["render_ms_per_rank"][r].get<double>();
        EXPECT_GE(ms, 0.0) << what << ": rank " << r;
        slowest = std::max(slowest, ms);
        const nlohmann::json& entry = u.done["stats"]["per_rank"][r];
        EXPECT_EQ(entry["render_ms"], t["render_ms_per_rank"][r]) << what;
        EXPECT_GE(entry["composite_ms"].get<double>(), 0.0) << what;
        EXPECT_LE(entry["render_ms"].get<double>(), entry["ms"].get<double>() + 1e-6) << what;
    }
    EXPECT_EQ(t["render_ms_slowest_rank"].get<double>(), slowest) << what;
    EXPECT_EQ(t["compositing_ms"], u.done["stats"]["per_rank"][0]["composite_ms"]) << what;
}

}  // namespace vs::server_test
