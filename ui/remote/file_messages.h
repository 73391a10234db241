// The server's file list and its scene files as the protocol carries them (list_files and
// read_scene): requests and answers as JSON, every field checked; both ends use these.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ui/session/file_browser_model.h"

namespace vs::server {

// The welcome's `features` names what a server answers beyond protocol 2's first questions, so
// a client asks only what the server it met can answer (an older server has none of these).
inline constexpr const char* kListFilesFeature = "list_files";
inline constexpr const char* kReadSceneFeature = "read_scene";
inline constexpr const char* kCompletedFeature = "completed";
// True when `welcome` lists `feature`.
bool welcome_offers(const nlohmann::json& welcome, const std::string& feature);

// A folder of the server's (absolute, or relative to the root it lists; empty: the root).
struct FilesRequest {
    std::string path;
    bool all_files = false;  // false: only what the loaders read (volumes, DICOM folders, scenes)
};
nlohmann::json files_request_json(const FilesRequest& request);
FilesRequest parse_files_request(const nlohmann::json& fields);

// A listed folder: its canonical path, the root the server lists below, and its entries in the
// explorer's order (ui/session/file_browser_model.h).
struct ServerFolder {
    std::string path, root;
    std::vector<ui::BrowserEntry> entries;
};
nlohmann::json folder_answer_json(const ServerFolder& folder);
ServerFolder parse_folder_answer(const nlohmann::json& fields);

// The kinds' names on the wire: folder, dicom_folder, volume, scene, other.
const char* entry_kind_name(ui::EntryKind kind);

// read_scene: a scene file of the server's, answered by `scene` (complete, scene_to_json) once
// the server has read it and checked that it shows the volume the server holds.
nlohmann::json read_scene_request_json(const std::string& path);
std::string parse_read_scene_request(const nlohmann::json& fields);

}  // namespace vs::server
