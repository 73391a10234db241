// A folder tree for the server's file list tests (tests/server, tests/remote): what lies inside
// the served root and a folder outside it that a link leads to.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "own_temp_folder.h"
#include "server_process.h"
#include "server_test_helpers.h"

namespace vs::server_test {

// root/: a volume's name (10 bytes), a scene of the server's volume and one of another, a text
// file, a folder, a link to that folder and a link out of the root.
struct ServedTree {
    using json = nlohmann::json;
    using path = std::filesystem::path;
    path root, outside;
    ServedTree() {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        const path base = vs::testing::own_temp_folder("server_files_" + test);
        std::filesystem::remove_all(base);
        root = base / "root";
        outside = base / "outside";
        std::filesystem::create_directories(root / "sub");
        std::filesystem::create_directories(outside);
        std::ofstream(root / "scan.nrrd") << "0123456789";
        std::ofstream(root / "notes.txt") << "not a volume";
        std::ofstream(root / "sub" / "deeper.nhdr") << "x";
        std::ofstream(root / "same.vseeds.json") << test_scene().dump();
        json other = test_scene();
        other["volume"]["size"] = {32, 32, 32};
        std::ofstream(root / "other.vseeds.json") << other.dump();
        std::ofstream(outside / "secret.vseeds.json") << test_scene().dump();
        std::filesystem::create_directory_symlink(root / "sub", root / "link_in");
        std::filesystem::create_directory_symlink(outside, root / "link_out");
    }
    // The test server showing this tree (--files root), its scene file named after the test.
    std::unique_ptr<ServerProcess> start_server() const {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        return start_test_server(test + ".vseeds.json", {"--files", root.string()});
    }
};

}  // namespace vs::server_test
