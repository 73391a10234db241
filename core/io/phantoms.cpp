// Analytic phantoms: uniform, sphere, Marschner-Lobb and a CT-like head, filled in parallel.
#include "phantoms.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "core/io/loader_support.h"
#include "core/volume/volume_box.h"
#include "core/util/parallel_for.h"

namespace vs {
namespace {

// Fills a volume from f(i, j, k), slices in parallel.
template <class F>
std::vector<float> fill(glm::ivec3 n, F f) {
    std::vector<float> v(std::size_t(n.x) * n.y * n.z);
    parallel_for(0, n.z, [&](int k) {
        for (int j = 0; j < n.y; ++j)
            for (int i = 0; i < n.x; ++i)
                v[(std::size_t(k) * n.y + j) * n.x + i] = f(i, j, k);
    });
    return v;
}

// 1 well inside the surface rho = edge, 0 well outside, a smooth step `width` wide across it.
double inside(double rho, double edge, double width) {
    const double t = std::clamp((edge + width - rho) / (2.0 * width), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double ellipsoid_norm(glm::dvec3 p, glm::dvec3 centre, glm::dvec3 axes) {
    return glm::length((p - centre) / axes);
}

double lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace

VolumePtr make_uniform_phantom(glm::ivec3 n, float value) {
    return std::make_shared<Volume>(n.x, n.y, n.z, glm::dvec3(1.0),
                                    std::vector<float>(std::size_t(n.x) * n.y * n.z, value),
                                    ScalarType::f32, "uniform");
}

double sphere_phantom_radius(glm::ivec3 n) {
    return 0.4 * double(std::min({n.x, n.y, n.z}) - 1);
}

namespace {
auto sphere_field(glm::ivec3 n) {
    const glm::dvec3 c = glm::dvec3(n - 1) * 0.5;
    const double r = std::max(sphere_phantom_radius(n), 1e-6);
    return [c, r](int i, int j, int k) { return float(1.0 - glm::length(glm::dvec3(i, j, k) - c) / r); };
}
}  // namespace

VolumePtr make_sphere_phantom(glm::ivec3 n) {
    return std::make_shared<Volume>(n.x, n.y, n.z, glm::dvec3(1.0), fill(n, sphere_field(n)), ScalarType::f32,
                                    "sphere");
}

double marschner_lobb(double x, double y, double z) {
    constexpr double fm = 6.0, alpha = 0.25, pi = std::numbers::pi;
    const double r = std::sqrt(x * x + y * y);
    const double rho_r = std::cos(2.0 * pi * fm * std::cos(pi * r / 2.0));
    return (1.0 - std::sin(pi * z / 2.0) + alpha * (1.0 + rho_r)) / (2.0 * (1.0 + alpha));
}

namespace {
auto marschner_lobb_field(glm::ivec3 n) {
    return [n](int i, int j, int k) {
        auto coord = [](int q, int count) { return count > 1 ? -1.0 + 2.0 * q / (count - 1) : 0.0; };
        return float(marschner_lobb(coord(i, n.x), coord(j, n.y), coord(k, n.z)));
    };
}
}  // namespace

VolumePtr make_marschner_lobb_phantom(glm::ivec3 n) {
    return std::make_shared<Volume>(n.x, n.y, n.z, glm::dvec3(1.0), fill(n, marschner_lobb_field(n)),
                                    ScalarType::f32, "marschner-lobb");
}

namespace {
// Anatomy is laid out in a 256 mm cube; the spacing makes any grid cover it (1,1,2 at the
// default 256x256x128, like the paper's CT head).
glm::dvec3 head_spacing(glm::ivec3 n) { return glm::dvec3(256.0) / glm::dvec3(n); }

auto head_field(glm::ivec3 n) {
    const glm::dvec3 spacing = head_spacing(n);
    const glm::dvec3 c(128.0, 128.0, 128.0);
    const glm::dvec3 head_axes(88.0, 106.0, 100.0), head_centre = c + glm::dvec3(0, 0, 12);
    // Edges about five voxels wide, like the partial-volume blur of a CT scanner; sharper edges
    // alias into wood-grain rings at half-voxel steps.
    const double w = 2.5 / 100.0;
    return [=](int i, int j, int k) {
        const glm::dvec3 p = glm::dvec3(i, j, k) * spacing;
        const double rho = ellipsoid_norm(p, head_centre, head_axes);
        // Air around the head (the nose reaches rho 1.15, the neck lies below c.z - 40): most
        // voxels end here, which keeps the build well under a second.
        if (rho > 1.25 && p.z > c.z - 40) return 0.0f;
        // Soft tissue: the head, a nose, and a neck below it.
        double soft = inside(rho, 1.0, w);
        soft = std::max(soft, inside(ellipsoid_norm(p, c + glm::dvec3(0, -104, 2), {11, 16, 22}), 1.0, 0.08));
        const double neck_r = glm::length(glm::dvec2(p.x - c.x, (p.y - c.y - 12) * 1.1));
        if (p.z < c.z - 40) soft = std::max(soft, inside(neck_r / 48.0, 1.0, 0.03));
        double v = 1040.0 * soft;
        // Skull: a shell between two ellipsoids, open at the orbits and the foramen magnum.
        double bone = inside(rho, 0.95, w) - inside(rho, 0.87, w);
        for (double side : {-1.0, 1.0}) {
            const double orbit = glm::length(p - (c + glm::dvec3(side * 30, -92, 18))) / 17.0;
            bone *= 1.0 - inside(orbit, 1.0, 0.08);
        }
        bone *= 1.0 - inside(glm::length(p - (c + glm::dvec3(0, 30, -85))) / 22.0, 1.0, 0.06);
        // Jaw: the front half of a shell below the cranium; spine: a column in the neck.
        const double jaw_rho = ellipsoid_norm(p, c + glm::dvec3(0, -22, -58), {62, 78, 36});
        if (p.y < c.y - 30 && p.z < c.z - 55)
            bone = std::max(bone, inside(jaw_rho, 1.0, 0.02) - inside(jaw_rho, 0.88, 0.02));
        if (p.z < c.z - 60)
            bone = std::max(bone, inside(glm::length(glm::dvec2(p.x - c.x, p.y - c.y - 35)) / 12.0, 1.0, 0.1));
        v = lerp(v, 2400.0, std::clamp(bone, 0.0, 1.0));
        // Brain inside the skull, with two ventricles.
        v = lerp(v, 1035.0, inside(rho, 0.85, w));
        for (double side : {-1.0, 1.0}) {
            const double vent = ellipsoid_norm(p, c + glm::dvec3(side * 11, 4, 24), {6, 26, 11});
            v = lerp(v, 1005.0, inside(vent, 1.0, 0.12));
        }
        // Vessels: two carotids rising from the neck into a ring at the skull base.
        double vessel = 0.0;
        for (double side : {-1.0, 1.0}) {
            const double d = glm::length(glm::dvec2(p.x - c.x - side * 22, p.y - c.y + 6));
            if (p.z < c.z + 6) vessel = std::max(vessel, inside(d / 3.2, 1.0, 0.25));
        }
        const glm::dvec3 q = p - (c + glm::dvec3(0, 0, 6));
        const double ring = glm::length(glm::dvec2(glm::length(glm::dvec2(q.x, q.y)) - 24.0, q.z));
        vessel = std::max(vessel, inside(ring / 2.6, 1.0, 0.25));
        if (rho > 0.86 && p.z > c.z - 40) vessel = 0.0;  // only inside the cranium and neck
        v = lerp(v, 1300.0, vessel);
        return float(v);
    };
}
}  // namespace

VolumePtr make_head_phantom(glm::ivec3 n) {
    return std::make_shared<Volume>(n.x, n.y, n.z, head_spacing(n), fill(n, head_field(n)), ScalarType::u16, "head");
}

glm::ivec3 default_phantom_size(const std::string& name) {
    if (name == "head") return {256, 256, 128};
    return {64, 64, 64};
}

PhantomField phantom_field(const std::string& name, glm::ivec3 size, float value) {
    if (size == glm::ivec3(0)) size = default_phantom_size(name);
    if (name == "uniform") return {name, glm::dvec3(1.0), [value](int, int, int) { return value; }};
    if (name == "sphere") return {name, glm::dvec3(1.0), sphere_field(size)};
    if (name == "marschner-lobb") return {name, glm::dvec3(1.0), marschner_lobb_field(size)};
    if (name == "head") return {name, head_spacing(size), head_field(size), ScalarType::u16};
    throw std::invalid_argument("unknown phantom \"" + name + "\" (known: uniform, sphere, marschner-lobb, head)");
}

VolumePtr make_phantom_box(const std::string& name, glm::ivec3 size, float value, const GridBox& box) {
    if (size == glm::ivec3(0)) size = default_phantom_size(name);
    const PhantomField field = phantom_field(name, size, value);
    if (const auto problem = box_problem(box, size)) throw std::invalid_argument("phantom \"" + name + "\": " + *problem);
    const glm::ivec3 n = box.size();
    if (auto shortfall = io::volume_memory_shortfall(n.x, n.y, n.z))
        throw std::runtime_error("phantom \"" + name + "\": " + *shortfall);
    // The field at whole-grid indices: the box holds exactly the whole phantom's values there.
    auto volume = std::make_shared<Volume>(
        n.x, n.y, n.z, field.spacing,
        fill(n, [&](int i, int j, int k) { return field.value(box.lo.x + i, box.lo.y + j, box.lo.z + k); }),
        field.source_type, field.name);
    volume->set_physical_space(box_space(PhysicalSpace{}, field.spacing, box.lo));
    return volume;
}

VolumePtr make_phantom(const std::string& name, glm::ivec3 size, float value) {
    if (size == glm::ivec3(0)) size = default_phantom_size(name);
    if (auto shortfall = io::volume_memory_shortfall(size.x, size.y, size.z))
        throw std::runtime_error("phantom \"" + name + "\": " + *shortfall);
    if (name == "uniform") return make_uniform_phantom(size, value);
    if (name == "sphere") return make_sphere_phantom(size);
    if (name == "marschner-lobb") return make_marschner_lobb_phantom(size);
    if (name == "head") return make_head_phantom(size);
    throw std::invalid_argument("unknown phantom \"" + name +
                                "\" (known: uniform, sphere, marschner-lobb, head)");
}

}  // namespace vs
