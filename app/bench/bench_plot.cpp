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

// Writes the rows of one series (all, or only the Pareto front sorted by time) for gnuplot.
void write_series(const std::vector<const SweepRow*>& rows, const std::string& path, bool front_only) {
    std::vector<const SweepRow*> sel;
    for (const SweepRow* w : rows)
        if (!front_only || w->pareto) sel.push_back(w);
    std::sort(sel.begin(), sel.end(), [](auto* a, auto* b) { return a->ms.median < b->ms.median; });
    std::ofstream out(path);
    out << "# rmse median_ms label\n";
    // Log axes cannot show 0: an exact match is drawn at 1e-7.
    for (const SweepRow* w : sel)
        out << std::max(w->rmse, 1e-7) << " " << w->ms.median << " \"" << label(*w) << "\"\n";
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
        std::ofstream g(gp);
        g << "# Time against error for " << scene << " (written by vseeds-bench)\n"
          << "set terminal pngcairo size 1000,650 font 'DejaVu Sans,10'\n"
          << "set output '" << dir << "/" << png << "'\n"
          << "set logscale xy\nset grid\nset key outside right top\n"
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
            const std::string c = " lc " + std::to_string(colour++);
            plot += "'" + stem + ".dat' using 1:2 with points pt 7 ps 0.8" + c + " title '" + name + "', \\\n  '" +
                    stem + "_front.dat' using 1:2 with linespoints pt 6 ps 1.4" + c + " title '" + name +
                    " front', \\\n  '" + stem + "_front.dat' using 1:2:3 with labels offset char 0.5,0.6 left font ',7'" +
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
