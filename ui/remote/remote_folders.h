// The Open dialog's folders while connected: the render server's, asked through the remote
// worker's questions (list_files), and the server's scene files read there (read_scene).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "ui/remote/remote_worker.h"
#include "ui/session/folder_source.h"

namespace vs::ui {

// A scene file read on the server: its scene (complete), or why not.
struct ServerScene {
    std::string path;  // as the server names it
    nlohmann::json scene;
    std::string error;
};

class RemoteFolders : public FolderSource {
public:
    explicit RemoteFolders(std::shared_ptr<RemoteWorker> worker);

    // Empty: the root the server shows. The answer's `top` is that root, so Up stops there.
    void ask(const std::string& folder, bool all_files) override;
    std::optional<FolderListing> take() override;
    bool local() const override { return false; }
    // The root the server shows, once a listing has named it.
    std::vector<std::string> places(const std::vector<std::string>& recent) const override;

    // Asks the server for its scene file `path`; the answer comes from take_scene().
    void ask_scene(const std::string& path);
    std::optional<ServerScene> take_scene();
    bool scene_pending() const { return scene_id_ != 0; }

private:
    void pump();

    std::shared_ptr<RemoteWorker> worker_;
    std::uint64_t folder_id_ = 0;  // the newest listing asked (0: none on its way)
    std::optional<FolderListing> folder_came_;
    std::string root_;
    std::uint64_t scene_id_ = 0;
    std::optional<ServerScene> scene_came_;
};

}  // namespace vs::ui
