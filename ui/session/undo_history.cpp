// The undo history's stacks.
#include "undo_history.h"

#include <utility>

#include "core/scene_file/scene_json.h"

namespace vs::ui {

// The key only compares scenes, so a path that is not UTF-8 (a Linux file name may hold any
// bytes) is compared with its bad bytes replaced rather than thrown on.
std::string scene_key(const Scene& scene) {
    return scene_to_json(scene).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

UndoHistory::Entry UndoHistory::entry_for(SceneSnapshot s) {
    // The selection alone is no edit: selecting a seed adds no entry.
    std::string key = s.scene ? scene_key(*s.scene) : std::string();
    return {std::move(s), std::move(key)};
}


void UndoHistory::reset(SceneSnapshot present) {
    undo_.clear();
    redo_.clear();
    present_ = entry_for(std::move(present));
}

bool UndoHistory::commit(SceneSnapshot next) {
    if (!present_) return false;
    Entry e = entry_for(std::move(next));
    if (e.key == present_->key) return false;
    undo_.push_back(std::move(*present_));
    present_ = std::move(e);
    redo_.clear();
    while (undo_.size() > depth_) undo_.pop_front();
    return true;
}

std::optional<SceneSnapshot> UndoHistory::undo() {
    if (undo_.empty() || !present_) return std::nullopt;
    redo_.push_back(std::move(*present_));
    present_ = std::move(undo_.back());
    undo_.pop_back();
    return present_->snapshot;
}

std::optional<SceneSnapshot> UndoHistory::redo() {
    if (redo_.empty() || !present_) return std::nullopt;
    undo_.push_back(std::move(*present_));
    present_ = std::move(redo_.back());
    redo_.pop_back();
    return present_->snapshot;
}

}  // namespace vs::ui
