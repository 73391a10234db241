// The front-to-back order of a split's parts for a scene's camera.
#include "part_order.h"

#include "core/march/render_setup.h"

namespace vs {

std::vector<int> scene_visibility_order(const GridSplit& split, const Scene& scene, const VolumePtr& volume) {
    // The render setup's camera is in (whole-)grid space; the split is in voxel coordinates.
    const std::unique_ptr<RenderSetup> setup = make_render_setup(scene, volume);
    const Camera& c = setup->camera;
    return visibility_order(split, c.eye() / setup->spacing, c.forward() / setup->spacing, !c.perspective());
}

}  // namespace vs
