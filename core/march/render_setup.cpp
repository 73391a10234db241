// Resolves a validated scene into the objects the ray marcher reads on every sample.
#include "render_setup.h"

#include <stdexcept>

namespace vs {

std::unique_ptr<RenderSetup> make_render_setup(const Scene& scene, VolumePtr volume, SeedMapsCache* seed_maps) {
    if (!volume) throw std::logic_error("make_render_setup: no volume");
    const Volume& v = *volume;
    const Box box = data_box(v);
    const double dt0 = v.voxel_step();
    const ValueRange range = v.range();
    // The one place world space meets grid space: the camera (its defaults framing the world
    // box), the seeds' centres and the cut normal move into grid space by the rigid map, so
    // distances, radii, steps and the depth cue are unchanged and the kernels never know.
    const PhysicalSpace& space = v.physical_space();
    const Camera camera =
        world_camera(scene.camera, scene.image.width, scene.image.height, v).in_grid_space(space);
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
    auto setup = std::unique_ptr<RenderSetup>(new RenderSetup{
        &scene, std::move(volume), box, camera, shader, std::move(matte),
        std::move(colour), std::move(opacity), std::move(table), v.spacing(), dt0,
        (reference ? 1.0 / 16.0 : scene.sampling.step) * dt0, reference ? 0.0 : scene.render.ert,
        reference, scene.sampling.preintegrated && !reference});
    // The seeds' pairs take the same gamma0, step and desaturation as the global ones
    // (build_composite_tables), though the blend reads only their `equivalent` table.
    const Matte& m = setup->matte;
    setup->seed_maps = build_seed_maps(m, scene, setup->table, range, setup->preintegrated,
                                       m.active ? float(m.gamma(0.0)) : 1.0f, float(setup->step / dt0),
                                       m.active && m.desaturate, seed_maps);
    return setup;
}

}  // namespace vs
