// 100 random explorer edits (tests/random_edits.h) at 1 to 4 ranks, through `mpirun vseeds-render --sequence` and through vseeds-server under mpirun, each picture against a one-process render.
#include <gtest/gtest.h>

#include <fstream>

#include "cli/cli_test_helpers.h"
#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/image_io.h"
#include "mpi_server_helpers.h"
#include "random_edits.h"
#include "server/server_test_helpers.h"

namespace vs::mpi_server_test {
namespace {

using nlohmann::json;

constexpr int kSteps = 100;
constexpr double kLevel = 1.0 / 255.0;

// The session: the complete starting scene, then each step's edit (the top-level sections it
// changed, whole) and the complete scene after it.
struct RandomSession {
    std::vector<json> sets;
    std::vector<json> scenes;  // scenes[0] is the start, scenes[i] follows sets[i - 1]
    std::vector<RenderResult> local;  // one process, on one set of caches
};

const RandomSession& random_session() {
    static const RandomSession session = [] {
        RandomSession r;
        json start = small_scene();
        // Two exact renders may stop a chunk apart: a threshold well below 1/255 keeps them
        // within it (as the lazy cache's random sequences do).
        start["render"]["ert"] = 1.0 / 1024;
        Scene s = scene_from_json(start);
        const VolumePtr volume = load_scene_volume(s);
        testing::RandomEdits edits(20261224);
        r.scenes.push_back(scene_to_json(s));
        while (int(r.sets.size()) < kSteps) {
            const Scene before = s;
            edits.apply(s, *volume);
            try {
                validate_scene(s);
            } catch (const SceneError&) {  // an edit the explorer would refuse (too many seeds)
                s = before;
                continue;
            }
            const json after = scene_to_json(s);
            json set = json::object();
            for (const auto& [key, value] : after.items())
                if (value != r.scenes.back()[key]) set[key] = value;
            r.sets.push_back(set);
            r.scenes.push_back(after);
        }
        r.local = server_test::local_render_results(r.scenes);
        return r;
    }();
    return session;
}

std::string describe(const RandomSession& r, int step) {
    return "step " + std::to_string(step) + " (" + (step == 0 ? "start" : r.sets[std::size_t(step - 1)].dump()) +
           ", local path " + to_string(r.local[std::size_t(step)].stats.path) + ")";
}

class MpiRandomSequence : public ::testing::TestWithParam<int> {};

TEST_P(MpiRandomSequence, TheCliAtEveryStepEqualsOneProcess) {
    const int ranks = GetParam();
    const RandomSession& r = random_session();
    const std::string tag = "random_np" + std::to_string(ranks);
    const std::string scene_path = cli_test::temp(tag + "_scene.json"), seq_path = cli_test::temp(tag + "_seq.json");
    const std::string first = cli_test::temp(tag + "_0.exr");
    std::ofstream(scene_path) << r.scenes[0].dump();
    json seq = json::array();
    std::vector<std::string> outs{first};
    for (int i = 1; i <= kSteps; ++i) {
        outs.push_back(cli_test::temp(tag + "_" + std::to_string(i) + ".exr"));
        seq.push_back({{"set", r.sets[std::size_t(i - 1)]}, {"out", outs.back()}});
    }
    std::ofstream(seq_path) << seq.dump();
    const std::string mpirun_text = std::string(VSEEDS_MPIEXEC) + " --allow-run-as-root --oversubscribe -np " +
                                    std::to_string(ranks);
    const cli_test::CliRun run = cli_test::run_after(mpirun_text, scene_path + " -o " + first + " --sequence " + seq_path);
    ASSERT_EQ(run.code, 0) << run.err;
    for (int i = 0; i <= kSteps; ++i) {
        const ImageError e = compare_images(read_image(outs[std::size_t(i)]), r.local[std::size_t(i)].image);
        ASSERT_LE(e.max_abs, kLevel) << describe(r, i) << ": RMSE " << e.rmse;
    }
}

TEST_P(MpiRandomSequence, TheServerAtEveryStepEqualsOneProcess) {
    const int ranks = GetParam();
    const RandomSession& r = random_session();
    auto server = start_server(ranks, r.scenes[0], "random_np" + std::to_string(ranks) + ".vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = server_test::welcomed_client(server->port());
    int cached = 0;
    for (int i = 0; i <= kSteps; ++i) {
        const int version = client->send_edit(i == 0 ? json::object() : r.sets[std::size_t(i - 1)]);
        const server::RenderUpdate u = client->wait_for(version);
        ASSERT_FALSE(u.done.is_null()) << describe(r, i) << ": " << u.error;
        const RenderPath local_path = r.local[std::size_t(i)].stats.path;
        // A part's path is never costlier than the whole's: a rank whose part a seed edit leaves
        // alone may find its image unchanged, but none samples afresh what one process re-composites.
        EXPECT_LE(int(local_path), int(*parse_render_path(u.done["path"].get<std::string>()))) << describe(r, i);
        if (local_path != RenderPath::fresh) ++cached;
        const ImageError e = compare_images(client->image(), r.local[std::size_t(i)].image);
        ASSERT_LE(e.max_abs, kLevel) << describe(r, i) << ": RMSE " << e.rmse;
    }
    EXPECT_GT(cached, kSteps / 4) << "the sequence exercises the cached paths";
}

INSTANTIATE_TEST_SUITE_P(Ranks, MpiRandomSequence, ::testing::Values(1, 2, 3, 4),
                         ranks_name);

}  // namespace
}  // namespace vs::mpi_server_test
