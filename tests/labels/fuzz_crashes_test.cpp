// The label fuzzers' seed corpus loads, and every input they ever crashed on (tests/fuzz/crashes/) is now a LabelError.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io_test_helpers.h"
#include "tests/fuzz/fuzz_files.h"
#include "tests/fuzz/label_fuzz_target.h"

namespace vs {
namespace {

namespace fs = std::filesystem;
using fuzz::file_bytes;

// The seeds are good files: each loads without an error, so the fuzzers start from inputs that
// reach the readers' ends rather than their first refusal.
TEST(LabelFuzzInputs, SeedCorpusLoads) {
    test::TempDir dir;
    const int fed = fuzz::for_each_seed(fuzz::kLabelKinds, [&](const std::string& kind, const fs::path& seed) {
        SCOPED_TRACE(seed.string());
        const std::string path = dir.file("seed" + std::string(kind == "seg" ? ".seg.nrrd" : ".txt"));
        std::ofstream(path, std::ios::binary) << file_bytes(seed);
        const LabelTable table = load_label_table(path);
        EXPECT_GT(table.size(), 0u);
        fuzz::feed_label_file(kind, file_bytes(seed), dir.file("fed"));
    });
    EXPECT_GE(fed, 7);
}

TEST(LabelFuzzInputs, EveryRecordedCrashIsNowALabelError) {
    test::TempDir dir;
    fuzz::for_each_recorded_crash(fuzz::kLabelKinds, [&](const std::string& kind, const fs::path& crash) {
        SCOPED_TRACE(crash.filename().string());
        fuzz::feed_label_file(kind, file_bytes(crash), dir.file("crash"));
    });
}

}  // namespace
}  // namespace vs
