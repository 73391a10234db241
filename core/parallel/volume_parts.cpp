// A part of a volume already in memory.
#include "volume_parts.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/march/gradient_slices.h"
#include "core/volume/volume_box.h"

namespace vs {

VolumePart describe_part(glm::ivec3 whole_dims, const GridBox& owned, const GridBox& held,
                         const PhysicalSpace& whole_space, ValueRange whole_range) {
    VolumePart p;
    p.whole_dims = whole_dims;
    p.owned = owned;
    p.held = held;
    p.whole_space = whole_space;
    p.whole_min = whole_range.min;
    p.whole_max = whole_range.max;
    return p;
}

WholeCells whole_cells(const Volume& whole) {
    const CellMeasure central = measure_gradients(whole, GradientMethod::central);
    const CellMeasure sobel = measure_gradients(whole, GradientMethod::sobel);
    return {central.max_gradient, sobel.max_gradient, central.integral && sobel.integral};
}

WholeCells combine_cells(const WholeCells& a, const WholeCells& b) {
    return {std::max(a.max_central, b.max_central), std::max(a.max_sobel, b.max_sobel), a.integral && b.integral};
}

VolumePtr extract_part(const Volume& whole, const GridSplit& split, int part, int ghost) {
    if (part < 0 || std::size_t(part) >= split.owned.size())
        throw std::invalid_argument("extract_part: no part " + std::to_string(part));
    if (split.dims != whole.dims()) throw std::invalid_argument("extract_part: the split is of another grid");
    const GridBox& owned = split.owned[std::size_t(part)];
    const GridBox held = held_box(owned, whole.dims(), ghost);
    std::shared_ptr<Volume> volume = copy_box(whole, held);
    VolumePart description = describe_part(whole.dims(), owned, held, whole.physical_space(), whole.range());
    description.cells = whole_cells(whole);
    volume->set_part(description);
    return volume;
}

GridBox owned_voxels(const VolumePart& part) {
    GridBox box;
    for (int a = 0; a < 3; ++a) {
        // A face on the border owns everything outward of it, the last voxel included.
        box.lo[a] = (part.on_border(a, false) ? 0 : part.owned.lo[a]) - part.held.lo[a];
        box.hi[a] = (part.on_border(a, true) ? part.whole_dims[a] : part.owned.hi[a]) - part.held.lo[a];
    }
    return box;
}

}  // namespace vs
