// Block value ranges (with apron) and their classification for empty-space skipping.
#include "skip_grid.h"

#include <algorithm>
#include <type_traits>

#include "core/util/parallel_for.h"

namespace vs {

BlockRanges::BlockRanges(const Volume& v) {
    const glm::ivec3 n = v.dims();
    blocks_ = glm::max((n + kBlock - 1) / kBlock, glm::ivec3(1));
    const std::size_t count = std::size_t(blocks_.x) * blocks_.y * blocks_.z;
    spans_.assign(count, Span{0.0f, 0.0f});
    v.voxels().visit([&](const auto* data) {
        using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
        parallel_for(0, blocks_.z, [&](int bz) {
            for (int by = 0; by < blocks_.y; ++by) {
                for (int bx = 0; bx < blocks_.x; ++bx) {
                    const glm::ivec3 lo = glm::ivec3(bx, by, bz) * kBlock;
                    const glm::ivec3 hi = glm::min(lo + kBlock, n - 1);  // the apron: one voxel past
                    T mn = data[v.index(lo.x, lo.y, lo.z)], mx = mn;
                    for (int k = lo.z; k <= hi.z; ++k)
                        for (int j = lo.y; j <= hi.y; ++j) {
                            const T* row = data + v.index(0, j, k);
                            for (int i = lo.x; i <= hi.x; ++i) {
                                mn = std::min(mn, row[i]);
                                mx = std::max(mx, row[i]);
                            }
                        }
                    const std::size_t b = (std::size_t(bz) * blocks_.y + by) * blocks_.x + bx;
                    spans_[b] = Span{float(mn), float(mx)};
                }
            }
        });
    });
}

SkipGrid::SkipGrid(const BlockRanges& r, const ClassificationTable& table, glm::dvec3 spacing, glm::dvec3 origin)
    : ranges_(&r), blocks_(r.blocks()), spacing_(spacing), origin_(origin), flags_(r.count()) {
    for (std::size_t b = 0; b < flags_.size(); ++b)
        flags_[b] = table.transparent_between(r.span(b).lo, r.span(b).hi) ? 1 : 0;
}

double SkipGrid::transparent_fraction() const {
    if (flags_.empty()) return 0.0;
    return double(std::count(flags_.begin(), flags_.end(), 1)) / double(flags_.size());
}

}  // namespace vs
