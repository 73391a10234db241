// vseeds-bench: times every interactive path, sweeps time against error, and runs VTK beside us.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include <CLI/CLI.hpp>
#include <tbb/info.h>

#include "core/scene/scene_fields.h"
#include "core/util/allocator_policy.h"
#include "bench_big.h"
#include "bench_mpi.h"
#include "bench_plan.h"
#include "bench_plot.h"
#include "bench_remote.h"
#include "bench_report.h"
#include "bench_vtk.h"

namespace fs = std::filesystem;
using namespace vs::bench;

namespace {

// When the run started, so a reader can tell a current table from an old one.
std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
    return buf;
}

// The commit measured, and whether the working tree differed from it (others edit it live).
std::string source_revision() {
    const std::string cmd = "git -C '" VSEEDS_SOURCE_DIR "' describe --always --dirty 2>/dev/null";
    std::string rev;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[128];
        while (std::fgets(buf, sizeof buf, p)) rev += buf;
        pclose(p);
    }
    while (!rev.empty() && (rev.back() == '\n' || rev.back() == ' ')) rev.pop_back();
    return rev.empty() ? "unknown" : rev;
}

std::optional<BenchScene> build_scene(const SceneSpec& spec, std::vector<std::string>& notes) {
    if (spec.phantom.empty()) {
        std::string why;
        auto b = load_file_scene(spec.name, spec.path, why);
        if (!b) {
            notes.push_back("skipped " + spec.name + " (" + spec.path + "): " + why);
            std::printf("skipping %s: %s\n", spec.name.c_str(), why.c_str());
        }
        return b;
    }
    return make_phantom_scene(spec.name, spec.phantom, spec.size);
}

VtkTimes vtk_times(const std::string& scene, int size, const nlohmann::json& t) {
    auto s = [&](const std::string& k) {
        return VtkTimes::Op{summarize(t.at(k).get<std::vector<double>>()),
                            summarize(t.at(k + "_cpu").get<std::vector<double>>())};
    };
    return {scene, size, s("first"), s("opacity"), s("colour"), s("camera")};
}

void add_vtk_convergence(BenchResults& r, const std::string& scene, int size, const nlohmann::json& rows) {
    for (const auto& row : rows) {
        SweepRow w{scene, "vtk", vs::RenderPath::fresh, size, row.at("step").get<double>(), 0, "vtk", -1.0,
                   summarize(row.at("ms").get<std::vector<double>>()),
                   summarize(row.at("cpu_ms").get<std::vector<double>>()), row.at("rmse").get<double>(),
                   row.at("max_abs").get<double>(), "VTK at a 10x finer step"};
        r.sweep.push_back(w);
    }
}

void run_scene(const Plan& plan, const BenchScene& b, VtkRunner* vtk, BenchResults& r) {
    r.memory.push_back(measure_memory(b));
    const MemoryRow& m = r.memory.back();
    std::printf("%s: %.2f bytes per voxel resident besides the sample cache\n", b.name.c_str(), m.per_voxel(m.total()));
    for (const int size : plan.sizes) {
        std::printf("%s at %dx%d: interactive paths\n", b.name.c_str(), size, size);
        std::fflush(stdout);
        for (const PathRow& row : measure_paths(b, size, plan.repeats, plan.measures)) {
            // CPU ns per composited sample: the re-composite's and overlay's cost model.
            const double ns = row.visited > 0 ? row.cpu.median * 1e6 / double(row.visited) : 0.0;
            std::printf("  %-20s %-11s %9.1f ms  %9.1f ms CPU  %6.2f ns CPU/visited sample  (n=%d)\n",
                        row.measure.c_str(), to_string(row.path), row.ms.median, row.cpu.median, ns, row.ms.n);
            r.paths.push_back(row);
        }
    }
    const bool swept = std::find(plan.sweep_scenes.begin(), plan.sweep_scenes.end(), b.name) != plan.sweep_scenes.end();
    if (swept) {
        std::printf("%s: time against error at %dx%d\n", b.name.c_str(), plan.sweep_size, plan.sweep_size);
        for (const SweepRow& w : run_sweep(b, plan.sweep_size, plan.grid, plan.repeats)) r.sweep.push_back(w);
    }
    if (!vtk) return;
    try {
        std::printf("%s: VTK timings\n", b.name.c_str());
        std::fflush(stdout);
        const nlohmann::json t = vtk->timings(b, plan.sizes, plan.vtk_repeats);
        for (const int size : plan.sizes) r.vtk.push_back(vtk_times(b.name, size, t.at("timing").at(std::to_string(size))));
        r.vtk_version = t.value("vtk_version", "");
        if (swept) {
            std::printf("%s: VTK convergence\n", b.name.c_str());
            std::fflush(stdout);
            const nlohmann::json c = vtk->convergence(b, plan.sweep_size, plan.grid.steps, 10.0, plan.vtk_repeats);
            add_vtk_convergence(r, b.name, plan.sweep_size, c.at("convergence"));
        }
    } catch (const std::exception& e) {
        r.notes.push_back("VTK comparison for " + b.name + " failed: " + e.what());
        std::printf("VTK comparison for %s failed: %s\n", b.name.c_str(), e.what());
    }
}

void write_outputs(BenchResults& r, const std::string& out, const std::string& assets) {
    fs::create_directories(out);
    mark_pareto(r.sweep);
    std::string why;
    const std::vector<std::string> plots = plot_sweep(r, out, why);
    if (!why.empty()) r.notes.push_back(why);
    write_paths_csv(r, out + "/paths.csv");
    write_sweep_csv(r, out + "/time_vs_error.csv");
    const std::string md = summary_markdown(r, plots);
    std::ofstream(out + "/summary.md") << md;
    std::printf("\n%s", md.c_str());
    if (assets.empty()) return;
    fs::create_directories(assets);
    for (const std::string f : {"paths.csv", "time_vs_error.csv", "summary.md"})
        fs::copy_file(out + "/" + f, assets + "/" + f, fs::copy_options::overwrite_existing);
    for (const std::string& p : plots) fs::copy_file(out + "/" + p, assets + "/" + p, fs::copy_options::overwrite_existing);
    std::printf("\nwrote %s and %s\n", out.c_str(), assets.c_str());
}

// Draws the plots of an earlier run's sweep again (after a change to the plot code).
int replot_sweep(const std::string& csv, const std::string& out, const std::string& assets) {
    try {
        BenchResults r;
        r.sweep = read_sweep_csv(csv);
        fs::create_directories(out);
        std::string why;
        const std::vector<std::string> plots = plot_sweep(r, out, why);
        if (!why.empty()) throw std::runtime_error(why);
        for (const std::string& p : plots) {
            if (!assets.empty()) fs::copy_file(out + "/" + p, assets + "/" + p, fs::copy_options::overwrite_existing);
            std::printf("wrote %s/%s\n", assets.empty() ? out.c_str() : assets.c_str(), p.c_str());
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "vseeds-bench: %s\n", e.what());
        return 1;
    }
}

// An option taking one of a scene enum's names, as scene files spell them.
template <class E>
void add_enum_option(CLI::App& app, const std::string& flag, std::string& name, const std::string& help) {
    std::vector<std::string> names;
    for (const auto& [n, value] : vs::enum_names(E{})) names.emplace_back(n);
    app.add_option(flag, name, help)->check(CLI::IsMember(names));
}

// The enum value of a name add_enum_option accepted.
template <class E>
E enum_named(const std::string& name) {
    for (const auto& [n, value] : vs::enum_names(E{}))
        if (name == n) return value;
    throw std::invalid_argument("no such name: " + name);
}

}  // namespace

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
    CLI::App app{"vseeds-bench: time the renderer's paths, sweep time against error, compare with VTK"};
    bool quick = false, smoke = false, no_vtk = false, no_assets = false;
    std::string out = "bench-out", assets, cthead = VSEEDS_SHARED_DATA "/cthead/CThead.nhdr";
    std::string python = "/usr/bin/python3";
    std::vector<int> sizes;
    std::vector<std::string> only, sweep_only;
    int big = -1;
    std::string big_folder;
    std::vector<int> mpi_ranks;
    vs::bench::MpiBenchOptions mpi;
    app.add_flag("--quick", quick, "a small subset that finishes in under two minutes");
    app.add_flag("--smoke", smoke, "with --quick: a tiny run (< 20 s) that checks the harness, no VTK");
    app.add_option("--out", out, "folder for CSVs, plots and summary.md");
    app.add_option("--assets", assets, "also copy the results here (default for a full run: assets/bench/)");
    app.add_flag("--no-assets", no_assets, "do not copy the results into assets/");
    app.add_flag("--no-vtk", no_vtk, "skip the VTK comparison");
    app.add_option("--cthead", cthead, "the CT head volume (skipped if it does not load)");
    app.add_option("--python", python, "the Python that has VTK (python3-vtk9)");
    app.add_option("--sizes", sizes, "image sizes instead of the mode's");
    app.add_option("--scenes", only, "only these scenes (names as printed)");
    app.add_option("--sweep-scenes", sweep_only, "sweep time against error on these scenes instead of the mode's");
    app.add_option("--big", big, "edge of the big uint16 volume case, e.g. 1024 (0: skip; the full run's default is 1024)");
    app.add_option("--mpi", mpi_ranks, "only the data-parallel case: vseeds-render under mpirun at these rank counts "
                                       "(e.g. 1 2 3 4), into OUT/mpi.md and OUT/mpi.csv")->expected(1, 64);
    app.add_option("--mpi-volume", mpi.volume, "with --mpi: the Marschner-Lobb phantom's edge")->capture_default_str();
    app.add_option("--mpi-file", mpi.volume_file, "with --mpi: render this volume file instead of the phantom");
    app.add_option("--mpi-image", mpi.image, "with --mpi: image width and height")->capture_default_str();
    app.add_option("--mpi-repeats", mpi.repeats, "with --mpi: runs per rank count (medians)")->capture_default_str();
    app.add_option("--big-folder", big_folder, "where the big volume's raw file is written and reused (default: OUT/big)");
    std::string storage_name = "auto";
    add_enum_option<vs::GradientStorage>(
        app, "--gradient-storage", storage_name,
        "sampling.gradient_storage for every scene: compare cells with on_the_fly (default auto)");
    bool preintegrated = false;
    app.add_flag("--preintegrated", preintegrated, "sampling.preintegrated on for every scene's path measures");
    bool depth_cue = false;
    app.add_flag("--depth-cue", depth_cue,
                 "lighting.depth_cue on for every scene's path measures (a new scene's default; VTK has none)");
    std::vector<std::string> measures;
    app.add_option("--measures", measures, "only these path measures (fresh always runs: it fills the cache)");
    bool remote = false;
    vs::bench::RemoteBenchOptions remote_options;
    app.add_flag("--remote", remote, "only the explorer over the network: opacity edits and seed moves through "
                                     "vseeds-server on the loopback address, stage by stage, into OUT/remote.md and "
                                     "OUT/remote.json");
    app.add_option("--remote-ranks", remote_options.ranks, "with --remote: the servers, 1 for one process, N > 1 "
                                                           "under mpirun -np N")->capture_default_str();
    app.add_option("--remote-volume", remote_options.volume, "with --remote: the Marschner-Lobb phantom's edge")->capture_default_str();
    app.add_option("--remote-image", remote_options.image, "with --remote: image width and height")->capture_default_str();
    app.add_option("--remote-edits", remote_options.edits, "with --remote: counted edits of each kind (medians)")->capture_default_str();
    std::string replot;
    app.add_option("--replot", replot, "only draw the time-against-error plots again from this time_vs_error.csv, into "
                                       "--out (and --assets if given)");
    CLI11_PARSE(app, argc, argv);
    if (!replot.empty()) return replot_sweep(replot, out, assets);
    if (!mpi_ranks.empty()) {
        mpi.render_exe = VSEEDS_RENDER_EXE;
        mpi.folder = out;
        mpi.ranks = mpi_ranks;
        try {
            vs::bench::run_mpi_bench(mpi);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "vseeds-bench: %s\n", e.what());
            return 1;
        }
        return 0;
    }
    if (remote) {
        remote_options.server_exe = VSEEDS_SERVER_EXE;
        remote_options.mpi_built = VSEEDS_SERVER_MPI;
        remote_options.folder = out;
        try {
            std::printf("\n%s", vs::bench::run_remote_bench(remote_options).c_str());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "vseeds-bench: %s\n", e.what());
            return 1;
        }
        return 0;
    }
    const auto storage = enum_named<vs::GradientStorage>(storage_name);

    const auto start = std::chrono::steady_clock::now();
    const std::string mode = smoke ? "smoke" : quick ? "quick" : "full";
    Plan plan = make_plan(mode, cthead);
    if (!sizes.empty()) plan.sizes = sizes;
    if (!sweep_only.empty()) plan.sweep_scenes = sweep_only;
    if (big >= 0) plan.big = big;
    plan.measures = measures;
    if (!only.empty())
        std::erase_if(plan.scenes, [&](const SceneSpec& s) { return std::find(only.begin(), only.end(), s.name) == only.end(); });
    if (assets.empty() && mode == "full" && !no_assets) assets = VSEEDS_SOURCE_DIR "/assets/bench";
    if (no_assets) assets.clear();

    BenchResults r;
    r.mode = mode;
    r.notes.push_back("machine: " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, oneTBB " +
                      std::to_string(tbb::info::default_concurrency()) + " threads; load average at start " + load_average());
    r.notes.push_back("date: " + utc_now());
    r.notes.push_back("source: " + source_revision() + " (as built; \"dirty\" means uncommitted edits in the tree)");
    r.notes.push_back("scenes: step 0.5 voxel, 16-bit cache, central gradients, shading on (ka 0.1, kd 0.7, ks 0.2, "
                      "m 10, headlight), depth cue " + std::string(depth_cue ? "on (VTK has none)" : "off") + ", linear opacity, matte on with one seed; repeats: " +
                      std::to_string(plan.repeats.warmup) + " warm-up, then " + std::to_string(plan.repeats.min_runs) +
                      ".." + std::to_string(plan.repeats.max_runs) + " counted; gradient storage " + storage_name);

    std::optional<VtkRunner> vtk;
    if (plan.vtk && !no_vtk) {
        fs::create_directories(out);
        vtk.emplace(VtkOptions{python, VSEEDS_BENCH_DIR "/vtk_reference.py", out + "/vtk", 2});
        std::string why;
        if (!vtk->available(why)) {
            r.notes.push_back("VTK comparison skipped: " + why);
            std::printf("VTK comparison skipped: %s\n", why.c_str());
            vtk.reset();
        }
    } else {
        r.notes.push_back("VTK comparison not run in this mode");
    }

    try {
        for (const SceneSpec& spec : plan.scenes)
            if (auto b = build_scene(spec, r.notes)) {
                b->scene.sampling.gradient_storage = storage;
                if (preintegrated) b->scene.sampling.preintegrated = true;
                if (depth_cue) b->scene.lighting.depth_cue = true;
                run_scene(plan, *b, vtk ? &*vtk : nullptr, r);
            }
    } catch (const PathMismatch& e) {
        std::fprintf(stderr, "vseeds-bench: %s\n", e.what());
        return 1;
    }
    if (plan.big > 0) {
        std::printf("big volume %d^3 at %d^2\n", plan.big, plan.big_image);
        std::fflush(stdout);
        try {
            r.big = run_big_volume(VSEEDS_RENDER_EXE, big_folder.empty() ? out + "/big" : big_folder, glm::ivec3(plan.big), plan.big_image);
        } catch (const std::exception& e) {
            r.notes.push_back(std::string("big-volume case failed: ") + e.what());
            std::printf("big-volume case failed: %s\n", e.what());
        }
    }
    r.notes.push_back("load average at end " + load_average());
    r.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_outputs(r, out, assets);
    return 0;
}
