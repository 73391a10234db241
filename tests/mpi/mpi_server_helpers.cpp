// Starting the server under mpirun and finding its ranks among mpirun's children in /proc.
#include "mpi_server_helpers.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <signal.h>

namespace vs::mpi_server_test {

std::vector<std::string> mpirun(int ranks) {
    return {VSEEDS_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
}

std::unique_ptr<server_test::ServerProcess> start_server(int ranks, const nlohmann::json& scene, const std::string& name) {
    return std::make_unique<server_test::ServerProcess>(
        std::vector<std::string>{server_test::write_scene_file(scene, name), "--listen", "127.0.0.1:0"}, mpirun(ranks));
}

nlohmann::json small_scene() {
    nlohmann::json s = server_test::test_scene();
    s["volume"]["size"] = {48, 48, 48};
    s["image"]["width"] = 48;
    s["image"]["height"] = 48;
    s["matte"]["seeds"] = {{{"position", {16, 24, 24}}, {"radius", 7}}};
    s["render"]["progressive"] = true;
    return s;
}

namespace {

// The parent process id in /proc/PID/stat: the field after the command's closing parenthesis.
int parent_of(const std::string& pid) {
    std::ifstream in("/proc/" + pid + "/stat");
    std::string stat((std::istreambuf_iterator<char>(in)), {});
    const auto close = stat.rfind(')');
    if (close == std::string::npos) return -1;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    int parent = -1;
    rest >> state >> parent;
    return parent;
}

bool has_environment(const std::string& pid, const std::string& entry) {
    std::ifstream in("/proc/" + pid + "/environ");
    for (std::string e; std::getline(in, e, '\0');)
        if (e == entry) return true;
    return false;
}

}  // namespace

int rank_pid(int launcher_pid, int rank) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const fs::directory_entry& d : fs::directory_iterator("/proc", ec)) {
        const std::string pid = d.path().filename().string();
        if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
        if (parent_of(pid) == launcher_pid && has_environment(pid, "OMPI_COMM_WORLD_RANK=" + std::to_string(rank)))
            return std::stoi(pid);
    }
    return -1;
}

bool alive(int pid) { return pid > 0 && ::kill(pid, 0) == 0; }

}  // namespace vs::mpi_server_test
