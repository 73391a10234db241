// vseeds-render as a user runs it: outputs, stats, and one clear line for each bad input.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli/cli_test_helpers.h"

namespace {

namespace fs = std::filesystem;

using vs::cli_test::CliRun;
using vs::cli_test::run;
using vs::cli_test::temp;

const std::string kBinary = vs::cli_test::binary();

TEST(Cli, RendersTheDefaultSceneWithStats) {
    const std::string out = temp("default.png"), stats = temp("stats.json");
    const CliRun r = run("-o " + out + " --stats " + stats + " --set image.width=64 --set image.height=48");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
    std::ifstream in(stats);
    const auto j = nlohmann::json::parse(in);
    EXPECT_GT(j["ms"].get<double>(), 0.0);
    EXPECT_GT(j["rays"].get<int>(), 0);
    EXPECT_GT(j["samples"].get<long>(), 0);
    EXPECT_GT(j["samples_cached"].get<long>(), 0);
    EXPECT_EQ(j["samples_cached"].get<long>() % 32, 0) << "whole chunks";
    EXPECT_EQ(j["path"], "fresh");
}

TEST(Cli, WritesExrAndTiff) {
    for (const char* name : {"x.exr", "x.tiff", "x.tif"}) {
        const std::string out = temp(name);
        const CliRun r = run("-o " + out + " --set image.width=16 --set image.height=16");
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_TRUE(fs::exists(out)) << name;
    }
}

void expect_refused(const std::string& args, const std::string& fragment) {
    const std::string out = temp("refused.png");
    const CliRun r = run(args + " -o " + out);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "not one line: " << r.err;
}

TEST(Cli, BadInputExitsNonZeroWithOneLineAndNoOutput) {
    expect_refused("/no/such/scene.json", "cannot open scene file");
    expect_refused("--set colour.keys=[]", "unknown scene key \"colour\"");
    expect_refused("--set lighting.depth_cue.k=0", "lighting.depth_cue.k");
    expect_refused("--set volume.size=[64,-1,64]", "volume.size");
    expect_refused("--set image.width=100000 --set image.height=100000", "image.width");
    expect_refused("--set volume.phantom=teapot", "unknown phantom");
    expect_refused("--volume /no/such/volume.nrrd", "/no/such/volume.nrrd");
    const std::string bad = temp("bad.json");
    std::ofstream(bad) << "{ \"camera\": ";
    expect_refused(bad, "not valid JSON");
}

TEST(Cli, DeeplyNestedJsonIsRefusedBeforeParsing) {
    const std::string deep = temp("deep.json");
    std::ofstream(deep) << std::string(100000, '[') << std::string(100000, ']');
    expect_refused(deep, "scene file \"" + deep + "\" is nested deeper than 64 levels");
    expect_refused("--sequence " + deep, "sequence file \"" + deep + "\" is nested deeper");
}

TEST(Cli, UnsupportedOutputExtensionIsRefused) {
    const CliRun r = run("-o " + temp("x.bmp"));
    EXPECT_NE(r.code, 0);
    EXPECT_NE(r.err.find(".png"), std::string::npos);
}


// Nothing is written before a failure: a bad step, a missing folder for any output, or a bad
// "out" leaves no output of the renders that came before it.
TEST(CliPartialOutput, NothingIsWrittenWhenAnyPartFails) {
    const std::string out = temp("partial.png"), step1 = temp("partial_step1.png"), slice = temp("partial_slice.png");
    const std::string small = " --set image.width=24 --set image.height=24 ";
    int sequences = 0;
    const auto seq = [&](const std::string& steps) {
        const std::string path = temp("partial_seq" + std::to_string(++sequences) + ".json");
        std::ofstream(path) << steps;
        return path;
    };
    const std::string step1_json = "{\"set\": {\"camera.height\": 200}, \"out\": \"" + step1 + "\"}";
    const std::pair<std::string, std::string> cases[] = {
        {"-o " + out + small + "--sequence " + seq("[" + step1_json + ", {\"set\": {\"volume.path\": \"/no/such.nrrd\"}}]"),
         "/no/such.nrrd"},
        {"-o " + out + small + "--sequence " + seq("[" + step1_json + ", {\"out\": \"/no/such/folder/x.png\"}]"),
         "does not exist"},
        {"-o " + out + small + "--sequence " + seq("[" + step1_json + ", {\"out\": 5}]"), "sequence step 2: \"out\""},
        {"-o " + out + small + "--slice-out " + slice + " --stats /no/such/folder/s.json", "stats file"},
        {"--slice-out " + slice + " -o /no/such/folder/o.png" + small, "does not exist"},
    };
    for (const auto& [args, message] : cases) {
        const CliRun r = run(args);
        EXPECT_NE(r.code, 0) << args;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
        for (const std::string& f : {out, step1, slice}) EXPECT_FALSE(fs::exists(f)) << f << " written for " << args;
    }
}

// --reference applies to every render of a sequence, not only the first.
TEST(CliSequence, ReferenceAppliesToEveryStep) {
    const std::string seq = temp("reference_seq.json"), stats = temp("reference_stats.json");
    std::ofstream(seq) << "[{\"set\": {\"camera.height\": 220}}, {\"set\": {\"opacity_map.points\": [[0, 0], [3000, 0.5]]}}]";
    const CliRun r = run("--reference --set image.width=16 --set image.height=16 --sequence " + seq + " --stats " + stats);
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream in(stats);
    for (const auto& render : nlohmann::json::parse(in)) EXPECT_EQ(render["path"], "reference");
}

// sampling.complete_when_idle: the cache is completed between the steps, that time reported
// apart as idle_ms, and a step that reveals what the first image hid samples nothing.
TEST(CliSequence, CompletingWhenIdleMakesARevealARecompositeAndReportsItsTime) {
    const std::string seq = temp("idle_seq.json");
    std::ofstream(seq) << "[{\"set\": {\"opacity_map.points\": [[0, 0.002], [3272, 0.002]]}}]";
    auto stats_of = [&](const std::string& idle, const std::string& name) {
        const std::string stats = temp(name);
        const CliRun r = run("--set image.width=24 --set image.height=24 --set sampling.complete_when_idle=" + idle +
                             " --sequence " + seq + " --stats " + stats);
        EXPECT_EQ(r.code, 0) << r.err;
        std::ifstream in(stats);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json on = stats_of("true", "idle_on.json"), off = stats_of("false", "idle_off.json");
    ASSERT_EQ(on.size(), 2u);
    EXPECT_TRUE(on[0].contains("idle_ms"));
    EXPECT_GT(on[0]["idle_samples"].get<double>(), 0.0);
    EXPECT_FALSE(on[1].contains("idle_ms")) << "nothing follows the last step";
    EXPECT_EQ(on[1]["path"], "recomposite");
    EXPECT_EQ(on[1]["samples"], 0);
    EXPECT_FALSE(off[0].contains("idle_ms"));
    EXPECT_EQ(off[1]["path"], "recomposite");
    EXPECT_GT(off[1]["samples"].get<double>(), 0.0) << "without completion the reveal samples what it shows";
}

// A scene file after "--set KEY=VALUE" is the scene, not a second override.
TEST(CliArguments, ASceneAfterASetIsTheScene) {
    const std::string scene = temp("after_set.vseeds.json"), out = temp("after_set.png");
    std::ofstream(scene) << "{\"image\": {\"width\": 20, \"height\": 10}}";
    const CliRun r = run("--set camera.height=100 " + scene + " -o " + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(out));
}

}  // namespace

namespace {

// stdout of one run (for --info), with its exit code.
CliRun run_stdout(const std::string& args) {
    const std::string out_file = temp("stdout.txt");
    const int status = std::system((kBinary + " " + args + " > " + out_file + " 2>/dev/null").c_str());
    std::ifstream in(out_file);
    return {WEXITSTATUS(status), std::string((std::istreambuf_iterator<char>(in)), {})};
}

TEST(Cli, InfoPrintsOriginDirectionsAndOrientation) {
    const std::string path = temp("ras.nhdr");
    std::ofstream(path) << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nspace: right-anterior-superior\n"
                           "space directions: (0,-1.5,0) (0,0,2) (-0.5,0,0)\nspace origin: (10,20,30)\n"
                           "encoding: ascii\n\n0 1 2 3 4 5 6 7\n";
    const CliRun r = run_stdout("--info " + path);
    ASSERT_EQ(r.code, 0);
    // RAS (10, 20, 30) is LPS (-10, -20, 30); i points posterior, j superior, k left.
    EXPECT_NE(r.err.find("origin:      -10, -20, 30"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("i -> 0, 1, 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("k -> 1, 0, 0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("orientation: PSL (patient space"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("modality:    unknown"), std::string::npos) << r.err;
}

TEST(Cli, VolumeSpacingOverrideIsSetAndNoted) {
    const std::string out = temp("spaced.png");
    const CliRun r = run("-o " + out + " --set volume.phantom='\"sphere\"' --set 'volume.spacing=[2,2,3]'"
                         " --set image.width=16 --set image.height=16");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("note: phantom"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("volume.spacing [2, 2, 3] overrides the stored [1, 1, 1]"), std::string::npos) << r.err;
    const CliRun bad = run("-o " + out + " --set 'volume.spacing=[2,0,3]'");
    EXPECT_NE(bad.code, 0);
    EXPECT_NE(bad.err.find("volume.spacing"), std::string::npos) << bad.err;
}

// The default scene's maps are placed for the head phantom (nothing below 500 is visible); a
// volume given with --volume takes maps chosen for its own histogram, unless an override sets
// them. samples counts what the render sampled: zero when every value is transparent.
TEST(Cli, VolumeWithoutASceneTakesMapsChosenForIt) {
    const std::string raw = temp("ball.raw"), out = temp("ball.png"), stats = temp("ball.json");
    {
        std::ofstream f(raw, std::ios::binary);
        for (int z = 0; z < 24; ++z)
            for (int y = 0; y < 24; ++y)
                for (int x = 0; x < 24; ++x) {
                    const int r2 = (x - 12) * (x - 12) + (y - 12) * (y - 12) + (z - 12) * (z - 12);
                    f.put(char(r2 < 64 ? 100 : 0));
                }
    }
    auto samples = [&](const std::string& extra) {
        const CliRun r = run("--volume " + raw + " --raw 24,24,24:uint8 -o " + out + " --stats " + stats +
                             " --set image.width=32 --set image.height=32 " + extra);
        EXPECT_EQ(r.code, 0) << r.err;
        std::ifstream in(stats);
        return nlohmann::json::parse(in)["samples"].get<long>();
    };
    EXPECT_GT(samples(""), 0);
    EXPECT_EQ(samples("--set 'opacity_map.points=[[0,0],[500,0]]'"), 0);
}

}  // namespace
