// Sequence files: a JSON list of steps, each a set of scene overrides and an optional output.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/scene.h"

namespace vs {

struct SequenceStep {
    Scene scene;
    std::string out;  // empty: rendered for its statistics only
};

// Reads every step of `sequence` (`[{"set": {"key.path": value, ...}, "out": FILE}, ...]`):
// each step's overrides apply on top of the previous step's scene, starting from `scene_json`;
// `adjust` (which may be empty) then changes the step's scene (the CLI's --volume/--reference)
// before it is validated. The whole list is read before anything renders, so a typo in step 5
// costs nothing. Throws SceneError naming the step ("sequence step 3: ...").
std::vector<SequenceStep> read_sequence_steps(const nlohmann::json& sequence, const nlohmann::json& scene_json,
                                              const std::string& base_dir,
                                              const std::function<void(Scene&)>& adjust = {});

}  // namespace vs
