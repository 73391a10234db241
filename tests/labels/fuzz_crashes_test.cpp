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

const fs::path kFuzzFolder = fuzz::fuzz_folder();
using fuzz::file_bytes;

// The seeds are good files: each loads without an error, so the fuzzers start from inputs that
// reach the readers' ends rather than their first refusal.
TEST(LabelFuzzInputs, SeedCorpusLoads) {
    test::TempDir dir;
    int fed = 0;
    for (const std::string kind : {"table", "seg"}) {
        for (const auto& entry : fs::directory_iterator(kFuzzFolder / "corpus" / kind)) {
            SCOPED_TRACE(entry.path().string());
            const std::string path = dir.file("seed" + std::string(kind == "seg" ? ".seg.nrrd" : ".txt"));
            std::ofstream(path, std::ios::binary) << file_bytes(entry.path());
            const LabelTable table = load_label_table(path);
            EXPECT_GT(table.size(), 0u);
            fuzz::feed_label_file(kind, file_bytes(entry.path()), dir.file("fed"));
            ++fed;
        }
    }
    EXPECT_GE(fed, 7);
}

TEST(LabelFuzzInputs, EveryRecordedCrashIsNowALabelError) {
    test::TempDir dir;
    for (const auto& entry : fs::directory_iterator(kFuzzFolder / "crashes")) {
        const std::string name = entry.path().filename().string();
        const std::string kind = name.substr(0, name.find('-'));
        if (kind != "table" && kind != "seg") continue;
        SCOPED_TRACE(name);
        fuzz::feed_label_file(kind, file_bytes(entry.path()), dir.file("crash"));
    }
}

}  // namespace
}  // namespace vs
