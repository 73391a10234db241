// A label map on the scan's grid: one integer label per scan voxel, 0 = background, at 8 or 16 bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/volume/voxel_storage.h"

namespace vs {

// Every failure to read a label map or a label table: the message names the file (and the line,
// for a table) and the problem, ready to show a user.
class LabelError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The labels of one label map, resampled into (or already on) the scan's grid
// (core/labels/README.md): voxel index i of the scan holds label at(i). The labels are kept at
// the narrowest width that holds the largest one, u8 up to 255, u16 above (labels go up to 65535),
// x fastest as the scan's voxels are. Immutable once built.
class LabelVolume {
public:
    // `labels` must be u8 or u16 storage of dims.x * dims.y * dims.z elements; throws
    // std::invalid_argument otherwise.
    LabelVolume(glm::ivec3 dims, VoxelStorage labels, std::string name);

    glm::ivec3 dims() const { return dims_; }
    std::size_t voxel_count() const { return labels_.count(); }
    // StorageType::u8 or StorageType::u16.
    StorageType type() const { return labels_.type(); }
    const VoxelStorage& labels() const { return labels_; }
    std::uint16_t at(std::size_t index) const {
        return type() == StorageType::u8 ? labels_.as<std::uint8_t>()[index] : labels_.as<std::uint16_t>()[index];
    }
    const std::string& name() const { return name_; }
    // A process-unique id: samples cached with this map's labels are never reused for another
    // (a copy keeps it: it holds the same labels).
    std::uint64_t id() const { return id_; }

    // The distinct non-zero labels the map holds, ascending (found once, when built).
    const std::vector<std::uint16_t>& present() const { return present_; }
    std::uint16_t max_label() const { return present_.empty() ? 0 : present_.back(); }

    // How many of the scan's voxel centres lie inside the label file's grid (all of them when
    // the grids are the same): a part of a data-parallel scan may lie outside a map that the
    // whole scan overlaps, so its caller sums this over the parts (load_label_volume).
    std::size_t voxels_inside() const { return inside_; }
    void set_voxels_inside(std::size_t inside) { inside_ = inside; }

    // Sentences for the user about how the map was read (resampled, a layer chosen, ...).
    const std::vector<std::string>& notes() const { return notes_; }
    void add_note(std::string note) { notes_.push_back(std::move(note)); }

    // f(const T* first) with T std::uint8_t or std::uint16_t: loops over the labels compile once per width.
    template <class F>
    decltype(auto) visit(F&& f) const {
        if (type() == StorageType::u8) return f(labels_.as<std::uint8_t>());
        return f(labels_.as<std::uint16_t>());
    }

private:
    glm::ivec3 dims_;
    VoxelStorage labels_;
    std::string name_;
    std::uint64_t id_;
    std::vector<std::uint16_t> present_;
    std::size_t inside_ = 0;
    std::vector<std::string> notes_;
};

}  // namespace vs
