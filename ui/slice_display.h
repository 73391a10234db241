// The slicer's GPU side: the slice values and colour-map LUT as textures, drawn by the shaders
// in shaders/slice.* from inside ImGui's draw list.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <imgui.h>

#include "core/maps/window_level.h"
#include "core/scene/scene.h"
#include "core/volume/volume.h"
#include "core/view/slice.h"

namespace vs::ui {

class SliceDisplay {
public:
    SliceDisplay();  // needs a current GL context
    ~SliceDisplay();
    SliceDisplay(const SliceDisplay&) = delete;
    SliceDisplay& operator=(const SliceDisplay&) = delete;

    void upload_slice(const SliceImage& slice);
    // Tabulates the scene's colour and opacity maps over `range` (ColourFunction/OpacityFunction).
    void upload_maps(const ColourMapSettings& colour, const OpacityMapSettings& opacity, ValueRange range);
    // Tabulates greyscale window/level over `range` instead (window_grey).
    void upload_window(WindowLevel window, ValueRange range);
    // The label layer over the slice: w x h RGBA8 pixels (label_overlay_pixels); empty: none.
    void upload_labels(const std::vector<std::uint32_t>& rgba, int w, int h);
    // Queues drawing the slice, then the label layer, into the screen rectangle [min, max] of
    // the current window.
    void draw(ImDrawList* list, ImVec2 min, ImVec2 max, glm::vec3 outside);
    bool has_slice() const { return slice_width_ > 0; }

private:
    void upload_lut(const std::vector<float>& rgba);
    static void draw_callback(const ImDrawList* list, const ImDrawCmd* cmd);
    std::uint32_t program_ = 0, vao_ = 0, slice_tex_ = 0, lut_tex_ = 0, labels_tex_ = 0;
    bool has_labels_ = false;
    int slice_width_ = 0, slice_height_ = 0;
    // Read by the draw callback, which runs later in the same frame.
    ImVec2 min_, max_;
    glm::vec3 outside_{0.0f};
};

}  // namespace vs::ui
