// LabelVolume: checks its storage and finds which labels it holds.
#include "core/labels/label_volume.h"

#include <array>
#include <atomic>
#include <utility>

#include "core/util/parallel_for.h"

namespace vs {

namespace {

// Which of the 65536 possible labels occur, in one parallel pass over the slices: each slice
// marks what it sees (a relaxed store of true is idempotent, so no ordering is needed).
std::vector<std::uint16_t> labels_present(const LabelVolume& map) {
    std::vector<std::atomic<bool>> seen(65536);
    const std::size_t slice = std::size_t(map.dims().x) * std::size_t(map.dims().y);
    map.visit([&](const auto* labels) {
        constexpr std::size_t kValues = std::size_t(1) << (8 * sizeof(*labels));
        parallel_for(0, map.dims().z, [&](int k) {
            std::array<bool, kValues> local{};
            const auto* first = labels + std::size_t(k) * slice;
            for (std::size_t n = 0; n < slice; ++n) local[first[n]] = true;
            for (std::size_t v = 1; v < local.size(); ++v)
                if (local[v]) seen[v].store(true, std::memory_order_relaxed);
        });
    });
    std::vector<std::uint16_t> present;
    for (std::size_t v = 1; v < seen.size(); ++v)
        if (seen[v].load(std::memory_order_relaxed)) present.push_back(std::uint16_t(v));
    return present;
}

std::uint64_t next_label_volume_id() {
    static std::atomic<std::uint64_t> counter{1};
    return counter++;
}

}  // namespace

LabelVolume::LabelVolume(glm::ivec3 dims, VoxelStorage labels, std::string name)
    : dims_(dims), labels_(std::move(labels)), name_(std::move(name)), id_(next_label_volume_id()) {
    if (labels_.type() != StorageType::u8 && labels_.type() != StorageType::u16)
        throw std::invalid_argument("LabelVolume: labels must be u8 or u16");
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0 ||
        std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z) != labels_.count())
        throw std::invalid_argument("LabelVolume: dimensions do not match the label count");
    present_ = labels_present(*this);
    inside_ = labels_.count();
}

}  // namespace vs
