// Replays every input the fuzzers ever crashed on (tests/fuzz/crashes/) through load_volume:
// each must end in a VolumeLoadError or a volume, never a crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"
#include "tests/fuzz/fuzz_files.h"

namespace vs {
namespace {

TEST(FuzzCrashes, EveryRecordedCrashIsNowAnError) {
    ASSERT_TRUE(std::filesystem::is_directory(fuzz::fuzz_folder() / "crashes")) << fuzz::fuzz_folder();
    test::TempDir dir;
    // Crash files are named <format>-<anything>; the format gives the extension to load as. The
    // scene fuzzers' crashes are replayed by tests/scene_file, the label fuzzers' by tests/labels.
    auto volume_kind = [](const std::string& kind) {
        return !fuzz::is_one_of(kind, fuzz::kSceneKinds) && !fuzz::is_one_of(kind, fuzz::kLabelKinds);
    };
    const int replayed = fuzz::for_each_recorded_crash_where(volume_kind, [&](const std::string& format,
                                                                              const std::filesystem::path& crash) {
        SCOPED_TRACE(crash.filename().string());
        if (format == "layout") {  // the raw-layout fuzzer feeds text to parse_raw_layout
            try {
                parse_raw_layout(fuzz::file_bytes(crash));
            } catch (const VolumeLoadError&) {
            }
            return;
        }
        const std::string path = dir.file("input." + format);
        std::filesystem::copy_file(crash, path, std::filesystem::copy_options::overwrite_existing);
        try {
            load_volume(path);
        } catch (const VolumeLoadError& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    });
    std::cout << "replayed " << replayed << " recorded fuzz crash input(s)\n";
    // A moved or emptied folder must not turn this test green by replaying nothing.
    EXPECT_GT(replayed, 0) << "no <format>-<name> crash file in " << fuzz::fuzz_folder() / "crashes";
}

}  // namespace
}  // namespace vs
