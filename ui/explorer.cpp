// One explorer frame: poll the load job and the render mailbox, draw the panes, apply shortcuts,
// and publish the edited scene to the worker as an immutable snapshot.
#include "explorer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/io/mapped_voxels.h"
#include "core/util/image_io.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "ui/help_overlay.h"
#include "ui/panes.h"
#include "ui/splitter.h"
#include "ui/session/config_folder.h"
#include "ui/session/geometry_edits.h"
#include "ui/session/recent_files.h"
#include "ui/session/scene_edits.h"
#include "ui/session/seed_edits.h"
#include "ui/session/session_files.h"
#include "ui/session/view_actions.h"
#include "ui/view_buttons.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

bool is_scene_file(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".json";
}

std::string trimmed(std::string s) {
    const char* space = " \t\r\n\"'";
    s.erase(0, s.find_first_not_of(space));
    s.erase(s.find_last_not_of(space) + 1);
    return s;
}

std::string describe(const Volume& v) {
    const glm::ivec3 d = v.dims();
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z) + " " +
           scalar_type_name(v.source_type());
}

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
    state.recent = load_recent_files(config_);
    pane_sizes_ = load_pane_sizes(config_).value_or(PaneSizes{});
    if (options.open.empty()) {
        load_default_volume();
    } else {
        open_path(options.open);
    }
}

Explorer::~Explorer() = default;

void Explorer::open_path(const std::string& raw_path) {
    const std::string path = trimmed(raw_path);
    if (path.empty()) return state.say("Type the path of a volume or a scene file to open.", true);
    if (load_) return state.say("Still loading " + load_->label() + ": press Esc to cancel it first.", true);
    const std::string name = std::filesystem::path(path).filename().string();
    Scene s;
    if (is_scene_file(path)) {
        try {
            s = load_scene_file(path);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
            if (!state.volume) load_default_volume();
            return;
        }
        state.scene_path = path;
        state.scene_path_owned = is_users_own_session(path);
        load_is_scene_file_ = true;
    } else {
        std::error_code ec;
        const std::filesystem::path abs = std::filesystem::absolute(path, ec);
        s.volume.path = ec ? path : abs.string();
        load_is_scene_file_ = false;
    }
    load_path_ = path;
    state.say("Loading " + name + "...", false);
    load_ = std::make_unique<VolumeLoadJob>(std::move(s), name);
}

// With nothing open yet (no file given, or the first file failed) the explorer still shows
// something to explore: the default scene on the head phantom; an error message stays up.
void Explorer::load_default_volume() {
    load_path_.clear();
    load_is_scene_file_ = true;
    load_ = std::make_unique<VolumeLoadJob>(initial_, "the head phantom");
}

// The open file again with other volume settings (another frame of a 4-D file, or a geometry
// correction), read in the background like any volume; when it arrives only the data is
// swapped, so maps, seeds, the slicer and the undo history stay as they are. A geometry change
// carries the seeds onto the same voxels and shows the default view of the corrected volume.
void Explorer::reload_volume(const VolumeRequest& request) {
    if (load_) return state.say("Still loading " + load_->label() + ": press Esc to cancel it first.", true);
    Scene s = state.scene;
    s.volume = request.volume;
    load_is_reload_ = true;
    load_ = std::make_unique<VolumeLoadJob>(std::move(s), request.label);
}

void Explorer::cancel_load() {
    if (load_) load_->cancel();
}

void Explorer::poll_load() {
    if (!load_ || !load_->done()) return;
    std::unique_ptr<VolumeLoadJob> job = std::move(load_);
    if (std::exchange(load_is_reload_, false)) {
        if (!job->result()) return state.say(job->error(), true);
        const VolumePtr data = job->result()->volume;
        const bool moved = carry_scene_to_geometry(state.scene, *state.volume, *data);
        state.volume = data;
        state.scene.volume = job->result()->scene.volume;
        if (moved) {
            state.opened_camera = state.scene.camera;
            state.slicer = SlicerState{};
            history_.reset(snapshot());  // earlier snapshots hold the old geometry's world
        }
        state.edit();
        std::string text = "Showing " + job->label() +
                           (data->frame_count() > 1 ? " of " + std::to_string(data->frame_count()) : "") + " (" +
                           describe(*data) + ").";
        if (moved)
            for (const std::string& note : data->notes()) text += " Note: " + note + ".";
        return state.say(text, false);
    }
    if (!job->result()) {
        state.say(job->error(), true);
        // With nothing open yet the explorer still shows something to explore.
        if (!state.volume && !job->cancelled()) load_default_volume();
        return;
    }
    LoadedScene loaded = std::move(*job->result());
    const bool first = !state.volume;
    std::string maps_note;
    if (!load_is_scene_file_)
        loaded.scene = scene_for_new_volume(first ? initial_ : state.scene, loaded, state.keep_maps, &maps_note);
    const bool keep_message = first && state.message.error;
    state.scene = std::move(loaded.scene);
    state.volume = std::move(loaded.volume);
    state.opened_camera = state.scene.camera;
    state.seeds = seed_tool_for(state.scene, *state.volume);
    state.slicer = SlicerState{};
    if (load_is_scene_file_ && !load_path_.empty())
        if (const auto view = load_session_view(load_path_)) {
            select_seed(state.scene, state.seeds, view->selected);
            if (view->plane) {
                state.slicer.plane = *view->plane;
                state.slicer.placed = true;
            }
        }
    state.edit();
    history_.reset(snapshot());
    opened_scene_ = load_is_scene_file_ ? load_path_ : std::string();
    gesture_.clear();
    if (!load_path_.empty()) {
        add_recent_file(state.recent, load_path_);
        save_recent_files(config_, state.recent);
    }
    if (!keep_message) {
        std::string text = "Opened " + job->label() + " (" + describe(*state.volume) + ")" +
                           (maps_note.empty() ? "" : "; " + maps_note) + ".";
        for (const std::string& note : state.volume->notes()) text += " Note: " + note + ".";
        state.say(text, false);
    }
}

void Explorer::poll_render() {
    if (std::optional<RenderUpdate> u = worker_.take()) {
        if (u->image) {
            render_texture_.upload(*u->image, u->dirty);
            shown_image_ = u->image;
        }
        if (u->finished) {
            state.shown_version = u->version;
            state.render_error = u->error;
            if (u->error.empty()) {
                state.stats = u->stats;
                state.has_stats = true;
            }
        }
    }
    state.rendering = worker_.busy();
}

void Explorer::publish() {
    if (!state.volume) return;
    state.published_version += 1;
    RenderRequest request{std::make_shared<const Scene>(state.scene), state.volume};
    request.policy.use_cache = !state.camera_dragging;
    request.version = state.published_version;
    worker_.submit(std::move(request));
    state.stale = false;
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

void Explorer::save_scene(const std::string& raw_path) {
    const std::string path = trimmed(raw_path);
    if (path.empty()) return state.say("Type a scene file name (name.vseeds.json) to save to.", true);
    try {
        save_scene_file(state.scene, path);
        SessionView view{std::nullopt, state.seeds.selected};
        if (state.slicer.placed) view.plane = state.slicer.plane;
        save_session_view(path, view);
        state.scene_path = path;
        state.scene_path_owned = true;
        std::error_code ec;
        state.say("Saved the scene to " + std::filesystem::absolute(path, ec).string() + ".", false);
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

void Explorer::save() {
    // A typed name differs from the opened file: the user chose it, so it is theirs to write.
    const bool opened_here = !opened_scene_.empty() && state.scene_path == opened_scene_;
    if (state.scene_path.empty() || (opened_here && !state.scene_path_owned)) return ask_save_as();
    save_scene(state.scene_path);
}

void Explorer::ask_save_as() {
    std::error_code ec;
    state.save_as_path = save_as_proposal(state.scene_path, std::filesystem::current_path(ec).string());
    state.save_as_open = true;
}

// The in-app browser, starting in the session's folder (or the working folder).
void Explorer::show_open_dialog() {
    std::error_code ec;
    const std::string folder = state.scene_path.empty()
                                   ? std::filesystem::current_path(ec).string()
                                   : std::filesystem::absolute(state.scene_path, ec).parent_path().string();
    browser_.open(folder);
}

void Explorer::save_as_window() {
    if (state.save_as_open) {
        ImGui::OpenPopup("Save As");
        state.save_as_open = false;
    }
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.8f, 44.0f * ImGui::GetFontSize()), 0.0f));
    save_as_shown_ = ImGui::BeginPopupModal("Save As", nullptr, ImGuiWindowFlags_NoSavedSettings);
    if (!save_as_shown_) return;
    if (!state.scene_path_owned && !state.scene_path.empty())
        ImGui::TextWrapped("%s is not your own session (a shipped example or a file you cannot write): save a copy.",
                           state.scene_path.c_str());
    ImGui::TextUnformatted("Scene file:");
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ImGui::InputText("##save_as_path", &state.save_as_path, ImGuiInputTextFlags_EnterReturnsTrue);
    record_rect(state, "save_as_field");
    if (ImGui::Button("Save") || enter) {
        save_scene(state.save_as_path);
        if (!state.message.error) ImGui::CloseCurrentPopup();
    }
    record_rect(state, "save_as_save");
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false)) ImGui::CloseCurrentPopup();
    state.rects["save_as_dialog"] = {ImGui::GetWindowPos().x, ImGui::GetWindowPos().y,
                                     ImGui::GetWindowPos().x + ImGui::GetWindowWidth(),
                                     ImGui::GetWindowPos().y + ImGui::GetWindowHeight()};
    ImGui::EndPopup();
}

void Explorer::export_image(const std::string& raw_path) {
    std::error_code ec;
    const std::string path = export_path_for(trimmed(raw_path), state.scene_path_owned ? state.scene_path : "",
                                             std::filesystem::current_path(ec).string());
    if (!is_supported_image_path(path))
        return state.say("Export needs a file name ending in .png, .exr, .tif or .tiff.", true);
    if (!shown_image_) return state.say("Nothing has been rendered yet.", true);
    try {
        write_image(*shown_image_, path);
        state.export_path = path;  // shown in the field: the absolute path written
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
    state.scene = *s.scene;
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

bool Explorer::idle(double now) const {
    const SlicerState& sl = state.slicer;
    const bool slicer_settled = now - sl.last_motion > kSlicerSettleSeconds && !sl.resample;
    return !load_ && worker_.idle() && (!state.stale || !state.live) && slicer_settled && !gesture_.pending();
}

void Explorer::shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) && load_) cancel_load();
    if (io.WantTextInput) return;  // letters typed into a field are text, not commands
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) state.show_help = !state.show_help;
    for (const ImWchar c : io.InputQueueCharacters)
        if (c == '?') state.show_help = !state.show_help;
    const bool ctrl = io.KeyCtrl;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
    if (ctrl && pressed(GLFW_KEY_O)) show_open_dialog();
    if (ctrl && pressed(GLFW_KEY_S)) io.KeyShift ? ask_save_as() : save();
    if (ctrl && pressed(GLFW_KEY_Z)) io.KeyShift ? redo() : undo();
    if (ctrl && pressed(GLFW_KEY_Y)) redo();
    if (ctrl && pressed(GLFW_KEY_E)) export_image(state.export_path);
    if (ctrl || !state.volume) return;
    if (!io.KeyShift && pressed(GLFW_KEY_R)) reset_to_opened_view(state);
    standard_view_keys(state);
    if (pressed(GLFW_KEY_C)) {
        state.scene.cut.enabled = !state.scene.cut.enabled;
        state.edit();
    }
    if (pressed(GLFW_KEY_F)) state.frame_seed_requested = true;
    if (pressed(GLFW_KEY_P)) state.show_slice_plane = !state.show_slice_plane;
    if (pressed(GLFW_KEY_DELETE) && delete_seed(state.scene, state.seeds, state.seeds.selected)) state.edit();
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
    ImGui::TextWrapped("Loading %s", load_->label().c_str());
    ImGui::ProgressBar(float(load_->progress()), ImVec2(-1.0f, 0.0f));
    if (ImGui::Button("Cancel")) cancel_load();
    tooltip("Stop loading (Esc).");
    ImGui::End();
}

// A volume mapped from its file shows whatever the file holds now: when the file shrank, was
// replaced or was rewritten, say so (once per change) and that a reload is the cure. A stat
// a second is all it costs.
void Explorer::check_mapped_file(double now) {
    if (!state.volume || now - mapped_file_checked_ < 1.0) return;
    mapped_file_checked_ = now;
    const auto change = io::mapped_file_change(*state.volume);
    if (change && *change != mapped_file_warning_) state.say("Warning: " + *change + ".", true);
    mapped_file_warning_ = change.value_or("");
}

void Explorer::frame(double now) {
    state.edited = false;
    state.render_requested = false;
    poll_load();
    if (state.requested_volume) {
        reload_volume(*state.requested_volume);
        state.requested_volume.reset();
    }
    poll_render();
    check_mapped_file(now);
    const Layout layout = layout_panes(ImGui::GetIO().DisplaySize, ImGui::GetFrameHeightWithSpacing(), pane_sizes_);
    if (begin_pane("##files", layout.files, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_MenuBar)) {
        menu_bar(*this);
        file_bar(*this);
    }
    ImGui::End();
    if (state.volume) {
        if (begin_pane("Controls", layout.controls) && controls_pane(state)) state.edit();
        ImGui::End();
        if (begin_pane("Slicer", layout.slicer, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            slicer_view(state, slice_display_, now))
            state.edit();
        ImGui::End();
        if (begin_pane("Render", layout.render, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            render_view(state, render_texture_))
            state.edit();
        ImGui::End();
        if (begin_pane("Maps", layout.maps, ImGuiWindowFlags_NoScrollbar) && maps_pane_.draw(state)) state.edit();
        ImGui::End();
    }
    if (state.volume && pane_splitters(layout, pane_sizes_, state)) {
        try {
            save_pane_sizes(config_, pane_sizes_);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
        }
    }
    load_progress_window();
    save_as_window();
    help_overlay(state.show_help);
    if (const std::string chosen = browser_.draw(state); !chosen.empty()) {
        state.open_path = chosen;
        open_path(chosen);
    }
    shortcuts();
    sync_cut_normal();
    record_history(now);
    if (state.edited) state.stale = true;
    if ((state.stale && state.live) || state.render_requested) publish();
}

nlohmann::json Explorer::state_json() const {
    using nlohmann::json;
    const Scene& s = state.scene;
    json seeds = json::array();
    for (const Seed& seed : s.matte.seeds)
        seeds.push_back({{"position", {seed.position.x, seed.position.y, seed.position.z}},
                         {"radius", std::isinf(seed.radius) ? json("inf") : json(seed.radius)}});
    json j = {{"seeds", seeds},
              {"selected", state.seeds.selected},
              {"message", {{"text", state.message.text}, {"error", state.message.error}}},
              {"loading", bool(load_)},
              {"render",
               {{"path", state.has_stats ? to_string(state.stats.path) : ""},
                {"ms", state.stats.ms},
                {"cache_bytes", state.stats.cache_bytes},
                {"error", state.render_error},
                {"published_version", state.published_version},
                {"shown_version", state.shown_version}}}};
    j["rects"] = state.rects;
    j["show_slice_plane"] = state.show_slice_plane;
    j["save_as_open"] = save_as_shown_;
    j["pane_sizes"] = {{"controls", pane_sizes_.controls}, {"slicer", pane_sizes_.slicer}, {"maps", pane_sizes_.maps}};
    j["history"] = {{"undo", history_.undo_count()}, {"redo", history_.redo_count()}, {"pending", gesture_.pending()}};
    const SlicePlane& p = state.slicer.plane;
    j["slice"] = {{"centre", {p.centre.x, p.centre.y, p.centre.z}}, {"normal", {p.normal.x, p.normal.y, p.normal.z}},
                  {"height", p.height}, {"u", {p.u.x, p.u.y, p.u.z}}, {"v", {p.v.x, p.v.y, p.v.z}},
                  {"window", {state.slicer.look.window.level, state.slicer.look.window.width}},
                  {"colour_map", state.slicer.look.colour_map}};
    if (state.volume) {
        const glm::ivec3 d = state.volume->dims();
        j["volume"] = {{"name", state.volume->name()}, {"dims", {d.x, d.y, d.z}}};
        j["scene"] = scene_to_json(s);
    }
    return j;
}

}  // namespace vs::ui
