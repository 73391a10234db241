// The Open dialog's state without its window: the folder shown, its entries, the selection,
// and a listing on its way (a server's folder comes a frame or more later: until then the old
// entries stay and the dialog says "listing..."). No ImGui or GL here.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ui/session/folder_source.h"

namespace vs::ui {

class BrowserModel {
public:
    explicit BrowserModel(std::shared_ptr<FolderSource> source = std::make_shared<LocalFolders>());
    // Lists another source's folders from now on (the server's while connected, else this
    // machine's); the entries shown are dropped, they were the other's.
    void use(std::shared_ptr<FolderSource> source);
    const FolderSource& source() const { return *source_; }

    // Asks for `folder` (empty: where the source starts); what is shown stays until it came.
    void enter(const std::string& folder);
    // The folder above the one shown, when there is one the source lets Up reach.
    bool can_go_up() const;
    void up();
    void set_all_files(bool all);
    bool all_files() const { return all_files_; }

    // Once a frame: takes in the listing asked for, if it came. True when what is shown changed.
    bool poll();
    bool listing() const { return asked_; }  // a listing is on its way

    const std::string& folder() const { return folder_; }
    const std::vector<BrowserEntry>& entries() const { return entries_; }
    // The newest listing's refusal (a folder that cannot be read, or outside a server's root).
    const std::string& error() const { return error_; }

    int selected() const { return selected_; }
    void select(int i);  // -1: none
    const BrowserEntry* selected_entry() const;
    // The selected entry's path in the source's file system, else empty.
    std::string chosen_path() const;
    std::string path_of(const BrowserEntry& e) const;

private:
    std::shared_ptr<FolderSource> source_;
    std::string folder_, top_, error_;
    std::vector<BrowserEntry> entries_;
    int selected_ = -1;
    bool all_files_ = false;
    bool asked_ = false;
    std::string asked_folder_;
};

}  // namespace vs::ui
