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

const fs::path kFuzzFolder = fuzz::fuzz_folder();
using fuzz::file_bytes;

TEST(SceneFuzzInputs, SeedCorpusIsAcceptedAndReadsBack) {
    int fed = 0;
    for (const std::string kind : {"scene", "sequence", "set"}) {
        for (const auto& entry : fs::directory_iterator(kFuzzFolder / "corpus" / kind)) {
            SCOPED_TRACE(entry.path().string());
            const std::string text = file_bytes(entry.path());
            fuzz::feed_scene_text(kind, text);  // aborts on a scene that does not read back
            ++fed;
        }
    }
    EXPECT_GE(fed, 6);
}

TEST(SceneFuzzInputs, EveryRecordedCrashIsNowARefusal) {
    for (const auto& entry : fs::directory_iterator(kFuzzFolder / "crashes")) {
        const std::string name = entry.path().filename().string();
        const std::string kind = name.substr(0, name.find('-'));
        if (kind != "scene" && kind != "sequence" && kind != "set") continue;
        SCOPED_TRACE(name);
        fuzz::feed_scene_text(kind, file_bytes(entry.path()));
    }
}

}  // namespace
}  // namespace vs
