// A label map as the renderer draws it: the map on the scan's grid and each label's look.
#pragma once

#include <memory>

#include "core/labels/label_lookup.h"
#include "core/labels/label_volume.h"

namespace vs {

// A label map drawn with the scan: the map (on the scan's grid) and every label's look (the
// scene's label settings resolved over the map's table, resolve_label_lookup). The renderer
// takes it beside the volume (RenderPolicy::labels); a new map means new samples, a new look
// only a re-composite. Every opacity in the look is in [0, 1] (0: hidden), so every
// transparency test the renderer makes from values alone (empty-space skipping, the lazy
// cache's chunk ranges) still holds with labels drawn.
struct LabelLayer {
    std::shared_ptr<const LabelVolume> map;
    LabelLookup look;
};

}  // namespace vs
