// Replays every input the fuzzers ever crashed on (tests/fuzz/crashes/) through load_volume:
// each must end in a VolumeLoadError or a volume, never a crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

TEST(FuzzCrashes, EveryRecordedCrashIsNowAnError) {
    const std::filesystem::path folder = std::filesystem::path(VSEEDS_SOURCE_DIR) / "tests/fuzz/crashes";
    ASSERT_TRUE(std::filesystem::is_directory(folder)) << folder;
    int replayed = 0;
    test::TempDir dir;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        // Crash files are named <format>-<anything>; the format gives the extension to load as.
        const std::string name = entry.path().filename().string();
        const auto dash = name.find('-');
        if (!entry.is_regular_file() || dash == std::string::npos) continue;
        const std::string format = name.substr(0, dash);
        // The scene fuzzers' crashes are replayed by tests/scene_file, the label fuzzers' by tests/labels.
        if (format == "scene" || format == "sequence" || format == "set" || format == "table" || format == "seg")
            continue;
        SCOPED_TRACE(name);
        ++replayed;
        if (format == "layout") {  // the raw-layout fuzzer feeds text to parse_raw_layout
            const auto bytes = test::read_file(entry.path().string());
            try {
                parse_raw_layout(std::string(bytes.begin(), bytes.end()));
            } catch (const VolumeLoadError&) {
            }
            continue;
        }
        const std::string path = dir.file("input." + format);
        std::filesystem::copy_file(entry.path(), path, std::filesystem::copy_options::overwrite_existing);
        try {
            load_volume(path);
        } catch (const VolumeLoadError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    }
    std::cout << "replayed " << replayed << " recorded fuzz crash input(s)\n";
    // A moved or emptied folder must not turn this test green by replaying nothing.
    EXPECT_GT(replayed, 0) << "no <format>-<name> crash file in " << folder;
}

}  // namespace
}  // namespace vs
