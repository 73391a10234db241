// Finding a rank's process among mpirun's children in /proc: Open MPI tells each its rank in the environment.
#include "rank_process.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <fstream>
#include <sstream>

namespace vs::server_test {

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

}  // namespace vs::server_test
