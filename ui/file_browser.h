// The Open dialog: an in-app file browser (folders, places, a filter by the formats the
// loaders read, DICOM folders as one volume) with a preview of the chosen volume's summary.
#pragma once

#include <memory>
#include <utility>
#include <string>
#include <vector>

#include "ui/session/explorer_state.h"
#include "ui/session/file_browser_model.h"
#include "ui/session/volume_load_job.h"

namespace vs::ui {

class FileBrowser {
public:
    // `title` names the dialog, and tells two browsers' dialogs apart (ImGui knows a popup by it).
    explicit FileBrowser(std::string title = "Open") : title_(std::move(title)) {}
    // Opens the dialog in `folder` (empty: the working folder).
    void open(const std::string& folder);
    // Draws the dialog while open (its places include the folders of `recent`); returns the path
    // the user chose to open, else empty.
    std::string draw(const std::vector<std::string>& recent, PaneRects& rects);

private:
    void enter(const std::string& folder);
    void select(int i);
    std::string chosen_path() const;

    std::string title_;
    bool open_requested_ = false;
    std::string folder_, folder_field_, error_;
    std::vector<BrowserEntry> entries_;
    int selected_ = -1;
    bool all_files_ = false;
    // The preview loads the selection in the background and shows --info's summary.
    std::unique_ptr<VolumeLoadJob> preview_job_;
    std::string preview_;
};

}  // namespace vs::ui
