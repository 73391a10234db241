// Listing the files of a slice folder in natural order ("slice2" before "slice10").
#pragma once

#include <string>
#include <vector>

#include "core/io/loader_support.h"

namespace vs::io {

// True if `a` sorts before `b` when runs of digits compare by value (natural sort).
bool natural_less(const std::string& a, const std::string& b);

// The regular, non-hidden files directly inside `folder`, naturally sorted by name.
// Fails naming the folder if it cannot be read or holds no files.
std::vector<std::string> list_slice_files(const LoadContext& ctx, const std::string& folder);

}  // namespace vs::io
