// One stderr file per call and process: CTest runs the CLI tests in parallel.
#include "cli_test_helpers.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

namespace vs::cli_test {

namespace fs = std::filesystem;

std::string binary() { return std::string(VSEEDS_BINARY_DIR) + "/app/vseeds-render"; }

CliRun run_after(const std::string& prefix, const std::string& args) {
    static int calls = 0;
    const std::string err_file = ::testing::TempDir() + "/vseeds_cli_stderr_" + std::to_string(::getpid()) + "_" +
                                 std::to_string(++calls) + ".txt";
    const int status = std::system((prefix + " " + binary() + " " + args + " 2> " + err_file + " > /dev/null").c_str());
    std::ifstream in(err_file);
    std::string err((std::istreambuf_iterator<char>(in)), {});
    return {WEXITSTATUS(status), err};
}

CliRun run(const std::string& args) { return run_after("", args); }

std::string temp(const std::string& name) {
    const std::string dir = ::testing::TempDir() + "/vseeds_cli_" + std::to_string(::getpid());
    fs::create_directories(dir);
    const std::string path = dir + "/" + name;
    fs::remove(path);
    return path;
}

}  // namespace vs::cli_test
