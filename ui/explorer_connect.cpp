// The explorer on a vseeds-server session: connecting (the command line's --connect or File >
// Connect...), taking the server's volume and scene once it has answered, saying a drop or a
// refusal with the server's reason, reconnecting, which re-sends the session's scene, and
// opening a session of the server's volume there.
#include "explorer.h"

#include <cstring>
#include <filesystem>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/scene_file/scene_json.h"
#include "ui/remote/remote_folders.h"
#include "ui/remote/remote_volume.h"
#include "ui/remote/remote_voxels.h"
#include "ui/remote/remote_worker.h"
#include "ui/session/change_words.h"
#include "ui/session/seed_edits.h"
#include "ui/session/session_files.h"
#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

void Explorer::connect_to(const std::string& address, const std::string& token) {
    std::string problem;
    const std::optional<RemoteTarget> parsed = parse_remote_target(address, problem);
    if (!parsed) {
        state.say("Cannot connect: " + problem + ".", true);
        if (!state.volume && !load_) load_default_volume();
        return;
    }
    RemoteTarget target = *parsed;
    target.token = token;
    // Another server (or a local volume) gives way whole: the new server describes its own.
    state.volume.reset();
    cancel_load();
    retire_connection();
    remote_ = std::make_shared<RemoteWorker>(target);
    remote_voxels_ = std::make_shared<RemoteVoxels>(remote_);
    remote_folders_ = std::make_shared<RemoteFolders>(remote_);
    worker_ = remote_;
    state.voxels = remote_voxels_;
    facts_asked_ = false;
    was_connected_ = false;
    state.say("Connecting to " + target.text() + "...", false);
}

void Explorer::use_local_worker() {
    if (!remote_) return;
    retire_connection();
    worker_ = std::make_shared<RenderWorker>();
    state.voxels = std::make_shared<LocalVoxels>();
}

// The UI thread never waits on the network: the connection's worker, whose destructor says bye
// and joins its network thread (which may be connecting, for seconds, to a host that does not
// answer), is let go on a thread of its own once nothing here refers to it.
void Explorer::retire_connection() {
    if (!remote_) return;
    remote_voxels_.reset();
    remote_folders_.reset();
    browser_.use(local_folders_);
    state.voxels = std::make_shared<LocalVoxels>();
    worker_.reset();
    retired_connections_.emplace_back([last = std::move(remote_)]() mutable { last.reset(); });
}

// Called once a frame: the first answer of a connection brings the volume's description; a
// connection that ends is said once, with what the server or the network said.
void Explorer::poll_connection() {
    if (!remote_) return;
    const WorkerLink link = remote_->link();
    if (link.connected && !was_connected_) {
        was_connected_ = true;
        if (state.volume) {
            state.say("Reconnected to " + link.server + ": the session's scene was sent again.", false);
        } else if (!facts_asked_) {
            remote_voxels_->ask_facts();
            facts_asked_ = true;
        }
    }
    if (!link.connected && !remote_->connecting() && (was_connected_ || !link.problem.empty())) {
        const std::string& said = state.message.text;
        if (was_connected_ || said.rfind("Connecting", 0) == 0 || said.rfind("Reconnecting", 0) == 0) {
            const std::string then = state.volume ? ". The session stays here: Reconnect sends it again." : ".";
            state.say(as_sentence(link.problem) + then, true);
        }
        was_connected_ = false;
    }
    take_focus_maps();
    if (const std::optional<ServerScene> read = remote_folders_->take_scene()) take_server_scene(*read);
    if (state.volume || !facts_asked_) return;
    std::optional<RemoteAnswer> facts = remote_voxels_->take_facts();
    if (!facts) return;
    if (!facts->error.empty()) return state.say("The server did not describe its volume: " + facts->error, true);
    try {
        const nlohmann::json welcome = remote_->welcome();
        VolumePtr volume = described_volume(welcome.at("volume"), facts->facts_answer);
        take_connected_volume(std::move(volume), scene_from_json(welcome.at("scene")));
    } catch (const std::exception& e) {
        state.say(e.what(), true);
    }
}

// A seed planted over the connection got the global maps; its own come a frame or more later
// and are given to it if it is still where it was planted and has none yet (one more edit).
void Explorer::take_focus_maps() {
    const auto came = remote_voxels_->take_focus_maps();
    if (!came) return;
    const auto& [asked, maps] = *came;
    std::vector<Seed>& seeds = state.scene.matte.seeds;
    if (asked.seed_index < 0 || std::size_t(asked.seed_index) >= seeds.size()) return;
    Seed& seed = seeds[std::size_t(asked.seed_index)];
    if (seed.position != asked.position || seed.opacity_map || seed.colour_map) return;
    seed.opacity_map = maps.opacity;
    seed.colour_map = maps.colour;
    state.edit();
    std::string& said = state.message.text;
    if (const std::size_t at = said.find("are on their way from"); at != std::string::npos)
        said.replace(at, std::strlen("are on their way from"), "came from");
}

void Explorer::take_connected_volume(VolumePtr volume, Scene scene) {
    state.volume = std::move(volume);
    // The explorer's sessions complete the server's cache while the user looks, as its own
    // scenes do locally: the server's scene came from its command line, where the key is off.
    scene.sampling.complete_when_idle = true;
    adopt_server_scene(std::move(scene));
    state.say("Connected to " + remote_->link().server + ": " + state.volume->name() + " (" +
                  volume_size_words(*state.volume) + ") is rendered, sliced and probed there.",
              false);
}

// The server's scene (the welcome's, or a scene file read there) becomes the opened view, as
// opening a scene file does. Its files are the server's: Save asks for a file here.
void Explorer::adopt_server_scene(Scene scene) {
    start_from_scene(std::move(scene));
    state.files.opened_scene.clear();
    state.files.scene_path.clear();
    state.files.opened_path = state.files.open_path = "";
}

// A session saved while connected (or any scene file) of the volume the server holds opens
// over the connection: the server renders it, nothing is read here. False for a scene of
// another volume, which opens here as any file does.
bool Explorer::open_over_connection(const std::string& path) {
    if (!remote_ || !state.volume || !is_scene_file_path(path)) return false;
    Scene scene;
    try {
        scene = load_scene_file(path);
    } catch (const std::exception&) {
        return false;  // opened here, which says what is wrong with the file
    }
    if (!same_voxels(scene.volume, state.scene.volume)) return false;
    start_from_scene(std::move(scene), path);
    take_opened_file(path, true);
    state.say("Opened " + std::filesystem::path(path).filename().string() + " on the server at " +
                  remote_->link().server + ", which holds its volume.",
              false);
    return true;
}

void Explorer::connection_window() {
    if (!remote_ || remote_->link().connected || remote_->connecting()) return;
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(std::min(display.x * 0.6f, 36.0f * ImGui::GetFontSize()), 0.0f));
    ImGui::Begin("Connection", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_NoSavedSettings);
    ImGui::TextWrapped("%s", remote_->link().problem.c_str());
    if (state.volume) ImGui::TextWrapped("The session (seeds, maps, camera) is kept here and sent again on reconnect.");
    if (ImGui::Button("Reconnect")) {
        remote_->reconnect();
        state.say("Reconnecting to " + remote_->link().server + "...", false);
    }
    record_rect(state.rects, "reconnect");
    tooltip("Connect to the same server again and send it the session's scene.");
    ImGui::SameLine();
    if (ImGui::Button("Connect elsewhere...")) connect_dialog_ = true;
    ImGui::End();
}

void Explorer::connect_dialog_window() {
    if (!connect_dialog_) return;
    ImGui::OpenPopup("Connect to a server");
    ImGui::SetNextWindowSize(ImVec2(30.0f * ImGui::GetFontSize(), 0.0f));
    if (!ImGui::BeginPopupModal("Connect to a server", nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
    ImGui::TextWrapped("A vseeds-server renders its volume for this window (the volume stays there). Across machines, "
                       "tunnel it: ssh -L 7070:localhost:7070 cluster, then connect to 127.0.0.1:7070.");
    ImGui::InputText("host:port", &connect_address_);
    ImGui::InputText("token", &connect_token_, ImGuiInputTextFlags_Password);
    if (ImGui::Button("Connect")) {
        connect_dialog_ = false;
        connect_to(connect_address_, connect_token_);
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
        connect_dialog_ = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace vs::ui
