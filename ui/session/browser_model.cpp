// The Open dialog's folder, entries and selection, over a local or a remote folder source.
#include "browser_model.h"

#include <filesystem>

namespace vs::ui {
namespace fs = std::filesystem;

BrowserModel::BrowserModel(std::shared_ptr<FolderSource> source) : source_(std::move(source)) {}

void BrowserModel::use(std::shared_ptr<FolderSource> source) {
    if (source == source_) return;
    source_ = std::move(source);
    folder_.clear();
    top_.clear();
    error_.clear();
    entries_.clear();
    selected_ = -1;
    asked_ = false;
}

void BrowserModel::enter(const std::string& folder) {
    asked_folder_ = folder;
    asked_ = true;
    source_->ask(folder, all_files_);
    poll();  // a local source has answered already
}

bool BrowserModel::can_go_up() const {
    if (folder_.empty()) return false;
    const fs::path here(folder_);
    return here.has_parent_path() && here.parent_path() != here && (top_.empty() || folder_ != top_);
}

void BrowserModel::up() {
    if (can_go_up()) enter(fs::path(folder_).parent_path().string());
}

void BrowserModel::set_all_files(bool all) {
    all_files_ = all;
    enter(asked_ ? asked_folder_ : folder_);
}

bool BrowserModel::poll() {
    if (!asked_) return false;
    std::optional<FolderListing> l = source_->take();
    if (!l) return false;
    asked_ = false;
    if (!l->error.empty()) {
        error_ = std::move(l->error);  // the folder shown stays
        return true;
    }
    error_.clear();
    folder_ = std::move(l->folder);
    top_ = std::move(l->top);
    entries_ = std::move(l->entries);
    selected_ = -1;
    return true;
}

void BrowserModel::select(int i) { selected_ = i >= 0 && i < int(entries_.size()) ? i : -1; }

const BrowserEntry* BrowserModel::selected_entry() const {
    return selected_ < 0 ? nullptr : &entries_[std::size_t(selected_)];
}

std::string BrowserModel::path_of(const BrowserEntry& e) const { return (fs::path(folder_) / e.name).string(); }

std::string BrowserModel::chosen_path() const {
    const BrowserEntry* e = selected_entry();
    return e ? path_of(*e) : std::string();
}

}  // namespace vs::ui
