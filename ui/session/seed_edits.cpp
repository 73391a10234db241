// The seed edits and their selection rule.
#include "seed_edits.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace vs::ui {
namespace {

bool in_range(const Scene& scene, int i) { return i >= 0 && i < int(scene.matte.seeds.size()); }

bool numbers_fit(const Scene& scene, const std::vector<int>& numbers) {
    if (numbers.size() != scene.matte.seeds.size()) return false;
    std::vector<int> sorted = numbers;
    std::sort(sorted.begin(), sorted.end());
    return (sorted.empty() || sorted.front() > 0) && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

std::vector<int> one_to_n(std::size_t n) {
    std::vector<int> numbers(n);
    for (std::size_t i = 0; i < n; ++i) numbers[i] = int(i) + 1;
    return numbers;
}

}  // namespace

int seed_number(const Scene& scene, const SeedTool& tool, int i) {
    return numbers_fit(scene, tool.numbers) && in_range(scene, i) ? tool.numbers[std::size_t(i)] : i + 1;
}

std::vector<int> seed_numbers(const Scene& scene, const SeedTool& tool) {
    return numbers_fit(scene, tool.numbers) ? tool.numbers : one_to_n(scene.matte.seeds.size());
}

void set_seed_numbers(const Scene& scene, SeedTool& tool, std::vector<int> numbers) {
    tool.numbers = numbers_fit(scene, numbers) ? std::move(numbers) : one_to_n(scene.matte.seeds.size());
    for (const int n : tool.numbers) tool.next_number = std::max(tool.next_number, n + 1);
}

Seed* selected_seed(Scene& scene, const SeedTool& tool) {
    return in_range(scene, tool.selected) ? &scene.matte.seeds[std::size_t(tool.selected)] : nullptr;
}

void select_seed(const Scene& scene, SeedTool& tool, int i) { tool.selected = in_range(scene, i) ? i : -1; }

void add_seed(Scene& scene, SeedTool& tool, glm::dvec3 p) {
    set_seed_numbers(scene, tool, seed_numbers(scene, tool));
    tool.numbers.push_back(tool.next_number++);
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
    std::vector<int> numbers = seed_numbers(scene, tool);
    numbers.erase(numbers.begin() + i);
    seeds.erase(seeds.begin() + i);
    tool.numbers = std::move(numbers);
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
    set_seed_numbers(scene, tool, {});
    return tool;
}

}  // namespace vs::ui
