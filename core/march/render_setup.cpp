// Resolves a validated scene into the objects the ray marcher reads on every sample.
#include "render_setup.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/scene/scene_validation.h"

namespace vs {

std::string label_layer_problem(const LabelLayer& labels, const Volume& volume) {
    if (!labels.map) return "a label layer without a label map";
    if (labels.map->dims() != volume.dims())
        return "the label map is not on the volume's grid (resample it onto the scan first)";
    // A part's map is on the part's held grid (load_label_volume reads it so), indexed by the
    // same local voxel positions as its samples.
    return {};
}

std::unique_ptr<RenderSetup> make_render_setup(const Scene& scene, VolumePtr volume, SeedMapsCache* seed_maps,
                                               const LabelLayer* labels) {
    if (!volume) throw std::logic_error("make_render_setup: no volume");
    volume->require_voxels("rendering");
    const Volume& v = *volume;
    // A part renders in the whole grid's space, over the whole grid's box (core/README.md,
    // "Data-parallel rendering"); its range() is already the whole grid's.
    const VolumePart* part = v.part() ? &*v.part() : nullptr;
    const Box box = part ? data_box(part->whole_dims, v.spacing()) : data_box(v);
    const double dt0 = v.voxel_step();
    const ValueRange range = v.range();
    // The one place world space meets grid space: the camera (its defaults framing the world
    // box), the seeds' centres and the cut normal move into grid space by the rigid map, so
    // distances, radii, steps and the depth cue are unchanged and the kernels never know.
    const PhysicalSpace& space = part ? part->whole_space : v.physical_space();
    const Camera camera =
        Camera(scene.camera, scene.image.width, scene.image.height, world_box(box, space)).in_grid_space(space);
    Matte matte = Matte::from_scene(scene, dt0);
    if (!space.is_identity()) {
        for (Seed& seed : matte.seeds) {
            seed.position = space.grid_from_world(seed.position);
            if (seed.cut_normal) seed.cut_normal = space.grid_direction(*seed.cut_normal);
        }
        matte.cut_normal = space.grid_direction(matte.cut_normal);
    }
    if (scene.cut.facing == CutFacing::viewer) {
        // Every plane faces the camera: its normal is the viewing direction (already in grid
        // space), whatever cut.normal or a seed's own says.
        matte.cut_normal = camera.forward();
        for (Seed& seed : matte.seeds) seed.cut_normal.reset();
    }

    const LightingSettings& l = scene.lighting;
    // The light is fixed to the camera, so the grid camera's basis carries it to grid space too.
    Shader shader{l.ka, l.kd, l.ks, l.m, l.two_sided, l.depth_cue, l.k,
                  camera.to_world(glm::normalize(l.light_dir)),
                  1e-6 * double(range.span()) / dt0};

    ColourFunction colour(scene.colour_map, range);
    OpacityFunction opacity(scene.opacity_map, range);
    ClassificationTable table(colour, opacity, range);
    const bool reference = scene.render.reference;
    const double step_voxels = reference ? 1.0 / 16.0 : scene.sampling.step;
    auto setup = std::unique_ptr<RenderSetup>(new RenderSetup{
        &scene, std::move(volume), box, camera, shader, std::move(matte),
        std::move(colour), std::move(opacity), std::move(table), v.spacing(), dt0,
        step_voxels * dt0, reference ? 0.0 : scene.render.ert,
        reference, scene.sampling.preintegrated && !reference});
    setup->part = part;
    setup->step_voxels = step_voxels;
    setup->background = part ? glm::vec3(0.0f) : glm::vec3(scene.image.background);
    if (part) {
        setup->voxel_offset = glm::vec3(part->held.lo);
        if (part->ghost() < VolumePart::ghost_needed(step_voxels))
            throw SceneError("scene key \"sampling.step\": a step of " + std::to_string(step_voxels) +
                             " voxels needs a ghost layer of " + std::to_string(VolumePart::ghost_needed(step_voxels)) +
                             " voxels around each part; this part holds " + std::to_string(part->ghost()));
    }
    // The seeds' pairs take the same gamma0, step and desaturation as the global ones
    // (build_composite_tables), though the blend reads only their `equivalent` table.
    const Matte& m = setup->matte;
    setup->seed_maps = build_seed_maps(m, scene, setup->table, range, setup->preintegrated,
                                       m.active ? float(m.gamma(0.0)) : 1.0f, float(setup->step / dt0),
                                       m.active && m.desaturate, seed_maps);
    if (labels) {
        if (const std::string problem = label_layer_problem(*labels, v); !problem.empty())
            throw SceneError("labels: " + problem);
        setup->labels = labels;
    } else {
        setup->matte.drop_label_rules();
    }
    return setup;
}

RayGeometry RenderSetup::ray_geometry(const Ray& ray) const {
    const RayGeometry g = vs::ray_geometry(ray, box, step);
    return part ? part_ray_geometry(ray, g, *part, spacing, step) : g;
}

bool part_owns_sample(const Ray& ray, const RayGeometry& g, const VolumePart& part, glm::dvec3 spacing, double step,
                      std::uint32_t i) {
    // Sample i belongs to the part whose owned box holds its midpoint, in whole-grid voxel
    // coordinates, computed here in double from the whole ray's geometry: every rank computes
    // the same numbers, so every sample belongs to exactly one part.
    const double s0 = std::max(double(g.t_in), double(g.t_grid) + step * double(i));
    const double s1 = std::min(double(g.t_out), double(g.t_grid) + step * double(i + 1));
    return part.owns((ray.origin + ray.dir * (0.5 * (s0 + s1))) / spacing);
}

RayGeometry part_ray_geometry(const Ray& ray, const RayGeometry& g, const VolumePart& part, glm::dvec3 spacing,
                              double step) {
    if (g.n == 0) return g;
    auto owns = [&](std::uint32_t i) { return part_owns_sample(ray, g, part, spacing, step, i); };
    // A first guess from the ray clipped to the owned box (its border faces out to the whole
    // box), a step wider each way; the exact test then moves each end by a sample or two.
    const Box whole = data_box(part.whole_dims, spacing);
    Box owned{glm::dvec3(part.owned.lo) * spacing, glm::dvec3(part.owned.hi) * spacing};
    for (int a = 0; a < 3; ++a) {
        if (part.on_border(a, false)) owned.lo[a] = whole.lo[a];
        if (part.on_border(a, true)) owned.hi[a] = whole.hi[a];
    }
    double t0, t1;
    if (!clip_ray(ray, owned, t0, t1)) return {};
    const double n = double(g.n);
    auto index = [&](double t) { return std::uint32_t(std::clamp(std::floor((t - double(g.t_grid)) / step), 0.0, n)); };
    std::uint32_t a = index(t0 - step), b = std::min(g.n, index(t1 + step) + 1);
    while (a > 0 && owns(a - 1)) --a;
    while (a < b && !owns(a)) ++a;
    while (b < g.n && owns(b)) ++b;
    while (b > a && !owns(b - 1)) --b;
    if (a >= b) return {};
    RayGeometry run;
    run.lead = a > 0;
    const std::uint32_t first = a - (run.lead ? 1 : 0);
    run.t_grid = float(double(g.t_grid) + step * double(first));
    run.t_in = first == 0 ? g.t_in : run.t_grid;
    run.n = b - first;
    run.open_back = b < g.n;
    run.t_out = run.open_back ? float(double(run.t_grid) + step * double(run.n)) : g.t_out;
    return run;
}

}  // namespace vs
