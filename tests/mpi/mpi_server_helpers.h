// What the data-parallel server tests share: vseeds-server started under mpirun, its ranks' processes, a small scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/rank_process.h"
#include "server/server_process.h"

namespace vs::mpi_server_test {

// `mpirun -np RANKS` as ServerProcess's launcher (the tests' machine may have fewer cores).
std::vector<std::string> mpirun(int ranks);

// `mpirun -np RANKS vseeds-server SCENE --listen 127.0.0.1:0`, the scene written to a scratch
// file named `name`.
std::unique_ptr<server_test::ServerProcess> start_server(int ranks, const nlohmann::json& scene, const std::string& name);

// A 48^3 sphere phantom at 48x48, progressive, with a seed: small, so that every rank count
// runs in well under a second per render on two cores.
nlohmann::json small_scene();

// The process id of rank `rank` among the children of mpirun `launcher_pid`, or -1.
using server_test::rank_pid;

// "npN": the name of a test run at N ranks.
inline std::string ranks_name(const ::testing::TestParamInfo<int>& info) { return "np" + std::to_string(info.param); }

// Whether process `pid` still exists.
bool alive(int pid);

}  // namespace vs::mpi_server_test
