// Replays the scene, sequence and --set fuzzers' seed corpus and every input they ever crashed
// on (tests/fuzz/crashes/{scene,sequence,set}-*) through the fuzz target: each must end cleanly.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/scene_fuzz_target.h"

namespace vs {
namespace {

namespace fs = std::filesystem;
using fuzz::file_bytes;

TEST(SceneFuzzInputs, SeedCorpusIsAcceptedAndReadsBack) {
    const int fed =
        fuzz::for_each_seed(fuzz::kSceneKinds, [](const std::string& kind, const fs::path& seed) {
            SCOPED_TRACE(seed.string());
            fuzz::feed_scene_text(kind, file_bytes(seed));  // aborts on a scene that does not read back
        });
    EXPECT_GE(fed, 6);
}

TEST(SceneFuzzInputs, EveryRecordedCrashIsNowARefusal) {
    fuzz::for_each_recorded_crash(fuzz::kSceneKinds, [](const std::string& kind, const fs::path& crash) {
        SCOPED_TRACE(crash.filename().string());
        fuzz::feed_scene_text(kind, file_bytes(crash));
    });
}

}  // namespace
}  // namespace vs
