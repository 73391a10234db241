// The hand-written readers and writers of the field table's composite rows (map sources, seeds,
// the format tag): fields whose reading involves other fields or files.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scene/scene.h"

namespace vs {

struct CompositeField {
    const char* key;
    // Reads the value at `path`; `base_dir` is the scene file's folder.
    void (*read)(const nlohmann::json& value, const std::string& path, Scene& scene, const std::string& base_dir);
    // The value to save, or nothing when the key is left out (a map source not in use).
    std::optional<nlohmann::json> (*write)(const Scene& scene);
};

// The reader and writer of a composite row; throws std::logic_error for a key without one.
const CompositeField& composite_field(const std::string& key);

// The checks across a section's keys, once they are read: one source per map. `path` names the
// section in messages.
void check_section(const std::string& section, const std::string& path, const nlohmann::json& j);

// Reads one section of the field table ("opacity_map") from `j` into `scene` by the same rules
// as a whole scene; `path` names it in messages ("matte.seeds[0].opacity_map"). A seed's own
// maps are read so, into a scratch scene. (In scene_reader.cpp.)
void read_scene_section(const nlohmann::json& j, const std::string& section, const std::string& path, Scene& scene,
                        const std::string& base_dir);
// The keys of one section of `scene` as the scene writer writes them. (In scene_writer.cpp.)
nlohmann::json scene_section_to_json(const Scene& scene, const std::string& section);

// Before an override sets one source key of a map (`colour_map.preset`), removes the map's other
// source keys (and what belongs only to them, a template's params), so the new source replaces
// the old one instead of clashing with it.
void drop_other_sources(nlohmann::json& scene_json, const std::string& key);

}  // namespace vs
