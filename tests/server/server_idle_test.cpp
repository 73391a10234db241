// The server completes the sample cache while its client is idle, as the explorer's own worker
// does: after it a reveal re-composites and samples nothing; a frame during it cancels it and
// is answered, and the completion is taken up again once the client is idle again.
#include <gtest/gtest.h>

#include "server_process.h"
#include "server_test_helpers.h"
#include "ui/remote/query_messages.h"

namespace vs::server_test {
namespace {

using nlohmann::json;
using server::Client;

TEST(ServerIdle, WithoutCompletionARevealSamplesWhatTheShellHid) {
    // The control: the reveal needs samples when nothing completed the cache.
    auto server = start_test_server("idle_control.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const json lazy = opaque_shell(false);
    ASSERT_FALSE(client->wait_for(client->send_scene(lazy)).done.is_null());
    const json done = client->wait_for(client->send_scene(revealed(lazy))).done;
    EXPECT_EQ(done["path"], "recomposite");
    EXPECT_GT(done["stats"]["samples"].get<std::uint64_t>(), 0u);
}

TEST(ServerIdle, AfterTheIdleCompletionARevealRecompositesWithNoSamples) {
    auto server = start_test_server("idle_reveal.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const json s = opaque_shell(true);
    const int v = client->send_scene(s);
    const json first = client->wait_for(v).done;
    ASSERT_FALSE(first.is_null());
    const json completed = wait_for_completed(*client, v);
    ASSERT_FALSE(completed.is_null());
    EXPECT_GT(completed["samples"].get<std::uint64_t>(), 0u) << "the core behind the shell was sampled";
    EXPECT_GT(completed["cache_bytes"].get<std::uint64_t>(), 0u);
    EXPECT_GE(completed["ms"].get<double>(), 0.0);
    const json reveal = client->wait_for(client->send_scene(revealed(s))).done;
    EXPECT_EQ(reveal["path"], "recomposite");
    EXPECT_EQ(reveal["stats"]["samples"], 0) << reveal.dump();
    // The picture equals a local render of the same two scenes (the completion changes no bit).
    const Image local = local_renders({s, revealed(s)});
    EXPECT_EQ(client->image().pixels, local.pixels);
}

TEST(ServerIdle, AFrameDuringTheCompletionCancelsItIsAnsweredAndTheCompletionResumes) {
    auto server = start_test_server("idle_cancel.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    // A bigger image: more rays to complete, so the probe is likely to find it under way.
    const json s = opaque_shell(true, 512);
    const int v = client->send_scene(s);
    ASSERT_FALSE(client->wait_for(v).done.is_null());
    ASSERT_TRUE(server->log_shows("completing the cache of version " + std::to_string(v), 30000)) << server->log();
    const glm::dvec3 centre(31.5, 31.5, 31.5);
    const server::Frame probe = client->wait_for_answer(client->ask("probe", server::probe_request_json(centre)));
    EXPECT_TRUE(server::parse_probe_answer(probe.header).inside);
    // Once idle again the completion is taken up where it stopped and ends.
    const json completed = wait_for_completed(*client, v);
    ASSERT_FALSE(completed.is_null());
    const std::string log = server->log();
    const bool gave_way = log.find("completion of version " + std::to_string(v) + " gave way") != std::string::npos;
    if (!gave_way) GTEST_SKIP() << "the completion ended before the probe arrived; nothing to cancel on this machine";
    // Begun twice: the first gave way to the probe.
    const std::string begun = "completing the cache of version " + std::to_string(v);
    EXPECT_NE(log.find(begun, log.find(begun) + 1), std::string::npos) << log;
    const json reveal = client->wait_for(client->send_scene(revealed(s))).done;
    EXPECT_EQ(reveal["stats"]["samples"], 0) << "the resumed completion sampled the rest";
}

TEST(ServerIdle, ASceneDuringTheIdleDelayIsRenderedWithoutACompletion) {
    auto server = start_test_server("idle_delay.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const json s = opaque_shell(true);
    // Both sent at once: the second arrives long before the idle delay ends.
    const int v1 = client->send_scene(s);
    const int v2 = client->send_scene(revealed(s));
    const json done = client->wait_for(v2).done;
    ASSERT_FALSE(done.is_null());
    EXPECT_GT(done["stats"]["samples"].get<std::uint64_t>(), 0u) << "no completion ran between them";
    EXPECT_EQ(server->log().find("completing the cache of version " + std::to_string(v1)), std::string::npos);
    // The reveal's own cache is completed afterwards.
    EXPECT_FALSE(wait_for_completed(*client, v2).is_null());
}

}  // namespace
}  // namespace vs::server_test
