// The data-parallel server's idle completion: every rank completes its own cache once the
// client is idle, so a reveal afterwards re-composites with no samples on any rank; a frame
// during it cancels every rank's completion and is answered, and the ranks stay in step.
#include <gtest/gtest.h>

#include "mpi_server_helpers.h"
#include "server/server_test_helpers.h"

namespace vs::mpi_server_test {
namespace {

using nlohmann::json;
using server_test::opaque_shell;
using server_test::revealed;
using server_test::wait_for_completed;
using server_test::welcomed_client;

class MpiServerIdle : public ::testing::TestWithParam<int> {};

TEST_P(MpiServerIdle, AfterEveryRanksCompletionARevealSamplesNothing) {
    const int ranks = GetParam();
    const json shell = opaque_shell(true);
    auto server = start_server(ranks, shell, "idle_np" + std::to_string(ranks) + ".vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const int v = client->send_scene(shell);
    const json first = client->wait_for(v).done;
    ASSERT_FALSE(first.is_null());
    EXPECT_GT(first["stats"]["samples"].get<std::uint64_t>(), 0u);
    const json completed = wait_for_completed(*client, v);
    ASSERT_FALSE(completed.is_null()) << server->log();
    EXPECT_GT(completed["samples"].get<std::uint64_t>(), 0u);
    const json reveal = client->wait_for(client->send_scene(revealed(shell))).done;
    EXPECT_EQ(reveal["path"], "recomposite") << reveal.dump();
    EXPECT_EQ(reveal["stats"]["samples"], 0) << "summed over the ranks: " << reveal.dump();
    EXPECT_EQ(reveal["stats"]["ranks"], ranks);
}

TEST_P(MpiServerIdle, AFrameDuringTheCompletionCancelsEveryRankAndTheyStayInStep) {
    const int ranks = GetParam();
    const json shell = opaque_shell(true, 384);
    auto server = start_server(ranks, shell, "idle_cancel_np" + std::to_string(ranks) + ".vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const int v = client->send_scene(shell);
    ASSERT_FALSE(client->wait_for(v).done.is_null());
    const std::string begun = "completing the cache of version " + std::to_string(v);
    ASSERT_TRUE(server->log_shows(begun, 30000)) << server->log();
    // volume_info: a question every backend answers from rank 0 alone.
    client->request_volume_info();
    for (;;)
        if (client->receive().header["type"] == "volume_info") break;
    ASSERT_FALSE(wait_for_completed(*client, v).is_null()) << server->log();
    // Whether or not the question caught it under way, every rank renders the next scene with the others.
    const json reveal = client->wait_for(client->send_scene(revealed(shell))).done;
    EXPECT_EQ(reveal["stats"]["samples"], 0) << reveal.dump();
    const std::string log = server->log();
    if (log.find("completion of version " + std::to_string(v) + " gave way") == std::string::npos)
        GTEST_SKIP() << "the completion ended before the question arrived; nothing was cancelled";
    EXPECT_NE(log.find(begun, log.find(begun) + 1), std::string::npos) << "taken up again: " << log;
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiServerIdle, ::testing::Values(1, 2), ranks_name);

}  // namespace
}  // namespace vs::mpi_server_test
