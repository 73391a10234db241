// Building the matte from a scene, and the ray-sphere test that bounds where B(p) can be > 0.
#include "matte.h"

namespace vs {

FalloffTable::FalloffTable() {
    for (int i = 0; i <= kSize; ++i) v_[i] = float(seed_falloff(std::sqrt(double(i) / kSize), 1.0));
}

const FalloffTable& FalloffTable::instance() {
    static const FalloffTable table;
    return table;
}

Matte Matte::from_scene(const Scene& scene, double voxel_step) {
    Matte m;
    m.active = scene.matte.enabled;
    m.enhance = scene.matte.enhance_opacity;
    m.desaturate = scene.matte.desaturate;
    m.mn = scene.matte.mn;
    m.mx = scene.matte.mx;
    m.seeds = scene.matte.seeds;
    m.cut = scene.cut.enabled;
    m.cut_normal = glm::normalize(scene.cut.normal);
    m.r_cut = scene.cut.r_cut.value_or(2.0 * voxel_step);
    if (scene.cut.values) {
        m.selective = true;
        m.cut_lo = std::min((*scene.cut.values)[0], (*scene.cut.values)[1]);
        m.cut_hi = std::max((*scene.cut.values)[0], (*scene.cut.values)[1]);
    }
    return m;
}

bool ray_sphere_interval(const Ray& ray, glm::dvec3 c, double r, double& t0, double& t1) {
    if (!(r > 0.0)) return false;
    if (std::isinf(r)) {
        t0 = -std::numeric_limits<double>::infinity();
        t1 = std::numeric_limits<double>::infinity();
        return true;
    }
    const glm::dvec3 oc = ray.origin - c;
    const double b = glm::dot(oc, ray.dir);
    const double disc = b * b - (glm::dot(oc, oc) - r * r);
    if (disc <= 0.0) return false;
    const double s = std::sqrt(disc);
    t0 = -b - s;
    t1 = -b + s;
    return true;
}

}  // namespace vs
