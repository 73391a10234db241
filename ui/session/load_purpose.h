// What a volume load is for: it decides what the loaded scene replaces when it arrives.
#pragma once

#include <string>
#include <variant>

#include "ui/session/undo_history.h"

namespace vs::ui {

// Nothing is open yet (no file given, or the first one failed): the default scene on the head
// phantom, so there is still something to explore.
struct LoadDefaultScene {};

// A volume file: it opens with the maps and the view a new volume gets (or keeps the maps when
// asked); `path` goes to the recent files.
struct LoadVolumeFile {
    std::string path;
};

// A scene file: its scene as saved, with the session's selected seed and slice plane beside it;
// it becomes the session's own file.
struct LoadSceneFile {
    std::string path;
};

// The open file read again with other volume settings (a frame, a geometry fix): only the data
// is swapped, so maps, seeds, the slicer and the undo history stay.
struct LoadReloadedVolume {};

// An undo or redo to a snapshot whose volume settings name other voxels (a flip, another frame):
// the file is read with them, then the snapshot is restored whole over it.
struct LoadRestoredSnapshot {
    SceneSnapshot snapshot;
};

using LoadPurpose =
    std::variant<LoadDefaultScene, LoadVolumeFile, LoadSceneFile, LoadReloadedVolume, LoadRestoredSnapshot>;

}  // namespace vs::ui
