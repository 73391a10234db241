// Reading and writing the list_files and read_scene messages, every field checked.
#include "file_messages.h"

#include <algorithm>

#include "query_messages.h"

namespace vs::server {

using nlohmann::json;

namespace {

constexpr std::pair<ui::EntryKind, const char*> kKinds[] = {{ui::EntryKind::folder, "folder"},
                                                           {ui::EntryKind::dicom_folder, "dicom_folder"},
                                                           {ui::EntryKind::volume, "volume"},
                                                           {ui::EntryKind::scene, "scene"},
                                                           {ui::EntryKind::other, "other"}};

ui::EntryKind parse_kind(const json& j) {
    if (j.is_string())
        for (const auto& [kind, name] : kKinds)
            if (j.get<std::string>() == name) return kind;
    throw QueryError("an entry's \"kind\" must be folder, dicom_folder, volume, scene or other, not " + j.dump());
}

std::string string_field(const json& j, const char* key, bool required) {
    if (!j.contains(key)) {
        if (required) throw QueryError(std::string("\"") + key + "\" is missing");
        return {};
    }
    if (!j[key].is_string()) throw QueryError(std::string("\"") + key + "\" must be a string");
    return j[key].get<std::string>();
}

}  // namespace

bool welcome_offers(const json& welcome, const std::string& feature) {
    const json f = welcome.is_object() ? welcome.value("features", json::array()) : json::array();
    return f.is_array() && std::find(f.begin(), f.end(), json(feature)) != f.end();
}

const char* entry_kind_name(ui::EntryKind kind) {
    for (const auto& [k, name] : kKinds)
        if (k == kind) return name;
    return "other";
}

json files_request_json(const FilesRequest& r) { return {{"path", r.path}, {"all_files", r.all_files}}; }

FilesRequest parse_files_request(const json& j) {
    FilesRequest r;
    r.path = string_field(j, "path", false);
    if (j.contains("all_files")) {
        if (!j["all_files"].is_boolean()) throw QueryError("\"all_files\" must be true or false");
        r.all_files = j["all_files"].get<bool>();
    }
    return r;
}

json folder_answer_json(const ServerFolder& f) {
    json entries = json::array();
    for (const ui::BrowserEntry& e : f.entries)
        entries.push_back({{"name", e.name}, {"kind", entry_kind_name(e.kind)}, {"bytes", e.bytes}});
    return {{"path", f.path}, {"root", f.root}, {"entries", std::move(entries)}};
}

ServerFolder parse_folder_answer(const json& j) {
    ServerFolder f;
    f.path = string_field(j, "path", true);
    f.root = string_field(j, "root", true);
    const json entries = j.value("entries", json());
    if (!entries.is_array()) throw QueryError("\"entries\" must be an array");
    for (const json& e : entries) {
        if (!e.is_object()) throw QueryError("each entry must be {name, kind, bytes}");
        ui::BrowserEntry out;
        out.name = string_field(e, "name", true);
        if (out.name.empty() || out.name.find('/') != std::string::npos || out.name == "." || out.name == "..")
            throw QueryError("an entry's \"name\" must be one file name, not \"" + out.name + "\"");
        out.kind = parse_kind(e.value("kind", json()));
        const json bytes = e.value("bytes", json(0));
        if (!bytes.is_number_unsigned() && !(bytes.is_number_integer() && bytes.get<long long>() >= 0))
            throw QueryError("an entry's \"bytes\" must be a whole number of bytes");
        out.bytes = bytes.get<std::uint64_t>();
        f.entries.push_back(std::move(out));
    }
    return f;
}

json read_scene_request_json(const std::string& path) { return {{"path", path}}; }

std::string parse_read_scene_request(const json& j) {
    std::string path = string_field(j, "path", true);
    if (path.empty()) throw QueryError("\"path\" must name a scene file");
    return path;
}

}  // namespace vs::server
