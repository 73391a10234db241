// The explorer's undo and redo: scene snapshots, one history entry per edit gesture.
#include "explorer.h"

#include <cmath>
#include <string>

#include <imgui.h>

#include "ui/session/change_words.h"
#include "ui/session/seed_edits.h"

namespace vs::ui {

SceneSnapshot Explorer::snapshot() const {
    SceneSnapshot s{std::make_shared<const Scene>(state.scene), state.seeds.selected, std::nullopt,
                    seed_numbers(state.scene, state.seeds)};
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
    set_seed_numbers(state.scene, state.seeds, s.seed_numbers);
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

// "Undid: planted seed 2." The words describe the edit stepped over: for an undo from the
// restored scene to the one left, for a redo from the one left to the restored scene.
void Explorer::say_history_step(bool undoing, const Scene& before, const std::vector<int>& before_numbers) {
    const std::vector<int> now_numbers = seed_numbers(state.scene, state.seeds);
    const std::string words = undoing ? describe_change(state.scene, now_numbers, before, before_numbers)
                                      : describe_change(before, before_numbers, state.scene, now_numbers);
    const std::string verb = undoing ? "Undid" : "Redid";
    state.say(words.empty() ? verb + " the last edit." : verb + ": " + words + ".", false);
}

// A gesture still in progress is committed before an undo (so it is what is undone) and leaves
// nothing to redo.
void Explorer::step_history(bool undoing) {
    if (load_) return state.say("Still loading " + load_->job->label() + ": press Esc to cancel it first.", true);
    if (gesture_.pending()) {
        if (!undoing) return state.say("Nothing to redo.", false);
        gesture_.clear();
        history_.commit(snapshot());
    }
    const Scene before = state.scene;
    const std::vector<int> numbers = seed_numbers(state.scene, state.seeds);
    if (const auto s = undoing ? history_.undo() : history_.redo()) {
        restore(*s);
        say_history_step(undoing, before, numbers);
    } else {
        state.say(undoing ? "Nothing to undo." : "Nothing to redo.", false);
    }
}

void Explorer::undo() { step_history(true); }
void Explorer::redo() { step_history(false); }

// One history entry per edit gesture: a drag or slider motion ends when nothing is held. A
// finished gesture that moved or deleted seeds says so ("Moved seed 3."); plants say so as they
// happen, with where they landed.
void Explorer::record_history(double now) {
    const bool held = ImGui::IsAnyMouseDown() || ImGui::IsAnyItemActive();
    if (state.edited && !restored_) gesture_.edited(now, held);
    if (gesture_.ended(now, held)) {
        const SceneSnapshot* present = history_.present();
        const SceneSnapshot before = present ? *present : SceneSnapshot{};
        if (history_.commit(snapshot()) && before.scene) {
            const std::string words = describe_change(*before.scene, before.seed_numbers, state.scene,
                                                seed_numbers(state.scene, state.seeds));
            if (is_seed_move_or_delete(words)) state.say(as_sentence(words) + ".", false);
        }
    }
    restored_ = false;
}

}  // namespace vs::ui
