// Data-parallel runs timed through vseeds-render's stats: one scene and its edits at every rank count.
#include "bench_mpi.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bench_child.h"

namespace vs::bench {
namespace {

using json = nlohmann::json;

const char* const kStepNames[] = {"fill (cold)", "recomposite_opacity", "recomposite_colour", "overlay_seed_move",
                                  "fill (camera move)"};

json bench_scene(const MpiBenchOptions& o) {
    json scene = seed_scene_json(o.volume, o.image, o.volume_file);
    scene["render"] = {{"progressive", false}};
    return scene;
}

json bench_sequence(const MpiBenchOptions& o) {
    const double c = 0.5 * (o.volume - 1);
    return json::array(
        {{{"set", {{"opacity_map.points", {{0, 0}, {0.4, 0}, {0.6, 0.3}, {1, 0.6}}}}}},
         {{"set", {{"colour_map.keys", {{0, 0.2, 0.3, 0.9}, {0.5, 0.9, 0.9, 0.9}, {1, 0.9, 0.4, 0.2}}}}}},
         {{"set", {{"matte.seeds", {{{"position", {c + 0.05 * o.volume, c, c}}, {"radius", 0.1 * o.volume}}}}}}},
         {{"set", {{"camera.eye_dir", {0.3, -1, 0.2}}}}}});
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// What one step of one run measured.
struct StepSample {
    double wall_ms = 0, slowest_ms = 0, fastest_ms = 0, bytes_sent = 0, samples_max = 0, samples_min = 0, rss_max_gb = 0;
    std::string paths;
};

std::vector<StepSample> read_stats(const std::string& file) {
    std::ifstream in(file);
    const json stats = json::parse(in);
    std::vector<StepSample> out;
    for (const json& render : stats) {
        StepSample s;
        s.wall_ms = render.at("ms").get<double>();
        if (!render.contains("per_rank")) {
            s.slowest_ms = s.fastest_ms = s.wall_ms;
            s.samples_max = s.samples_min = render.at("samples").get<double>();
            s.paths = render.at("path").get<std::string>();
        } else {
            s.fastest_ms = 1e300;
            s.samples_min = 1e300;
            for (const json& r : render.at("per_rank")) {
                const double ms = r.at("ms").get<double>(), n = r.at("samples").get<double>();
                s.slowest_ms = std::max(s.slowest_ms, ms);
                s.fastest_ms = std::min(s.fastest_ms, ms);
                s.samples_max = std::max(s.samples_max, n);
                s.samples_min = std::min(s.samples_min, n);
                s.bytes_sent += r.at("bytes_sent").get<double>();
                s.rss_max_gb = std::max(s.rss_max_gb, r.at("peak_rss_bytes").get<double>() / 1e9);
                const std::string p = r.at("path").get<std::string>();
                if (s.paths.find(p) == std::string::npos) s.paths += (s.paths.empty() ? "" : "/") + p;
            }
        }
        out.push_back(s);
    }
    return out;
}

}  // namespace

json seed_scene_json(int volume, int image, const std::string& volume_file) {
    const double c = 0.5 * (volume - 1);
    json v = volume_file.empty() ? json{{"phantom", "marschner-lobb"}, {"size", {volume, volume, volume}}}
                                 : json{{"path", volume_file}};
    return {{"format", "vseeds-scene"},
            {"version", 1},
            {"volume", v},
            {"image", {{"width", image}, {"height", image}}},
            {"sampling", {{"step", 0.5}}},
            {"matte", {{"enabled", true}, {"seeds", {{{"position", {c, c, c}}, {"radius", 0.1 * volume}}}}}}};
}

std::string run_mpi_bench(const MpiBenchOptions& o) {
    namespace fs = std::filesystem;
    fs::create_directories(o.folder);
    const std::string scene = o.folder + "/mpi_scene.vseeds.json", sequence = o.folder + "/mpi_sequence.json";
    std::ofstream(scene) << bench_scene(o).dump(1);
    std::ofstream(sequence) << bench_sequence(o).dump(1);
    std::ostringstream md, csv;
    csv << "ranks,step,paths,wall_ms,slowest_rank_ms,fastest_rank_ms,compositing_ms,bytes_sent,samples_per_rank_max,"
           "samples_per_rank_min,peak_rss_gb_max\n";
    md << "| ranks | step | paths | wall ms | slowest rank ms | fastest rank ms | compositing ms | bytes sent | "
          "samples per rank (max / min) | peak RSS per rank, GB |\n|---|---|---|---:|---:|---:|---:|---:|---|---:|\n";
    // 0 stands for the plain program, without mpirun.
    std::vector<int> counts{0};
    counts.insert(counts.end(), o.ranks.begin(), o.ranks.end());
    for (const int n : counts) {
        std::vector<std::vector<StepSample>> runs;
        for (int rep = 0; rep < o.repeats; ++rep) {
            const std::string stats = o.folder + "/mpi_stats_" + std::to_string(n) + ".json";
            std::vector<std::string> args;
            if (n > 0) args = {o.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", std::to_string(n)};
            for (const std::string& a : {o.render_exe, scene, std::string("--sequence"), sequence, std::string("--stats"),
                                         stats, std::string("-o"), o.folder + "/mpi_" + std::to_string(n) + ".png"})
                args.push_back(a);
            double wall_s = 0, rss = 0;
            const std::string err = stats + ".stderr";
            if (const int code = run_child(args, err, wall_s, rss); code != 0)
                throw std::runtime_error("vseeds-render at " + std::to_string(n) + " ranks exited " + std::to_string(code) +
                                         ": " + last_line(err));
            runs.push_back(read_stats(stats));
        }
        for (std::size_t step = 0; step < runs[0].size() && step < std::size(kStepNames); ++step) {
            auto med = [&](double StepSample::*field) {
                std::vector<double> v;
                for (const auto& run : runs) v.push_back(run[step].*field);
                return median(v);
            };
            const StepSample& any = runs[0][step];
            const double wall = med(&StepSample::wall_ms), slowest = med(&StepSample::slowest_ms);
            const std::string ranks = n == 0 ? "1 (no MPI)" : std::to_string(n);
            char row[512];
            std::snprintf(row, sizeof row, "| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.0f | %.3g / %.3g | %.2f |\n",
                          ranks.c_str(), kStepNames[step], any.paths.c_str(), wall, slowest, med(&StepSample::fastest_ms),
                          n == 0 ? 0.0 : std::max(0.0, wall - slowest), med(&StepSample::bytes_sent),
                          med(&StepSample::samples_max), med(&StepSample::samples_min), med(&StepSample::rss_max_gb));
            md << row;
            csv << ranks << "," << kStepNames[step] << "," << any.paths << "," << wall << "," << slowest << ","
                << med(&StepSample::fastest_ms) << "," << (n == 0 ? 0.0 : std::max(0.0, wall - slowest)) << ","
                << med(&StepSample::bytes_sent) << "," << med(&StepSample::samples_max) << ","
                << med(&StepSample::samples_min) << "," << med(&StepSample::rss_max_gb) << "\n";
            std::printf("%s", row);
            std::fflush(stdout);
        }
    }
    std::ofstream(o.folder + "/mpi.csv") << csv.str();
    std::ofstream(o.folder + "/mpi.md") << md.str();
    return md.str();
}

}  // namespace vs::bench
