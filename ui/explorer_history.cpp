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

}  // namespace vs::ui
