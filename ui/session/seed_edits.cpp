// The seed edits and their selection rule.
#include "seed_edits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vs::ui {
namespace {

bool in_range(const Scene& scene, int i) { return i >= 0 && i < int(scene.matte.seeds.size()); }

}  // namespace

Seed* selected_seed(Scene& scene, const SeedTool& tool) {
    return in_range(scene, tool.selected) ? &scene.matte.seeds[std::size_t(tool.selected)] : nullptr;
}

void select_seed(const Scene& scene, SeedTool& tool, int i) { tool.selected = in_range(scene, i) ? i : -1; }

void add_seed(Scene& scene, SeedTool& tool, glm::dvec3 p) {
    scene.matte.enabled = true;
    scene.matte.seeds.push_back({p, tool.new_radius});
    tool.selected = int(scene.matte.seeds.size()) - 1;
}

bool move_seed(Scene& scene, SeedTool& tool, int i, glm::dvec3 p) {
    if (!in_range(scene, i)) return false;
    scene.matte.seeds[std::size_t(i)].position = p;
    tool.selected = i;
    return true;
}

void plant_seed(Scene& scene, SeedTool& tool, glm::dvec3 p, bool add) {
    if (add || scene.matte.seeds.empty()) return add_seed(scene, tool, p);
    scene.matte.enabled = true;
    move_seed(scene, tool, in_range(scene, tool.selected) ? tool.selected : 0, p);
}

bool delete_seed(Scene& scene, SeedTool& tool, int i) {
    if (!in_range(scene, i)) return false;
    auto& seeds = scene.matte.seeds;
    seeds.erase(seeds.begin() + i);
    const int n = int(seeds.size());
    if (tool.selected > i) tool.selected -= 1;            // the same seed, one place earlier
    else if (tool.selected == i) tool.selected = std::min(i, n - 1);  // its successor, else the last
    if (!in_range(scene, tool.selected)) tool.selected = -1;
    if (tool.maps_seed > i) tool.maps_seed -= 1;
    else if (tool.maps_seed == i) tool.maps_seed = -1;
    return true;
}

void set_radius(Scene& scene, SeedTool& tool, double radius) {
    tool.new_radius = radius;
    if (Seed* s = selected_seed(scene, tool)) s->radius = radius;
}

SeedTool seed_tool_for(const Scene& scene, const Volume& volume) {
    const auto& seeds = scene.matte.seeds;
    SeedTool tool;
    tool.selected = seeds.empty() ? -1 : 0;
    tool.new_radius = !seeds.empty() && std::isfinite(seeds[0].radius)
                          ? seeds[0].radius
                          : 0.1 * glm::length(volume.world_extent());
    return tool;
}

}  // namespace vs::ui
