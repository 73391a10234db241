// The slicer's label layer as pixels: each visible label's outline or translucent fill over the
// slice, in the label's colour (core/labels/label_lookup.h). No ImGui or GL here.
#pragma once

#include <cstdint>
#include <vector>

#include "core/labels/label_lookup.h"
#include "core/maps/label_settings.h"

namespace vs::ui {

// RGBA8 pixels (r in the lowest byte, non-premultiplied) for a w x h image of `labels` (one value
// per pixel, row 0 at the top, as sample_label_slice gives them). Label 0 and hidden labels are
// transparent. fill: every pixel of a visible label at `opacity`; outline: only its pixels with a
// 4-neighbour of another label (the image's border counts as no label), at `opacity`. The label
// `selected` (when not -1) is drawn both ways, its outline opaque, so it stands out.
std::vector<std::uint32_t> label_overlay_pixels(const std::vector<std::uint16_t>& labels, int w, int h,
                                                const LabelLookup& lookup, SlicerLabelStyle style, double opacity,
                                                int selected);

}  // namespace vs::ui
