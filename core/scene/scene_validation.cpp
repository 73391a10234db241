// Range and consistency checks of a scene, shared by the scene file, the CLI and the renderer.
#include "scene_validation.h"

#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

namespace vs {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw SceneError("scene key \"" + path + "\": " + what);
}

}  // namespace

void validate_scene(const Scene& s) {
    auto check = [](bool ok, const std::string& key, const std::string& what) {
        if (!ok) fail(key, what);
    };
    const ImageSettings& im = s.image;
    check(im.width >= 1 && im.width <= kMaxImageSide, "image.width",
          "must be between 1 and " + std::to_string(kMaxImageSide) + ", got " + std::to_string(im.width));
    check(im.height >= 1 && im.height <= kMaxImageSide, "image.height",
          "must be between 1 and " + std::to_string(kMaxImageSide) + ", got " + std::to_string(im.height));
    const CameraSettings& c = s.camera;
    check(glm::length(c.eye_dir) > 1e-12, "camera.eye_dir", "must not be zero");
    check(glm::length(glm::cross(glm::normalize(c.eye_dir), c.up)) > 1e-9 * glm::length(c.up), "camera.up",
          "must not be zero or parallel to camera.eye_dir");
    check(!c.height || *c.height > 0, "camera.height", "must be > 0");
    check(c.fov_y_deg > 0 && c.fov_y_deg < 180, "camera.fov_y_deg", "must be in (0, 180)");
    check(!c.distance || *c.distance > 0, "camera.distance", "must be > 0");
    check(s.sampling.step >= kMinStep && s.sampling.step <= kMaxStep, "sampling.step",
          "must be between 1/256 and 10000 voxel steps, got " + std::to_string(s.sampling.step));
    check(s.sampling.value_bits == 8 || s.sampling.value_bits == 16, "sampling.value_bits", "must be 8 or 16");
    const LightingSettings& l = s.lighting;
    check(l.ka >= 0 && l.kd >= 0 && l.ks >= 0, "lighting", "ka, kd and ks must be >= 0");
    check(l.m >= 0 && l.m <= 1e6, "lighting.m", "must be in [0, 1e6]");
    check(glm::length(l.light_dir) > 1e-12, "lighting.light_dir", "must not be zero");
    check(l.k > 0, "lighting.depth_cue.k", "must be > 0 (it divides the shading)");
    for (const ColourKey& k : s.colour_map.keys)
        check(glm::all(glm::greaterThanEqual(k.rgb, glm::dvec3(0))) && glm::all(glm::lessThanEqual(k.rgb, glm::dvec3(1))),
              "colour_map.keys", "colours must be in [0, 1]");
    for (const OpacityPoint& p : s.opacity_map.points)
        check(p.alpha >= 0 && p.alpha <= 1, "opacity_map.points", "opacities must be in [0, 1]");
    check(s.matte.mn >= 0 && s.matte.mx >= 0, "matte", "mn and mx must be >= 0");
    for (const Seed& seed : s.matte.seeds)
        check(seed.radius >= 0, "matte.seeds", "radius must be >= 0 or \"inf\"");
    check(glm::length(s.cut.normal) > 1e-12, "cut.normal", "must not be zero");
    check(!s.cut.r_cut || *s.cut.r_cut >= 0, "cut.r_cut", "must be >= 0");
    check(s.render.ert >= 0 && s.render.ert < 1, "render.ert", "must be in [0, 1)");
    check(s.render.cache_budget_mb >= 0, "render.cache_budget_mb", "must be >= 0");
    if (s.volume.path.empty()) {
        check(!s.volume.size || (s.volume.size->x >= 1 && s.volume.size->y >= 1 && s.volume.size->z >= 1 &&
                                 double(s.volume.size->x) * s.volume.size->y * s.volume.size->z <= 1024.0 * 1024 * 1024),
              "volume.size", "must be positive with at most 2^30 voxels");
    }
}

}  // namespace vs
