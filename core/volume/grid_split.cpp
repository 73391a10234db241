// The k-d split of a grid into part boxes, and their front-to-back order.
#include "grid_split.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>

namespace vs {
namespace {

std::string dims_text(glm::ivec3 d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

// Splits `box` (continuous coordinates) into `parts`, appending leaves to split.owned; returns
// the node index, or ~leaf for a single part.
int split_box(GridSplit& split, const GridBox& box, int parts) {
    if (parts == 1) {
        split.owned.push_back(box);
        return ~int(split.owned.size() - 1);
    }
    const int low_parts = parts / 2, high_parts = parts - low_parts;
    // The axis with the most cells that can still give each side at least one cell per part.
    int axis = -1;
    for (int a = 0; a < 3; ++a) {
        const int cells = box.hi[a] - box.lo[a];
        if (cells < parts) continue;
        if (axis < 0 || cells > box.hi[axis] - box.lo[axis]) axis = a;
    }
    if (axis < 0) return 0x7fffffff;  // cannot split: the caller reports it
    const int cells = box.hi[axis] - box.lo[axis];
    const int plane = box.lo[axis] + int((long long)cells * low_parts / parts);
    const int index = int(split.nodes.size());
    split.nodes.push_back({axis, plane, 0, 0});
    GridBox low = box, high = box;
    low.hi[axis] = plane;
    high.lo[axis] = plane;
    const int l = split_box(split, low, low_parts);
    const int h = split_box(split, high, high_parts);
    if (l == 0x7fffffff || h == 0x7fffffff) return 0x7fffffff;
    split.nodes[std::size_t(index)].low = l;
    split.nodes[std::size_t(index)].high = h;
    return index;
}

}  // namespace

GridSplit split_grid(glm::ivec3 dims, int parts) {
    if (parts < 1) throw std::invalid_argument("cannot split a grid into " + std::to_string(parts) + " parts");
    if (dims.x < 1 || dims.y < 1 || dims.z < 1) throw std::invalid_argument("cannot split an empty grid");
    GridSplit split;
    split.dims = dims;
    const GridBox whole{{0, 0, 0}, dims - 1};
    if (split_box(split, whole, parts) == 0x7fffffff)
        throw std::invalid_argument("a grid of " + dims_text(dims) + " voxels has too few cells to split into " +
                                    std::to_string(parts) + " parts: use fewer ranks");
    return split;
}

GridBox held_box(const GridBox& owned, glm::ivec3 dims, int ghost) {
    GridBox held;
    for (int a = 0; a < 3; ++a) {
        held.lo[a] = std::max(0, owned.lo[a] - ghost);
        held.hi[a] = std::min(dims[a], owned.hi[a] + 1 + ghost);
    }
    return held;
}

std::vector<int> visibility_order(const GridSplit& split, const glm::dvec3& eye, const glm::dvec3& forward,
                                  bool orthographic) {
    std::vector<int> order;
    order.reserve(split.owned.size());
    if (split.nodes.empty()) {
        for (std::size_t p = 0; p < split.owned.size(); ++p) order.push_back(int(p));
        return order;
    }
    std::function<void(int)> visit = [&](int child) {
        if (child < 0) {
            order.push_back(~child);
            return;
        }
        const GridSplit::Node& n = split.nodes[std::size_t(child)];
        const bool low_first = orthographic ? forward[n.axis] >= 0.0 : eye[n.axis] < double(n.plane);
        visit(low_first ? n.low : n.high);
        visit(low_first ? n.high : n.low);
    };
    visit(0);
    return order;
}

}  // namespace vs
