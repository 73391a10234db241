// vseeds-render under mpirun as users run it: a sequence of edits equals the one-process renders, stats per rank, a bad file named by rank.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_test_helpers.h"
#include "core/util/image.h"
#include "core/util/image_io.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

std::string mpirun(int ranks) {
    return std::string(VSEEDS_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " + std::to_string(ranks);
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
    std::vector<std::string> found;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) found.push_back(line);
    return found;
}

// Camera, opacity, colour, lighting and seed edits, and a longer step (so the ranks load the
// ghost the longest step needs), each step written out.
void write_sequence(const std::string& path, const std::string& out_prefix) {
    const nlohmann::json steps = nlohmann::json::parse(R"([
        {"set": {"camera.eye_dir": [0.8, -0.5, 0.3]}},
        {"set": {"opacity_map.points": [[0, 0], [500, 0], [800, 0.3], [1000, 0], [1300, 0.6], [3272, 0.9]]}},
        {"set": {"colour_map.keys": [[0, 0, 0, 0], [800, 0.4, 0.6, 0.9], [3272, 1, 1, 0.8]]}},
        {"set": {"lighting.kd": 0.4, "lighting.ks": 0.5, "lighting.light_dir": [0.3, 0.6, 1]}},
        {"set": {"matte.enabled": true, "matte.mx": 2.0, "matte.seeds": [{"position": [128, 100, 134], "radius": 60}]}},
        {"set": {"matte.seeds": [{"position": [140, 92, 124], "radius": 60}]}},
        {"set": {"sampling.step": 1.5}}
    ])");
    nlohmann::json seq = nlohmann::json::array();
    for (std::size_t i = 0; i < steps.size(); ++i) {
        nlohmann::json step = steps[i];
        step["out"] = out_prefix + std::to_string(i + 1) + ".exr";
        seq.push_back(step);
    }
    std::ofstream(path) << seq.dump(2);
}

const char* kSmall = "--set image.width=72 --set image.height=56 ";

TEST(MpiCli, ASequenceOfEditsEqualsTheOneProcessRenders) {
    // cli_test::temp clears its path, so each is asked for once.
    const std::string one_seq = cli_test::temp("one_seq.json"), one_prefix = cli_test::temp("one_step");
    const std::string one_first = cli_test::temp("one_first.exr");
    write_sequence(one_seq, one_prefix);
    const cli_test::CliRun one = cli_test::run(std::string(kSmall) + "-o " + one_first + " --sequence " + one_seq);
    ASSERT_EQ(one.code, 0) << one.err;
    for (const int ranks : {2, 3, 4}) {
        const std::string tag = "np" + std::to_string(ranks);
        const std::string seq = cli_test::temp(tag + "_seq.json"), prefix = cli_test::temp(tag + "_step");
        const std::string stats = cli_test::temp(tag + "_stats.json"), first = cli_test::temp(tag + "_first.exr");
        write_sequence(seq, prefix);
        const cli_test::CliRun run = cli_test::run_after(
            mpirun(ranks), std::string(kSmall) + "-o " + first + " --sequence " + seq + " --stats " + stats);
        ASSERT_EQ(run.code, 0) << tag << ": " << run.err;
        for (int step = 0; step <= 7; ++step) {
            const std::string a = step == 0 ? one_first : one_prefix + std::to_string(step) + ".exr";
            const std::string b = step == 0 ? first : prefix + std::to_string(step) + ".exr";
            ASSERT_TRUE(fs::exists(a) && fs::exists(b)) << tag << " step " << step;
            const ImageError d = compare_images(read_image(a), read_image(b));
            EXPECT_LE(d.max_abs, 1.0 / 255.0) << tag << " step " << step << ": RMSE " << d.rmse;
        }
        std::ifstream in(stats);
        const nlohmann::json s = nlohmann::json::parse(in);
        ASSERT_TRUE(s.is_array());
        ASSERT_EQ(s.size(), 8u);
        for (const nlohmann::json& render : s) {
            EXPECT_EQ(render.at("ranks"), ranks);
            ASSERT_EQ(render.at("per_rank").size(), std::size_t(ranks));
            for (int r = 0; r < ranks; ++r) {
                const nlohmann::json& e = render["per_rank"][std::size_t(r)];
                EXPECT_EQ(e.at("rank"), r);
                for (const char* key : {"path", "ms", "samples", "bytes_sent", "peak_rss_bytes"})
                    EXPECT_TRUE(e.contains(key)) << key;
                EXPECT_GT(e.at("peak_rss_bytes").get<long long>(), 0);
            }
        }
    }
}

// Samples behind opaque pixels: counted by each rank behind an opaque front, wherever rays
// terminate early (with render.ert 0 too: composites stop below kCompositeErt; the reference
// mode never does), and summed over the ranks.
TEST(MpiCli, SamplesBehindOpaquePixelsAreCountedPerRank) {
    const std::string opaque = "--set image.width=48 --set image.height=48 --set camera.eye_dir=[0.3,-0.4,1] "
                               "--set 'opacity_map.points=[[0,0],[500,1],[3272,1]]' ";
    for (const std::string set : {"render.ert=0.1", "render.ert=0", "render.reference=true"}) {
        const std::string stats = cli_test::temp("behind_" + set.substr(7) + ".json");
        const cli_test::CliRun run = cli_test::run_after(
            mpirun(3), opaque + "--set " + set + " -o " + cli_test::temp("behind.png") + " --stats " + stats);
        ASSERT_EQ(run.code, 0) << run.err;
        std::ifstream in(stats);
        const nlohmann::json s = nlohmann::json::parse(in);
        std::uint64_t sum = 0, zero_ranks = 0;
        for (const nlohmann::json& r : s.at("per_rank")) {
            sum += r.at("samples_behind_opaque").get<std::uint64_t>();
            zero_ranks += r["samples_behind_opaque"] == 0 ? 1 : 0;
        }
        EXPECT_EQ(s.at("samples_behind_opaque").get<std::uint64_t>(), sum) << set;
        if (set == "render.reference=true") {
            EXPECT_EQ(sum, 0u) << "no ray terminates early, so no sample is behind an opaque front";
        } else {
            EXPECT_GT(sum, 0u) << "the skin is opaque: the ranks behind it march on";
            EXPECT_GE(zero_ranks, 1u) << "the rank in front of every pixel wastes nothing";
        }
    }
}

TEST(MpiCli, ABadFileIsNamedWithTheRankAndEveryRankExitsNonZero) {
    const std::string bad = cli_test::temp("bad.nrrd"), out = cli_test::temp("bad_out.png");
    std::ofstream(bad) << "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 40 40 40\nencoding: raw\n\nshort";
    const cli_test::CliRun run = cli_test::run_after(mpirun(3), "--volume " + bad + " -o " + out);
    EXPECT_NE(run.code, 0);
    const std::vector<std::string> ours = lines_starting(run.err, "vseeds-render:");
    ASSERT_EQ(ours.size(), 1u) << run.err;
    EXPECT_EQ(ours[0].rfind("vseeds-render: rank ", 0), 0u) << ours[0];
    EXPECT_NE(ours[0].find("bad.nrrd"), std::string::npos) << ours[0];
    EXPECT_FALSE(fs::exists(out));
}

TEST(MpiCli, ASceneErrorReadsAsInOneProcess) {
    const cli_test::CliRun run =
        cli_test::run_after(mpirun(2), "--set camera.nonsense=1 -o " + cli_test::temp("scene_error.png"));
    EXPECT_NE(run.code, 0);
    const std::vector<std::string> ours = lines_starting(run.err, "vseeds-render:");
    ASSERT_EQ(ours.size(), 1u) << run.err;
    EXPECT_EQ(ours[0], lines_starting(cli_test::run("--set camera.nonsense=1 -o " + cli_test::temp("x.png")).err,
                                      "vseeds-render:")
                           .at(0));
}

// A 4^3 label map of label 1 with its first voxel at `origin` (LPS mm).
std::string write_corner_labels(const std::string& name, const std::string& origin) {
    const std::string path = cli_test::temp(name);
    std::ofstream out(path, std::ios::binary);
    out << "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 4 4\n"
           "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: "
        << origin << "\nencoding: raw\n\n"
        << std::string(64, '\1');
    return path;
}

// Each rank reads the label map onto its own part; one that only some parts overlap draws, and
// one that no part overlaps is refused as in one process, naming the key, with no rank named.
TEST(MpiCli, ALabelMapIsJudgedByWhatTheWholeScanOverlaps) {
    const std::string corner = write_corner_labels("corner_labels.nrrd", "(0,0,0)");
    const std::string out = cli_test::temp("corner_labels.png");
    const cli_test::CliRun drawn = cli_test::run_after(mpirun(3), kSmall + std::string("--set labels.path=") + corner + " -o " + out);
    EXPECT_EQ(drawn.code, 0) << drawn.err;
    EXPECT_TRUE(fs::exists(out));

    const std::string far = write_corner_labels("far_labels.nrrd", "(5000,5000,5000)");
    const std::string far_out = cli_test::temp("far_labels.png");
    const cli_test::CliRun refused = cli_test::run_after(mpirun(3), kSmall + std::string("--set labels.path=") + far + " -o " + far_out);
    EXPECT_NE(refused.code, 0);
    const std::vector<std::string> ours = lines_starting(refused.err, "vseeds-render:");
    ASSERT_EQ(ours.size(), 1u) << refused.err;
    EXPECT_NE(ours[0].find("labels.path"), std::string::npos) << ours[0];
    EXPECT_NE(ours[0].find("does not overlap the scan"), std::string::npos) << ours[0];
    EXPECT_EQ(ours[0].find("rank "), std::string::npos) << ours[0];
    EXPECT_FALSE(fs::exists(far_out));
}

}  // namespace
}  // namespace vs
