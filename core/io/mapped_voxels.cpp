// file_voxels: map a file's voxels when their layout is the storage's, else read and convert them.
#include "core/io/mapped_voxels.h"

#include <cmath>

#include "core/io/box_bytes.h"
#include "core/io/file_bytes.h"

namespace vs::io {

namespace {

// True when any f32 voxel is NaN or Inf (the Volume refuses those in a map).
bool holds_non_finite(const float* values, std::size_t count) {
    bool found = false;
    for (std::size_t n = 0; n < count; ++n) found |= !std::isfinite(values[n]);
    return found;
}

// `count` samples of `type` that `fill` writes as the file stores them into the memory it is
// given, swapped (`swap`) or converted into owned storage: in place at the storage width, or
// through a buffer for f64, which is wider than its storage. `from`..`to` is the progress of the
// fill and the conversion together.
template <class Fill>
VoxelStorage stored_voxels(const LoadContext& ctx, std::size_t count, ScalarType type, bool swap, double from,
                           double to, Fill&& fill) {
    const double middle = from + (to - from) * 0.6;
    if (type == ScalarType::f64) {
        std::vector<unsigned char> data(byte_count(count, type));
        fill(data.data(), from, middle);
        return owned_voxels(ctx, data.data(), count, type, swap, middle, to);
    }
    // Read straight into the storage and swapped or converted there: never held twice.
    VoxelStorage storage = VoxelStorage::allocate(storage_type_for(type), count);
    fill(storage.mutable_data(), from, middle);
    convert_in_place(ctx, storage, type, swap, middle, to);
    return storage;
}

std::size_t box_count(const GridBox& box) {
    const glm::ivec3 n = box.size();
    return std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z);
}

}  // namespace

VoxelStorage file_box_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset, glm::ivec3 dims,
                             const GridBox& box, ScalarType type, bool big_endian, double from, double to) {
    const StoredBox stored{dims, scalar_type_size(type), box};
    check_file_holds(ctx, file, offset, std::size_t(stored.end()));  // before allocating anything
    return stored_voxels(ctx, box_count(box), type, big_endian != host_is_big_endian(), from, to,
                         [&](void* bytes, double a, double b) { read_box_into(ctx, file, offset, stored, bytes, a, b); });
}

VoxelStorage inflated_box_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                                 std::uintmax_t skip, glm::ivec3 dims, const GridBox& box, ScalarType type,
                                 bool big_endian, double from, double to) {
    const StoredBox stored{dims, scalar_type_size(type), box};
    check_inflatable(ctx, file, offset, skip + stored.end());  // before allocating anything
    return stored_voxels(ctx, box_count(box), type, big_endian != host_is_big_endian(), from, to,
                         [&](void* bytes, double a, double b) {
                             inflate_box_into(ctx, file, offset, skip, stored, bytes, a, b);
                         });
}

bool can_map(const LoadContext& ctx, std::uintmax_t offset, ScalarType type, bool big_endian) {
    // u32, i32 and f64 are converted to f32, which a map cannot do.
    const bool storage_type = type != ScalarType::u32 && type != ScalarType::i32 && type != ScalarType::f64;
    return ctx.options().map_files && storage_type && big_endian == host_is_big_endian() &&
           offset % scalar_type_size(type) == 0;
}

VoxelStorage file_voxels(const LoadContext& ctx, const std::string& file, std::uintmax_t offset,
                         std::size_t count, ScalarType type, bool big_endian, double from, double to) {
    const std::size_t bytes = byte_count(count, type);
    check_file_holds(ctx, file, offset, bytes);  // before allocating or mapping anything
    if (!can_map(ctx, offset, type, big_endian))
        return stored_voxels(ctx, count, type, big_endian != host_is_big_endian(), from, to,
                             [&](void* data, double a, double b) { read_file_into(ctx, file, offset, data, bytes, a, b); });
    std::shared_ptr<const MappedFile> map;
    try {
        map = MappedFile::open(file, offset, bytes);
    } catch (const MappedFileError& e) {
        ctx.fail_in(file, e.problem());
    }
    const StorageType storage = storage_type_for(type);
    if (storage == StorageType::f32 && holds_non_finite(static_cast<const float*>(map->data()), count))
        return owned_voxels(ctx, map->data(), count, type, false, from, to);
    ctx.progress(to);
    return VoxelStorage::borrowed(storage, map->data(), count, map);
}

std::shared_ptr<const MappedFile> mapped_file_of(const Volume& volume) {
    if (!volume.voxels().is_borrowed()) return nullptr;
    return MappedFile::containing(volume.voxels().data());
}

std::optional<std::string> mapped_file_change(const Volume& volume) {
    const auto map = mapped_file_of(volume);
    return map ? map->changed_on_disk() : std::nullopt;
}

}  // namespace vs::io
