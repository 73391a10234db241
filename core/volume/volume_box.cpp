// A box of a volume's voxels as a volume of its own.
#include "volume_box.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace vs {

PhysicalSpace box_space(const PhysicalSpace& space, glm::dvec3 spacing, glm::ivec3 box_lo) {
    PhysicalSpace s = space;
    s.origin = space.world_from_grid(glm::dvec3(box_lo) * spacing);
    return s;
}

std::string box_text(const GridBox& box) {
    std::string text;
    for (int a = 0; a < 3; ++a)
        text += (a ? " x [" : "[") + std::to_string(box.lo[a]) + ", " + std::to_string(box.hi[a]) + ")";
    return text;
}

std::optional<std::string> box_problem(const GridBox& box, glm::ivec3 dims) {
    if (box.empty()) return "volume box " + box_text(box) + " is empty";
    for (int a = 0; a < 3; ++a)
        if (box.lo[a] < 0 || box.hi[a] > dims[a])
            return "volume box " + box_text(box) + ": [" + std::to_string(box.lo[a]) + ", " +
                   std::to_string(box.hi[a]) + ") along axis " + std::to_string(a) + " is outside the grid of " +
                   std::to_string(dims[a]) + " voxels";
    return std::nullopt;
}

std::shared_ptr<Volume> copy_box(const Volume& volume, const GridBox& box) {
    if (const auto problem = box_problem(box, volume.dims())) throw std::invalid_argument(*problem);
    const glm::ivec3 n = box.size();
    const VoxelStorage& src = volume.voxels();
    const std::size_t element = storage_type_size(src.type());
    VoxelStorage dst = VoxelStorage::allocate(src.type(), std::size_t(n.x) * std::size_t(n.y) * std::size_t(n.z));
    const auto* from = static_cast<const unsigned char*>(src.data());
    auto* to = static_cast<unsigned char*>(dst.mutable_data());
    const std::size_t row = std::size_t(n.x) * element;
    for (int k = 0; k < n.z; ++k)
        for (int j = 0; j < n.y; ++j)
            std::memcpy(to + (std::size_t(k) * std::size_t(n.y) + std::size_t(j)) * row,
                        from + volume.index(box.lo.x, box.lo.y + j, box.lo.z + k) * element, row);
    auto out = std::make_shared<Volume>(n.x, n.y, n.z, volume.spacing(), std::move(dst), volume.source_type(),
                                        volume.name());
    out->set_physical_space(box_space(volume.physical_space(), volume.spacing(), box.lo));
    out->set_modality(volume.modality());
    out->set_value_calibration(volume.value_calibration());
    out->set_frame_count(volume.frame_count());
    for (const std::string& note : volume.notes()) out->add_note(note);
    return out;
}

}  // namespace vs
