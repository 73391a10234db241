// Sequence files: a JSON list of steps, each a set of scene overrides and an optional output.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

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

// The volume each step renders: `volume`, loaded for `scene`, wherever the step's volume
// settings equal the scene's (so a camera sweep never reloads), else what `load` gives for the
// step's scene.
std::vector<VolumePtr> step_volumes(const Scene& scene, const VolumePtr& volume, const std::vector<SequenceStep>& steps,
                                    const std::function<VolumePtr(const Scene&)>& load);

}  // namespace vs
