// What an edit changed, in words for the status line ("planted seed 2", "moved seed 3", "edited
// the opacity map"), so undo, redo, moves and deletes are reported. No ImGui or GL here.
#pragma once

#include <string>
#include <vector>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs::ui {

// The change from `before` to `after`, seeds named by their numbers (seed_edits.h): a planted or
// deleted seed first, then a moved or resized one, then the first part of the scene that differs;
// empty when the scenes are the same.
std::string describe_change(const Scene& before, const std::vector<int>& before_numbers, const Scene& after,
                            const std::vector<int>& after_numbers);

// True when the words name a seed moved or deleted (what the status line reports when such an
// edit ends; plants report themselves as they happen).
bool is_seed_move_or_delete(const std::string& words);

// The words begun as a sentence: their first letter in upper case ("moved seed 3" becomes
// "Moved seed 3"; a network's "the connection was lost" becomes "The connection was lost").
std::string as_sentence(std::string words);

// A volume's size and type for the status line: "256x256x113 uint16".
std::string volume_size_words(const Volume& volume);

}  // namespace vs::ui
