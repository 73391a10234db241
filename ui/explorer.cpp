// One explorer frame: poll the load job and the render mailbox, draw the panes, apply shortcuts,
// and publish the edited scene to the worker as an immutable snapshot.
#include "explorer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>
#include <variant>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/io/mapped_voxels.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/image_io.h"
#include "ui/help_overlay.h"
#include "ui/panes.h"
#include "ui/session/config_folder.h"
#include "ui/session/geometry_edits.h"
#include "ui/session/recent_files.h"
#include "ui/session/scene_edits.h"
#include "ui/session/seed_edits.h"
#include "ui/session/session_files.h"
#include "ui/session/view_actions.h"
#include "ui/splitter.h"
#include "ui/view_buttons.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

// Every pane is a fixed window laid out by layout_panes, so the panes follow the window size.
bool begin_pane(const char* title, const PaneRect& r, ImGuiWindowFlags extra = 0) {
    ImGui::SetNextWindowPos(r.pos);
    ImGui::SetNextWindowSize(r.size);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus | extra;
    return ImGui::Begin(title, nullptr, flags);
}

}  // namespace

Explorer::Explorer(const ExplorerOptions& options) : options_(options) {
    initial_ = default_scene();
    initial_.image.width = initial_.image.height = options.render_size;
    if (options_.remember_recent || !options_.config_dir.empty()) config_ = config_folder(options_.config_dir);
    state.files.recent = load_recent_files(config_);
    pane_sizes_ = load_pane_sizes(config_).value_or(PaneSizes{});
    if (options.open.empty()) {
        load_default_volume();
    } else {
        open_path(options.open);
    }
}

Explorer::~Explorer() = default;

void Explorer::poll_render() {
    if (std::optional<RenderUpdate> u = worker_.take()) {
        if (u->image) {
            render_texture_.upload(*u->image, u->dirty);
            shown_image_ = u->image;
        }
        if (u->finished) {
            state.render.shown_version = u->version;
            state.render.render_error = u->error;
            if (u->error.empty()) {
                state.render.stats = u->stats;
                state.render.has_stats = true;
            }
        }
    }
    state.render.rendering = worker_.busy();
}

void Explorer::publish() {
    if (!state.scene.volume.data) return;
    state.render.published_version += 1;
    RenderRequest request;
    request.scene = std::make_shared<const Scene>(state.scene);
    request.policy.use_cache = !state.render.camera_dragging;
    request.version = state.render.published_version;
    worker_.submit(std::move(request));
    state.render.stale = false;
}

void Explorer::sync_cut_normal() {
    Scene& s = state.scene;
    if (!s.cut.enabled || !state.slicer.placed) return;
    const glm::dvec3 n = cut_normal_for(s, state.slicer.plane);
    if (glm::length(n - s.cut.normal) > 1e-9) {
        s.cut.normal = n;
        state.edit();
    }
}

bool Explorer::idle(double now) const {
    const SlicerState& sl = state.slicer;
    const bool slicer_settled = now - sl.last_motion > kSlicerSettleSeconds && !sl.resample;
    return !load_ && worker_.idle() && (!state.render.stale || !state.render.live) && slicer_settled && !gesture_.pending();
}

void Explorer::shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) && load_) cancel_load();
    if (io.WantTextInput) return;  // letters typed into a field are text, not commands
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) state.view.show_help = !state.view.show_help;
    for (const ImWchar c : io.InputQueueCharacters)
        if (c == '?') state.view.show_help = !state.view.show_help;
    const bool ctrl = io.KeyCtrl;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (ctrl && pressed(GLFW_KEY_O)) show_open_dialog();
    if (ctrl && pressed(GLFW_KEY_S)) io.KeyShift ? ask_save_as() : save();
    if (ctrl && pressed(GLFW_KEY_Z)) io.KeyShift ? redo() : undo();
    if (ctrl && pressed(GLFW_KEY_Y)) redo();
    if (ctrl && pressed(GLFW_KEY_E)) export_image(state.files.export_path);
    if (ctrl || !state.scene.volume.data) return;
    if (!io.KeyShift && pressed(GLFW_KEY_R)) reset_to_opened_view(state, state.slicer);
    standard_view_keys(state, state.slicer);
    if (pressed(GLFW_KEY_C)) {
        state.scene.cut.enabled = !state.scene.cut.enabled;
        state.edit();
    }
    if (pressed(GLFW_KEY_F)) state.view.frame_seed_requested = true;
    if (pressed(GLFW_KEY_P)) state.view.show_slice_plane = !state.view.show_slice_plane;
    if (pressed(GLFW_KEY_DELETE) && delete_seed(state.scene, state.seeds, state.seeds.selected)) state.edit();
}

// A volume mapped from its file shows whatever the file holds now: when the file shrank, was
// replaced or was rewritten, say so (once per change) and that a reload is the cure. A stat
// a second is all it costs.
void Explorer::check_mapped_file(double now) {
    if (!state.scene.volume.data || now - mapped_file_checked_ < 1.0) return;
    mapped_file_checked_ = now;
    const auto change = io::mapped_file_change(*state.scene.volume.data);
    if (change && *change != mapped_file_warning_) state.say("Warning: " + *change + ".", true);
    mapped_file_warning_ = change.value_or("");
}

void Explorer::frame(double now) {
    state.edited = false;
    state.render.render_requested = false;
    poll_load();
    if (state.files.requested_volume) {
        reload_volume(*state.files.requested_volume);
        state.files.requested_volume.reset();
    }
    poll_render();
    check_mapped_file(now);
    const Layout layout = layout_panes(ImGui::GetIO().DisplaySize, ImGui::GetFrameHeightWithSpacing(), pane_sizes_);
    if (begin_pane("##files", layout.files, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_MenuBar)) {
        menu_bar(*this);
        file_bar(*this);
    }
    ImGui::End();
    ExplorerState& st = state;
    if (state.scene.volume.data) {
        if (begin_pane("Controls", layout.controls) &&
            controls_pane(st, st.seeds, st.view, st.files, st.message, st.rects))
            state.edit();
        ImGui::End();
        mark_maps_changed();
        if (begin_pane("Slicer", layout.slicer, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            slicer_view(st, st.seeds, st.slicer, st.message, st.rects, slice_display_, now))
            state.edit();
        ImGui::End();
        if (begin_pane("Render", layout.render, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            render_view(st, st.seeds, st.slicer, st.view, st.render, st.message, st.rects, render_texture_))
            state.edit();
        ImGui::End();
        if (begin_pane("Maps", layout.maps, ImGuiWindowFlags_NoScrollbar) && maps_pane_.draw(st.scene, st.rects))
            state.edit();
        ImGui::End();
    }
    if (state.scene.volume.data && pane_splitters(layout, pane_sizes_, state.rects)) {
        try {
            save_pane_sizes(config_, pane_sizes_);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
        }
    }
    load_progress_window();
    save_as_window();
    help_overlay(state.view.show_help);
    if (const std::string chosen = browser_.draw(state.files.recent, state.rects); !chosen.empty()) {
        state.files.open_path = chosen;
        open_path(chosen);
    }
    shortcuts();
    sync_cut_normal();
    record_history(now);
    mark_maps_changed();
    if (state.edited) state.render.stale = true;
    if ((state.render.stale && state.render.live) || state.render.render_requested) publish();
}

// Every scene edit re-tabulates the slicer's colour map LUT: edits before the slicer is drawn
// show in this frame's slice, later ones in the next.
void Explorer::mark_maps_changed() {
    if (state.edited) state.slicer.maps_changed = true;
}

nlohmann::json Explorer::state_json() const {
    using nlohmann::json;
    const Scene& s = state.scene;
    json j = {{"seeds", seeds_to_json(s.matte.seeds)},
              {"selected", state.seeds.selected},
              {"message", {{"text", state.message.text}, {"error", state.message.error}}},
              {"loading", bool(load_)},
              {"render",
               {{"path", state.render.has_stats ? to_string(state.render.stats.path) : ""},
                {"ms", state.render.stats.ms},
                {"cache_bytes", state.render.stats.cache_bytes},
                {"error", state.render.render_error},
                {"published_version", state.render.published_version},
                {"shown_version", state.render.shown_version}}}};
    j["rects"] = state.rects;
    j["show_slice_plane"] = state.view.show_slice_plane;
    j["save_as_open"] = save_as_shown_;
    j["pane_sizes"] = {{"controls", pane_sizes_.controls}, {"slicer", pane_sizes_.slicer}, {"maps", pane_sizes_.maps}};
    j["history"] = {{"undo", history_.undo_count()}, {"redo", history_.redo_count()}, {"pending", gesture_.pending()}};
    const SlicePlane& p = state.slicer.plane;
    j["slice"] = {{"centre", {p.centre.x, p.centre.y, p.centre.z}}, {"normal", {p.normal.x, p.normal.y, p.normal.z}},
                  {"height", p.height}, {"u", {p.u.x, p.u.y, p.u.z}}, {"v", {p.v.x, p.v.y, p.v.z}},
                  {"window", {state.slicer.look.window.level, state.slicer.look.window.width}},
                  {"colour_map", state.slicer.look.colour_map}};
    if (s.volume.data) {
        const glm::ivec3 d = s.volume.data->dims();
        j["volume"] = {{"name", s.volume.data->name()}, {"dims", {d.x, d.y, d.z}}};
        j["scene"] = scene_to_json(s);
    }
    return j;
}

namespace {

std::string describe(const Volume& v) {
    const glm::ivec3 d = v.dims();
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) + " " +
           scalar_type_name(v.source_type());
}

}  // namespace

void Explorer::start_load(Scene scene, std::string label, LoadPurpose purpose) {
    load_ = Load{std::make_unique<VolumeLoadJob>(std::move(scene), std::move(label)), std::move(purpose)};
}

void Explorer::open_path(const std::string& raw_path) {
    const std::string path = trimmed_path(raw_path);
    if (path.empty()) return state.say("Type the path of a volume or a scene file to open.", true);
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    const std::string name = std::filesystem::path(path).filename().string();
    Scene s;
    LoadPurpose purpose;
    if (is_scene_file_path(path)) {
        try {
            s = load_scene_file(path);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
            if (!state.scene.volume.data) load_default_volume();
            return;
        }
        state.files.scene_path = path;
        state.files.scene_path_owned = is_users_own_session(path);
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
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    Scene s = state.scene;
    s.volume = request.volume;
    s.volume.data.reset();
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
    if (!load.job->result()) {
        state.say(load.job->error(), true);
        // With nothing open yet the explorer still shows something to explore.
        if (!state.scene.volume.data && !load.job->cancelled()) load_default_volume();
        return;
    }
    take_opened_scene(*load.job, load.purpose);
}

void Explorer::take_reloaded_volume(VolumeLoadJob& job) {
    if (!job.result()) return state.say(job.error(), true);
    const VolumeSettings& read = job.result()->volume;
    const bool moved = carry_scene_to_geometry(state.scene, read.data);
    state.scene.volume = read;
    if (moved) {
        state.opened_camera = state.scene.camera;
        state.slicer = SlicerState{};
        history_.reset(snapshot());  // earlier snapshots hold the old geometry's world
    }
    state.edit();
    std::string text = "Showing " + job.label() +
                       (read.data->frame_count() > 1 ? " of " + std::to_string(read.data->frame_count()) : "") + " (" +
                       describe(*read.data) + ").";
    if (moved)
        for (const std::string& note : read.data->notes()) text += " Note: " + note + ".";
    state.say(text, false);
}

// A new scene replaces the open one whole: its camera becomes the opened view, its seeds the
// selection, the slicer starts afresh and the undo history starts from it.
void Explorer::take_opened_scene(VolumeLoadJob& job, const LoadPurpose& purpose) {
    const auto* volume_file = std::get_if<LoadVolumeFile>(&purpose);
    const auto* scene_file = std::get_if<LoadSceneFile>(&purpose);
    Scene s = std::move(*job.result());
    const bool first = !state.scene.volume.data;
    std::string maps_note;
    if (volume_file)
        s = scene_for_new_volume(first ? initial_ : state.scene, s.volume, state.files.keep_maps, &maps_note);
    const bool keep_message = first && state.message.error;
    state.scene = std::move(s);
    state.opened_camera = state.scene.camera;
    state.seeds = seed_tool_for(state.scene);
    state.slicer = SlicerState{};
    if (scene_file)
        if (const auto view = load_session_view(scene_file->path)) {
            select_seed(state.scene, state.seeds, view->selected);
            if (view->plane) {
                state.slicer.plane = *view->plane;
                state.slicer.placed = true;
            }
        }
    state.edit();
    history_.reset(snapshot());
    state.files.opened_scene = scene_file ? scene_file->path : std::string();
    gesture_.clear();
    if (const std::string* path = scene_file ? &scene_file->path : volume_file ? &volume_file->path : nullptr) {
        add_recent_file(state.files.recent, *path);
        save_recent_files(config_, state.files.recent);
    }
    if (!keep_message) {
        std::string text = "Opened " + job.label() + " (" + describe(*state.scene.volume.data) + ")" +
                           (maps_note.empty() ? "" : "; " + maps_note) + ".";
        for (const std::string& note : state.scene.volume.data->notes()) text += " Note: " + note + ".";
        state.say(text, false);
    }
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

void Explorer::save_scene(const std::string& raw_path) {
    const std::string path = trimmed_path(raw_path);
    if (path.empty()) return state.say("Type a scene file name (name.vseeds.json) to save to.", true);
    try {
        save_scene_file(state.scene, path);
        SessionView view{std::nullopt, state.seeds.selected};
        if (state.slicer.placed) view.plane = state.slicer.plane;
        save_session_view(path, view);
        state.files.scene_path = path;
        state.files.scene_path_owned = true;
        std::error_code ec;
        state.say("Saved the scene to " + std::filesystem::absolute(path, ec).string() + ".", false);
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

void Explorer::save() {
    const FileSession& f = state.files;
    // A typed name differs from the opened file: the user chose it, so it is theirs to write.
    const bool opened_here = !f.opened_scene.empty() && f.scene_path == f.opened_scene;
    if (f.scene_path.empty() || (opened_here && !f.scene_path_owned)) return ask_save_as();
    save_scene(f.scene_path);
}

void Explorer::ask_save_as() {
    std::error_code ec;
    state.files.save_as_path = save_as_proposal(state.files.scene_path, std::filesystem::current_path(ec).string());
    state.files.save_as_open = true;
}

// The in-app browser, starting in the session's folder (or the working folder).
void Explorer::show_open_dialog() {
    std::error_code ec;
    const std::string& scene_path = state.files.scene_path;
    const std::string folder = scene_path.empty() ? std::filesystem::current_path(ec).string()
                                                  : std::filesystem::absolute(scene_path, ec).parent_path().string();
    browser_.open(folder);
}

void Explorer::save_as_window() {
    FileSession& f = state.files;
    if (f.save_as_open) {
        ImGui::OpenPopup("Save As");
        f.save_as_open = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.8f, 44.0f * ImGui::GetFontSize()), 0.0f));
    save_as_shown_ = ImGui::BeginPopupModal("Save As", nullptr, ImGuiWindowFlags_NoSavedSettings);
    if (!save_as_shown_) return;
    if (!f.scene_path_owned && !f.scene_path.empty())
        ImGui::TextWrapped("%s is not your own session (a shipped example or a file you cannot write): save a copy.",
                           f.scene_path.c_str());
    ImGui::TextUnformatted("Scene file:");
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##save_as_path", &f.save_as_path, ImGuiInputTextFlags_EnterReturnsTrue);
    record_rect(state.rects, "save_as_field");
    if (ImGui::Button("Save") || enter) {
        save_scene(f.save_as_path);
        if (!state.message.error) ImGui::CloseCurrentPopup();
    }
    record_rect(state.rects, "save_as_save");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) ImGui::CloseCurrentPopup();
    record_rect(state.rects, "save_as_dialog", ImGui::GetWindowPos(),
                ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowWidth(),
                       ImGui::GetWindowPos().y + ImGui::GetWindowHeight()));
    ImGui::EndPopup();
}

void Explorer::export_image(const std::string& raw_path) {
    std::error_code ec;
    const FileSession& f = state.files;
    const std::string path = export_path_for(trimmed_path(raw_path), f.scene_path_owned ? f.scene_path : "",
                                             std::filesystem::current_path(ec).string());
    if (!is_supported_image_path(path))
        return state.say("Export needs a file name ending in .png, .exr, .tif or .tiff.", true);
    if (!shown_image_) return state.say("Nothing has been rendered yet.", true);
    try {
        write_image(*shown_image_, path);
        state.files.export_path = path;  // shown in the field: the absolute path written
        state.say("Exported the image to " + path + (worker_.busy() ? " (a newer render is still running)." : "."),
                  false);
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

SceneSnapshot Explorer::snapshot() const {
    SceneSnapshot s{std::make_shared<const Scene>(state.scene), state.seeds.selected, std::nullopt};
    if (state.slicer.placed) s.plane = state.slicer.plane;
    return s;
}

// An undo or redo goes through the same path as any edit: the restored scene is published, so
// the renderer compares it with the last one and takes the overlay or re-composite path.
void Explorer::restore(const SceneSnapshot& s) {
    VolumePtr data = state.scene.volume.data;
    state.scene = *s.scene;
    state.scene.volume.data = data;  // the snapshot holds the same volume; keep the one in use
    select_seed(state.scene, state.seeds, s.selected);
    if (const Seed* seed = selected_seed(state.scene, state.seeds); seed && std::isfinite(seed->radius))
        state.seeds.new_radius = seed->radius;
    if (s.plane) {
        state.slicer.plane = *s.plane;
        state.slicer.placed = true;
        state.slicer.resample = true;
    }
    state.edit();
    restored_ = true;
}

void Explorer::undo() {
    if (gesture_.pending()) {
        gesture_.clear();
        history_.commit(snapshot());
    }
    if (const auto s = history_.undo()) restore(*s);
    else state.say("Nothing to undo.", false);
}

void Explorer::redo() {
    if (gesture_.pending()) return state.say("Nothing to redo.", false);
    if (const auto s = history_.redo()) restore(*s);
    else state.say("Nothing to redo.", false);
}

// One history entry per edit gesture: a drag or slider motion ends when nothing is held.
void Explorer::record_history(double now) {
    const bool held = ImGui::IsAnyMouseDown() || ImGui::IsAnyItemActive();
    if (state.edited && !restored_) gesture_.edited(now, held);
    if (gesture_.ended(now, held)) history_.commit(snapshot());
    restored_ = false;
}

}  // namespace vs::ui
