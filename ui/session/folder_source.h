// Where the Open dialog's folders come from: this machine's file system (LocalFolders), or the
// render server's while the explorer is connected (RemoteFolders, ui/remote), whose answers
// come a frame or more later. No ImGui or GL here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ui/session/file_browser_model.h"

namespace vs::ui {

struct FolderListing {
    std::string folder;  // the folder listed (absolute)
    std::string top;     // the highest folder Up may reach (empty: the file system's root)
    std::vector<BrowserEntry> entries;
    std::string error;   // why the folder asked for was not listed (folder and entries are then empty)
};

class FolderSource {
public:
    virtual ~FolderSource() = default;
    // Asks for `folder`'s entries (empty: where the source starts); the answer comes from
    // take(), at once or later. A newer ask replaces one still on its way.
    virtual void ask(const std::string& folder, bool all_files) = 0;
    // The answer to the newest ask, once; nullopt while it is on its way.
    virtual std::optional<FolderListing> take() = 0;
    // The files are this machine's: a preview may read them, and they open here.
    virtual bool local() const = 0;
    // The places to start from (recent: the recent files' paths).
    virtual std::vector<std::string> places(const std::vector<std::string>& recent) const = 0;
};

// This machine's folders, listed at once (list_folder).
class LocalFolders : public FolderSource {
public:
    void ask(const std::string& folder, bool all_files) override;
    std::optional<FolderListing> take() override;
    bool local() const override { return true; }
    std::vector<std::string> places(const std::vector<std::string>& recent) const override;

private:
    std::optional<FolderListing> answer_;
};

}  // namespace vs::ui
