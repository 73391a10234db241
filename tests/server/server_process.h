// vseeds-server as a subprocess for the tests: started on port 0, its port read from stdout,
// its log kept in a file, stopped when the test ends.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace vs::server_test {

class ServerProcess {
public:
    // Starts `LAUNCHER vseeds-server ARGS` (a launcher such as `mpirun -np 2`, its program
    // given by absolute path, or none); waits (30 s at most) for "listening on ADDR:PORT" or the
    // process's end. started() says which.
    explicit ServerProcess(const std::vector<std::string>& args, const std::vector<std::string>& launcher = {});
    ~ServerProcess();  // SIGTERM, then SIGKILL if it does not stop within 10 s

    bool started() const { return port_ > 0; }
    int pid() const { return pid_; }  // the launcher's, when there is one
    int port() const { return port_; }
    // The exit code of a server that did not start (waited for), else -1.
    int exit_code();
    // SIGKILL, as a crash or a lost machine would end it (the destructor then does nothing).
    void kill();
    // What the server wrote to stderr so far.
    std::string log() const;
    // Waits up to `ms` for `text` to appear in the log.
    bool log_shows(const std::string& text, int ms) const;

private:
    int pid_ = -1;
    int port_ = 0;
    int exit_code_ = -1;
    std::string log_path_;
};

// `mpirun -np N` (as root, oversubscribed) when the environment sets VSEEDS_MPI_NP=N, else no
// launcher (the one-process server): the server tests, the remote worker's and the golden suite
// through the server run against a data-parallel server so. Throws std::invalid_argument for a
// VSEEDS_MPI_NP that is not a rank count, or in a build without mpirun.
std::vector<std::string> launcher_from_environment();
// The ranks the server runs at under launcher_from_environment(): VSEEDS_MPI_NP, else 1.
int ranks_from_environment();

// A scene file for the tests: a 64^3 sphere phantom at 64x64 with a seed, written to a
// scratch file whose path is returned.
nlohmann::json test_scene();
std::string write_scene_file(const nlohmann::json& scene, const std::string& name);

}  // namespace vs::server_test
