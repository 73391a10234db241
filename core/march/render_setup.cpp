// Resolves a validated scene into the objects the ray marcher reads on every sample.
#include "render_setup.h"

#include <stdexcept>

namespace vs {

std::unique_ptr<RenderSetup> make_render_setup(const Scene& scene) {
    if (!scene.volume.data) throw std::logic_error("make_render_setup: the scene has no volume");
    const Volume& v = *scene.volume.data;
    const Box box = data_box(v);
    const double dt0 = v.voxel_step();
    const ValueRange range = v.range();
    Camera camera(scene.camera, scene.image.width, scene.image.height, box);

    const LightingSettings& l = scene.lighting;
    Shader shader{l.ka, l.kd, l.ks, l.m, l.two_sided, l.depth_cue, l.k,
                  camera.to_world(glm::normalize(l.light_dir)),
                  1e-6 * double(range.span()) / dt0};

    ColourFunction colour(scene.colour_map, range);
    OpacityFunction opacity(scene.opacity_map, range);
    ClassificationTable table(colour, opacity, range);
    const bool reference = scene.render.reference;
    return std::unique_ptr<RenderSetup>(new RenderSetup{
        &scene, scene.volume.data, box, camera, shader, Matte::from_scene(scene, dt0),
        std::move(colour), std::move(opacity), std::move(table), v.spacing(), dt0,
        (reference ? 1.0 / 16.0 : scene.sampling.step) * dt0, reference ? 0.0 : scene.render.ert,
        reference});
}

}  // namespace vs
