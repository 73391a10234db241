// Where the explorer saves and exports: whether a scene file is the user's own session, the
// Save As proposal, absolute export paths in the session's folder, and the explorer's own part
// of a session (slice plane, selected seed, seed numbers) in a file beside the scene. No ImGui or GL here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/view/slice.h"

namespace vs::ui {

// A typed, pasted or dropped path without the blanks and quotes around it.
std::string trimmed_path(std::string path);

// True for a name ending in .json (any case): the explorer opens it as a scene file.
bool is_scene_file_path(const std::string& path);

// True when Save may overwrite `path` without asking: it is not inside a folder named
// "assets" (the examples shipped with VolumeSeeds) and, if it exists, it can be written.
bool is_users_own_session(const std::string& path);

// The file Save As proposes for a scene first opened from `path` (empty: none): the same name
// in the working folder, or with "-mine" added when that is the same file; never a shipped one.
std::string save_as_proposal(const std::string& path, const std::string& working_folder);

// `path` made absolute against the session's folder (the scene file's folder when there is a
// session, else `working_folder`); an empty path becomes "<scene stem>.png" there.
std::string export_path_for(const std::string& path, const std::string& scene_path, const std::string& working_folder);

// The explorer's part of a session, which the scene format does not carry.
struct SessionView {
    std::optional<SlicePlane> plane;
    int selected = -1;
    std::vector<int> seed_numbers;  // the seeds' numbers (ui/session/seed_edits.h); empty: 1, 2, ...
    // "HOST:PORT" of the vseeds-server the session was saved from (empty: saved from a local
    // volume). The scene then names the volume by the server's path, which may not exist here.
    std::string server;
};

// "NAME.explorer.json" beside "NAME.json" (or beside any other name).
std::string session_view_path(const std::string& scene_path);
// Written atomically; throws std::runtime_error naming the file.
void save_session_view(const std::string& scene_path, const SessionView& view);
// Nullopt when there is no such file; a damaged one is ignored (the scene still opens).
std::optional<SessionView> load_session_view(const std::string& scene_path);

}  // namespace vs::ui
