// Replays the scene, sequence and --set fuzzers' seed corpus and every input they ever crashed
// on (tests/fuzz/crashes/{scene,sequence,set}-*) through the fuzz target: each must end cleanly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/fuzz/scene_fuzz_target.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path kFuzzFolder = fs::path(VSEEDS_SOURCE_DIR) / "tests/fuzz";

TEST(SceneFuzzInputs, SeedCorpusIsAcceptedAndReadsBack) {
    int fed = 0;
    for (const std::string kind : {"scene", "sequence", "set"}) {
        for (const auto& entry : fs::directory_iterator(kFuzzFolder / "corpus" / kind)) {
            SCOPED_TRACE(entry.path().string());
            const std::string text = slurp(entry.path());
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
        fuzz::feed_scene_text(kind, slurp(entry.path()));
    }
}

}  // namespace
}  // namespace vs
