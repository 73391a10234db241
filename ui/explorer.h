// The explorer: owns the UI state, the render worker, the load job and the view textures, and
// runs one UI frame of panes at a time. Needs a current GL context and an ImGui frame.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "ui/file_browser.h"
#include "ui/image_texture.h"
#include "ui/labels_pane.h"
#include "ui/panes.h"
#include "ui/session/explorer_state.h"
#include "ui/session/load_purpose.h"
#include "ui/session/pane_sizes.h"
#include "ui/session/render_worker.h"
#include "ui/session/undo_history.h"
#include "ui/session/volume_load_job.h"
#include "ui/slice_display.h"

namespace vs::ui {

class RemoteWorker;
class RemoteVoxels;
class RemoteFolders;
struct ServerScene;

struct ExplorerOptions {
    std::string open;         // a volume or a scene file; empty: the built-in head phantom
    int render_size = 384;    // image side for scenes the explorer makes (files keep theirs)
    // Keep recent files and pane sizes in the config folder (ui/session/config_folder.h):
    // `config_dir` when given, else the user's; headless runs keep nothing unless given one.
    bool remember_recent = true;
    std::string config_dir;
    // "HOST:PORT" of a vseeds-server to explore instead of a local file (the volume stays
    // there), and the token it was started with.
    std::string connect;
    std::string token;
};

class Explorer {
public:
    explicit Explorer(const ExplorerOptions& options);
    ~Explorer();

    // Draws every pane for one frame; `now` in seconds.
    void frame(double now);

    // File actions (menus, keys, drag and drop and the replay all come through these).
    // Opening another file with unsaved changes asks first (the unsaved-changes prompt).
    void open_path(const std::string& path);
    void save_scene(const std::string& path);
    // Save (Ctrl+S): to the session's file when it is the user's own, else through Save As.
    void save();
    void ask_save_as();
    // Writes the shown image; a relative or empty path is placed in the session's folder, and
    // the message names the absolute path written.
    void export_image(const std::string& path);
    void show_open_dialog();
    // File > Open label map...: the file browser, choosing the scene's labels.path.
    void show_label_map_dialog();
    // Explores the volume of the vseeds-server at "HOST:PORT": it renders, slices, probes and
    // picks; this process holds the scene (seeds, maps, camera), which a reconnect re-sends.
    void connect_to(const std::string& address, const std::string& token);
    void show_connect_dialog() { connect_dialog_ = true; }
    void cancel_load();
    // Undo and redo of scene edits (ui/session/undo_history.h); a gesture still in progress is
    // committed first, so Ctrl+Z during a quiet spell undoes the edit just made.
    void undo();
    void redo();
    bool can_undo() const { return history_.can_undo() || gesture_.pending(); }
    bool can_redo() const { return history_.can_redo() && !gesture_.pending(); }

    // Quit (File > Quit, Ctrl+Q, closing the window): at once when nothing is unsaved, else once
    // the prompt is answered Save (and the save succeeded) or Discard; Cancel keeps the session.
    void request_quit();
    bool quit_confirmed() const { return quit_confirmed_; }
    // The scene differs from the one last saved or opened (computed when asked: it compares JSON).
    bool has_unsaved_changes() const;

    // No render queued or running, no load running, the slicer at full resolution.
    bool idle(double now) const;
    bool rendering() const { return worker_->busy(); }
    // Seeds, the last message, the render status and the whole scene, for tests and tools.
    nlohmann::json state_json() const;

    ExplorerState state;

private:
    // The running load and what it is for.
    struct Load {
        std::unique_ptr<VolumeLoadJob> job;
        LoadPurpose purpose;
    };

    // What waits on the unsaved-changes prompt.
    struct PendingQuit {};
    struct PendingOpen {
        std::string path;
        bool on_server = false;  // a scene file of the server's (read there, not here)
    };
    using PendingAction = std::variant<PendingQuit, PendingOpen>;

    void start_load(Scene scene, std::string label, LoadPurpose purpose);
    void open_now(const std::string& path);
    void ask_before(PendingAction action);
    void proceed();
    void drop_pending();
    void unsaved_changes_window();
    void finish_save_for_prompt();
    void mark_saved();
    void step_history(bool undoing);  // undo() and redo()
    void say_history_step(bool undoing, const Scene& before, const std::vector<int>& before_numbers);
    void poll_load();
    void take_reloaded_volume(VolumeLoadJob& job);
    void take_restored_volume(VolumeLoadJob& job, const SceneSnapshot& s);
    void take_opened_scene(VolumeLoadJob& job, const LoadPurpose& purpose);
    // `scene` replaces the open one whole, over the open volume: its camera becomes the opened
    // view, its seeds the selection, the slicer starts afresh and the undo history starts from
    // it; `session_path` (a scene file) brings the explorer's view saved beside it.
    void start_from_scene(Scene scene, const std::string& session_path = "");
    void take_session_view(const std::string& scene_path);
    void take_opened_file(const std::string& path, bool scene_file);
    void load_default_volume();
    void reload_volume(const VolumeRequest& request);
    void mark_maps_changed();
    void poll_render();
    void check_mapped_file(double now);
    void publish();
    void sync_cut_normal();
    void shortcuts();
    void load_progress_window();
    // The connection: the server's volume and scene once it has answered, a drop's message
    // and Reconnect button, the Connect dialog.
    void poll_connection();
    void take_connected_volume(VolumePtr volume, Scene scene);
    // A scene file of the server's volume, opened while connected: rendered there, not here.
    bool open_over_connection(const std::string& path);
    // What the server's file browser chose (ui/explorer_server_files.cpp): a scene file of the
    // server's volume is read there and opened; another volume is refused, saying why.
    void open_server_path(const std::string& path, EntryKind kind);
    void open_server_scene_now(const std::string& path);
    void take_server_scene(const ServerScene& read);
    // The server's scene (the welcome's, or a scene file read there) becomes the opened view.
    void adopt_server_scene(Scene scene);
    void take_focus_maps();
    void connection_window();
    void connect_dialog_window();
    void use_local_worker();
    void retire_connection();
    void save_as_window();
    SceneSnapshot snapshot() const;
    void restore(const SceneSnapshot& s);
    void restore_in_place(const SceneSnapshot& s);
    void record_history(double now);

    ExplorerOptions options_;
    Scene initial_;                // for "reset view"
    std::shared_ptr<Worker> worker_;  // local, or remote while connected to a server
    std::shared_ptr<RemoteWorker> remote_;         // the same worker when remote, else null
    std::shared_ptr<RemoteVoxels> remote_voxels_;  // its questions about the voxels
    std::shared_ptr<RemoteFolders> remote_folders_;  // its file browser's questions
    std::shared_ptr<FolderSource> local_folders_ = std::make_shared<LocalFolders>();
    bool facts_asked_ = false;    // the connection's volume_facts is on its way
    bool was_connected_ = false;  // what poll_connection saw last, to say a drop once
    bool connect_dialog_ = false;
    std::string connect_address_ = "127.0.0.1:7070", connect_token_;
    std::optional<Load> load_;
    ImageTexture render_texture_;
    std::shared_ptr<const Image> shown_image_;  // the pixels the texture holds (for export)
    SliceDisplay slice_display_;
    MapsPane maps_pane_;
    LabelsPane labels_pane_;
    std::filesystem::path config_;  // empty: remember nothing
    PaneSizes pane_sizes_;
    FileBrowser browser_;
    UndoHistory history_;
    EditGesture gesture_;
    double mapped_file_checked_ = 0.0;   // when check_mapped_file last looked (seconds)
    std::string mapped_file_warning_;     // what it last said, so it is said once
    bool restored_ = false;       // this frame's edit is an undo or redo, not a new entry
    // What sync_cut_normal saw last; reset when a scene opens.
    struct CutSync {
        bool enabled = false;
        CutFacing facing = CutFacing::normal;
        glm::dvec3 slicer_normal{0.0};
        std::size_t seeds = 0;
        bool operator==(const CutSync&) const = default;
    };
    std::optional<CutSync> cut_sync_;
    bool save_as_shown_ = false;  // the Save As dialog was on screen this frame
    std::string saved_key_;       // scene_key of the scene last saved or opened
    std::optional<PendingAction> pending_;  // asked about on the unsaved-changes prompt
    bool ask_unsaved_ = false;    // open the prompt on the next frame
    bool unsaved_shown_ = false;  // the prompt was on screen this frame
    bool saving_for_prompt_ = false;  // the prompt's Save went to Save As; go on once it closes
    bool quit_confirmed_ = false;
    // Connections given up (another server, a local file): each ends on a thread of its own,
    // since saying bye to a server, or giving up connecting to one, may take seconds.
    std::vector<std::jthread> retired_connections_;
};

}  // namespace vs::ui
