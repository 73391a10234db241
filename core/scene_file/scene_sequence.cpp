// Reading sequence steps: cumulative overrides, each step validated and named in errors.
#include "scene_sequence.h"

#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_json.h"

namespace vs {

using nlohmann::json;

namespace {

SequenceStep read_step(const json& step, const std::string& where, json& current, const std::string& base_dir,
                       const std::function<void(Scene&)>& adjust) {
    if (!step.is_object()) throw SceneError(where + " must be an object with \"set\" and \"out\"");
    for (const auto& item : step.items())
        if (item.key() != "set" && item.key() != "out") throw SceneError(where + ": unknown key \"" + item.key() + "\"");
    if (step.contains("set")) {
        if (!step["set"].is_object()) throw SceneError(where + ": \"set\" must be an object");
        apply_overrides(current, step["set"]);
    }
    if (step.contains("out") && !step["out"].is_string())
        throw SceneError(where + ": \"out\" must be a file name, got " + std::string(step["out"].type_name()));
    SequenceStep s{scene_from_json(current, base_dir), step.value("out", std::string())};
    if (adjust) adjust(s.scene);
    validate_scene(s.scene);
    return s;
}

}  // namespace

std::vector<SequenceStep> read_sequence_steps(const json& sequence, const json& scene_json,
                                              const std::string& base_dir,
                                              const std::function<void(Scene&)>& adjust) {
    if (!sequence.is_array()) throw SceneError("a sequence must be a JSON list of steps");
    std::vector<SequenceStep> steps;
    json current = scene_json;
    for (std::size_t i = 0; i < sequence.size(); ++i) {
        const std::string where = "sequence step " + std::to_string(i + 1);
        try {
            steps.push_back(read_step(sequence[i], where, current, base_dir, adjust));
        } catch (const SceneError& e) {
            const std::string what = e.what();
            throw SceneError(what.rfind(where, 0) == 0 ? what : where + ": " + what);
        }
    }
    return steps;
}

std::vector<VolumePtr> step_volumes(const Scene& scene, const VolumePtr& volume, const std::vector<SequenceStep>& steps,
                                    const std::function<VolumePtr(const Scene&)>& load) {
    std::vector<VolumePtr> volumes;
    volumes.reserve(steps.size());
    for (const SequenceStep& step : steps)
        volumes.push_back(same_voxels(step.scene.volume, scene.volume) ? volume : load(step.scene));
    return volumes;
}

}  // namespace vs
