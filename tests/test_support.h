// Small scene builders shared by the test suites.
#pragma once

#include <cmath>
#include <limits>
#include <ostream>
#include <random>
#include <type_traits>

#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"

namespace vs::testing {

// A scene with ambient-only shading (S = 1), white colour and no depth cue:
// pixels then read directly as accumulated opacity.
inline Scene ambient_scene(int width, int height) {
    Scene s;
    s.image.width = width;
    s.image.height = height;
    s.lighting.ka = 1.0;
    s.lighting.kd = 0.0;
    s.lighting.ks = 0.0;
    s.lighting.depth_cue = false;
    s.colour_map.explicit_keys() = {{-1e9, {1, 1, 1}}, {1e9, {1, 1, 1}}};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

// A constant opacity a0 per voxel step over every value.
inline OpacityMapSettings constant_opacity(double a0) {
    return {OpacityPoints{{-1e9, a0}, {1e9, a0}}, OpacityInterpolation::linear};
}

// The image the scene gives without any cache: what every cached path must equal.
inline Image uncached_image(Scene s, const VolumePtr& volume) {
    s.render.cache = false;
    return render_once(s, volume).image;
}

// `edited` rendered in the caches that rendering `base` (into new ones) left: the path the
// edit takes from there, and its image.
inline RenderResult render_after(const Scene& base, const Scene& edited, const VolumePtr& volume) {
    CancelToken never;
    RenderCaches caches;
    render(base, volume, caches, never);
    return render(edited, volume, caches, never);
}

// The opacity edit every cached-against-fresh check makes: point 3 to `alpha` and the matte's mn
// to `mn`. Rendered after `base`, it must re-composite (asserted) and equal an uncached fresh
// render of the edit within the cache's quantisation (1/255).
inline void expect_recomposite_matches_fresh(const Scene& base, const VolumePtr& volume, double alpha, double mn) {
    Scene edited = base;
    edited.opacity_map.explicit_points()[3].alpha = alpha;
    edited.matte.mn = mn;
    const RenderResult cached = render_after(base, edited, volume);
    ASSERT_EQ(cached.stats.path, RenderPath::recomposite);
    EXPECT_LT(compare_images(cached.image, uncached_image(edited, volume)).max_abs, 1.0 / 255);
}

// After rendering `base`, the overlay that `moved` (a seed edit) gives, and the full
// re-composite of `moved` in caches of their own: the two must be equal to the bit.
struct OverlayAndRecomposite {
    RenderResult overlay, recomposite;
};
inline OverlayAndRecomposite overlay_and_recomposite(const Scene& base, const Scene& moved, const VolumePtr& volume) {
    CancelToken never;
    RenderCaches overlay_caches, full_caches;
    render(base, volume, overlay_caches, never);
    RenderResult overlay = render(moved, volume, overlay_caches, never);
    render(base, volume, full_caches, never);
    Scene full = moved;
    full.render.overlay = false;
    return {std::move(overlay), render(full, volume, full_caches, never)};
}

// After rendering `base`, the seed edit `moved` must take the overlay path and give the full
// re-composite's image to the bit.
inline void expect_overlay_equals_recomposite(const Scene& base, const Scene& moved, const VolumePtr& volume) {
    const auto [overlay, recomposite] = overlay_and_recomposite(base, moved, volume);
    ASSERT_EQ(overlay.stats.path, RenderPath::overlay);
    ASSERT_EQ(recomposite.stats.path, RenderPath::recomposite);
    EXPECT_EQ(compare_images(overlay.image, recomposite.image).max_abs, 0.0);
}

// The head phantom at 64x64x32: small enough for hundreds of renders in a test.
inline const VolumePtr& small_head() {
    static const VolumePtr head = make_head_phantom({64, 64, 32});
    return head;
}

// A scene for small_head() with skin and bone maps, seen obliquely, matte off.
inline Scene small_head_scene(int pixels) {
    Scene s;
    s.image.width = s.image.height = pixels;
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.4, -1, 0.3));
    s.colour_map.explicit_keys() = {{0, {0, 0, 0}}, {1000, {0.9, 0.6, 0.5}}, {2400, {1, 1, 1}}};
    s.opacity_map.explicit_points() = {{0, 0}, {500, 0}, {800, 0.1}, {1000, 0}, {1600, 0}, {2400, 0.5}};
    s.matte.enabled = false;
    s.render.progressive = false;
    return s;
}

// small_head_scene with `n` seeds at x = 0, 1, 2, ... (radius 5), so a seed's x names it.
inline Scene scene_with_seeds(int n) {
    Scene s = small_head_scene(8);
    for (int i = 0; i < n; ++i) s.matte.seeds.push_back({glm::dvec3(i, 0, 0), 5.0});
    return s;
}

// A volume of random voxels of T over most of T's range (so signed types have negative voxels
// and the widening's sign matters), stored at its own width, with anisotropic spacing.
template <class T>
Volume random_typed_volume(glm::ivec3 n, unsigned seed) {
    std::mt19937 rng(seed);
    const bool is_float = std::is_floating_point_v<T>;
    std::uniform_real_distribution<double> u(is_float ? -1000.0 : double(std::numeric_limits<T>::lowest()),
                                             is_float ? 3000.0 : double(std::numeric_limits<T>::max()));
    const std::size_t count = std::size_t(n.x) * n.y * n.z;
    VoxelStorage storage = VoxelStorage::allocate(storage_type_of<T>(), count);
    T* out = storage.mutable_as<T>();
    for (std::size_t i = 0; i < count; ++i) out[i] = T(u(rng));
    return Volume(n.x, n.y, n.z, {1.0, 0.7, 2.0}, std::move(storage), ScalarType::u16, "typed");
}

inline bool finite_pixels(const Image& im) {
    for (const auto& p : im.pixels)
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    return true;
}

}  // namespace vs::testing

namespace vs {
// GoogleTest prints a failing path by its name rather than as bytes.
inline void PrintTo(RenderPath path, std::ostream* os) { *os << to_string(path); }
}  // namespace vs
