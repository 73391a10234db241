// Undo and redo of scene edits: a bounded history of the immutable scene snapshots the explorer
// publishes, and the rule that coalesces a drag or a slider motion into one entry. No ImGui or GL here.
#pragma once

#include <cstddef>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/view/slice.h"

namespace vs::ui {

// One history entry: the whole scene (shared, never modified), which seed was selected, the
// seeds' numbers (ui/session/seed_edits.h) and where the slicer's plane was (the cut-away's
// normal follows it, so it must come back too).
struct SceneSnapshot {
    std::shared_ptr<const Scene> scene;
    int selected = -1;
    std::optional<SlicePlane> plane;
    std::vector<int> seed_numbers;
};

// The scene as the history compares it: its JSON, with the bad bytes of a path that is not UTF-8
// replaced. Two scenes with the same key save the same file.
std::string scene_key(const Scene& scene);

inline constexpr std::size_t kUndoDepth = 100;

// The present state plus the states before it (undo) and after it (redo). Entries are compared
// by their scene's JSON, so an edit that changes nothing (a click on a slider that leaves its
// value) adds no entry.
class UndoHistory {
public:
    explicit UndoHistory(std::size_t depth = kUndoDepth) : depth_(depth) {}

    // A new document: the history holds only `present`.
    void reset(SceneSnapshot present);
    // A finished edit: `next` becomes the present, the old present goes onto the undo stack and
    // the redo stack is dropped; false (nothing changes) when `next` equals the present or no
    // present was set. The oldest entries go beyond `depth`.
    bool commit(SceneSnapshot next);
    // Steps back or forward; the new present, or nullopt when there is nothing to step to.
    std::optional<SceneSnapshot> undo();
    std::optional<SceneSnapshot> redo();

    // The present entry (null before reset).
    const SceneSnapshot* present() const { return present_ ? &present_->snapshot : nullptr; }

    bool can_undo() const { return !undo_.empty(); }
    bool can_redo() const { return !redo_.empty(); }
    std::size_t undo_count() const { return undo_.size(); }
    std::size_t redo_count() const { return redo_.size(); }

private:
    struct Entry {
        SceneSnapshot snapshot;
        std::string key;  // the scene's JSON, for telling real edits from no-ops
    };
    static Entry entry_for(SceneSnapshot s);

    std::size_t depth_;
    std::optional<Entry> present_;
    std::deque<Entry> undo_, redo_;
};

// When an edit gesture has ended, so that a drag or a slider motion makes one history entry:
// edits are noted as they happen, and the gesture ends on the first frame with no mouse button
// held and no widget active, and (for wheel steps and key presses, which hold nothing) once
// `quiet_s` seconds have passed without another edit.
class EditGesture {
public:
    explicit EditGesture(double quiet_s = 0.4) : quiet_s_(quiet_s) {}
    // An edit this frame; `input_held`: a mouse button or a widget is held while it happens.
    void edited(double now, bool input_held) {
        pending_ = true;
        last_edit_ = now;
        held_ = held_ || input_held;
    }
    // True once, on the frame the pending gesture ends.
    bool ended(double now, bool input_held) {
        if (!pending_ || input_held) return false;
        if (!held_ && now - last_edit_ < quiet_s_) return false;
        pending_ = held_ = false;
        return true;
    }
    bool pending() const { return pending_; }
    void clear() { pending_ = held_ = false; }

private:
    double quiet_s_;
    bool pending_ = false, held_ = false;
    double last_edit_ = 0.0;
};

}  // namespace vs::ui
