// What the scene, sequence and override fuzzers feed their input to, shared with the crash replay.
#pragma once

#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_sequence.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/json_depth.h"

namespace vs::fuzz {

// `kind` is "scene" (the text is a scene file), "sequence" (a sequence file) or "set" (the text
// of one --set override on the default scene). A bad input must end in a clean refusal
// (a JsonFile problem or a SceneError); anything else escapes and the fuzzer reports it. A
// scene that is accepted must also survive being written and read back.
inline void feed_scene_text(const std::string& kind, std::string_view text) {
    try {
        if (kind == "set") {
            nlohmann::json j = scene_to_json(default_scene());
            apply_override(j, std::string(text));
            validate_scene(scene_from_json(j));
            return;
        }
        const JsonFile file = parse_json_text(text);
        if (!file.value) return;
        if (kind == "sequence") {
            read_sequence_steps(*file.value, scene_to_json(default_scene()), "/nonexistent");
            return;
        }
        const Scene scene = scene_from_json(*file.value, "/nonexistent");
        validate_scene(scene);
        try {
            validate_scene(scene_from_json(scene_to_json(scene), "/nonexistent"));
        } catch (const SceneError& e) {
            std::fprintf(stderr, "an accepted scene did not read back: %s\n", e.what());
            std::abort();
        }
    } catch (const SceneError&) {
        // the expected answer to a bad scene
    }
}

}  // namespace vs::fuzz
