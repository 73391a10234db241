// vseeds-render's outputs as one set: an output that cannot be written (a device, a full disk)
// leaves no file of the run behind, and paths that are not UTF-8 or hold a newline stay safe.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_test_helpers.h"

namespace vs::cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kSmall = " --set image.width=8 --set image.height=8 ";
// A file-size limit of 8 KB: the small PNGs fit, a 160x160 EXR or 40 renders' stats do not.
// write() then fails with EFBIG part way, as on a full disk (SIGXFSZ ignored, so it is an error).
const std::string kDiskOf8K = "trap \"\" XFSZ; ulimit -f 16;";

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string sequence_file(const std::string& name, const std::string& steps) {
    const std::string path = temp(name);
    std::ofstream(path) << steps;
    return path;
}

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

// The files of the run: none of them may be left (an existing one keeps its old content).
void expect_nothing_written(const CliRun& r, const std::vector<std::string>& outputs, const std::string& fragment) {
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << "not one line: " << r.err;
    for (const std::string& f : outputs) EXPECT_FALSE(fs::exists(f)) << f << " was left behind: " << r.err;
}

TEST(CliOutputs, ASecondOutputThatIsADeviceLeavesNoOutput) {
    const std::string out = temp("dev_main.png"), first = temp("dev_first.png"), slice = temp("dev_slice.png"),
                      stats = temp("dev_stats.json"), device = temp("dev_full.png"), kept = temp("dev_kept.png");
    fs::create_symlink("/dev/full", device);
    std::ofstream(kept) << "old";
    const std::string seq = sequence_file(
        "dev_seq.json", "[{\"set\": {\"camera.height\": 200}, \"out\": \"" + first + "\"}, {\"out\": \"" + kept +
                            "\"}, {\"out\": \"" + device + "\"}]");
    const CliRun r = run("-o " + out + kSmall + "--slice-out " + slice + " --stats " + stats + " --sequence " + seq);
    expect_nothing_written(r, {out, first, slice, stats}, "sequence step 3 output \"" + device + "\"");
    EXPECT_EQ(read_all(kept), "old") << "a file that was there before the run lost its content";
}

TEST(CliOutputs, ASecondOutputOnAFullDiskLeavesNoOutput) {
    const std::string out = temp("full_main.png"), big = temp("full_big.exr"), stats = temp("full_stats.json");
    const std::string seq = sequence_file(
        "full_seq.json", "[{\"set\": {\"image.width\": 160, \"image.height\": 160}, \"out\": \"" + big + "\"}]");
    const CliRun r = run_after(kDiskOf8K, "-o " + out + kSmall + "--stats " + stats + " --sequence " + seq);
    expect_nothing_written(r, {out, big, stats}, "sequence step 1 output \"" + big + "\" cannot be written: File too large");
}

TEST(CliOutputs, StatsThatCannotBeWrittenRemoveTheImage) {
    const std::string out = temp("stats_fail.png"), device = temp("stats_full.json");
    fs::create_symlink("/dev/full", device);
    expect_nothing_written(run("-o " + out + kSmall + "--stats " + device), {out},
                           "stats file \"" + device + "\" is not a regular file");

    // On a full disk: the image fits, the stats of 40 renders do not.
    std::string steps = "[";
    for (int i = 0; i < 40; ++i) steps += std::string(i ? ", " : "") + "{\"set\": {\"camera.height\": " + std::to_string(200 + i) + "}}";
    const std::string seq = sequence_file("stats_seq.json", steps + "]"), stats = temp("stats_big.json");
    expect_nothing_written(run_after(kDiskOf8K, "-o " + out + kSmall + "--stats " + stats + " --sequence " + seq),
                           {out, stats}, "stats file \"" + stats + "\" cannot be written: File too large");
}

// --stats naming a link loop is refused with errno's text; the link stays a link.
TEST(CliOutputs, StatsOnALinkLoopKeepTheLink) {
    const std::string out = temp("loop.png"), a = temp("loop_a.json"), b = temp("loop_b.json");
    fs::create_symlink(b, a);
    fs::create_symlink(a, b);
    expect_nothing_written(run("-o " + out + kSmall + "--stats " + a), {out},
                           "stats file \"" + a + "\" cannot be written: Too many levels of symbolic links");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(a)));
}

// JSON holds only UTF-8: a path with other bytes goes into the stats with those bytes escaped.
TEST(CliOutputs, AnOutputPathThatIsNotUtf8IsEscapedInTheStats) {
    const std::string dir = temp("bytes");
    fs::create_directories(dir);
    const std::string out = dir + "/\xff\xfe.png", stats = temp("bytes_stats.json");
    const CliRun r = run("-o '" + out + "'" + kSmall + "--stats " + stats);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    std::ifstream in(stats);
    EXPECT_EQ(nlohmann::json::parse(in)["out"], dir + "/\\xff\\xfe.png");
}

// A path's newline or stray bytes are escaped in the error, which stays one line.
TEST(CliOutputs, AnErrorNamingAPathWithANewlineIsOneLine) {
    const CliRun r = run("'" + temp("no\nsuch") + "/x\xff.json' -o " + temp("newline.png"));
    EXPECT_NE(r.code, 0);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("no\\nsuch/x\\xff.json"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vs::cli_test
