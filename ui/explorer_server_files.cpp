// Opening what the server's file browser chose while connected: the server holds one volume,
// so another volume is refused saying so, and a scene file is read on the server (which checks
// that it shows its volume) and opened with its maps, seeds and view.
#include "explorer.h"

#include <filesystem>

#include "core/scene_file/scene_json.h"
#include "ui/remote/remote_folders.h"
#include "ui/remote/remote_worker.h"

namespace vs::ui {

void Explorer::open_server_path(const std::string& path, EntryKind kind) {
    const std::string name = std::filesystem::path(path).filename().string();
    if (!remote_ || !state.volume) return state.say("Not connected to a server: " + name + " is the server's.", true);
    if (kind == EntryKind::other) return state.say(name + " is neither a volume nor a scene file.", true);
    if (kind != EntryKind::scene) {
        if (path == state.scene.volume.path) return state.say(name + " is the volume this server holds: it is open.", false);
        return state.say("Cannot open " + name + " here: the server holds one volume (" + state.volume->name() +
                             "). Start a vseeds-server on " + name + " and connect to it to explore it.",
                         true);
    }
    if (has_unsaved_changes()) return ask_before(PendingOpen{path, true});
    open_server_scene_now(path);
}

void Explorer::open_server_scene_now(const std::string& path) {
    if (!remote_folders_) return;
    remote_folders_->ask_scene(path);
    state.say("Reading " + std::filesystem::path(path).filename().string() + " on the server...", false);
}

void Explorer::take_server_scene(const ServerScene& read) {
    const std::string name = std::filesystem::path(read.path).filename().string();
    if (!read.error.empty()) return state.say(read.error, true);
    try {
        adopt_server_scene(scene_from_json(read.scene));
    } catch (const std::exception& e) {
        return state.say("The server's " + name + " does not read here: " + std::string(e.what()), true);
    }
    state.say("Opened " + name + " from the server: its maps, seeds and view (Save writes a copy here).", false);
}

}  // namespace vs::ui
