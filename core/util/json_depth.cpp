// The JSON nesting and duplicate-key checks and whole-file reading for JSON inputs.
#include "json_depth.h"
#include "text_file.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>
#include <vector>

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

namespace {

// Parses `text` (throwing nlohmann's parse_error when malformed), noting in `problem` the first
// key an object repeats: one pass for both jobs.
nlohmann::json parse_noting_duplicates(std::string_view text, std::optional<std::string>& problem) {
    using json = nlohmann::json;
    // The keys seen so far in each object being parsed, innermost last, and the key that led
    // into each level, so the message can name where the duplicate sits.
    std::vector<std::set<std::string>> seen;
    std::vector<std::string> trail;
    const json::parser_callback_t note_keys = [&](int depth, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start: seen.emplace_back(); break;
            case json::parse_event_t::object_end: seen.pop_back(); break;
            case json::parse_event_t::key: {
                const auto& key = parsed.get_ref<const std::string&>();
                trail.resize(std::size_t(std::max(depth, 1)));
                trail.back() = key;
                if (!seen.empty() && !seen.back().insert(key).second && !problem) {
                    std::string where;
                    // Levels with no key are arrays: "seeds[].r".
                    for (const auto& k : trail) where += k.empty() ? "[]" : (where.empty() ? "" : ".") + k;
                    problem = "has the key \"" + where + "\" twice (JSON keys must be unique)";
                }
                break;
            }
            default: break;
        }
        return true;
    };
    return json::parse(text, note_keys);
}

}  // namespace

std::optional<std::string> duplicate_key_problem(std::string_view text) {
    std::optional<std::string> problem;
    try {
        (void)parse_noting_duplicates(text, problem);
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;  // malformed: the real parse reports it
    }
    return problem;
}

JsonFile read_json_file(const std::string& path) {
    TextFile file = read_text_file(path, kMaxJsonBytes);
    if (!file.text) return {std::nullopt, file.unreadable, file.problem};
    return parse_json_text(*file.text);
}

JsonFile parse_json_text(std::string_view text) {
    if (auto problem = json_depth_problem(text)) return {std::nullopt, false, *problem};
    try {
        std::optional<std::string> duplicate;
        nlohmann::json value = parse_noting_duplicates(text, duplicate);
        if (duplicate) return {std::nullopt, false, *duplicate};
        return {std::move(value), false, ""};
    } catch (const nlohmann::json::exception& e) {
        // A syntax error, or a number too large for a double (1e400: out_of_range 406).
        return {std::nullopt, false, std::string("is not valid JSON: ") + e.what()};
    }
}

}  // namespace vs
