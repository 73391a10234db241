// Random edits of the kinds an explorer session makes, seeded, for tests that check every path
// the renderer takes through a long session (the lazy cache's tests, the data-parallel server's).
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>

#include "core/scene/scene.h"
#include "core/view/camera.h"
#include "core/volume/volume.h"

namespace vs::testing {

// One random edit of the kinds an explorer session makes.
class RandomEdits {
public:
    explicit RandomEdits(std::uint32_t seed) : rng_(seed) {}

    void apply(Scene& s, const Volume& volume) {
        const ValueRange r = volume.range();
        const Box box = data_box(volume);
        const glm::dvec3 size = box.hi - box.lo;
        switch (pick(10)) {
        case 0: {  // camera move
            glm::dvec3 d = s.camera.eye_dir + glm::dvec3(u(-0.3, 0.3), u(-0.3, 0.3), u(-0.3, 0.3));
            s.camera.eye_dir = glm::normalize(d);
            break;
        }
        case 1: {  // a band of values made opaque, or visible from nothing
            const double lo = u(r.min, r.max), hi = lo + u(0.02, 0.3) * r.span();
            set_band(s, lo, hi, u(0.05, 1.0));
            break;
        }
        case 2: {  // a band made transparent (opaque material removed)
            const double lo = u(r.min, r.max), hi = lo + u(0.05, 0.5) * r.span();
            set_band(s, lo, hi, 0.0);
            break;
        }
        case 3:  // colour edit
            for (ColourKey& k : s.colour_map.explicit_keys()) k.rgb = {u(0, 1), u(0, 1), u(0, 1)};
            break;
        case 4:  // seed planted
            s.matte.enabled = true;
            s.matte.seeds.push_back({box.lo + glm::dvec3(u(0, 1), u(0, 1), u(0, 1)) * size,
                                     u(0.1, 0.4) * glm::length(size)});
            break;
        case 5:  // seed moved (or planted when there is none)
            s.matte.enabled = true;
            if (s.matte.seeds.empty()) s.matte.seeds.push_back({box.centre(), 0.2 * glm::length(size)});
            s.matte.seeds[pick(int(s.matte.seeds.size()))].position += glm::dvec3(u(-1, 1), u(-1, 1), u(-1, 1)) * 0.1 * size;
            break;
        case 6:  // cut on or off, sometimes selective
            s.cut.enabled = !s.cut.enabled;
            s.cut.normal = glm::normalize(glm::dvec3(u(-1, 1), u(0.2, 1), u(-1, 1)));
            if (pick(2) == 0) {
                const double lo = u(r.min, r.max);
                s.cut.values = std::array<double, 2>{lo, lo + u(0.1, 0.6) * r.span()};
            } else {
                s.cut.values.reset();
            }
            break;
        case 7:  // what scales opacity: mn, mx (enhancing above 1), enhance-opacity
            s.matte.mn = u(0, 1.5);
            s.matte.mx = u(0.5, 4.0);
            s.matte.enhance_opacity = pick(4) != 0;
            break;
        case 8:  // lighting: the cache holds normal codes, so this re-composites
            random_lighting(s.lighting);
            break;
        default:  // termination threshold and the overlay machinery
            s.render.ert = pick(2) ? 0.0 : u(0.0, 1.0 / 1024);
            s.matte.desaturate = pick(2) == 0;
            break;
        }
    }

private:
    // One of the lighting settings changed (the depth cue's k only while it is on).
    void random_lighting(LightingSettings& l) {
        switch (pick(7)) {
        case 0: l.ka = u(0, 0.5); break;
        case 1: l.kd = u(0, 1); break;
        case 2: l.ks = u(0, 1); break;
        case 3: l.m = pick(2) ? double(pick(40)) : u(1, 30); break;
        case 4: l.light_dir = glm::normalize(glm::dvec3(u(-1, 1), u(-1, 1), u(0.1, 1))); break;
        case 5: l.two_sided = !l.two_sided; break;
        default:
            l.depth_cue = pick(3) != 0;
            l.k = u(0.2, 3);
            break;
        }
    }
    double u(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    // Opacity `a` over [lo, hi], the points outside it kept.
    static void set_band(Scene& s, double lo, double hi, double a) {
        OpacityPoints& p = s.opacity_map.explicit_points();
        OpacityPoints out;
        for (const OpacityPoint& q : p)
            if (q.value < lo || q.value > hi) out.push_back(q);
        out.push_back({lo, a});
        out.push_back({hi, a});
        std::sort(out.begin(), out.end(), [](const OpacityPoint& x, const OpacityPoint& y) { return x.value < y.value; });
        p = out;
    }
    std::mt19937 rng_;
};

}  // namespace vs::testing
