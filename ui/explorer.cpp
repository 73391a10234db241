// The explorer's frame: polls the load and the render, draws the panes and publishes the scene.
#include "explorer.h"

#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "core/io/mapped_voxels.h"
#include "core/maps/map_choice.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "core/util/elapsed.h"
#include "ui/help_overlay.h"
#include "ui/remote/remote_folders.h"
#include "ui/remote/remote_voxels.h"
#include "ui/remote/remote_worker.h"
#include "ui/panes.h"
#include "ui/splitter.h"
#include "ui/session/config_folder.h"
#include "ui/session/cut_edits.h"
#include "ui/session/recent_files.h"
#include "ui/session/scene_edits.h"
#include "ui/session/seed_edits.h"
#include "ui/session/seed_maps.h"
#include "ui/session/view_actions.h"
#include "ui/view_buttons.h"

namespace vs::ui {
namespace {

// Every pane is a fixed window laid out by layout_panes, so the panes follow the window size.
// The panes tile the window, so their background is the frame's clear colour (window_clear_colour)
// and is not drawn: a software rasteriser pays for every pixel of a window-sized quad, blended.
bool begin_pane(const char* title, const PaneRect& r, ImGuiWindowFlags extra = 0) {
    ImGui::SetNextWindowPos(r.pos);
    ImGui::SetNextWindowSize(r.size);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                   ImGuiWindowFlags_NoBackground | extra;
    return ImGui::Begin(title, nullptr, flags);
}

// A text field is being edited now, at the end of this frame. Not io.WantTextInput: that says
// whether one was at the start of the frame, so the shortcut just after a Return that ended the
// editing would still go to the field.
bool text_field_active() {
    const ImGuiID id = ImGui::GetActiveID();
    return id != 0 && ImGui::GetInputTextState(id) != nullptr;
}

}  // namespace

Explorer::Explorer(const ExplorerOptions& options) : options_(options), worker_(std::make_shared<RenderWorker>()) {
    initial_ = default_scene();
    initial_.image.width = initial_.image.height = options.render_size;
    // The explorer's own scenes cut by removing, on planes facing the viewer, so the Controls
    // show from the start what Cut Away (C) will do; scene files keep the cut they state.
    initial_.cut.floor = 0.0;
    initial_.cut.facing = CutFacing::viewer;
    // And they complete the sample cache while the user looks, so that reveals re-composite.
    initial_.sampling.complete_when_idle = true;
    if (options_.remember_recent || !options_.config_dir.empty()) config_ = config_folder(options_.config_dir);
    state.files.recent = load_recent_files(config_);
    pane_sizes_ = load_pane_sizes(config_).value_or(PaneSizes{});
    if (!options.connect.empty()) {
        connect_to(options.connect, options.token);
    } else if (options.open.empty()) {
        load_default_volume();
    } else {
        open_path(options.open);
    }
}

Explorer::~Explorer() = default;

void Explorer::poll_render() {
    if (std::optional<RenderUpdate> u = worker_->take()) {
        if (u->image) {
            const auto start = SteadyClock::now();
            render_texture_.upload(*u->image, u->dirty);
            const double ms = ms_since(start);
            if (u->version != state.render.display_version) state.render.display_ms = 0.0;
            state.render.display_version = u->version;
            state.render.display_ms += ms;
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
    const std::optional<CompletionReport> done = worker_->last_completion();
    state.render.cache_completed = done && done->version == state.render.shown_version;
    state.render.completed_bytes = state.render.cache_completed ? done->cache_bytes : 0;
    state.render.rendering = worker_->busy();
    state.render.link = worker_->link();
}

void Explorer::publish() {
    if (!state.volume) return;
    state.render.published_version += 1;
    RenderRequest request;
    request.scene = std::make_shared<const Scene>(state.scene);
    request.volume = state.volume;
    request.policy.use_cache = !state.render.camera_dragging;
    // Null while the map the scene names is loading: the scan shows without it until then.
    request.policy.labels = label_layer(state.labels, state.scene);
    state.voxels->draw_labels(request.policy.labels);
    state.render.published_labels = state.labels;
    request.version = state.render.published_version;
    worker_->submit(std::move(request));
    state.render.stale = false;
}

// In "slicer plane" mode the selected seed takes the slicer's normal when the user turns the
// slicer, turns the cut on, chooses the mode or plants the seed; not when a scene opens, another
// seed is selected or an undo restores a plane, so each seed keeps the plane it was given.
void Explorer::sync_cut_normal() {
    if (!state.slicer.placed) return;  // the slicer is re-placed on its next frame
    Scene& s = state.scene;
    CutSync now{s.cut.enabled, s.cut.facing, state.slicer.plane.normal, s.matte.seeds.size()};
    const std::optional<CutSync> before = std::exchange(cut_sync_, now);
    if (!before || restored_ || !s.cut.enabled) return;
    const bool planted = now.seeds > before->seeds;
    now.seeds = before->seeds;
    if ((planted || !(now == *before)) && give_slicer_normal(s, state.seeds, state.slicer.plane)) state.edit();
}

bool Explorer::idle(double now) const {
    const SlicerState& sl = state.slicer;
    // Without a volume (a connection refused before the server described one) there is no slicer.
    const bool slicer_settled = !state.volume || (now - sl.last_motion > kSlicerSettleSeconds && !sl.resample);
    // Connected but not yet described: the server's volume and scene are still to come.
    const bool awaiting_volume = remote_ && !state.volume && (remote_->connecting() || remote_->link().connected);
    const bool awaiting_maps = remote_voxels_ && remote_voxels_->focus_pending() && remote_->link().connected;
    const bool awaiting_scene = remote_folders_ && remote_folders_->scene_pending() && remote_->link().connected;
    return !load_ && !labels_pane_.loading() && !awaiting_volume && !awaiting_maps && !awaiting_scene &&
           !browser_.listing() && worker_->idle() &&
           (!state.render.stale || !state.render.live) && slicer_settled && !gesture_.pending();
}

void Explorer::shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) && load_) cancel_load();
    if (unsaved_shown_) return;  // the prompt takes its own keys; nothing may change under it
    // Quit works from a text field too: no field takes Ctrl+Q.
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false)) return request_quit();
    if (text_field_active()) return;  // letters typed into a field are text, not commands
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
    if (ctrl || !state.volume) return;
    if (!io.KeyShift && pressed(GLFW_KEY_R)) reset_to_opened_view(state, state.slicer);
    standard_view_keys(state, state.slicer);
    if (pressed(GLFW_KEY_C) && set_cut_enabled(state.scene, !state.scene.cut.enabled)) state.edit();
    if (pressed(GLFW_KEY_F)) state.view.frame_seed_requested = true;
    if (pressed(GLFW_KEY_P)) state.view.show_slice_plane = !state.view.show_slice_plane;
    if (pressed(GLFW_KEY_DELETE) && delete_seed(state.scene, state.seeds, state.seeds.selected)) state.edit();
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
    state.render.render_requested = false;
    poll_load();
    labels_pane_.sync(state, state.message);
    if (state.files.requested_volume) {
        reload_volume(*state.files.requested_volume);
        state.files.requested_volume.reset();
    }
    poll_connection();
    poll_render();
    check_mapped_file(now);
    const Layout layout = layout_panes(ImGui::GetIO().DisplaySize, ImGui::GetFrameHeightWithSpacing(), pane_sizes_,
                                       LabelsPane::wanted(state));
    if (begin_pane("##files", layout.files, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_MenuBar)) {
        menu_bar(*this);
        file_bar(*this);
    }
    ImGui::End();
    ExplorerState& st = state;
    if (state.volume) {
        if (begin_pane("Controls", layout.controls) &&
            controls_pane(st, st.seeds, st.label_tool, st.view, st.files, st.message, st.rects, st.render.link))
            state.edit();
        ImGui::End();
        mark_maps_changed();
        if (begin_pane("Slicer", layout.slicer, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            slicer_view(st, st.seeds, st.label_tool, st.slicer, st.message, st.rects, slice_display_, now))
            state.edit();
        ImGui::End();
        if (begin_pane("Render", layout.render, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse) &&
            render_view(st, st.seeds, st.slicer, st.view, st.render, st.message, st.rects, render_texture_))
            state.edit();
        ImGui::End();
        if (begin_pane("Maps", layout.maps, ImGuiWindowFlags_NoScrollbar) && maps_pane_.draw(st.scene, *st.volume, st.seeds, st.rects))
            state.edit();
        ImGui::End();
        if (LabelsPane::wanted(state)) {
            if (begin_pane("Labels", layout.labels, ImGuiWindowFlags_NoScrollbar) &&
                labels_pane_.draw(st, st.label_tool, st.seeds, st.rects))
                state.edit();
            ImGui::End();
        }
    }
    if (state.volume && pane_splitters(layout, pane_sizes_, state.rects)) {
        try {
            save_pane_sizes(config_, pane_sizes_);
        } catch (const std::exception& e) {
            state.say(e.what(), true);
        }
    }
    load_progress_window();
    connection_window();
    connect_dialog_window();
    save_as_window();
    unsaved_changes_window();
    finish_save_for_prompt();
    help_overlay(state.view.show_help);
    if (const std::string chosen = browser_.draw(state.files.recent, state.rects); !chosen.empty()) {
        if (!browser_.shows_local_files()) {
            open_server_path(chosen, browser_.chosen_kind());
        } else {
            state.files.open_path = chosen;
            open_path(chosen);
        }
    }
    if (labels_pane_.draw_browser(state, state.files.recent, state.message, state.rects)) state.edit();
    shortcuts();
    sync_cut_normal();
    record_history(now);
    mark_maps_changed();
    if (state.edited || state.labels != state.render.published_labels) state.render.stale = true;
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
              {"maps_target", maps_target(s, state.seeds)},
              {"message",
               {{"text", state.message.text}, {"error", state.message.error}, {"offer_flips", state.message.offer_flips}}},
              {"loading", bool(load_)},
              {"render",
               {{"path", state.render.has_stats ? to_string(state.render.stats.path) : ""},
                {"ms", state.render.stats.ms},
                {"cache_bytes", state.render.stats.cache_bytes},
                {"cache_completed", state.render.cache_completed},
                {"error", state.render.render_error},
                {"published_version", state.render.published_version},
                {"shown_version", state.render.shown_version},
                {"display_ms", state.render.display_ms},
                {"display_version", state.render.display_version}}}};
    const WorkerLink& link = state.render.link;
    const LinkStages& st = link.stages;
    j["link"] = {{"remote", link.remote},
                 {"connected", link.connected},
                 {"server", link.server},
                 {"problem", link.problem},
                 {"round_trip_ms", link.round_trip_ms},
                 {"server_ms", link.server_ms},
                 {"stages",
                  {{"server_ms", st.server_ms},
                   {"handout_ms", st.handout_ms},
                   {"render_ms", st.render_ms},
                   {"compositing_ms", st.compositing_ms},
                   {"encoding_ms", st.encoding_ms},
                   {"sending_ms", st.sending_ms},
                   {"transfer_ms", st.transfer_ms},
                   {"decoding_ms", st.decoding_ms},
                   {"painting_ms", st.painting_ms},
                   {"payload_bytes", st.payload_bytes},
                   {"patches", st.patches},
                   {"ranks", st.ranks},
                   {"peak_rss_bytes", st.peak_rss_bytes}}}};
    j["rects"] = state.rects;
    j["show_slice_plane"] = state.view.show_slice_plane;
    j["save_as_open"] = save_as_shown_;
    j["unsaved_prompt_open"] = unsaved_shown_;
    j["unsaved"] = has_unsaved_changes();
    j["seed_numbers"] = seed_numbers(s, state.seeds);
    j["open_path"] = state.files.open_path;
    j["pane_sizes"] = {{"controls", pane_sizes_.controls}, {"slicer", pane_sizes_.slicer}, {"maps", pane_sizes_.maps}};
    const SceneLabels* labels = state.labels.get();
    j["labels"] = {{"path", s.labels.path},
                   {"loaded", labels ? nlohmann::json(labels->map.present().size()) : nlohmann::json()},
                   {"loading", labels_pane_.loading()},
                   {"selected", state.label_tool.selected}};
    j["history"] = {{"undo", history_.undo_count()}, {"redo", history_.redo_count()}, {"pending", gesture_.pending()}};
    const SlicePlane& p = state.slicer.plane;
    j["slice"] = {{"centre", {p.centre.x, p.centre.y, p.centre.z}}, {"normal", {p.normal.x, p.normal.y, p.normal.z}},
                  {"height", p.height}, {"u", {p.u.x, p.u.y, p.u.z}}, {"v", {p.v.x, p.v.y, p.v.z}},
                  {"window", {state.slicer.look.window.level, state.slicer.look.window.width}},
                  {"colour_map", state.slicer.look.colour_map}};
    constexpr const char* kOrientations[] = {"axial", "coronal", "sagittal", "view"};
    const auto& lit = state.slicer.highlighted;
    j["slice"]["highlighted"] = lit ? nlohmann::json(kOrientations[int(*lit)]) : nlohmann::json();
    if (state.volume) {
        const glm::ivec3 d = state.volume->dims();
        const ValueRange r = state.volume->range();
        const UnitsDecision units = decide_value_units(*state.volume, s.volume.units);
        j["volume"] = {{"name", state.volume->name()},
                       {"dims", {d.x, d.y, d.z}},
                       {"range", {r.min, r.max}},
                       {"anatomical", state.volume->physical_space().anatomical},
                       {"units", {{"units", value_units_name(units.units)}, {"why", units.why}}}};
        j["scene"] = scene_to_json(s);
    }
    return j;
}

}  // namespace vs::ui
