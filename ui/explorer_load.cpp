// The explorer's load job: starts each load, shows its progress and takes its result in.
#include "explorer.h"

#include <algorithm>
#include <filesystem>
#include <utility>
#include <variant>

#include <imgui.h>

#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/view/standard_views.h"
#include "ui/session/change_words.h"
#include "ui/session/geometry_edits.h"
#include "ui/session/recent_files.h"
#include "ui/session/scene_edits.h"
#include "ui/session/seed_edits.h"
#include "ui/session/session_files.h"
#include "ui/session/view_actions.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// A session saved while connected names the volume by its path on the server's machine: when
// that cannot be read here, the message names the server that holds it, then the reader's words.
std::string failed_open_message(const LoadPurpose& purpose, const std::string& error) {
    const auto* scene_file = std::get_if<LoadSceneFile>(&purpose);
    const std::optional<SessionView> view = scene_file ? load_session_view(scene_file->path) : std::nullopt;
    if (!view || view->server.empty()) return error;
    return "The session's volume is held by the server at " + view->server + " and cannot be read here (" + error +
           "): connect to that server (vseeds --connect " + view->server +
           ", or File > Connect...) and open the session there, or put the volume at the same path here.";
}

}  // namespace

void Explorer::start_load(Scene scene, std::string label, LoadPurpose purpose) {
    load_ = Load{std::make_unique<VolumeLoadJob>(std::move(scene), std::move(label)), std::move(purpose)};
}

void Explorer::open_path(const std::string& raw_path) {
    const std::string path = trimmed_path(raw_path);
    if (path.empty()) return state.say("Type the path of a volume or a scene file to open.", true);
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    if (has_unsaved_changes()) return ask_before(PendingOpen{path});
    open_now(path);
}

// A failed open leaves the session as it was: the path field goes back to the file that is
// open, and the error stays in the message line.
void Explorer::open_now(const std::string& path) {
    if (open_over_connection(path)) return;
    use_local_worker();  // any other file opened here is rendered here, even while connected
    const std::string name = std::filesystem::path(path).filename().string();
    Scene s;
    LoadPurpose purpose;
    if (is_scene_file_path(path)) {
        try {
            s = load_scene_file(path);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
            state.files.open_path = state.files.opened_path;
            if (!state.volume) load_default_volume();
            return;
        }
        purpose = LoadSceneFile{path};
    } else {
        std::error_code ec;
        const std::filesystem::path abs = std::filesystem::absolute(path, ec);
        s.volume.path = ec ? path : abs.string();
        purpose = LoadVolumeFile{path};
    }
    state.say("Loading " + name + "...", false);
    start_load(std::move(s), name, std::move(purpose));
}

// With nothing open yet (no file given, or the first file failed) the explorer still shows
// something to explore: the default scene on the head phantom; an error message stays up.
void Explorer::load_default_volume() { start_load(initial_, "the head phantom", LoadDefaultScene{}); }

// The open file again with other volume settings (another frame of a 4-D file, or a geometry
// correction), read in the background like any volume; when it arrives only the data is
// swapped, so maps, seeds, the slicer and the undo history stay as they are. A geometry change
// carries the seeds onto the same voxels and shows the default view of the corrected volume.
void Explorer::reload_volume(const VolumeRequest& request) {
    if (!state.volume->holds_voxels())
        return state.say("The server holds this volume: another frame, spacing, origin or orientation needs it "
                         "opened again there.", true);
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    Scene s = state.scene;
    s.volume = request.volume;
    start_load(std::move(s), request.label, LoadReloadedVolume{});
}

void Explorer::cancel_load() {
    if (load_) load_->job->cancel();
}

void Explorer::poll_load() {
    if (!load_ || !load_->job->done()) return;
    const Load load = std::move(*load_);
    load_.reset();
    if (std::holds_alternative<LoadReloadedVolume>(load.purpose)) return take_reloaded_volume(*load.job);
    if (const auto* restored = std::get_if<LoadRestoredSnapshot>(&load.purpose))
        return take_restored_volume(*load.job, restored->snapshot);
    if (!load.job->result()) {
        state.say(failed_open_message(load.purpose, load.job->error()), true);
        state.files.open_path = state.files.opened_path;
        // With nothing open yet the explorer still shows something to explore.
        if (!state.volume && !load.job->cancelled()) load_default_volume();
        return;
    }
    take_opened_scene(*load.job, load.purpose);
}

void Explorer::take_reloaded_volume(VolumeLoadJob& job) {
    if (!job.result()) return state.say(job.error(), true);
    const VolumePtr data = job.result()->volume;
    const bool moved = carry_scene_to_geometry(state.scene, *state.volume, *data);
    state.volume = data;
    state.labels = job.result()->labels;
    state.scene.volume = job.result()->scene.volume;
    if (moved) {
        state.opened_camera = state.scene.camera;
        state.slicer = SlicerState{};
    }
    // An edit like any other: the history's earlier snapshots keep the old settings (and the old
    // geometry's world), and undoing to one reads the file with them again (restore()).
    state.edit();
    std::string text = "Showing " + job.label() +
                       (data->frame_count() > 1 ? " of " + std::to_string(data->frame_count()) : "") + " (" +
                       volume_size_words(*data) + ").";
    if (moved)
        for (const std::string& note : data->notes()) text += " Note: " + note + ".";
    state.say(text, false);
}

// The data an undo or redo asked for has arrived: the snapshot is restored whole over it (its
// seeds and camera are in that data's world already), and the slicer starts afresh if the
// geometry changed, as after the edit being undone.
void Explorer::take_restored_volume(VolumeLoadJob& job, const SceneSnapshot& s) {
    if (!job.result()) return state.say(job.error(), true);
    const VolumePtr data = job.result()->volume;
    const bool moved = data->physical_space() != state.volume->physical_space() || data->spacing() != state.volume->spacing();
    state.volume = data;
    state.labels = job.result()->labels;
    if (moved) {
        const SlicerLook look = state.slicer.look;
        state.slicer = SlicerState{};
        state.slicer.look = look;
        const Scene& scene = *s.scene;
        state.opened_camera =
            default_view(*data, double(scene.image.width) / double(std::max(scene.image.height, 1)), scene.camera);
    }
    restore_in_place(s);
    state.say("Back to " + job.label() + " (" + volume_size_words(*data) + ").", false);
    state.message.offer_flips = !data->physical_space().anatomical && !state.scene.volume.path.empty();
}

// A loaded volume and its scene replace the open ones whole (start_from_scene), and the file
// opened becomes the one shown and the newest recent file.
void Explorer::take_opened_scene(VolumeLoadJob& job, const LoadPurpose& purpose) {
    const auto* volume_file = std::get_if<LoadVolumeFile>(&purpose);
    const auto* scene_file = std::get_if<LoadSceneFile>(&purpose);
    LoadedScene loaded = std::move(*job.result());
    const bool first = !state.volume;
    std::string maps_note;
    if (volume_file)
        loaded.scene = scene_for_new_volume(first ? initial_ : state.scene, loaded, state.files.keep_maps, &maps_note);
    const bool keep_message = first && state.message.error;
    state.volume = std::move(loaded.volume);
    state.labels = std::move(loaded.labels);
    start_from_scene(std::move(loaded.scene), scene_file ? scene_file->path : std::string());
    if (scene_file) {
        take_opened_file(scene_file->path, true);
    } else {
        state.files.opened_scene.clear();
        take_opened_file(volume_file ? volume_file->path : std::string(), false);
    }
    if (!keep_message) {
        // A file that states no orientation may show upside down or mirrored: say so first, next
        // to the flips the message line then offers (a phantom's grid is its own, nothing to fix).
        const bool unoriented = !state.volume->physical_space().anatomical && !state.scene.volume.path.empty();
        std::string text = unoriented ? job.label() + " states no orientation: shown on its grid axes with +z up; flip it "
                                        "if it is upside down or mirrored. "
                                      : "";
        text += "Opened " + job.label() + " (" + volume_size_words(*state.volume) + ")" +
                (maps_note.empty() ? "" : "; " + maps_note) + ".";
        for (const std::string& note : state.volume->notes()) text += " Note: " + note + ".";
        if (state.labels)
            text += " Label map " + state.labels->map.name() + ": " + std::to_string(state.labels->map.present().size()) +
                    " labels.";
        state.say(text, false);
        state.message.offer_flips = unoriented;
    }
}

void Explorer::start_from_scene(Scene scene, const std::string& session_path) {
    state.scene = std::move(scene);
    state.opened_camera = state.scene.camera;
    state.seeds = seed_tool_for(state.scene, *state.volume);
    state.label_tool = LabelTool{};
    state.slicer = SlicerState{};
    cut_sync_.reset();
    if (!session_path.empty()) take_session_view(session_path);
    state.edit();
    history_.reset(snapshot());
    mark_saved();
    gesture_.clear();
}

// The explorer's part of a session saved beside its scene file: the selected seed, the seeds'
// numbers and the slice plane.
void Explorer::take_session_view(const std::string& scene_path) {
    const auto view = load_session_view(scene_path);
    if (!view) return;
    select_seed(state.scene, state.seeds, view->selected);
    set_seed_numbers(state.scene, state.seeds, view->seed_numbers);
    if (view->plane) {
        state.slicer.plane = *view->plane;
        state.slicer.placed = true;
        state.slicer.look.orientation =
            shown_orientation(state.scene, *state.volume, *view->plane).value_or(state.slicer.look.orientation);
    }
}

// The file now open (a scene file is also the session Save writes to, when it is the user's
// own), in the path field and the recent files; empty: none (the head phantom).
void Explorer::take_opened_file(const std::string& path, bool scene_file) {
    FileSession& files = state.files;
    if (scene_file) {
        files.opened_scene = files.scene_path = path;
        files.scene_path_owned = is_users_own_session(path);
    }
    files.opened_path = files.open_path = path;
    if (path.empty()) return;
    add_recent_file(files.recent, path);
    save_recent_files(config_, files.recent);
}

void Explorer::load_progress_window() {
    if (!load_) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    const float w = std::min(display.x * 0.6f, 36.0f * ImGui::GetFontSize());
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(w, 0.0f));
    ImGui::Begin("Loading", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextWrapped("Loading %s", load_->job->label().c_str());
    ImGui::ProgressBar(float(load_->job->progress()), ImVec2(-1.0f, 0.0f));
    if (ImGui::Button("Cancel")) cancel_load();
    tooltip("Stop loading (Esc).");
    ImGui::End();
}

}  // namespace vs::ui
