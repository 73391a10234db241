// The sizes the user gave the explorer's panes with the splitters, as fractions of the window so
// they survive a different window size or content scale, kept in the config folder between runs.
// No ImGui or GL here.
#pragma once

#include <filesystem>
#include <optional>

namespace vs::ui {

struct PaneSizes {
    double controls = 0.26;  // the Controls pane's share of the window width
    double slicer = 0.46;    // the slicer's share of the width right of the Controls
    double maps = 0.36;      // the Maps pane's share of the height under the files bar
    bool operator==(const PaneSizes&) const = default;
};

// Each fraction clamped to [0.05, 0.9].
PaneSizes clamped(PaneSizes sizes);

// FOLDER/layout.json; nullopt when missing or unreadable (a damaged file is not worth an error).
std::optional<PaneSizes> load_pane_sizes(const std::filesystem::path& folder);
// Written atomically (core/util/atomic_file.h); throws std::runtime_error naming the file.
void save_pane_sizes(const std::filesystem::path& folder, const PaneSizes& sizes);

}  // namespace vs::ui
