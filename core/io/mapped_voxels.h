// Voxels straight from a data file: memory-mapped when the file's layout is the storage's, read otherwise.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/io/loader_support.h"
#include "core/util/mapped_file.h"

namespace vs::io {

// `count` samples of `type` at byte `offset` of `file`, stored in byte order `big_endian`; the
// file must hold them all (checked before mapping or reading, naming the file and both sizes).
// Mapped read-only (the page cache holds the data; the storage keeps the map alive) when the
// byte order is native, the type is a storage type (u8, i8, u16, i16, f32) and `offset` is a
// multiple of the element size, unless the options say not to map; f32 data holding NaN or
// Inf is then copied into owned storage, since a map cannot be fixed (core/README.md, Loading).
// Otherwise read into owned storage, swapped or converted by owned_voxels.
VoxelStorage file_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                         std::size_t count, ScalarType type, bool big_endian, double from = 0.0,
                         double to = 1.0);

// The voxels of `box` of a grid of `dims` samples of `type`, stored x fastest from byte
// `offset` of `file` (core/io/box_bytes.h), into owned storage swapped or converted as
// file_voxels does: only the box's rows are read, and the file must hold only those.
VoxelStorage file_box_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, glm::ivec3 dims,
                             const GridBox& box, ScalarType type, bool big_endian, double from = 0.0,
                             double to = 1.0);
// The same from the zlib or gzip stream at byte `offset` of `file`, the grid starting `skip`
// bytes into the inflated data: inflated up to the box's end, the box kept.
VoxelStorage inflated_box_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                 std::uintmax_t skip, glm::ivec3 dims, const GridBox& box, ScalarType type,
                                 bool big_endian, double from = 0.0, double to = 1.0);

// Whether file_voxels maps such data rather than reading it.
bool can_map(const LoadContext& ctx, std::uintmax_t offset, ScalarType type, bool big_endian);

// The map a volume's voxels live in, or nothing when they were read into memory.
std::shared_ptr<const MappedFile> mapped_file_of(const Volume& volume);

// A sentence for the user when the file a volume is mapped from has changed on disk since it
// was opened ("the file X shrank on disk while open ...; reload it"), else nothing; always
// nothing for a volume read into memory (its data cannot change).
std::optional<std::string> mapped_file_change(const Volume& volume);

}  // namespace vs::io
