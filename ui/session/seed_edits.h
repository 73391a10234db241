// Every seed edit the explorer makes (add, move, delete, select, set radius), with one rule for
// which seed is selected afterwards, so every pane and key binding agrees. No ImGui or GL here.
//
// The rule: the seed an operation touches becomes the selected one. Deleting a seed keeps the
// selected seed selected when it was another one; deleting the selected seed selects the seed
// that took its place in the list, else the one before it, else none.
//
// Seeds keep their numbers: seed 2 stays "seed 2" when seed 1 is deleted, and a new seed gets one
// more than the highest number given since the scene was opened, never one given before, even to
// a seed that was deleted or undone: the status line and the history name seeds by number, so a
// number names one seed while the scene is open (docs/explorer.md, "Seeds").
#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs::ui {

// The selection, the radius new seeds get and the seeds' numbers; `selected` is an index into the
// scene's seeds or -1. Functions below take the scene whose seeds it indexes.
struct SeedTool {
    int selected = -1;
    double new_radius = 20.0;
    std::vector<int> numbers;  // seed i's number, numbers[i]; 1, 2, ... when they do not fit the scene
    int next_number = 1;       // the number the next new seed gets
    int maps_seed = -1;  // the seed whose own maps the Maps panel edits; -1: the global maps
};

// The number seed i is shown with.
int seed_number(const Scene& scene, const SeedTool& tool, int i);

// The numbers of all the scene's seeds (1, 2, ... where the tool's do not fit the scene).
std::vector<int> seed_numbers(const Scene& scene, const SeedTool& tool);

// Takes `numbers` (from a session file or an undo step) when they fit the scene's seeds (as many,
// positive, distinct), else numbers the seeds 1, 2, ...; the next new seed's number stays above
// every number used.
void set_seed_numbers(const Scene& scene, SeedTool& tool, std::vector<int> numbers);

// The selected seed, or null when there is none (or the index no longer fits the scene).
Seed* selected_seed(Scene& scene, const SeedTool& tool);

// Selects seed i; an index out of range selects none.
void select_seed(const Scene& scene, SeedTool& tool, int i);

// Appends a seed of the tool's radius at p and selects it; turns the matte on.
void add_seed(Scene& scene, SeedTool& tool, glm::dvec3 p);

// Moves seed i to p and selects it; false (and nothing changes) when i is out of range.
bool move_seed(Scene& scene, SeedTool& tool, int i, glm::dvec3 p);

// A click's seed: a new one at p when `add` or there is none, else the selected seed (or the
// first) moved to p. Turns the matte on.
void plant_seed(Scene& scene, SeedTool& tool, glm::dvec3 p, bool add);

// Removes seed i (see the rule above; the Maps panel's seed follows its seed, or goes back to
// the global maps when that seed is deleted); false when i is out of range.
bool delete_seed(Scene& scene, SeedTool& tool, int i);

// Sets the radius new seeds get, and the selected seed's (kInf for an infinite one).
void set_radius(Scene& scene, SeedTool& tool, double radius);

// The tool for a newly opened scene: its first seed selected, new seeds that seed's size (or,
// without a finite one, a tenth of the volume's diagonal; the volume must be loaded).
SeedTool seed_tool_for(const Scene& scene, const Volume& volume);

}  // namespace vs::ui
