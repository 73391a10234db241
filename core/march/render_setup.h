// Everything a frame needs, resolved once from the scene: camera, box, shader, matte, maps.
// Everything in it is in grid space (core/README.md, Coordinates): the scene's world-space
// camera, seeds, cut and light are carried there once, in make_render_setup.
#pragma once

#include <memory>

#include "core/view/camera.h"
#include "core/matte/matte.h"
#include "core/scene/scene.h"
#include "core/march/seed_maps.h"
#include "core/march/shade_table.h"
#include "core/march/shading.h"
#include "core/maps/transfer_function.h"

namespace vs {

struct RenderSetup {
    const Scene* scene;
    VolumePtr volume;
    Box box;
    Camera camera;
    Shader shader;
    Matte matte;
    ColourFunction colour;
    OpacityFunction opacity;
    ClassificationTable table;
    glm::dvec3 spacing;
    double voxel_step;   // dt0, world units
    double step;         // sample spacing, world units
    double ert;          // transmittance below which a composite may stop (0 = never)
    bool reference;
    bool preintegrated;  // sampling.preintegrated, never in the reference mode
    SeedMaps seed_maps;  // the seeds' own maps (none when no seed has any)
    // The frame's shade table over normal codes, which the float paths shade through (set by
    // the renderer's frame); null: shade in float from the gradient, as the reference does.
    const ShadeTable* shade_table = nullptr;

    // The volume's rigid map between grid space (where everything here lives) and world space.
    const PhysicalSpace& space() const { return volume->physical_space(); }

    // Depth-cue distance d(p) in [0,1] inside the volume (core/README.md, Coordinates).
    double depth(glm::dvec3 p) const {
        const double r = box.bounding_radius();
        return r > 0 ? (glm::dot(p - box.centre(), camera.forward()) + r) / (2.0 * r) : 0.0;
    }
};

// The table whose transparency a sample's zero opacity is read from: the global one, or where
// `seed_maps` (samples that may see a seed's own maps), the global one covering the seeds' maps.
inline const ClassificationTable& visibility_table(const RenderSetup& s, bool seed_maps) {
    return seed_maps && s.seed_maps.coverage ? *s.seed_maps.coverage : s.table;
}

// Builds the setup for `scene` over `volume`; the scene must have passed validate_scene. The
// seeds' own classifications come from `seed_maps` where it holds them (and are kept there).
std::unique_ptr<RenderSetup> make_render_setup(const Scene& scene, VolumePtr volume,
                                               SeedMapsCache* seed_maps = nullptr);

}  // namespace vs
