// CSV and markdown for vseeds-bench: one table per question, ratios only between same-run numbers.
#include "bench_report.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace vs::bench {
namespace {

// The image size of the summary's first table: the size the speed budgets and the README speak of.
constexpr int kHeadlineSize = 512;

std::string fmt(const char* f, ...) {
    char buf[512];
    va_list args;
    va_start(args, f);
    std::vsnprintf(buf, sizeof buf, f, args);
    va_end(args);
    return buf;
}

// Which VTK timing corresponds to each of our measures ("" = VTK has no such operation).
std::string vtk_counterpart(const std::string& measure) {
    static const std::map<std::string, std::string> m = {
        {"cold", "first"}, {"fresh", "camera"}, {"drag_uncached", "camera"}, {"first_level", "camera"},
        {"recomposite_opacity", "opacity"}, {"recomposite_colour", "colour"},
        // VTK re-renders in full for a lighting edit too: its opacity re-render is that work.
        {"recomposite_lighting", "opacity"},
        // VTK re-renders every opacity edit in full; its re-render after the 0.9 scaling is the
        // nearest operation it has (a reveal makes its rays run deeper, so no faster for it).
        {"reveal", "opacity"}, {"reveal_after_idle", "opacity"}};
    const auto it = m.find(measure);
    return it == m.end() ? "" : it->second;
}

const VtkTimes* find_vtk(const BenchResults& r, const std::string& scene, int size) {
    for (const VtkTimes& v : r.vtk)
        if (v.scene == scene && v.size == size) return &v;
    return nullptr;
}

const VtkTimes::Op* vtk_op(const VtkTimes* v, const std::string& which) {
    if (!v || which.empty()) return nullptr;
    if (which == "first") return &v->first;
    if (which == "camera") return &v->camera;
    if (which == "opacity") return &v->opacity;
    return &v->colour;
}

std::ofstream open_out(const std::string& path) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write " + path);
    return out;
}

std::string mb(std::size_t bytes) { return fmt("%.1f", double(bytes) / (1024.0 * 1024.0)); }

std::string ert_text(double e) {
    if (e < 0) return "-";
    if (e == 0) return "0";
    return fmt("1/%.0f", 1.0 / e);
}

std::string paths_table(const BenchResults& r) {
    std::string s = "| scene | image | measure | path | ours wall ms | ours CPU ms | n | VTK op | VTK wall ms | VTK CPU ms | "
                    "wall ours/VTK | CPU ours/VTK | cache MB |\n"
                    "|---|---|---|---|---:|---:|---:|---|---:|---:|---:|---:|---:|\n";
    for (const PathRow& p : r.paths) {
        const std::string which = vtk_counterpart(p.measure);
        const VtkTimes::Op* v = vtk_op(find_vtk(r, p.scene, p.width), which);
        // first_level has no CPU time of its own (the level is part of one render call).
        const bool level = p.measure == "first_level";
        const std::string cpu = level ? "-" : fmt("%.1f", p.cpu.median);
        s += fmt("| %s | %d^2 | %s | %s | %.1f | %s | %d | %s | %s | %s | %s | %s | %s |\n", p.scene.c_str(), p.width,
                 p.measure.c_str(), to_string(p.path), p.ms.median, cpu.c_str(), p.ms.n, v ? which.c_str() : "-",
                 v ? fmt("%.1f", v->wall.median).c_str() : "-", v ? fmt("%.1f", v->cpu.median).c_str() : "-",
                 v ? fmt("%.2f", p.ms.median / v->wall.median).c_str() : "-",
                 v && !level ? fmt("%.2f", p.cpu.median / v->cpu.median).c_str() : "-", mb(p.cache_bytes).c_str());
    }
    return s;
}

// The speed budgets (core/README.md, Accuracy and budgets): 512^2, a 256^3 volume, step 0.5, shading on.
std::string budget_table(const BenchResults& r) {
    struct Budget { const char* measure; double ms; };
    const Budget budgets[] = {{"recomposite_opacity", 15}, {"recomposite_colour", 15}, {"overlay", 5},
                              {"fresh", 50}, {"first_level", 10}};
    std::string s = "| measure (marschner-lobb-256, 512^2, step 0.5) | budget ms | ours ms | standing |\n|---|---:|---:|---|\n";
    bool any = false;
    for (const Budget& b : budgets)
        for (const PathRow& p : r.paths)
            if (p.scene == "marschner-lobb-256" && p.width == 512 && p.measure == b.measure) {
                any = true;
                const double x = p.ms.median / b.ms;
                s += fmt("| %s | %.0f | %.1f | %s |\n", b.measure, b.ms, p.ms.median,
                         x <= 1 ? "met" : fmt("%.1fx over", x).c_str());
            }
    return any ? s : "(the budget case, marschner-lobb-256 at 512^2, was not part of this run)\n";
}

// The few numbers a reader asks first, one row per scene at one image size: our wall ms with the
// CPU ratio ours/VTK of the same run. A seed move is set against VTK's camera re-render, since
// VTK has no overlay and re-renders everything for it.
std::string headline_table(const BenchResults& r, int size) {
    struct Column { const char* measure; const char* title; };
    const Column columns[] = {{"fresh", "fill after a camera move"}, {"drag_uncached", "camera move, cache off (drags)"},
                              {"first_level", "first progressive level"}, {"recomposite_opacity", "opacity edit"},
                              {"reveal", "reveal"}, {"reveal_after_idle", "reveal after idle"},
                              {"overlay", "seed move"}};
    std::string s = "| scene |";
    for (const Column& c : columns) s += std::string(" ") + c.title + " |";
    s += " VTK after a camera move | VTK after an opacity edit | cache MB after the fill |\n|---|";
    for (std::size_t i = 0; i < std::size(columns) + 3; ++i) s += "---:|";
    s += "\n";
    std::vector<std::string> scenes;
    for (const PathRow& p : r.paths)
        if (p.width == size && std::find(scenes.begin(), scenes.end(), p.scene) == scenes.end()) scenes.push_back(p.scene);
    for (const std::string& scene : scenes) {
        const VtkTimes* v = find_vtk(r, scene, size);
        s += "| " + scene + " |";
        double cache = 0.0;
        for (const Column& c : columns) {
            const PathRow* row = nullptr;
            for (const PathRow& p : r.paths)
                if (p.scene == scene && p.width == size && p.measure == c.measure) row = &p;
            if (!row) {
                s += " - |";
                continue;
            }
            if (row->measure == std::string("fresh")) cache = double(row->cache_bytes) / (1024.0 * 1024.0);
            std::string which = vtk_counterpart(row->measure);
            if (row->measure == std::string("overlay")) which = "camera";
            const VtkTimes::Op* op = vtk_op(v, which);
            const bool level = row->measure == std::string("first_level");
            const double ratio = !op ? 0.0 : level ? row->ms.median / op->wall.median : row->cpu.median / op->cpu.median;
            // Two significant digits for the small ratios (a seed move's is about 0.02).
            s += fmt(" %.1f", row->ms.median) + (op ? fmt(ratio < 0.1 ? " (%.3f)" : " (%.2f)", ratio) : std::string()) + " |";
        }
        s += v ? fmt(" %.1f | %.1f |", v->camera.wall.median, v->opacity.wall.median) : std::string(" - | - |");
        s += fmt(" %.1f |\n", cache);
    }
    return scenes.empty() ? fmt("(no path was measured at %d^2 in this run)\n", size) : s;
}

std::string memory_table(const BenchResults& r) {
    std::string s =
        "| scene | voxels | values B/voxel | cells B/voxel | skip grid B/voxel | preview level B/voxel | total B/voxel | "
        "total MB |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const MemoryRow& m : r.memory)
        s += fmt("| %s | %zu | %.2f | %.2f | %.3f | %.2f | %.2f | %s |\n", m.scene.c_str(), m.voxels,
                 m.per_voxel(m.values), m.per_voxel(m.cells), m.per_voxel(m.skip), m.per_voxel(m.preview),
                 m.per_voxel(m.total()),
                 mb(m.total()).c_str());
    return s;
}

std::string big_table(const BenchResults& r) {
    std::string s = "| volume | file GB | image | cache | open + render s | peak RSS GB | peak RSS B/voxel | result |\n"
                    "|---|---:|---:|---|---:|---:|---:|---|\n";
    for (const BigVolumeRow& b : r.big)
        s += fmt("| head %dx%dx%d uint16 | %.2f | %d^2 | %s | %.1f | %.2f | %.2f | %s |\n", b.size.x, b.size.y, b.size.z,
                 b.file_gb, b.image, b.cache ? "on" : "off", b.wall_s, b.peak_rss_gb, b.bytes_per_voxel,
                 b.exit_code == 0 ? "ok" : ("exit " + std::to_string(b.exit_code) + ": " + b.error).c_str());
    return s;
}

std::string sweep_table(const BenchResults& r) {
    std::string s = "| scene | renderer | path | image | step | bits | gradient | ert | wall ms | CPU ms | RMSE | max abs | Pareto |\n"
                    "|---|---|---|---|---:|---:|---|---:|---:|---:|---:|---:|:-:|\n";
    for (const SweepRow& w : r.sweep)
        s += fmt("| %s | %s | %s | %d^2 | %g | %s | %s | %s | %.1f | %.1f | %.5f | %.4f | %s |\n", w.scene.c_str(),
                 w.renderer.c_str(), to_string(w.path), w.size, w.step, w.bits ? fmt("%d", w.bits).c_str() : "-",
                 w.gradient.c_str(), ert_text(w.ert).c_str(), w.ms.median, w.cpu.median, w.rmse, w.max_abs,
                 w.pareto ? "*" : "");
    return s;
}

}  // namespace

void write_paths_csv(const BenchResults& r, const std::string& path) {
    std::ofstream out = open_out(path);
    out << "scene,width,height,measure,path,median_ms,min_ms,max_ms,runs,median_cpu_ms,cache_bytes,pixels_recomputed,"
           "samples_fresh,vtk_op,vtk_median_ms,vtk_median_cpu_ms,vtk_runs,wall_ratio_ours_over_vtk,cpu_ratio_ours_over_vtk\n";
    for (const PathRow& p : r.paths) {
        const std::string which = vtk_counterpart(p.measure);
        const VtkTimes::Op* v = vtk_op(find_vtk(r, p.scene, p.width), which);
        out << fmt("%s,%d,%d,%s,%s,%.3f,%.3f,%.3f,%d,%.3f,%zu,%llu,%llu,", p.scene.c_str(), p.width, p.height,
                   p.measure.c_str(), to_string(p.path), p.ms.median, p.ms.min, p.ms.max, p.ms.n, p.cpu.median,
                   p.cache_bytes, static_cast<unsigned long long>(p.pixels),
                   static_cast<unsigned long long>(p.samples))
            << (v ? fmt("%s,%.3f,%.3f,%d,%.4f,%.4f", which.c_str(), v->wall.median, v->cpu.median, v->wall.n,
                        p.ms.median / v->wall.median, p.cpu.median / v->cpu.median)
                  : ",,,,,")
            << "\n";
    }
}

void write_sweep_csv(const BenchResults& r, const std::string& path) {
    std::ofstream out = open_out(path);
    out << "scene,renderer,path,size,step,value_bits,gradient,ert,median_ms,min_ms,max_ms,runs,median_cpu_ms,rmse,"
           "max_abs,error_against,pareto\n";
    for (const SweepRow& w : r.sweep)
        out << fmt("%s,%s,%s,%d,%g,%d,%s,%g,%.3f,%.3f,%.3f,%d,%.3f,%.6g,%.6g,%s,%d\n", w.scene.c_str(),
                   w.renderer.c_str(), to_string(w.path), w.size, w.step, w.bits, w.gradient.c_str(), w.ert, w.ms.median,
                   w.ms.min, w.ms.max, w.ms.n, w.cpu.median, w.rmse, w.max_abs, w.error_against.c_str(),
                   w.pareto ? 1 : 0);
}

std::vector<SweepRow> read_sweep_csv(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string line;
    std::getline(in, line);  // the header write_sweep_csv writes
    std::vector<SweepRow> rows;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::vector<std::string> f;
        std::stringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');) f.push_back(cell);
        if (f.size() != 17) throw std::runtime_error(path + ": a row without the 17 columns of time_vs_error.csv");
        SweepRow w;
        w.scene = f[0];
        w.renderer = f[1];
        const auto rp = parse_render_path(f[2]);
        if (!rp) throw std::runtime_error(path + ": unknown path \"" + f[2] + "\"");
        w.path = *rp;
        w.size = std::stoi(f[3]);
        w.step = std::stod(f[4]);
        w.bits = std::stoi(f[5]);
        w.gradient = f[6];
        w.ert = std::stod(f[7]);
        w.ms = {std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), std::stoi(f[11])};
        w.cpu.median = std::stod(f[12]);
        w.rmse = std::stod(f[13]);
        w.max_abs = std::stod(f[14]);
        w.error_against = f[15];
        w.pareto = f[16] == "1";
        rows.push_back(w);
    }
    return rows;
}

std::string summary_markdown(const BenchResults& r, const std::vector<std::string>& plots) {
    std::string s = "# vseeds-bench results (" + r.mode + " run)\n\n";
    for (const std::string& n : r.notes) s += "- " + n + "\n";
    if (!r.vtk_version.empty()) s += "- VTK " + r.vtk_version + ", vtkFixedPointVolumeRayCastMapper, 2 threads\n";
    s += fmt("- run took %.1f s\n\n", r.total_seconds);
    const int headline = kHeadlineSize;
    s += fmt("## Ours against VTK at %d^2\n\n", headline) +
         "Our wall ms, median, with in brackets the CPU time ours over VTK's in the same run (for the first level, "
         "which has no CPU time of its own, the wall time over VTK's camera re-render). VTK has no matte and no "
         "overlay: the seed move is set against its camera re-render, the reveal against its opacity re-render. "
         "The full table is below.\n\n" +
         headline_table(r, headline) + "\n";
    s += "## Interactive paths: ours against VTK (same run)\n\n"
         "Wall time of one `vs::render` call, median over the counted runs (a warm-up excluded); the path column "
         "is the one the renderer reported and the harness asserted. `first_level` is `RenderStats.levels[0].ms` "
         "of a progressive fresh render. CPU is the process CPU time (all threads) of the same calls: other "
         "engineers' builds share this machine, so wall times carry their load while CPU times say how much work "
         "a render was. VTK's times are `vtkRenderWindow::Render()` medians (wall and CPU); VTK has no overlay, and "
         "its `camera` re-render is set beside both our fresh render and our first level.\n\n";
    s += paths_table(r);
    s += "\n## Speed budgets\n\n" + budget_table(r);
    s += "\n## Resident memory besides the sample cache\n\n"
         "Bytes of what a render keeps per volume, counted from the objects themselves: the Volume's voxels "
         "at their own width, the compact value and gradient cells the kernels sample, "
         "the skip grid's block ranges, and the progressive preview's half-resolution level (its voxels, cells and "
         "block ranges; volumes of 2^21 to 2^28 voxels). The sample cache is the `cache MB` column above.\n\n" +
         memory_table(r);
    if (!r.big.empty())
        s += "\n## Big volumes\n\n"
             "The head phantom written as a uint16 raw file (`vseeds-phantom`), then opened and rendered by "
             "`vseeds-render --volume FILE` in a child process: its wall time from start to exit (open, build, one "
             "render, write the PNG) and its peak resident set from `wait4` (which counts the file's mapped pages "
             "it touched). The file is written once and reused.\n\n" +
             big_table(r);
    if (!r.sweep.empty()) {
        s += "\n## Time against error\n\n"
             "Our error is against the reference mode (double precision, 1/16-voxel steps) of the same gradient "
             "method; VTK's is against VTK at a 10x finer step. RMSE and max abs are over all channels in [0,1] "
             "(VTK's from its 8-bit window). `*` marks the Pareto front (time vs RMSE) within each "
             "scene/renderer/path. The fresh path runs with `render.cache=false`, so `value_bits` does not apply "
             "to it; the re-composite path is timed after an opacity edit.\n\n";
        s += sweep_table(r);
        for (const std::string& p : plots) s += "\n![" + p + "](" + p + ")\n";
    }
    return s;
}

}  // namespace vs::bench
