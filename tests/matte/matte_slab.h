// The matte tests' scene: a uniform slab seen along +y with one seed, whose pixels are line integrals.
#pragma once

#include "test_support.h"

namespace vs::testing {

// A uniform block 32 x 64 x 32 (value 1) seen along +y, one world unit per pixel, ambient only,
// background black: a pixel is the composite of the classification along its ray.
constexpr double kSlabA0 = 0.05;                  // the global opacity per voxel step
inline const glm::dvec3 kSlabSeed(16, 31.5, 15);  // on the ray of pixel (16, 16)

inline const VolumePtr& slab() {
    static const VolumePtr slab = make_uniform_phantom({32, 64, 32}, 1.0f);
    return slab;
}

// A scene for slab(): the matte on (mn 0.2, mx 1.6) with a seed of radius 10 at kSlabSeed.
inline Scene slab_matte_scene(bool cache) {
    Scene s = ambient_scene(32, 32);
    s.camera.eye_dir = {0, -1, 0};
    s.camera.up = {0, 0, 1};
    s.camera.height = 32.0;
    s.opacity_map = constant_opacity(kSlabA0);
    s.matte.enabled = true;
    s.matte.mn = 0.2;
    s.matte.mx = 1.6;
    s.matte.seeds = {{kSlabSeed, 10.0}};
    s.render.cache = cache;
    return s;
}

}  // namespace vs::testing
