// The Open dialog: an in-app file browser (folders, places, a filter by the formats the
// loaders read, DICOM folders as one volume) with a preview of the chosen volume's summary.
// While connected it shows the render server's folders (ui/remote/remote_folders.h).
#pragma once

#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "ui/session/browser_model.h"
#include "ui/session/explorer_state.h"
#include "ui/session/volume_load_job.h"

namespace vs::ui {

class FileBrowser {
public:
    // `title` names the dialog, and tells two browsers' dialogs apart (ImGui knows a popup by it).
    explicit FileBrowser(std::string title = "Open") : title_(std::move(title)) {}
    // Lists `source`'s folders from the next open on (this machine's by default).
    void use(std::shared_ptr<FolderSource> source) { model_.use(std::move(source)); }
    bool shows_local_files() const { return model_.source().local(); }
    // A folder's listing is on its way (the server's take a round trip).
    bool listing() const { return model_.listing(); }
    // Opens the dialog in `folder` (empty: where the source starts).
    void open(const std::string& folder);
    // Draws the dialog while open (its places include the folders of `recent`); returns the path
    // the user chose to open, else empty.
    std::string draw(const std::vector<std::string>& recent, PaneRects& rects);
    // What the path draw() returned last is (a volume, a DICOM folder, a scene, other).
    EntryKind chosen_kind() const { return chosen_kind_; }

private:
    void enter(const std::string& folder);
    void select(int i);
    void take_listing();

    std::string title_;
    bool open_requested_ = false;
    BrowserModel model_;
    std::string folder_field_;
    EntryKind chosen_kind_ = EntryKind::other;
    // The preview loads the selection in the background and shows --info's summary.
    std::unique_ptr<VolumeLoadJob> preview_job_;
    std::string preview_;
};

}  // namespace vs::ui
