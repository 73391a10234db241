// Canonicalising a client's path against the root, and listing a folder below it.
#include "served_files.h"

#include <filesystem>
#include <stdexcept>

#include "core/util/escaped_text.h"

namespace vs::server {
namespace fs = std::filesystem;

ServedFiles::ServedFiles(const std::string& root) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(root, ec);
    if (ec || !fs::is_directory(canonical, ec))
        throw std::runtime_error("the folder to show clients (--files), " + one_line(root) + ", is not one this server can list" +
                                 (ec ? " (" + ec.message() + ")" : std::string()));
    root_ = canonical.string();
}

std::string ServedFiles::resolve(const std::string& path) const {
    const fs::path asked = path.empty() ? fs::path(root_) : fs::path(root_) / path;  // an absolute path replaces the root
    std::error_code ec;
    const fs::path canonical = fs::canonical(asked, ec);
    if (ec) throw std::runtime_error(one_line(asked.string()) + ": " + ec.message());
    // Compared by whole components: /data/scans2 is not below /data/scans.
    const fs::path root(root_);
    auto c = canonical.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++c)
        if (c == canonical.end() || *c != *r)
            throw std::runtime_error(one_line(asked.string()) + " is outside the folder this server shows (" +
                                     one_line(root_) + "; vseeds-server --files chooses another)");
    return canonical.string();
}

ServerFolder ServedFiles::list(const FilesRequest& request) const {
    ServerFolder out;
    out.path = resolve(request.path);
    out.root = root_;
    std::error_code ec;
    if (!fs::is_directory(out.path, ec)) throw std::runtime_error(one_line(out.path) + " is not a folder");
    for (ui::BrowserEntry& e : ui::list_folder(out.path, request.all_files))
        if (escape_invalid_utf8(e.name) == e.name) out.entries.push_back(std::move(e));
    return out;
}

std::string default_files_root(const std::string& opened_path) {
    std::error_code ec;
    const fs::path abs = fs::absolute(opened_path, ec).lexically_normal();
    const fs::path parent = abs.has_filename() ? abs.parent_path() : abs.parent_path().parent_path();
    return parent.empty() ? fs::current_path(ec).string() : parent.string();
}

}  // namespace vs::server
