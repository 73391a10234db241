// Writes one data file per series and a gnuplot script per scene, then runs gnuplot.
#include "bench_plot.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>

namespace vs::bench {
namespace {

std::string label(const SweepRow& w) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "s%g%s%s%s", w.step, w.bits ? (" b" + std::to_string(w.bits)).c_str() : "",
                  w.gradient == "sobel" ? " sobel" : "",
                  w.ert > 0 ? (" ert1/" + std::to_string(int(1.0 / w.ert + 0.5))).c_str() : "");
    return buf;
}

// The scene file's defaults (step 0.5, 16-bit cache, central gradients, no early termination);
// VTK's rows count as default at the same step.
bool is_default(const SweepRow& w) {
    if (w.step != 0.5) return false;
    if (w.renderer == "vtk") return true;
    return (w.bits == 0 || w.bits == 16) && w.gradient == "central" && w.ert <= 0;
}

std::vector<const SweepRow*> front_of(const std::vector<const SweepRow*>& rows) {
    std::vector<const SweepRow*> sel;
    for (const SweepRow* w : rows)
        if (w->pareto) sel.push_back(w);
    std::sort(sel.begin(), sel.end(), [](auto* a, auto* b) { return a->ms.median < b->ms.median; });
    return sel;
}

// Log axes cannot show 0: an exact match is drawn at 1e-7.
void write_point(std::ofstream& out, const SweepRow& w, const std::string& text) {
    out << std::max(w.rmse, 1e-7) << " " << w.ms.median << " \"" << text << "\"\n";
}

// Writes the rows of one series (all, or only the Pareto front sorted by time) for gnuplot.
void write_series(const std::vector<const SweepRow*>& rows, const std::string& path, bool front_only) {
    std::ofstream out(path);
    out << "# rmse median_ms label\n";
    for (const SweepRow* w : front_only ? front_of(rows) : rows) write_point(out, *w, label(*w));
}

// The points that carry a label: the defaults and the two ends of the front. Labelling every
// point piles the labels up where a front's points crowd; the summary's table lists them all.
void write_labels(const std::vector<const SweepRow*>& rows, const std::string& path) {
    std::vector<const SweepRow*> marked;
    const std::vector<const SweepRow*> front = front_of(rows);
    if (!front.empty()) marked = {front.front(), front.back()};
    for (const SweepRow* w : rows)
        if (is_default(*w)) marked.push_back(w);
    std::sort(marked.begin(), marked.end());
    marked.erase(std::unique(marked.begin(), marked.end()), marked.end());
    std::ofstream out(path);
    out << "# rmse median_ms label\n";
    for (const SweepRow* w : marked) write_point(out, *w, (is_default(*w) ? "default " : "") + label(*w));
}

}  // namespace

std::vector<std::string> plot_sweep(const BenchResults& r, const std::string& dir, std::string& why_not) {
    if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
        why_not = "gnuplot not found (Debian package gnuplot-nox): no plots";
        return {};
    }
    std::map<std::string, std::map<std::string, std::vector<const SweepRow*>>> by_scene;
    std::map<std::string, int> sizes;
    for (const SweepRow& w : r.sweep) {
        by_scene[w.scene][w.renderer + " " + to_string(w.path)].push_back(&w);
        sizes[w.scene] = w.size;
    }
    std::vector<std::string> pngs;
    for (const auto& [scene, series] : by_scene) {
        const std::string png = "time_vs_error_" + scene + ".png";
        const std::string gp = dir + "/time_vs_error_" + scene + ".gp";
        // Room right of the last point for its label, which autoscaling would clip at the border.
        double max_rmse = 1e-7;
        for (const auto& [name, rows] : series)
            for (const SweepRow* w : rows) max_rmse = std::max(max_rmse, w->rmse);
        std::ofstream g(gp);
        g << "# Time against error for " << scene << " (written by vseeds-bench)\n"
          << "set terminal pngcairo size 1000,650 font 'DejaVu Sans,10'\n"
          << "set output '" << dir << "/" << png << "'\n"
          << "set logscale xy\nset grid\nset xrange [*:" << max_rmse * 4 << "]\nset key inside top right box opaque font ',9' spacing 1.1\n"
          << "set xlabel 'RMSE against the reference (our: reference mode; VTK: 10x finer step)'\n"
          << "set ylabel 'time per frame, ms (median)'\n"
          << "set title '" << scene << ": time against error, " << sizes[scene] << "x" << sizes[scene]
          << " image (lines: Pareto fronts)'\n";
        std::string plot = "plot ";
        int colour = 1;
        for (const auto& [name, rows] : series) {
            std::string stem = dir + "/sweep_" + scene + "_" + name;
            std::replace(stem.begin(), stem.end(), ' ', '_');
            write_series(rows, stem + ".dat", false);
            write_series(rows, stem + "_front.dat", true);
            write_labels(rows, stem + "_labels.dat");
            const std::string n = std::to_string(colour++);
            const std::string c = " lc " + n;
            // One legend entry per series: its points unlabelled, its front as the titled line.
            plot += "'" + stem + ".dat' using 1:2 with points pt 7 ps 0.7" + c + " notitle, \\\n  '" + stem +
                    "_front.dat' using 1:2 with linespoints pt 6 ps 1.3" + c + " title '" + name + "', \\\n  '" +
                    stem + "_labels.dat' using 1:2:3 with labels offset char 0.6,0.5 left font ',8' tc lt " + n +
                    " notitle, \\\n  ";
        }
        plot.resize(plot.size() - std::string(", \\\n  ").size());
        g << plot << "\n";
        g.close();
        const std::string cmd = "gnuplot '" + gp + "' 2>'" + gp + ".log'";
        if (std::system(cmd.c_str()) != 0) {
            why_not = "gnuplot failed on " + gp + " (see " + gp + ".log)";
            return {};
        }
        pngs.push_back(png);
    }
    return pngs;
}

}  // namespace vs::bench
