// Everything a frame needs, resolved once from the scene: camera, box, shader, matte, maps.
// Everything in it is in grid space (core/README.md, Coordinates): the scene's world-space
// camera, seeds, cut and light are carried there once, in make_render_setup.
#pragma once

#include <memory>
#include <string>

#include "core/labels/label_look.h"
#include "core/view/camera.h"
#include "core/view/ray_geometry.h"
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
    // A part of a whole grid (Volume::part): everything above is in the whole grid's space and
    // `box` is the whole grid's, the samplers subtract `voxel_offset` (the whole-grid index of
    // the part's first voxel) to find the part's voxels, rays sample only the part's own run
    // (ray_geometry), and there is no background: the image is partial.
    const VolumePart* part = nullptr;
    glm::vec3 voxel_offset{0.0f};
    glm::vec3 background{0.0f};
    // The step in voxel steps dt0 as the scene gives it (step / voxel_step need not round back
    // to it), for the opacity correction's law; set with `step`.
    double step_voxels = 0.5;
    // A label map drawn with the volume, on its grid (core/README.md, Labels), or null.
    const LabelLayer* labels = nullptr;

    // The volume's rigid map between grid space (where everything here lives) and world space:
    // a part's is the whole grid's.
    const PhysicalSpace& space() const { return part ? part->whole_space : volume->physical_space(); }

    // Where the pixel ray meets the box, and for a part the run of its samples the part owns.
    RayGeometry ray_geometry(const Ray& ray) const;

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

// Whether sample `i` of whole-ray geometry `g` (for a grid of `spacing`, sampled every `step`)
// is `part`'s: its midpoint, in double, lies in the part's owned box. Every part computes the
// same numbers, so each sample is exactly one part's.
bool part_owns_sample(const Ray& ray, const RayGeometry& g, const VolumePart& part, glm::dvec3 spacing, double step,
                      std::uint32_t i);

// The run of whole-ray geometry `g` whose samples `part` owns (RayGeometry: with a lead sample
// before it unless it starts the ray); no samples (n = 0) where the part holds none of them.
RayGeometry part_ray_geometry(const Ray& ray, const RayGeometry& g, const VolumePart& part, glm::dvec3 spacing,
                              double step);

// Builds the setup for `scene` over `volume`; the scene must have passed validate_scene. The
// seeds' own classifications come from `seed_maps` where it holds them (and are kept there).
// `labels`, the label map drawn (RenderPolicy::labels), must be drawable (label_layer_problem:
// a SceneError otherwise); without one the matte's label rules are dropped.
std::unique_ptr<RenderSetup> make_render_setup(const Scene& scene, VolumePtr volume,
                                               SeedMapsCache* seed_maps = nullptr, const LabelLayer* labels = nullptr);

// Why `labels` cannot be drawn over `volume` (not on its grid, or `volume` a part of a
// data-parallel render), or empty when they can.
std::string label_layer_problem(const LabelLayer& labels, const Volume& volume);

}  // namespace vs
