// Owned and borrowed voxel storage, and the element types data is kept in.
#include "core/volume/voxel_storage.h"

#include "core/util/huge_page_array.h"

namespace vs {

StorageType storage_type_for(ScalarType source) {
    switch (source) {
        case ScalarType::u8: return StorageType::u8;
        case ScalarType::i8: return StorageType::i8;
        case ScalarType::u16: return StorageType::u16;
        case ScalarType::i16: return StorageType::i16;
        case ScalarType::u32: case ScalarType::i32: case ScalarType::f32: case ScalarType::f64: break;
    }
    return StorageType::f32;
}

std::size_t storage_type_size(StorageType t) {
    switch (t) {
        case StorageType::u8: case StorageType::i8: return 1;
        case StorageType::u16: case StorageType::i16: return 2;
        case StorageType::f32: break;
    }
    return 4;
}

const char* storage_type_name(StorageType t) {
    switch (t) {
        case StorageType::u8: return "uint8";
        case StorageType::i8: return "int8";
        case StorageType::u16: return "uint16";
        case StorageType::i16: return "int16";
        case StorageType::f32: break;
    }
    return "float32";
}

VoxelStorage VoxelStorage::allocate(StorageType type, std::size_t count) {
    // Bytes, not elements: HugePageArray leaves them uninitialised, and the loader writes all.
    auto block = std::make_shared<HugePageArray<std::byte>>(count * storage_type_size(type));
    VoxelStorage s;
    s.type_ = type;
    s.data_ = block->data();
    s.count_ = count;
    s.owner_ = std::move(block);
    return s;
}

VoxelStorage VoxelStorage::from_floats(std::vector<float> values) {
    auto block = std::make_shared<std::vector<float>>(std::move(values));
    VoxelStorage s;
    s.type_ = StorageType::f32;
    s.data_ = block->data();
    s.count_ = block->size();
    s.owner_ = std::move(block);
    return s;
}

VoxelStorage VoxelStorage::borrowed(StorageType type, const void* data, std::size_t count,
                                    std::shared_ptr<const void> owner) {
    VoxelStorage s;
    s.type_ = type;
    s.data_ = data;
    s.count_ = count;
    s.borrowed_ = true;
    s.owner_ = std::move(owner);
    return s;
}

void* VoxelStorage::mutable_data() {
    if (borrowed_) throw std::logic_error("VoxelStorage: borrowed memory (a file map) cannot be written");
    return const_cast<void*>(data_);
}

std::vector<float> VoxelStorage::to_floats() const {
    return visit([&](const auto* p) { return std::vector<float>(p, p + count_); });
}

}  // namespace vs
