// A volume's voxels at their own width (8-bit, 16-bit or float), in memory we own or in a file map.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/volume/scalar_type.h"

namespace vs {

// The element types voxels are kept in (core/README.md, Volumes): 8- and 16-bit data stays at
// its width, so a 16-bit scan costs 2 bytes per voxel instead of a float's 4; everything else
// is kept as float.
enum class StorageType : std::uint8_t { u8, i8, u16, i16, f32 };

// u32, i32 and f64 are kept as f32 (the loader notes the loss); the others as they are.
StorageType storage_type_for(ScalarType source);
std::size_t storage_type_size(StorageType t);
const char* storage_type_name(StorageType t);

template <class T>
constexpr bool is_storage_element =
    std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::int8_t> || std::is_same_v<T, std::uint16_t> ||
    std::is_same_v<T, std::int16_t> || std::is_same_v<T, float>;

template <class T>
constexpr StorageType storage_type_of() {
    static_assert(is_storage_element<T>, "not a storage element type");
    if constexpr (std::is_same_v<T, std::uint8_t>) return StorageType::u8;
    else if constexpr (std::is_same_v<T, std::int8_t>) return StorageType::i8;
    else if constexpr (std::is_same_v<T, std::uint16_t>) return StorageType::u16;
    else if constexpr (std::is_same_v<T, std::int16_t>) return StorageType::i16;
    else return StorageType::f32;
}

// Voxels x fastest, then y, then z, unbricked: the layout every raw-like file has on disk, so
// a file can be mapped as it is. Copies share the same memory (it is immutable once a Volume
// holds it); the memory lives as long as any copy.
class VoxelStorage {
public:
    VoxelStorage() = default;

    // Owned, uninitialised memory for `count` elements, on huge pages when large.
    static VoxelStorage allocate(StorageType type, std::size_t count);
    // Owned f32 storage adopting `values`.
    static VoxelStorage from_floats(std::vector<float> values);
    // Memory someone else keeps (a file map), alive as long as `owner` is.
    static VoxelStorage borrowed(StorageType type, const void* data, std::size_t count,
                                 std::shared_ptr<const void> owner);

    StorageType type() const { return type_; }
    std::size_t count() const { return count_; }
    std::size_t bytes() const { return count_ * storage_type_size(type_); }
    // True for memory someone else keeps (a file map): it cannot be written.
    bool is_borrowed() const { return borrowed_; }
    // What keeps borrowed memory alive (a file map), for whoever needs to ask it something.
    const std::shared_ptr<const void>& owner() const { return owner_; }

    const void* data() const { return data_; }
    // Owned storage only; throws std::logic_error for borrowed memory.
    void* mutable_data();

    template <class T>
    const T* as() const {
        if (storage_type_of<T>() != type_) throw std::logic_error("VoxelStorage::as: element type mismatch");
        return static_cast<const T*>(data_);
    }
    template <class T>
    T* mutable_as() {
        if (storage_type_of<T>() != type_) throw std::logic_error("VoxelStorage::mutable_as: element type mismatch");
        return static_cast<T*>(mutable_data());
    }

    // Element i as float; for scattered reads (a probe, a slice), not for loops over the data.
    float at(std::size_t i) const {
        switch (type_) {
            case StorageType::u8: return float(static_cast<const std::uint8_t*>(data_)[i]);
            case StorageType::i8: return float(static_cast<const std::int8_t*>(data_)[i]);
            case StorageType::u16: return float(static_cast<const std::uint16_t*>(data_)[i]);
            case StorageType::i16: return float(static_cast<const std::int16_t*>(data_)[i]);
            case StorageType::f32: return static_cast<const float*>(data_)[i];
        }
        return 0.0f;
    }

    // f(const T* first) with T the element type: loops over the data compile once per type.
    template <class F>
    decltype(auto) visit(F&& f) const {
        switch (type_) {
            case StorageType::u8: return f(static_cast<const std::uint8_t*>(data_));
            case StorageType::i8: return f(static_cast<const std::int8_t*>(data_));
            case StorageType::u16: return f(static_cast<const std::uint16_t*>(data_));
            case StorageType::i16: return f(static_cast<const std::int16_t*>(data_));
            case StorageType::f32: break;
        }
        return f(static_cast<const float*>(data_));
    }

    std::vector<float> to_floats() const;

private:
    StorageType type_ = StorageType::f32;
    const void* data_ = nullptr;
    std::size_t count_ = 0;
    bool borrowed_ = false;
    std::shared_ptr<const void> owner_;
};

}  // namespace vs
