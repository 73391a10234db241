// Seeds with their own maps: planting with focus maps, own/global, and the Maps panel's target.
#include "seed_maps.h"

#include <algorithm>
#include <utility>

#include "core/maps/transfer_function.h"
#include "core/seeds/focus_maps.h"
#include "ui/session/first_seed.h"

namespace vs::ui {
namespace {

bool in_range(const Scene& scene, int i) { return i >= 0 && i < int(scene.matte.seeds.size()); }

}  // namespace

bool has_own_maps(const Seed& seed) { return seed.opacity_map || seed.colour_map; }

bool give_focus_maps(Scene& scene, const Volume& volume, int i) {
    LocalVoxels local;
    return give_focus_maps(scene, local, volume, i);
}

bool give_focus_maps(Scene& scene, VoxelSource& voxels, const Volume& volume, int i) {
    if (!in_range(scene, i)) return false;
    Seed& seed = scene.matte.seeds[std::size_t(i)];
    std::optional<FocusMaps> maps = voxels.focus_maps(volume, seed.position, seed.radius, i);
    if (!maps) return false;
    seed.opacity_map = std::move(maps->opacity);
    seed.colour_map = std::move(maps->colour);
    return true;
}

bool use_global_maps(Scene& scene, int i) {
    if (!in_range(scene, i) || !has_own_maps(scene.matte.seeds[std::size_t(i)])) return false;
    Seed& seed = scene.matte.seeds[std::size_t(i)];
    seed.opacity_map.reset();
    seed.colour_map.reset();
    return true;
}

void plant_focused_seed(Scene& scene, const Volume& volume, SeedTool& tool, glm::dvec3 p) {
    LocalVoxels local;
    plant_focused_seed(scene, local, volume, tool, p);
}

bool plant_focused_seed(Scene& scene, VoxelSource& voxels, const Volume& volume, SeedTool& tool, glm::dvec3 p) {
    apply_first_seed_defaults(scene, volume, tool);
    add_seed(scene, tool, p);
    const bool focused = give_focus_maps(scene, voxels, volume, tool.selected);
    tool.maps_seed = tool.selected;
    return focused;
}

int maps_target(const Scene& scene, const SeedTool& tool) {
    return in_range(scene, tool.maps_seed) && has_own_maps(scene.matte.seeds[std::size_t(tool.maps_seed)])
               ? tool.maps_seed
               : -1;
}

std::string maps_target_label(const Scene& scene, const SeedTool& tool, int target) {
    return target < 0 ? "Global maps" : "Seed " + std::to_string(seed_number(scene, tool, target)) + "'s maps";
}

const OpacityMapSettings& target_opacity_map(const Scene& scene, int target) {
    if (!in_range(scene, target)) return scene.opacity_map;
    const auto& own = scene.matte.seeds[std::size_t(target)].opacity_map;
    return own ? *own : scene.opacity_map;
}

const ColourMapSettings& target_colour_map(const Scene& scene, int target) {
    if (!in_range(scene, target)) return scene.colour_map;
    const auto& own = scene.matte.seeds[std::size_t(target)].colour_map;
    return own ? *own : scene.colour_map;
}

void set_target_opacity_map(Scene& scene, int target, OpacityMapSettings map) {
    if (in_range(scene, target)) scene.matte.seeds[std::size_t(target)].opacity_map = std::move(map);
    else scene.opacity_map = std::move(map);
}

void set_target_colour_map(Scene& scene, int target, ColourMapSettings map) {
    if (in_range(scene, target)) scene.matte.seeds[std::size_t(target)].colour_map = std::move(map);
    else scene.colour_map = std::move(map);
}

std::optional<glm::dvec3> seed_swatch(const Scene& scene, int i, ValueRange range) {
    if (!in_range(scene, i) || !has_own_maps(scene.matte.seeds[std::size_t(i)])) return std::nullopt;
    const OpacityFunction opacity(target_opacity_map(scene, i), range);
    // The middle of the span where the opacity is at its peak (a focus band's plateau).
    double lo = 0.5 * (double(range.min) + double(range.max)), hi = lo, peak = -1.0;
    for (const OpacityPoint& p : opacity.points()) {
        if (p.alpha > peak) lo = p.value;
        if (p.alpha >= peak) hi = p.value;
        peak = std::max(peak, p.alpha);
    }
    return ColourFunction(target_colour_map(scene, i), range)(0.5 * (lo + hi));
}

}  // namespace vs::ui
