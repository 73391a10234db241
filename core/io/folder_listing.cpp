// Natural-order listing of slice folders, shared by the DICOM and image-stack readers.
#include "core/io/folder_listing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

namespace vs::io {

bool natural_less(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
        const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
        if (da && db) {
            // Compare digit runs by value: skip leading zeros, then longer run = larger number.
            std::size_t ea = i, eb = j;
            while (ea < a.size() && std::isdigit(static_cast<unsigned char>(a[ea]))) ++ea;
            while (eb < b.size() && std::isdigit(static_cast<unsigned char>(b[eb]))) ++eb;
            std::size_t za = i, zb = j;
            while (za + 1 < ea && a[za] == '0') ++za;
            while (zb + 1 < eb && b[zb] == '0') ++zb;
            if (ea - za != eb - zb) return ea - za < eb - zb;
            const int c = a.compare(za, ea - za, b, zb, eb - zb);
            if (c != 0) return c < 0;
            i = ea;
            j = eb;
        } else {
            if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
            ++i;
            ++j;
        }
    }
    if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
    return a < b;  // e.g. "01" vs "1": any fixed order keeps the sort strict
}

std::vector<std::string> list_slice_files(const LoadContext& ctx, const std::string& folder) {
    std::vector<std::string> names;
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code type_ec;
        if (name.empty() || name[0] == '.' || !it->is_regular_file(type_ec)) continue;
        names.push_back(name);
    }
    if (ec) ctx.fail("cannot list folder (" + ec.message() + ")");
    if (names.empty()) ctx.fail("folder is empty: no slice files in it");
    std::sort(names.begin(), names.end(), natural_less);
    for (auto& name : names) name = (std::filesystem::path(folder) / name).string();
    return names;
}

}  // namespace vs::io
