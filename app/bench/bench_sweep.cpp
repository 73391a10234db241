// The time-against-error sweep: fresh and cached re-composite renders against the reference mode.
#include "bench_sweep.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

namespace vs::bench {

const char* gradient_name(GradientMethod g) { return g == GradientMethod::sobel ? "sobel" : "central"; }

std::vector<SweepRow> run_sweep(const BenchScene& b, int size, const SweepGrid& grid, const Repeats& repeats) {
    Scene base = b.scene;
    set_image_size(base, size, size);
    base.render.progressive = false;
    std::vector<SweepRow> rows;
    for (const GradientMethod gradient : grid.gradients) {
        Scene ref_scene = base;
        ref_scene.sampling.gradient = gradient;
        ref_scene.render.reference = true;
        const RenderResult ref = render_once(ref_scene, b.volume);
        std::printf("  reference %s %dx%d %s: %.0f ms\n", b.name.c_str(), size, size, gradient_name(gradient), ref.stats.ms);
        std::fflush(stdout);
        const std::string against = std::string("reference mode (") + gradient_name(gradient) + ")";

        // One RenderCaches per gradient method keeps its gradient volume across the grid.
        RenderCaches caches;
        // Pre-integrated classification is its own renderer row, so it gets its own Pareto front and curve.
        for (const bool pre : grid.preintegrated) {
            const char* renderer = pre ? "vseeds-preintegrated" : "vseeds";
            auto at_step = [&](double step) {
                Scene s = base;
                s.sampling.preintegrated = pre;
                s.sampling.gradient = gradient;
                s.sampling.step = step;
                return s;
            };
            for (const double step : grid.steps) {
                for (const double ert : grid.erts) {
                    Scene s = at_step(step);
                    s.render.ert = ert;
                    s.render.cache = false;
                    Image last;
                    const Timing t = time_renders("sweep fresh", s, b.volume, caches, [](Scene&) {}, RenderPath::fresh, repeats,
                                                  [&](const Scene&, const RenderResult& r) { last = r.image; });
                    const ImageError e = compare_images(last, ref.image);
                    rows.push_back({b.name, renderer, RenderPath::fresh, size, step, 0, gradient_name(gradient), ert,
                                    summarize(t.ms), summarize(t.cpu_ms), e.rmse, e.max_abs, against});
                }
                for (const int bits : grid.bits) {
                    Scene s = at_step(step);
                    s.sampling.value_bits = bits;
                    time_renders("sweep cache fill", s, b.volume, caches, [](Scene&) {}, RenderPath::fresh, Repeats{0, 1, 1, 0.0});
                    for (const double ert : grid.erts) {
                        s.render.ert = ert;
                        Image at_base;
                        // Opacity edits alternate away from and back to the reference's maps; the
                        // error is that of a re-composite at the reference's maps.
                        const Timing t = time_renders(
                            "sweep recomposite", s, b.volume, caches, [&](Scene& x) { toggle_opacity(x, base); }, RenderPath::recomposite,
                            repeats, [&](const Scene& x, const RenderResult& r) {
                                if (maps_at_base(x, base)) at_base = r.image;
                            });
                        if (at_base.pixels.empty()) {  // an odd run count ended away from the base maps
                            toggle_opacity(s, base);
                            at_base = render(s, b.volume, caches, CancelToken{}).image;
                        }
                        const ImageError e = compare_images(at_base, ref.image);
                        rows.push_back({b.name, renderer, RenderPath::recomposite, size, step, bits, gradient_name(gradient), ert,
                                        summarize(t.ms), summarize(t.cpu_ms), e.rmse, e.max_abs, against});
                    }
                }
                std::printf("  swept %s step %g %s%s\n", b.name.c_str(), step, gradient_name(gradient), pre ? " pre-integrated" : "");
                std::fflush(stdout);
            }
        }
    }
    return rows;
}

void mark_pareto(std::vector<SweepRow>& rows) {
    std::map<std::tuple<std::string, std::string, RenderPath>, std::vector<SweepRow*>> groups;
    for (SweepRow& r : rows) groups[{r.scene, r.renderer, r.path}].push_back(&r);
    for (auto& [key, group] : groups) {
        // Fastest first (ties: more accurate first); a row is on the front when it is more
        // accurate than every faster row.
        std::sort(group.begin(), group.end(), [](const SweepRow* a, const SweepRow* b) {
            return a->ms.median != b->ms.median ? a->ms.median < b->ms.median : a->rmse < b->rmse;
        });
        double best = 1e300;
        for (SweepRow* r : group) {
            r->pareto = r->rmse < best;
            best = std::min(best, r->rmse);
        }
    }
}

}  // namespace vs::bench
