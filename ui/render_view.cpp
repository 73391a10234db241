// The render view: the progressive volume rendering with seed markers, the slice plane, the HUD
// and Show Mapping. Drag orbits, right-drag pans, the wheel zooms, ctrl-click plants a new seed
// on the surface the pixel displays, ctrl-drag slides the selected seed over it; a Render
// button, the Live toggle and a status line of what the renderer did.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <imgui.h>

#include "core/view/navigation.h"
#include "core/render/picking.h"
#include "ui/data_probe.h"
#include "ui/hud.h"
#include "ui/image_texture.h"
#include "ui/orientation_marker.h"
#include "ui/panes.h"
#include "ui/scale_bar.h"
#include "ui/session/seed_maps.h"
#include "ui/session/scene_edits.h"
#include "ui/session/seed_edits.h"
#include "ui/slice_plane_overlay.h"
#include "ui/view_buttons.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

constexpr float kClickSlop = 3.0f;

void toolbar(RenderStatus& st, ViewToggles& view) {
    if (ImGui::Button("Render")) st.render_requested = true;
    tooltip("Render the current settings now (with Live off, edits wait for this).");
    ImGui::SameLine();
    checkbox("Live", st.live, "Render after every edit.");
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    tooltip("Drag: orbit.  Right-drag: pan.  Wheel: zoom.\nCtrl-click: plant a new seed on the surface under the cursor;"
            " ctrl-drag: slide the selected seed over the surface.\nF frames the selected seed, R resets the view;"
            " shift+A/P/L/R/S/I: standard views.  F1: all keys.");
    ImGui::SameLine();
    checkbox("Plane", view.show_slice_plane, "Draw the slicer's plane in the render view, or with the cut on the "
             "plane the selected seed cuts with, in red (P).");
    if (st.stale && !st.live) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "edited: press Render");
    } else if (st.rendering) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(0.5f, 0.8f, 1.0f, 1.0f), "rendering...");
    }
}

// Continuous image coordinates of a screen point, for an image drawn into [min, min + size].
glm::dvec2 to_image(ImVec2 p, ImVec2 min, ImVec2 size, const Scene& s) {
    return {(p.x - min.x) * s.image.width / size.x, (p.y - min.y) * s.image.height / size.y};
}

void draw_seeds(ImDrawList* draw, const Scene& s, const Volume& v, int selected, ImVec2 min, ImVec2 size) {
    const Camera cam = world_camera(s.camera, s.image.width, s.image.height, v);
    const float k = size.y / float(s.image.height);
    draw->PushClipRect(min, ImVec2(min.x + size.x, min.y + size.y), true);
    for (int i = 0; i < int(s.matte.seeds.size()); ++i) {
        const Seed& seed = s.matte.seeds[i];
        double x, y;
        if (!cam.project(seed.position, x, y)) continue;
        // project() gives pixel-centre coordinates; the texture's pixel i spans [i, i + 1).
        const ImVec2 c(min.x + float(x + 0.5) * k, min.y + float(y + 0.5) * k);
        const ImU32 colour = i == selected ? IM_COL32(255, 220, 60, 220) : IM_COL32(90, 220, 255, 200);
        draw->AddCircle(c, 4.0f, colour, 16, 2.0f);
        // The selected seed's sphere as seen from the camera, faintly, to judge its reach.
        if (i == selected && std::isfinite(seed.radius))
            draw->AddCircle(c, float(seed.radius / cam.pixel_size_at(seed.position)) * k, (colour & 0x00FFFFFF) | 0x60000000,
                            64, 1.0f);
    }
    draw->PopClipRect();
}

}  // namespace

bool render_view(EditedScene& st, SeedTool& seeds, SlicerState& slicer, ViewToggles& toggles, RenderStatus& render,
                 Message& message, PaneRects& rects, const ImageTexture& texture) {
    Scene& s = st.scene;
    toolbar(render, toggles);
    bool view_changed = view_buttons(st, slicer, rects);
    ImVec2 avail = ImGui::GetContentRegionAvail();
    const float room_below_toolbar = avail.y;  // the image's and the HUD's
    avail.y -= ImGui::GetTextLineHeightWithSpacing();
    // Fit the image into the pane, keeping its aspect ratio, centred.
    const float aspect = float(s.image.width) / float(s.image.height);
    ImVec2 size(avail.x, avail.x / aspect);
    if (size.y > avail.y) size = ImVec2(avail.y * aspect, avail.y);
    size = ImVec2(std::max(std::floor(size.x), 8.0f), std::max(std::floor(size.y), 8.0f));
    const ImVec2 cursor = ImGui::GetCursorScreenPos();
    const ImVec2 min(cursor.x + std::floor((avail.x - size.x) * 0.5f), cursor.y);
    ImGui::SetCursorScreenPos(min);
    ImGui::InvisibleButton("##render", size, ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    record_rect(rects, "render");
    const bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 max(min.x + size.x, min.y + size.y);
    if (!texture.empty())
        draw->AddImage(ImTextureID(std::intptr_t(texture.id())), min, max);
    else
        draw->AddRectFilled(min, max, IM_COL32(20, 20, 24, 255));

    const ImGuiIO& io = ImGui::GetIO();
    const Box box = world_box(*st.volume);  // the camera is in world space
    const CameraSettings before = resolve_camera(s.camera, box);
    CameraSettings cam = before;
    bool changed = view_changed;
    const glm::dvec2 delta(io.MouseDelta.x * s.image.height / size.y, io.MouseDelta.y * s.image.height / size.y);
    const bool moved = io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f;
    if (active && moved && ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlop) && !io.KeyCtrl) {
        const glm::dvec2 to = to_image(io.MousePos, min, size, s);
        cam = orbit_camera(cam, to - delta, to, s.image.width, s.image.height);
        changed = true;
    }
    if (active && moved && ImGui::IsMouseDragging(ImGuiMouseButton_Right, 0.0f)) {
        cam = pan_camera(cam, delta, s.image.height);
        changed = true;
    }
    if (hovered && io.MouseWheel != 0.0f) {
        cam = zoom_camera(cam, std::pow(1.1, double(io.MouseWheel)));
        changed = true;
    }
    if (changed) s.camera = cam;
    const bool dragging = active && ((ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlop) && !io.KeyCtrl) ||
                                     ImGui::IsMouseDragging(ImGuiMouseButton_Right, kClickSlop));
    if (render.camera_dragging && !dragging) changed = true;  // released: render once more, cached
    render.camera_dragging = dragging;
    // Ctrl-drag slides the selected seed over the displayed surface; a ctrl-click adds a seed.
    const bool ctrl_drag = active && io.KeyCtrl && ImGui::IsMouseDragging(ImGuiMouseButton_Left, kClickSlop) && moved;
    const bool ctrl_click = ImGui::IsItemDeactivated() && io.KeyCtrl && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
                            io.MouseDragMaxDistanceSqr[0] <= kClickSlop * kClickSlop;
    if ((ctrl_drag && selected_seed(s, seeds)) || ctrl_click)
        render.pick = PendingPick{to_image(ctrl_click ? io.MouseClickedPos[0] : io.MousePos, min, size, s), ctrl_click};
    // Asked each frame until answered: a local pick answers at once, a server's a frame or more later.
    if (render.pick) {
        const PendingPick pick = *render.pick;
        try {
            if (const auto answer = st.voxels->pick_displayed(s, st.volume, render.published_version, pick.at)) {
                render.pick.reset();
                if (const auto p = *answer) {
                    if (pick.plant) {
                        const bool focused = plant_focused_seed(s, *st.voxels, *st.volume, seeds, *p);
                        message.say("Planted seed " + std::to_string(seed_number(s, seeds, seeds.selected)) +
                                        (focused ? " on the surface." : " on the surface; its own maps are on their way from the server."),
                                    false);
                    } else if (selected_seed(s, seeds)) {
                        move_seed(s, seeds, seeds.selected, *p);
                        if (message.error) message.say("", false);
                    }
                    changed = true;
                } else if (pick.plant) {
                    message.say("Nothing visible under the cursor to plant a seed on.", true);
                }
            }
        } catch (const std::exception& e) {
            render.pick.reset();
            message.say(e.what(), true);
        }
    }
    if (toggles.frame_seed_requested) {
        toggles.frame_seed_requested = false;
        if (const Seed* seed = selected_seed(s, seeds)) {
            frame_seed(s, *seed);
            changed = true;
        }
    }
    // With the cut on, the plane shown is the one the selected seed cuts with, else the slicer's.
    const Seed* cutting = s.cut.enabled ? selected_seed(s, seeds) : nullptr;
    if (toggles.show_slice_plane && cutting)
        draw_seed_cut_plane(draw, s, *st.volume, *cutting, min, size);
    else if (toggles.show_slice_plane && slicer.placed)
        draw_slice_plane(draw, s, *st.volume, slicer.plane, min, size);
    draw_seeds(draw, s, *st.volume, seeds.selected, min, size);
    {
        const Camera view(s.camera, s.image.width, s.image.height, box);
        const float r = std::min(36.0f, 0.1f * size.y);
        draw_orientation_marker(draw, ImVec2(min.x + r * 1.5f, max.y - r * 1.5f), r, view,
                                st.volume->physical_space().anatomical);
        draw_scale_bar(draw, min, max, view.pixel_size_at(*resolve_camera(s.camera, box).target) * s.image.height / size.y);
        if (hovered && !active) {
            const auto probe = st.voxels->surface_probe(render.probe, s, st.volume, to_image(io.MousePos, min, size, s),
                                                        render.published_version);
            draw_probe_label(draw, min, max,
                             !probe    ? "probing..."
                             : *probe ? probe_text(st.facts, *st.volume, st.scene.volume.units, **probe)
                                      : "no visible surface here");
        }
    }
    if (toggles.show_mapping) {
        const float h = std::min(size.y * 0.3f, 8.0f * ImGui::GetFontSize());
        draw_map_preview(draw, ImVec2(min.x + 8.0f, max.y - h - 8.0f), ImVec2(max.x - 8.0f, max.y - 8.0f), s,
                         st.volume->range());
    }
    ImGui::SetCursorScreenPos(ImVec2(cursor.x, max.y + ImGui::GetStyle().ItemSpacing.y));
    // One line is kept for the HUD; where the pane is narrower than the image is tall it may
    // wrap into the room left below the image.
    hud_line(render, int((room_below_toolbar - size.y) / ImGui::GetTextLineHeightWithSpacing()));
    record_rect(rects, "hud");
    return changed;
}

}  // namespace vs::ui
