// The server renders at the explorer's render-thread priority, every thread of it, so an
// explorer on the same machine keeps its display rate; --nice chooses another, within 0..19.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/util/thread_priority.h"
#include "server_process.h"
#include "server_test_helpers.h"

namespace vs::server_test {
namespace {

// The nice value of each thread of process `pid` (field 19 of /proc/PID/task/TID/stat).
std::vector<int> thread_nice_values(int pid) {
    std::vector<int> out;
    for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task")) {
        std::ifstream in(task.path() / "stat");
        std::string stat((std::istreambuf_iterator<char>(in)), {});
        if (stat.rfind(')') == std::string::npos) continue;  // a thread that ended meanwhile
        std::istringstream fields(stat.substr(stat.rfind(')') + 2));  // after "pid (name) "
        std::string field;
        for (int n = 3; n <= 19 && fields >> field; ++n) {}
        out.push_back(std::stoi(field));
    }
    return out;
}

bool renders(int port) {
    auto client = welcomed_client(port);
    return !client->wait_for(client->send_scene(test_scene())).done.is_null();
}

std::vector<std::string> args(const std::vector<std::string>& extra) {
    std::vector<std::string> a{write_scene_file(test_scene(), "priority.vseeds.json"), "--listen", "127.0.0.1:0"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
}

TEST(ServerPriority, EveryThreadRendersAtTheExplorersRenderPriority) {
    if (!std::filesystem::exists("/proc/self/task")) GTEST_SKIP() << "no /proc: thread priorities not readable";
    ServerProcess server(args({}), {});  // no launcher: pid() is the server's own
    ASSERT_TRUE(server.started()) << server.log();
    ASSERT_TRUE(renders(server.port())) << "its render threads exist once it has rendered";
    const std::vector<int> nice = thread_nice_values(server.pid());
    ASSERT_GT(nice.size(), 1u) << "the server renders on threads of its own";
    for (int n : nice) EXPECT_EQ(n, render_nice);
}

TEST(ServerPriority, NiceChoosesAnotherPriorityAndAValueOutOfRangeIsRefused) {
    if (!std::filesystem::exists("/proc/self/task")) GTEST_SKIP() << "no /proc: thread priorities not readable";
    ServerProcess server(args({"--nice", "15"}), {});
    ASSERT_TRUE(server.started()) << server.log();
    for (int n : thread_nice_values(server.pid())) EXPECT_EQ(n, 15);

    ServerProcess refused(args({"--nice", "-5"}), {});
    EXPECT_FALSE(refused.started());
    EXPECT_EQ(refused.exit_code(), 2);
    EXPECT_NE(refused.log().find("--nice"), std::string::npos) << refused.log();
}

}  // namespace
}  // namespace vs::server_test
