// docs/scenes.md's table of scene keys, generated from the field table (vseeds-render --list-keys).
#include <algorithm>

#include "core/scene/scene_fields.h"
#include "core/scene_file/scene_json.h"

namespace vs {
namespace {

// Markdown table cells may not hold a bare "|".
std::string cell(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

std::string scene_keys_markdown() {
    const nlohmann::json defaults = scene_to_json(Scene{});
    std::string md = "| key | type | default | range | a change redoes | meaning |\n|---|---|---|---|---|---|\n";
    for (const SceneField& f : scene_fields()) {
        std::string pointer = "/" + std::string(f.key);
        std::replace(pointer.begin(), pointer.end(), '.', '/');
        const nlohmann::json::json_pointer at(pointer);
        const std::string value = defaults.contains(at) ? "`" + defaults[at].dump() + "`" : "";
        md += "| `" + std::string(f.key) + "` | " + cell(field_type_text(f)) + " | " + cell(value) + " | " +
              (f.range.limits() ? cell(f.range.text()) : "") + " | " + invalidates_name(f.invalidates) + " | " +
              cell(f.doc) + " |\n";
    }
    return md;
}

}  // namespace vs
