// Scene construction for vseeds-bench: everything explicit, so VTK can be given the same view.
#include "bench_scenes.h"

#include <cmath>

#include <glm/glm.hpp>

#include "core/view/camera.h"
#include "core/scene_file/scene_volume.h"

namespace vs::bench {
namespace {

// Maps, lighting, camera and seed shared by every bench scene; volume-specific maps come after.
void set_common(Scene& s, const Volume& volume) {
    s.image.background = {0, 0, 0};
    s.sampling = {0.5, 16, GradientMethod::central};
    // Depth cue off: VTK has none, and the comparison should be the same work.
    s.lighting = LightingSettings{};
    s.lighting.depth_cue = false;
    // Linear opacity: VTK's piecewise function is linear, so both renderers classify alike.
    s.opacity_map.interpolation = OpacityInterpolation::linear;
    s.colour_map.space = ColourSpace::rgb;
    s.render = RenderSettings{};
    s.render.progressive = false;

    // The camera of the default scene, written out in full (target and height resolved) so the
    // VTK script renders exactly this view.
    const Box box = data_box(volume);
    s.camera.projection = Projection::orthographic;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.45, -1.0, 0.25));
    s.camera.up = {0.0, 0.0, 1.0};
    s.camera.target = box.centre();
    s.camera.height = 0.75 * glm::length(box.hi - box.lo);

    // One seed near the centre, a tenth of the diagonal in radius: the paper's working state.
    const double diag = glm::length(box.hi - box.lo);
    s.matte.enabled = true;
    s.matte.mn = 0.2;
    s.matte.mx = 1.0;
    s.matte.enhance_opacity = true;
    s.matte.desaturate = false;
    s.matte.seeds = {Seed{box.centre() + glm::dvec3(0.1, 0.05, 0.0) * diag, 0.1 * diag}};
}

void set_maps_for(Scene& s, const std::string& phantom) {
    if (phantom == "marschner-lobb") {
        // A shell around the 0.5 level set of the signal (values lie in [0, 1]).
        s.colour_map.explicit_keys() = {{0.0, {0.1, 0.2, 0.8}}, {0.5, {0.9, 0.5, 0.2}}, {1.0, {1, 1, 1}}};
        s.opacity_map.explicit_points() = {{0.0, 0.0}, {0.35, 0.0}, {0.5, 0.4}, {0.65, 0.0}, {1.0, 0.0}};
    } else {
        // The head phantom and the CT head share the CT value scale: the default scene's maps.
        const Scene d = default_scene();
        s.colour_map.explicit_keys() = (*d.colour_map.keys());
        s.opacity_map.explicit_points() = (*d.opacity_map.points());
    }
}

bool same_opacity(const Scene& a, const Scene& b) {
    for (std::size_t i = 0; i < (*a.opacity_map.points()).size(); ++i)
        if ((*a.opacity_map.points())[i].alpha != (*b.opacity_map.points())[i].alpha) return false;
    return true;
}

bool same_colour(const Scene& a, const Scene& b) {
    for (std::size_t i = 0; i < (*a.colour_map.keys()).size(); ++i)
        if ((*a.colour_map.keys())[i].rgb != (*b.colour_map.keys())[i].rgb) return false;
    return true;
}

}  // namespace

BenchScene make_phantom_scene(const std::string& name, const std::string& phantom, glm::ivec3 size) {
    BenchScene b{name, Scene{}, nullptr};
    b.scene.volume.phantom = phantom;
    b.scene.volume.size = size;
    b.volume = load_scene_volume(b.scene);
    set_common(b.scene, *b.volume);
    set_maps_for(b.scene, phantom);
    return b;
}

std::optional<BenchScene> load_file_scene(const std::string& name, const std::string& path,
                                          std::string& why_not) {
    BenchScene b{name, Scene{}, nullptr};
    b.scene.volume.path = path;
    try {
        b.volume = load_scene_volume(b.scene);
    } catch (const std::exception& e) {
        why_not = e.what();
        return std::nullopt;
    }
    set_common(b.scene, *b.volume);
    set_maps_for(b.scene, "ct");
    return b;
}

void set_image_size(Scene& s, int width, int height) {
    s.image.width = width;
    s.image.height = height;
}

void toggle_camera(Scene& s, const Scene& base) {
    const glm::dvec3 a = base.camera.eye_dir, up = base.camera.up;
    const double t = 4.0 * M_PI / 180.0;
    // Rodrigues' rotation of the eye direction about the up vector.
    const glm::dvec3 b = a * std::cos(t) + glm::cross(up, a) * std::sin(t) + up * glm::dot(up, a) * (1 - std::cos(t));
    s.camera.eye_dir = s.camera.eye_dir == a ? glm::normalize(b) : a;
}

void toggle_opacity(Scene& s, const Scene& base) {
    const bool at_base = same_opacity(s, base);
    s.opacity_map.explicit_points() = (*base.opacity_map.points());
    if (at_base)
        for (OpacityPoint& p : s.opacity_map.explicit_points()) p.alpha *= 0.9;
}

void toggle_colour(Scene& s, const Scene& base) {
    const bool at_base = same_colour(s, base);
    s.colour_map.explicit_keys() = (*base.colour_map.keys());
    if (at_base)
        for (ColourKey& k : s.colour_map.explicit_keys()) k.rgb *= 0.9;
}

void toggle_lighting(Scene& s, const Scene& base) {
    const glm::dvec3 a = glm::normalize(base.lighting.light_dir);
    const double t = 10.0 * M_PI / 180.0;
    // Camera space: y is up, so the rotation keeps y and turns x and z.
    const glm::dvec3 b(a.x * std::cos(t) + a.z * std::sin(t), a.y, -a.x * std::sin(t) + a.z * std::cos(t));
    s.lighting.light_dir = glm::normalize(s.lighting.light_dir) == a ? b : a;
}

void toggle_seed(Scene& s, const Scene& base) {
    const Seed& b = base.matte.seeds.front();
    Seed& seed = s.matte.seeds.front();
    seed.position = seed.position == b.position ? b.position + glm::dvec3(0.25 * b.radius, 0, 0) : b.position;
}

void reveal_bone(Scene& s, const Scene& base, const Volume& volume) {
    OpacityPoints& points = s.opacity_map.explicit_points();
    points = *base.opacity_map.points();
    if (volume.range().span() <= 1.5) {
        // Marschner-Lobb: the shell made transparent, and a band of high values it hid shown.
        points = {{0.0, 0.0}, {0.7, 0.0}, {0.8, 0.4}, {0.9, 0.0}, {1.0, 0.0}};
        return;
    }
    // CT scale: everything below bone (skin, soft tissue, vessels) made transparent.
    for (OpacityPoint& p : points)
        if (p.value < 1600) p.alpha = 0.0;
}

bool maps_at_base(const Scene& s, const Scene& base) {
    return same_opacity(s, base) && same_colour(s, base);
}

}  // namespace vs::bench
