// The JSON nesting scan and whole-file reading for JSON inputs.
#include "json_depth.h"

#include <fstream>
#include <iterator>

namespace vs {

std::optional<std::string> json_depth_problem(std::string_view text, int max_depth) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return "is nested deeper than " + std::to_string(max_depth) + " levels";
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

JsonFile read_json_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return {std::nullopt, true, "cannot be opened"};
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (auto problem = json_depth_problem(text)) return {std::nullopt, false, *problem};
    try {
        return {nlohmann::json::parse(text), false, ""};
    } catch (const nlohmann::json::parse_error& e) {
        return {std::nullopt, false, std::string("is not valid JSON: ") + e.what()};
    }
}

}  // namespace vs
