// vseeds_server_render: vseeds-render's command line served by vseeds-server (under mpirun at
// VSEEDS_MPI_NP ranks, or one process), so the golden suite can judge the server's pictures.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app/render_options.h"
#include "app/scene_source.h"
#include "core/scene_file/scene_json.h"
#include "core/util/atomic_file.h"
#include "core/util/escaped_text.h"
#include "core/util/image_io.h"
#include "core/util/memory_budget.h"
#include "rank_process.h"
#include "server_process.h"
#include "ui/remote/client.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A fresh render of a golden case at 4 ranks on 2 shared cores takes seconds per level; a
// minute without a frame means the server is stuck.
constexpr int kFrameTimeoutMs = 60000;

using Options = vs::RenderOptions;

// `mpirun -np N` from VSEEDS_MPI_NP, or no launcher (the one-process server) when it is unset.
std::vector<std::string> launcher() {
    try {
        return vs::server_test::launcher_from_environment();
    } catch (const std::invalid_argument& e) {
        throw vs::CliError(e.what());
    }
}

// SIGTERM to the server, under mpirun to rank 0, which stops every rank (mpirun, signalled,
// would end the job with SIGCONT, SIGTERM and SIGKILL a second apart, and exit 1); a server
// that does not end cleanly within 30 s is an error (the ServerProcess then kills it).
void stop(vs::server_test::ServerProcess& server, bool under_mpirun) {
    const int target = under_mpirun ? vs::server_test::rank_pid(server.pid(), 0) : server.pid();
    if (target <= 0) throw vs::CliError("cannot find rank 0 of the server among mpirun's children to stop it");
    ::kill(target, SIGTERM);
    const int code = server.exit_code();
    if (code != 0)
        throw vs::CliError("vseeds-server did not stop cleanly on SIGTERM (" +
                           (code < 0 ? std::string("still running after 30 s") : "exit " + std::to_string(code)) +
                           "): " + vs::one_line(server.log()));
}

// One render through the session: the picture it leaves and its stats shaped as --stats writes them.
json serve_one(vs::server::Client& client, const vs::Scene& scene, const std::string& what, const std::string& out,
               std::vector<std::pair<std::string, vs::Image>>& images) {
    const int version = client.send_scene(vs::scene_to_json(scene));
    const vs::server::RenderUpdate update = client.wait_for(version);
    if (!update.error.empty()) throw vs::CliError("the server refused " + what + ": " + update.error);
    if (update.done.is_null()) throw vs::CliError("the server sent no done for " + what);
    json stats = update.done.value("stats", json::object());
    stats["out"] = out;
    if (!out.empty()) images.emplace_back(out, client.image());
    return stats;
}

int run(const Options& o) {
    if (!o.slice_output.empty()) throw vs::CliError("--slice-out: the server does not draw the slicer's view");
    if (!o.volume_path.empty() || !o.raw.empty())
        throw vs::CliError("--volume/--raw: name the volume in the scene (or with --set volume.path=...)");
    if (o.output.empty() && o.sequence_path.empty()) throw vs::CliError("no output: give -o OUT.exr or --sequence");
    Options abs = o;
    // Absolute, so the scene's relative volume path means the same in the server's scene file.
    if (!abs.scene_path.empty()) abs.scene_path = fs::absolute(abs.scene_path).lexically_normal().string();
    json scene_json;
    std::string base_dir;
    const vs::Scene scene = vs::assemble_scene(abs, scene_json, base_dir);
    const std::vector<vs::SequenceStep> steps =
        abs.sequence_path.empty() ? std::vector<vs::SequenceStep>{}
                                  : vs::read_sequence_file(abs, abs.sequence_path, scene_json, base_dir);

    const fs::path dir = fs::temp_directory_path() / ("vseeds_server_render_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string scene_file = (dir / "scene.vseeds.json").string();
    std::ofstream(scene_file) << vs::scene_to_json(scene).dump(2) << "\n";

    std::vector<std::pair<std::string, vs::Image>> images;
    json stats = json::array();
    {
        vs::server_test::ServerProcess server({scene_file, "--listen", "127.0.0.1:0"}, launcher());
        if (!server.started())
            throw vs::CliError("vseeds-server did not start (exit " + std::to_string(server.exit_code()) + "): " +
                               vs::one_line(server.log()));
        try {
            vs::server::Client client("127.0.0.1", server.port(), kFrameTimeoutMs);
            client.hello();
            stats.push_back(serve_one(client, scene, "the scene", o.output, images));
            for (std::size_t i = 0; i < steps.size(); ++i)
                stats.push_back(serve_one(client, steps[i].scene, "sequence step " + std::to_string(i + 1), steps[i].out, images));
            client.bye();
        } catch (const std::exception& e) {
            throw vs::CliError(std::string(e.what()) + "; server log: " + vs::one_line(server.log()));
        }
        stop(server, !launcher().empty());
    }
    fs::remove_all(dir);

    // Every output written as one set, as vseeds-render writes them.
    vs::StagedFiles files;
    for (const auto& [path, image] : images) files.stage(path, vs::encode_image_file(image, path));
    if (!o.stats_path.empty()) files.stage(o.stats_path, (o.sequence_path.empty() ? stats[0] : stats).dump(2) + "\n");
    files.commit();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"vseeds_server_render: vseeds-render's command line, rendered by vseeds-server"};
    Options o;
    // vseeds-render's options, so the golden test's command line parses alike; those the server
    // cannot honour are refused by run().
    vs::add_render_options(app, o);
    CLI11_PARSE(app, argc, argv);
    try {
        return run(o);
    } catch (const std::exception& e) {
        std::cerr << "vseeds_server_render: error: " << vs::one_line(vs::error_message(e)) << "\n";
        return 1;
    }
}
