// Every JSON input refuses duplicate keys, folders, FIFOs and devices with a message naming the file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "core/maps/paraview_json.h"
#include "core/scene_file/scene_json.h"
#include "core/util/json_depth.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
    const fs::path p = fs::path(::testing::TempDir()) / ("vseeds_json_inputs_" + name);
    fs::remove_all(p);
    return p.string();
}

template <class F>
std::string refusal(F read, const std::string& path) {
    try {
        read(path);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "accepted";
}

TEST(JsonInputs, DuplicateKeysAreNamedWithTheirPath) {
    EXPECT_FALSE(duplicate_key_problem(R"({"a": 1, "b": {"a": 2}, "c": [{"a": 1}, {"a": 2}]})"));
    const auto top = duplicate_key_problem(R"({"a": 1, "a": 2})");
    ASSERT_TRUE(top);
    EXPECT_NE(top->find("\"a\" twice"), std::string::npos) << *top;
    const auto inner = duplicate_key_problem(R"({"camera": {"up": [0,0,1], "target": [0,0,0], "up": [0,1,0]}})");
    ASSERT_TRUE(inner);
    EXPECT_NE(inner->find("\"camera.up\" twice"), std::string::npos) << *inner;
    // Keys repeated in sibling objects inside an array are fine; inside one element they are not.
    const auto in_array = duplicate_key_problem(R"({"seeds": [{"r": 1}, {"r": 2, "r": 3}]})");
    ASSERT_TRUE(in_array);
    EXPECT_NE(in_array->find("\"seeds[].r\" twice"), std::string::npos) << *in_array;
}

TEST(JsonInputs, SceneWithADuplicateKeyIsRefused) {
    const std::string path = temp_path("dup.vseeds.json");
    std::ofstream(path) << R"({"image": {"width": 64, "width": 128}})";
    const std::string what = refusal([](const std::string& p) { return load_scene_file(p); }, path);
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("\"image.width\" twice"), std::string::npos) << what;
}

// A number beyond double's range is nlohmann's out_of_range, not a parse_error: it must be a
// refusal naming the file like any malformed JSON (a sequence fuzzer found it escaping).
TEST(JsonInputs, ANumberTooLargeForADoubleIsRefusedAsInvalidJson) {
    const JsonFile parsed = parse_json_text("[1e400]");
    EXPECT_FALSE(parsed.value);
    EXPECT_NE(parsed.problem.find("is not valid JSON"), std::string::npos) << parsed.problem;
    EXPECT_NE(parsed.problem.find("number overflow"), std::string::npos) << parsed.problem;
    const std::string path = temp_path("overflow.vseeds.json");
    std::ofstream(path) << R"({"image": {"width": 1e400}})";
    const std::string what = refusal([](const std::string& p) { return load_scene_file(p); }, path);
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find("number overflow"), std::string::npos) << what;
}

TEST(JsonInputs, FolderIsNamedAsAFolder) {
    const std::string dir = temp_path("folder.json");
    fs::create_directories(dir);
    for (const std::string& what :
         {refusal([](const std::string& p) { return load_scene_file(p); }, dir),
          refusal([](const std::string& p) { return read_paraview_colour_map(p); }, dir)}) {
        EXPECT_NE(what.find("is a folder"), std::string::npos) << what;
        EXPECT_NE(what.find(dir), std::string::npos) << what;
        EXPECT_EQ(what.find("underflow"), std::string::npos) << what;
    }
}

TEST(JsonInputs, FifoAndDeviceAreRefusedWithoutBlocking) {
    const std::string fifo = temp_path("pipe.json");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    for (const std::string& path : {fifo, std::string("/dev/zero")}) {
        // A reader that opened the FIFO would block until a writer came: run it with a deadline.
        auto read = std::async(std::launch::async, [path] { return read_json_file(path); });
        ASSERT_EQ(read.wait_for(std::chrono::seconds(10)), std::future_status::ready) << path << " blocked";
        const JsonFile file = read.get();
        EXPECT_FALSE(file.value);
        EXPECT_NE(file.problem.find("not a regular file"), std::string::npos) << file.problem;
    }
    ::unlink(fifo.c_str());
}

TEST(JsonInputs, MissingFileSaysSo) {
    const JsonFile file = read_json_file("/no/such/file.json");
    EXPECT_TRUE(file.unreadable);
    EXPECT_EQ(file.problem, "does not exist");
}

}  // namespace
}  // namespace vs
