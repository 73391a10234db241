// Asking the server for its folders and scene files, keeping only the newest answer of each.
#include "remote_folders.h"

#include <utility>

namespace vs::ui {

RemoteFolders::RemoteFolders(std::shared_ptr<RemoteWorker> worker) : worker_(std::move(worker)) {}

void RemoteFolders::pump() {
    for (RemoteAnswer& a : worker_->take_answers_of({RemoteAnswer::files, RemoteAnswer::scene_file})) {
        if (a.kind == RemoteAnswer::files && a.id == folder_id_) {
            folder_id_ = 0;
            FolderListing l;
            if (a.error.empty()) {
                l.folder = std::move(a.folder.path);
                l.top = root_ = std::move(a.folder.root);
                l.entries = std::move(a.folder.entries);
            } else {
                l.error = std::move(a.error);
            }
            folder_came_ = std::move(l);
        } else if (a.kind == RemoteAnswer::scene_file && a.id == scene_id_) {
            scene_id_ = 0;
            scene_came_ = ServerScene{std::move(a.scene_path), std::move(a.scene_json), std::move(a.error)};
        }
        // Anything else answers an ask a newer one replaced.
    }
}

void RemoteFolders::ask(const std::string& folder, bool all_files) {
    folder_came_.reset();
    folder_id_ = worker_->ask_files({folder, all_files});
}

std::optional<FolderListing> RemoteFolders::take() {
    pump();
    return std::exchange(folder_came_, std::nullopt);
}

std::vector<std::string> RemoteFolders::places(const std::vector<std::string>&) const {
    return root_.empty() ? std::vector<std::string>{} : std::vector<std::string>{root_};
}

void RemoteFolders::ask_scene(const std::string& path) {
    scene_came_.reset();
    scene_id_ = worker_->ask_scene_file(path);
}

std::optional<ServerScene> RemoteFolders::take_scene() {
    pump();
    return std::exchange(scene_came_, std::nullopt);
}

}  // namespace vs::ui
