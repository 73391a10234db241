// Starting the server under mpirun, a small scene for it, and whether a rank process lives.
#include "mpi_server_helpers.h"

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

bool alive(int pid) { return pid > 0 && ::kill(pid, 0) == 0; }

}  // namespace vs::mpi_server_test
