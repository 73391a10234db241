// The explorer's undo and redo: scene snapshots, one history entry per edit gesture.
#include "explorer.h"

#include <cmath>

#include <imgui.h>

#include "ui/session/seed_edits.h"

namespace vs::ui {

SceneSnapshot Explorer::snapshot() const {
    SceneSnapshot s{std::make_shared<const Scene>(state.scene), state.seeds.selected, std::nullopt};
    if (state.slicer.placed) s.plane = state.slicer.plane;
    return s;
}

// An undo or redo goes through the same path as any edit: the restored scene is published, so
// the renderer compares it with the last one and takes the overlay or re-composite path. A
// snapshot whose volume settings name other voxels (before a flip, on another frame) first has
// the file read again with them in the background; it is restored when the data arrives.
void Explorer::restore(const SceneSnapshot& s) {
    if (state.volume && !same_voxels(s.scene->volume, state.scene.volume)) {
        const VolumeSettings& v = s.scene->volume;
        const std::string label = v.orientation.empty() ? "the file's own geometry" : "orientation " + v.orientation;
        start_load(*s.scene, v.frame != state.scene.volume.frame ? "frame " + std::to_string(v.frame) : label,
                   LoadRestoredSnapshot{s});
        return;
    }
    restore_in_place(s);
}

void Explorer::restore_in_place(const SceneSnapshot& s) {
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
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    if (gesture_.pending()) {
        gesture_.clear();
        history_.commit(snapshot());
    }
    if (const auto s = history_.undo()) restore(*s);
    else state.say("Nothing to undo.", false);
}

void Explorer::redo() {
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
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
