// Opacity edits and seed moves through the explorer's workers, local and over the loopback address, with each server's stage-by-stage timing.
#include "bench_remote.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include "bench_child.h"
#include "bench_display.h"
#include "bench_mpi.h"
#include "bench_timing.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/elapsed.h"
#include "ui/remote/remote_worker.h"
#include "ui/session/render_worker.h"

namespace vs::bench {
namespace {

using json = nlohmann::json;
using Clock = SteadyClock;

// One edit as the explorer saw it: submit to the finished update taken (polled every 0.2 ms,
// far finer than a UI frame, so the figure is the pipeline's, not the frame rate's).
struct Sample {
    double round_trip_ms = 0.0;  // the uploads into the texture left out (they are display_ms)
    double display_ms = 0.0;     // every update's dirty rectangle uploaded, as the explorer does
    RenderStats stats;
    ui::WorkerLink link;  // a remote worker's: its server's stages and this side's
};

Sample run_request(ui::Worker& worker, DisplayTimer& display, const Scene& scene, const VolumePtr& volume,
                   std::uint64_t version) {
    ui::RenderRequest r;
    r.scene = std::make_shared<const Scene>(scene);
    r.volume = volume;
    r.version = version;
    const auto start = Clock::now();
    worker.submit(std::move(r));
    const auto deadline = start + std::chrono::minutes(5);
    double display_ms = 0.0;
    while (Clock::now() < deadline) {
        std::optional<ui::RenderUpdate> u = worker.take();
        if (!u) {
            std::this_thread::sleep_for(std::chrono::microseconds(200));
            continue;
        }
        const double taken_ms = ms_since(start) - display_ms;
        if (u->image) display_ms += display.upload(*u->image, u->dirty);
        if (!u->finished || u->version != version) continue;
        if (!u->error.empty()) throw std::runtime_error("render " + std::to_string(version) + " failed: " + u->error);
        return {taken_ms, display_ms, u->stats, worker.link()};
    }
    const ui::WorkerLink link = worker.link();
    throw std::runtime_error("render " + std::to_string(version) + " did not finish within 5 minutes" +
                             (link.problem.empty() ? std::string() : ": " + link.problem));
}

// The scene and the two states each edit toggles between, so no edit is ever "unchanged".
struct Edits {
    Scene base, opacity_b, seed_b;
};

Edits bench_edits(const RemoteBenchOptions& o) {
    json scene = seed_scene_json(o.volume, o.image);
    const json opacity = {{0, 0}, {0.4, 0}, {0.6, 0.3}, {1, 0.6}};
    scene["opacity_map"] = {{"points", opacity}};
    json b = scene;
    // Every opacity scaled by 0.9, as vseeds-bench's recomposite_opacity does.
    for (json& p : b["opacity_map"]["points"]) p[1] = p[1].get<double>() * 0.9;
    json moved = scene;
    // The seed moved by a quarter of its radius, as vseeds-bench's overlay does.
    moved["matte"]["seeds"][0]["position"][0] = moved["matte"]["seeds"][0]["position"][0].get<double>() + 0.025 * o.volume;
    return {scene_from_json(scene), scene_from_json(b), scene_from_json(moved)};
}

struct EditRuns {
    std::vector<Sample> opacity, seed;
};

// Numbers of another path than the one measured would be of the wrong thing (as vseeds-bench's
// path measures, the run stops).
void expect_path(const Sample& s, RenderPath path, const std::string& what) {
    if (s.stats.path != path)
        throw PathMismatch(what + " took the " + to_string(s.stats.path) + " path, not " + to_string(path));
}

// The fill, one warm-up of each edit back and forth, then the counted edits, toggling.
EditRuns run_edits(ui::Worker& worker, DisplayTimer& display, const Edits& e, const VolumePtr& volume, int edits,
                   const std::string& who) {
    std::uint64_t version = 0;
    EditRuns out;
    const auto edit_and_wait = [&](const Scene& scene, const VolumePtr& v, std::uint64_t n) {
        return run_request(worker, display, scene, v, n);
    };
    edit_and_wait(e.base, volume, ++version);
    for (int i = 0; i < 2; ++i) edit_and_wait(i % 2 ? e.base : e.opacity_b, volume, ++version);
    for (int i = 0; i < edits; ++i) {
        out.opacity.push_back(edit_and_wait(i % 2 ? e.base : e.opacity_b, volume, ++version));
        expect_path(out.opacity.back(), RenderPath::recomposite, who + ": an opacity edit");
    }
    if (edits % 2) edit_and_wait(e.base, volume, ++version);  // back to the base's opacity, uncounted
    for (int i = 0; i < 2; ++i) edit_and_wait(i % 2 ? e.base : e.seed_b, volume, ++version);
    for (int i = 0; i < edits; ++i) {
        out.seed.push_back(edit_and_wait(i % 2 ? e.base : e.seed_b, volume, ++version));
        expect_path(out.seed.back(), RenderPath::overlay, who + ": a seed move");
    }
    return out;
}

// vseeds-server (under `mpirun -np ranks` when ranks > 1) on the scene file, on a free port.
class ServerChild {
public:
    ServerChild(const RemoteBenchOptions& o, const std::string& scene_file, int ranks) {
        const std::string stem = o.folder + "/remote_server_np" + std::to_string(ranks);
        out_ = stem + ".out";
        err_ = stem + ".log";
        std::vector<std::string> args;
        if (ranks > 1) args = {o.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(ranks)};
        for (const std::string& a : {o.server_exe, scene_file, std::string("--listen"), std::string("127.0.0.1:0")})
            args.push_back(a);
        pid_ = spawn_child(args, out_, err_);
        // The first line on stdout is "listening on HOST:PORT" once the volume is loaded.
        const auto deadline = Clock::now() + std::chrono::minutes(10);
        while (Clock::now() < deadline) {
            std::ifstream in(out_);
            std::string line;
            if (std::getline(in, line) && !in.eof()) {
                port_ = std::stoi(line.substr(line.rfind(':') + 1));
                return;
            }
            int status = 0;
            if (::waitpid(pid_, &status, WNOHANG) == pid_) {
                pid_ = -1;
                throw std::runtime_error("vseeds-server ended before it listened: " + last_line(err_));
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        throw std::runtime_error("vseeds-server did not listen within 10 minutes: " + last_line(err_));
    }
    ~ServerChild() {
        if (pid_ > 0) stop_child(pid_);
    }
    ServerChild(const ServerChild&) = delete;
    ServerChild& operator=(const ServerChild&) = delete;
    int port() const { return port_; }

private:
    std::string out_, err_;
    int pid_ = -1;
    int port_ = 0;
};

// The RemoteWorker the explorer would connect with, once welcomed.
void wait_for_welcome(const ui::RemoteWorker& worker) {
    const auto deadline = Clock::now() + std::chrono::minutes(1);
    while (Clock::now() < deadline) {
        const ui::WorkerLink link = worker.link();
        if (link.connected) return;
        if (!worker.connecting() && !link.problem.empty()) throw std::runtime_error(link.problem);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    throw std::runtime_error("no welcome from the server within a minute");
}

double median_of(const std::vector<Sample>& samples, double (*field)(const Sample&)) {
    std::vector<double> v;
    for (const Sample& s : samples) v.push_back(field(s));
    return summarize(v).median;
}

// The stages reported, in the order they happen; name and how to read each from a sample.
struct Stage {
    const char* name;
    double (*read)(const Sample&);
};
const Stage kStages[] = {
    {"round_trip_ms", [](const Sample& s) { return s.round_trip_ms; }},
    {"server_render_ms", [](const Sample& s) { return s.stats.ms; }},
    {"server_ms", [](const Sample& s) { return s.link.stages.server_ms; }},
    {"handout_ms", [](const Sample& s) { return s.link.stages.handout_ms; }},
    {"render_ms", [](const Sample& s) { return s.link.stages.render_ms; }},
    {"compositing_ms", [](const Sample& s) { return s.link.stages.compositing_ms; }},
    {"encoding_ms", [](const Sample& s) { return s.link.stages.encoding_ms; }},
    {"sending_ms", [](const Sample& s) { return s.link.stages.sending_ms; }},
    {"transfer_ms", [](const Sample& s) { return s.link.stages.transfer_ms; }},
    {"decoding_ms", [](const Sample& s) { return s.link.stages.decoding_ms; }},
    {"painting_ms", [](const Sample& s) { return s.link.stages.painting_ms; }},
    // The round trip outside every stage above: the scene's way to the server and its reading
    // and checking there, the done's way back, and the threads' wake-ups on both sides.
    {"elsewhere_ms",
     [](const Sample& s) {
         const ui::LinkStages& g = s.link.stages;
         return s.round_trip_ms - g.server_ms - g.transfer_ms - g.decoding_ms - g.painting_ms;
     }},
    {"display_ms", [](const Sample& s) { return s.display_ms; }},
    {"payload_bytes", [](const Sample& s) { return double(s.link.stages.payload_bytes); }},
    {"patches", [](const Sample& s) { return double(s.link.stages.patches); }},
};

json sample_json(const Sample& s) {
    json j = {{"path", to_string(s.stats.path)}};
    for (const Stage& st : kStages) j[st.name] = st.read(s);
    return j;
}

json medians_json(const std::vector<Sample>& samples) {
    json j = json::object();
    for (const Stage& st : kStages) j[st.name] = median_of(samples, st.read);
    return j;
}

std::string paths_of(const std::vector<Sample>& samples) {
    std::string paths;
    for (const Sample& s : samples) {
        const std::string p = to_string(s.stats.path);
        if (paths.find(p) == std::string::npos) paths += (paths.empty() ? "" : "/") + p;
    }
    return paths;
}

}  // namespace

std::string run_remote_bench(const RemoteBenchOptions& o) {
    namespace fs = std::filesystem;
    fs::create_directories(o.folder);
    const Edits edits = bench_edits(o);
    const std::string scene_file = fs::absolute(o.folder + "/remote_scene.vseeds.json").string();
    std::ofstream(scene_file) << scene_to_json(edits.base).dump(1);
    json report = {{"volume", o.volume}, {"image", o.image}, {"edits", o.edits}, {"load_average_start", load_average()}};
    std::vector<std::string> notes;

    std::printf("remote bench: Marschner-Lobb %d^3 at %d^2, %d opacity edits and %d seed moves per worker\n", o.volume,
                o.image, o.edits, o.edits);
    std::printf("local worker (no network)\n");
    std::fflush(stdout);
    DisplayTimer display;
    if (!display.available()) notes.push_back("display not measured: " + display.why_not());
    EditRuns local;
    {
        const VolumePtr volume = load_scene_volume(edits.base);
        ui::RenderWorker worker;
        local = run_edits(worker, display, edits, volume, o.edits, "the local worker");
    }
    struct Row {
        std::string server;
        EditRuns runs;
    };
    std::vector<Row> rows;
    for (const int ranks : o.ranks) {
        const std::string name = ranks > 1 ? "mpirun -np " + std::to_string(ranks) : "one process";
        if (ranks > 1 && !o.mpi_built) {
            notes.push_back(name + ": skipped, vseeds-server was built without MPI");
            continue;
        }
        std::printf("vseeds-server, %s\n", name.c_str());
        std::fflush(stdout);
        try {
            ServerChild server(o, scene_file, ranks);
            ui::RemoteWorker worker({"127.0.0.1", server.port(), ""});
            wait_for_welcome(worker);
            rows.push_back({name, run_edits(worker, display, edits, nullptr, o.edits, name)});
        } catch (const PathMismatch&) {
            throw;
        } catch (const std::exception& e) {
            notes.push_back(name + ": skipped, " + e.what());
            std::printf("  skipped: %s\n", e.what());
        }
    }

    if (rows.empty()) {
        std::string why;
        for (const std::string& n : notes) why += "; " + n;
        throw std::runtime_error("no server could be measured" + why);
    }
    std::ostringstream md;
    md << "| server | edit | path | round trip ms | local ms | network adds ms | server ms | hand-out | ranks' render | "
          "compositing | encoding | sending | transfer | decoding | painting | elsewhere | display | local display | "
          "KB sent | rectangles |\n"
          "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    json& out_rows = report["rows"] = json::array();
    for (const Row& row : rows) {
        for (const bool seed : {false, true}) {
            const std::vector<Sample>& remote = seed ? row.runs.seed : row.runs.opacity;
            const std::vector<Sample>& here = seed ? local.seed : local.opacity;
            const json m = medians_json(remote);
            const double local_ms = median_of(here, kStages[0].read);
            const double wire_ms = median_of(remote, [](const Sample& s) { return s.link.round_trip_ms; });
            json r = {{"server", row.server},
                      {"edit", seed ? "seed_move" : "opacity"},
                      {"paths", paths_of(remote)},
                      {"medians", m},
                      {"link_round_trip_ms", wire_ms},
                      {"local_round_trip_ms", local_ms},
                      {"local_render_ms", median_of(here, kStages[1].read)},
                      {"local_paths", paths_of(here)},
                      {"network_adds_ms", m["round_trip_ms"].get<double>() - local_ms},
                      {"samples", json::array()},
                      {"local_samples", json::array()}};
            for (const Sample& s : remote) r["samples"].push_back(sample_json(s));
            for (const Sample& s : here) r["local_samples"].push_back(sample_json(s));
            char line[512];
            std::snprintf(line, sizeof line,
                          "| %s | %s | %s | %.1f | %.1f | %+.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | "
                          "%.1f | %.1f | "
                          "%.0f | %.0f |\n",
                          row.server.c_str(), seed ? "seed move" : "opacity edit", r["paths"].get<std::string>().c_str(),
                          m["round_trip_ms"].get<double>(), local_ms, r["network_adds_ms"].get<double>(),
                          m["server_ms"].get<double>(), m["handout_ms"].get<double>(), m["render_ms"].get<double>(),
                          m["compositing_ms"].get<double>(), m["encoding_ms"].get<double>(),
                          m["sending_ms"].get<double>(), m["transfer_ms"].get<double>(),
                          m["decoding_ms"].get<double>(), m["painting_ms"].get<double>(), m["elsewhere_ms"].get<double>(),
                          m["display_ms"].get<double>(), median_of(here, [](const Sample& s) { return s.display_ms; }),
                          m["payload_bytes"].get<double>() / 1024.0, m["patches"].get<double>());
            md << line;
            out_rows.push_back(std::move(r));
        }
    }
    report["load_average_end"] = load_average();
    notes.push_back("medians of " + std::to_string(o.edits) + " edits each, after a fill and two warm-up edits; load "
                    "average " + report["load_average_start"].get<std::string>() + " at the start, " +
                    report["load_average_end"].get<std::string>() + " at the end");
    if (display.available())
        notes.push_back("display: every update's dirty rectangle uploaded into a float RGB texture (ui/image_texture) "
                        "of a hidden window's GL context, then glFinish; the round trips leave it out");
    report["notes"] = notes;
    md << "\n";
    for (const std::string& n : notes) md << "- " << n << "\n";
    std::ofstream(o.folder + "/remote.json") << report.dump(1);
    std::ofstream(o.folder + "/remote.md") << md.str();
    return md.str();
}

}  // namespace vs::bench
