// Pane sizes as a small JSON file.
#include "pane_sizes.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "config_folder.h"
#include "core/util/atomic_file.h"

namespace vs::ui {

PaneSizes clamped(PaneSizes s) {
    for (double* f : {&s.controls, &s.slicer, &s.maps}) *f = std::clamp(*f, 0.05, 0.9);
    return s;
}

std::optional<PaneSizes> load_pane_sizes(const std::filesystem::path& folder) {
    if (folder.empty()) return std::nullopt;
    const auto text = read_side_file(folder / "layout.json");
    if (!text) return std::nullopt;
    const nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (!j.is_object()) return std::nullopt;
    PaneSizes s;
    try {
        s.controls = j.value("controls", s.controls);
        s.slicer = j.value("slicer", s.slicer);
        s.maps = j.value("maps", s.maps);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    return clamped(s);
}

void save_pane_sizes(const std::filesystem::path& folder, const PaneSizes& s) {
    if (folder.empty()) return;
    const std::filesystem::path path = folder / "layout.json";
    try {
        std::filesystem::create_directories(folder);
        write_file_atomically(path.string(), nlohmann::json{{"controls", s.controls}, {"slicer", s.slicer}, {"maps", s.maps}}.dump(2) + '\n');
    } catch (const std::exception& e) {
        throw std::runtime_error(path.string() + ": " + e.what());
    }
}

}  // namespace vs::ui
