// Spawning vseeds-server with a pipe on its stdout, bounded by timeouts so a broken server
// fails a test instead of hanging it.
#include "server_process.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vs::server_test {

namespace {

std::string scratch(const std::string& name) {
    return ::testing::TempDir() + "/vseeds_server_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

std::vector<std::string> launcher_from_environment() {
    const char* np = std::getenv("VSEEDS_MPI_NP");
    if (!np || !*np) return {};
    if (std::string(np).find_first_not_of("0123456789") != std::string::npos || std::atoi(np) < 1)
        throw std::invalid_argument("VSEEDS_MPI_NP=\"" + std::string(np) + "\" must be a rank count of 1 or more");
    if (std::string(VSEEDS_MPIEXEC).empty())
        throw std::invalid_argument("VSEEDS_MPI_NP is set but this build found no mpirun");
    return {VSEEDS_MPIEXEC, "--allow-run-as-root", "--oversubscribe", "-np", np};
}

int ranks_from_environment() {
    const std::vector<std::string> launcher = launcher_from_environment();
    return launcher.empty() ? 1 : std::atoi(launcher.back().c_str());
}

ServerProcess::ServerProcess(const std::vector<std::string>& args, const std::vector<std::string>& launcher) {
    static int count = 0;
    log_path_ = scratch("log_" + std::to_string(++count) + ".txt");
    // Everything the child needs is made before the fork: the test process has threads, and
    // a child of a threaded process may only call async-signal-safe functions.
    std::vector<char*> argv;
    for (const std::string& a : launcher) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(const_cast<char*>(VSEEDS_SERVER_BINARY));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int err = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    int out[2];
    if (err < 0 || ::pipe2(out, O_CLOEXEC) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
        ::dup2(out[1], 1);
        ::dup2(err, 2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(err);
    ::close(out[1]);
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline) {
        pollfd p{out[0], POLLIN, 0};
        if (::poll(&p, 1, 200) <= 0) continue;
        char c;
        if (::read(out[0], &c, 1) != 1) break;  // the server ended without a line
        if (c != '\n') {
            line += c;
            continue;
        }
        const auto colon = line.rfind(':');
        if (line.rfind("listening on ", 0) == 0 && colon != std::string::npos) port_ = std::stoi(line.substr(colon + 1));
        break;
    }
    ::close(out[0]);  // the server writes nothing else on stdout
}

ServerProcess::~ServerProcess() {
    if (pid_ <= 0 || exit_code_ >= 0) return;
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 100; ++i) {
        if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "vseeds-server did not stop on SIGTERM within 10 s";
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
}

void ServerProcess::kill() {
    if (pid_ <= 0 || exit_code_ >= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    exit_code_ = 128 + SIGKILL;
}

int ServerProcess::exit_code() {
    if (exit_code_ >= 0 || pid_ <= 0) return exit_code_;
    for (int i = 0; i < 300; ++i) {
        int status = 0;
        if (::waitpid(pid_, &status, WNOHANG) == pid_) return exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return -1;
}

std::string ServerProcess::log() const {
    std::ifstream in(log_path_);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

bool ServerProcess::log_shows(const std::string& text, int ms) const {
    for (int waited = 0; waited <= ms; waited += 50) {
        if (log().find(text) != std::string::npos) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
}

nlohmann::json test_scene() {
    return nlohmann::json::parse(R"({
      "format": "vseeds-scene", "version": 1,
      "volume": {"phantom": "sphere", "size": [64, 64, 64]},
      "image": {"width": 64, "height": 64, "background": [0.1, 0.1, 0.2]},
      "colour_map": {"keys": [[-1, 0.2, 0.3, 0.9], [0.5, 0.9, 0.6, 0.3], [1, 1, 1, 1]]},
      "opacity_map": {"points": [[0, 0], [0.2, 0.05], [1, 0.6]]},
      "matte": {"enabled": true, "mn": 0.2, "mx": 1.0, "seeds": [{"position": [20, 32, 32], "radius": 8}]}
    })");
}

std::string write_scene_file(const nlohmann::json& scene, const std::string& name) {
    const std::string path = scratch(name);
    std::ofstream(path) << scene.dump(2);
    return path;
}

}  // namespace vs::server_test
