// The data slicer: an axial, coronal, sagittal or view-facing slice in greyscale window/level or
// the render's colour map, with the seeds' handles, edge labels, a scale bar and the data probe.
// A click plants a new seed (never moves one); dragging a seed's marker moves it in the plane,
// dragging its circle sets r; a drag elsewhere turns the plane (arcball), shift-drag pans,
// right-drag sets the window, the wheel moves it along its normal. Coarse while moving, full
// resolution once still.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <imgui.h>

#include "core/labels/label_lookup.h"
#include "core/view/label_slice.h"
#include "core/view/navigation.h"
#include "core/view/standard_views.h"
#include "ui/data_probe.h"
#include "ui/panes.h"
#include "ui/scale_bar.h"
#include "ui/session/label_edits.h"
#include "ui/session/label_overlay.h"
#include "ui/session/seed_maps.h"
#include "ui/session/seed_edits.h"
#include "ui/session/seed_handles.h"
#include "ui/session/view_actions.h"
#include "ui/slice_display.h"
#include "ui/view_buttons.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

constexpr float kClickSlop = 3.0f;  // pixels a press may move and still count as a click
constexpr int kCoarseDivisor = 3;   // slice resolution while the plane moves

glm::dvec2 local(ImVec2 p, ImVec2 origin) { return {p.x - origin.x, p.y - origin.y}; }

void draw_seeds(ImDrawList* draw, const SlicePlane& plane, const std::vector<Seed>& seeds, int selected, ImVec2 origin,
                ImVec2 size, const HandleHit& hover) {
    const auto on_slice = seeds_on_slice(plane, seeds, int(size.x), int(size.y));
    draw->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
    for (int i = 0; i < int(on_slice.size()); ++i) {
        const SeedOnSlice& s = on_slice[std::size_t(i)];
        const ImVec2 c(origin.x + float(s.centre.x), origin.y + float(s.centre.y));
        const bool meets = s.circle_px > 0.0 || std::isinf(seeds[std::size_t(i)].radius);
        const ImU32 colour = i == selected ? IM_COL32(255, 220, 60, 255) : IM_COL32(90, 220, 255, 255);
        const ImU32 faint = (colour & 0x00FFFFFF) | 0x70000000;
        const bool marker_hot = hover.seed == i && hover.part == HandlePart::marker;
        const bool circle_hot = hover.seed == i && hover.part == HandlePart::circle;
        const float arm = marker_hot ? 9.0f : 6.0f;
        draw->AddLine(ImVec2(c.x - arm, c.y), ImVec2(c.x + arm, c.y), meets ? colour : faint, 2.0f);
        draw->AddLine(ImVec2(c.x, c.y - arm), ImVec2(c.x, c.y + arm), meets ? colour : faint, 2.0f);
        if (marker_hot) draw->AddCircle(c, float(kMarkerGrabPx), colour, 24, 1.0f);
        if (s.circle_px > 0.0) draw->AddCircle(c, float(s.circle_px), colour, 64, circle_hot ? 3.0f : 1.5f);
    }
    draw->PopClipRect();
}

// A press on a handle grabs it; the drag then moves the seed or sets its radius. True on a change.
bool drag_handle(Scene& scene, SeedTool& tool, const SlicerState& sl, ImVec2 origin, int w, int h) {
    const ImGuiIO& io = ImGui::GetIO();
    const auto& seeds = scene.matte.seeds;
    if (sl.grab_seed < 0 || sl.grab_seed >= int(seeds.size())) return false;
    if (!ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlop) || (io.MouseDelta.x == 0.0f && io.MouseDelta.y == 0.0f))
        return false;
    const glm::dvec2 to = local(io.MousePos, origin), from = to - glm::dvec2(io.MouseDelta.x, io.MouseDelta.y);
    const Seed seed = seeds[std::size_t(sl.grab_seed)];
    if (sl.grab_part == 1)
        return move_seed(scene, tool, sl.grab_seed, dragged_seed_position(sl.plane, seed.position, from, to, w, h));
    select_seed(scene, tool, sl.grab_seed);
    set_radius(scene, tool, std::max(radius_through(sl.plane, seed.position, to, w, h), 0.0));
    return true;
}

// The direction each edge of the slice faces: L/R/A/P/S/I (or +x, ... without anatomy).
void draw_edge_labels(ImDrawList* draw, const SlicePlane& plane, ImVec2 min, ImVec2 max, bool anatomical) {
    const ImU32 colour = IM_COL32(255, 230, 120, 230);
    const ImVec2 mid(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
    const auto put = [&](glm::dvec3 dir, ImVec2 at, ImVec2 align) {
        const std::string label = direction_label(dir, anatomical);
        const ImVec2 size = ImGui::CalcTextSize(label.c_str());
        draw->AddText(ImVec2(at.x - align.x * size.x, at.y - align.y * size.y), colour, label.c_str());
    };
    const float m = 6.0f;
    put(plane.u, ImVec2(max.x - m, mid.y), ImVec2(1.0f, 0.5f));
    put(-plane.u, ImVec2(min.x + m, mid.y), ImVec2(0.0f, 0.5f));
    put(plane.v, ImVec2(mid.x, min.y + m), ImVec2(0.5f, 0.0f));
    put(-plane.v, ImVec2(mid.x, max.y - m), ImVec2(0.5f, 1.0f));
}

// The label layer, made again when the slice was sampled again (`resampled`), the map changed,
// or its look or the selected label did; empty without a map.
void update_label_layer(const EditedScene& st, const LabelTool& tool, SlicerState& sl, SliceDisplay& display,
                        bool resampled) {
    if (!st.labels) {
        if (sl.label_map) display.upload_labels({}, 0, 0);
        sl.label_map.reset();
        sl.label_values.clear();
        return;
    }
    const bool new_map = sl.label_map != st.labels;
    if (resampled || new_map)
        sl.label_values = sample_label_slice(*st.volume, st.labels->map, sl.plane, sl.sampled_w, sl.sampled_h);
    if (!resampled && !new_map && sl.label_look == st.scene.labels && sl.label_selected == tool.selected) return;
    sl.label_map = st.labels;
    sl.label_look = st.scene.labels;
    sl.label_selected = tool.selected;
    const LabelLookup lookup = resolve_label_lookup(st.scene.labels, st.labels->table);
    display.upload_labels(label_overlay_pixels(sl.label_values, sl.sampled_w, sl.sampled_h, lookup,
                                               st.scene.labels.slicer_style, st.scene.labels.slicer_opacity, tool.selected),
                          sl.sampled_w, sl.sampled_h);
}

// The name of the label under the pointer, in a box beside it (left of it near the right edge).
void draw_label_name(ImDrawList* draw, ImVec2 pointer, ImVec2 view_max, const std::string& name) {
    const ImVec2 size = ImGui::CalcTextSize(name.c_str());
    ImVec2 at(pointer.x + 14.0f, pointer.y + 10.0f);
    if (at.x + size.x + 4.0f > view_max.x) at.x = pointer.x - 14.0f - size.x;
    if (at.y + size.y + 4.0f > view_max.y) at.y = pointer.y - 10.0f - size.y;
    draw->AddRectFilled(ImVec2(at.x - 3.0f, at.y - 2.0f), ImVec2(at.x + size.x + 3.0f, at.y + size.y + 2.0f),
                        IM_COL32(0, 0, 0, 170), 3.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), name.c_str());
}

}  // namespace

bool slicer_view(EditedScene& st, SeedTool& seeds, LabelTool& labels, SlicerState& sl, Message& message, PaneRects& rects,
                 SliceDisplay& display, double now) {
    const Scene& scene = st.scene;
    const Volume& volume = *st.volume;
    slicer_toolbar(st, sl, rects);
    if (!sl.placed) {
        sl.plane = slicer_plane(scene, volume, sl.look.orientation);
        sl.placed = true;
        sl.resample = true;
    }
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.y -= ImGui::GetTextLineHeightWithSpacing();
    size = ImVec2(std::max(std::floor(size.x), 8.0f), std::max(std::floor(size.y), 8.0f));
    const int w = int(size.x), h = int(size.y);

    ImGui::InvisibleButton("##slice", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    record_rect(rects, "slicer");
    const ImGuiIO& io = ImGui::GetIO();
    const bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
    const auto on_slice = seeds_on_slice(sl.plane, scene.matte.seeds, w, h);
    const HandleHit hover = hovered && !active ? hit_seed_handle(on_slice, local(io.MousePos, origin), seeds.selected)
                                               : HandleHit{};
    if (ImGui::IsItemActivated()) {
        const HandleHit grab = hit_seed_handle(on_slice, local(io.MouseClickedPos[0], origin), seeds.selected);
        sl.grab_seed = grab.seed;
        sl.grab_part = grab.part == HandlePart::marker ? 1 : grab.part == HandlePart::circle ? 2 : 0;
        if (grab.seed >= 0) select_seed(st.scene, seeds, grab.seed);
    }
    bool changed = false;
    const SlicePlane before = sl.plane;
    if (active && sl.grab_seed >= 0) {
        changed |= drag_handle(st.scene, seeds, sl, origin, w, h);
    } else if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlop) &&
               (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        const glm::dvec2 to = local(io.MousePos, origin);
        const glm::dvec2 delta(io.MouseDelta.x, io.MouseDelta.y);
        sl.plane = io.KeyShift ? pan_slice(sl.plane, delta, h) : rotate_slice(sl.plane, to - delta, to, w, h);
    }
    if (active && !sl.look.colour_map && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f) &&
        (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        sl.look.window = drag_window(sl.look.window, io.MouseDelta.x, io.MouseDelta.y, h, volume.range());
        sl.maps_changed = true;
    }
    if (hovered && io.MouseWheel != 0.0f) sl.plane = push_slice(sl.plane, io.MouseWheel * 2.0 * volume.voxel_step());
    // A left click on empty slice plants a new seed; a click on a handle only selected it (above);
    // Ctrl+click selects the label under the pointer instead.
    if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
        io.MouseDragMaxDistanceSqr[0] <= kClickSlop * kClickSlop && sl.grab_seed < 0) {
        const glm::dvec2 at = local(io.MouseClickedPos[0], origin);
        const glm::dvec3 p = slice_point(sl.plane, at.x, at.y, w, h);
        if (io.KeyCtrl && st.labels) {
            const std::optional<std::uint16_t> value = label_at(volume, st.labels->map, p);
            if (value && *value != 0) {
                labels.selected = *value;
                labels.scroll_to = true;
                const LabelTable shown = apply_label_items(st.labels->table, scene.labels);
                message.say("Selected " + label_probe_text(st.labels.get(), shown, volume, p) + ".", false);
            } else {
                message.say("No label there: Ctrl+click a labelled voxel to select its label.", true);
            }
        } else if (inside_volume(volume, p)) {
            const bool focused = plant_focused_seed(st.scene, *st.voxels, *st.volume, seeds, p);
            message.say("Planted seed " + std::to_string(seed_number(scene, seeds, seeds.selected)) +
                            (focused ? "." : "; its own maps are on their way from the server."),
                        false);
            changed = true;
        } else {
            message.say("Click inside the volume to plant a seed.", true);
        }
    }
    if (ImGui::IsItemDeactivated()) sl.grab_seed = -1;
    if (sl.plane.centre != before.centre || sl.plane.normal != before.normal || sl.plane.u != before.u) {
        sl.last_motion = now;
        sl.resample = true;
    }
    const bool moving = now - sl.last_motion < kSlicerSettleSeconds;
    const int divisor = moving ? kCoarseDivisor : 1;
    const float fb = io.DisplayFramebufferScale.y;
    const int sw = std::max(int(w * fb) / divisor, 1), sh = std::max(int(h * fb) / divisor, 1);
    bool resampled = false;
    if (sl.resample || sw != sl.sampled_w || sh != sl.sampled_h) {
        // A remote slice comes a frame or more later: the newest one shows meanwhile, and the
        // plane is asked for again until its own answer has come.
        if (std::optional<SliceAnswer> slice = st.voxels->slice(volume, sl.plane, sw, sh)) {
            display.upload_slice(slice->image);
            if (slice->exact) {
                sl.sampled_w = sw;
                sl.sampled_h = sh;
                sl.resample = false;  // settling changes the resolution, which samples again
                resampled = true;
            }
        }
    }
    update_label_layer(st, labels, sl, display, resampled);
    if (sl.maps_changed) {
        if (sl.look.colour_map)
            display.upload_maps(scene.colour_map, scene.opacity_map, volume.range());
        else
            display.upload_window(sl.look.window, volume.range());
        sl.maps_changed = false;
    }
    ImDrawList* draw = ImGui::GetWindowDrawList();
    display.draw(draw, origin, ImVec2(origin.x + size.x, origin.y + size.y), glm::vec3(0.12f, 0.12f, 0.14f));
    draw_seeds(draw, sl.plane, scene.matte.seeds, seeds.selected, origin, size, hover);
    if (hover.part == HandlePart::marker) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
    if (hover.part == HandlePart::circle) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNESW);
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    draw_edge_labels(draw, sl.plane, origin, end, volume.physical_space().anatomical);
    draw_scale_bar(draw, origin, end, sl.plane.height / h);
    // The line under the slice: the probe and what a press there does when hovered, else the plane.
    const double offset = glm::dot(sl.plane.centre - world_box(volume).centre(), sl.plane.normal);
    if (hovered) {
        const glm::dvec3 p = slice_point(sl.plane, io.MousePos.x - origin.x, io.MousePos.y - origin.y, w, h);
        const char* hint = hover.part == HandlePart::marker   ? "drag: move seed"
                           : hover.part == HandlePart::circle ? "drag: radius"
                                                              : "click: new seed";
        const std::optional<ProbeSample> probe = st.voxels->probe(volume, p);
        std::string lead = probe ? probe_text(st.facts, volume, st.scene.volume.units, *probe) : std::string("probing...");
        if (st.labels) {
            const LabelTable shown = apply_label_items(st.labels->table, scene.labels);
            const std::string name = label_probe_text(st.labels.get(), shown, volume, p);
            if (!name.empty()) lead += "  " + name;
            if (!name.empty() && name != "unlabelled") draw_label_name(draw, io.MousePos, end, name);
        }
        if (st.labels) hint_line(lead + " ", {hint, "ctrl+click: select label"}, false);
        else hint_line(lead + " ", {hint}, false);
    } else {
        char lead[64];
        std::snprintf(lead, sizeof lead, "offset %.1f%s", offset, moving ? "  (coarse)" : "");
        if (st.labels)
            hint_line(lead, {"click: new seed", "ctrl+click: select label", "drag: turn", "shift-drag: pan",
                             "right-drag: window/level", "wheel: move"},
                      true);
        else
            hint_line(lead, {"click: new seed", "drag: turn", "shift-drag: pan", "right-drag: window/level", "wheel: move"},
                      true);
    }
    return changed;
}

}  // namespace vs::ui
