// The Controls pane: the paper's r, mn, mx; the cut-away; rendering, sampling and lighting
// settings; and the seed list.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include <imgui.h>

#include "ui/frame_slider.h"
#include "ui/info_pane.h"
#include "ui/panes.h"
#include "ui/session/cut_edits.h"
#include "ui/session/value_format.h"
#include "ui/widgets.h"

namespace vs::ui {
namespace {

double box_diagonal(const Volume& v) { return std::max(glm::length(v.world_extent()), 1.0); }

bool seed_controls(Scene& s, const Volume& v, SeedTool& tool, PaneRects& rects) {
    MatteSettings& m = s.matte;
    bool changed = false;
    const Seed* sel = selected_seed(s, tool);
    double r = sel ? sel->radius : tool.new_radius;
    const bool infinite = std::isinf(r);
    if (infinite) ImGui::BeginDisabled();
    double shown = infinite ? box_diagonal(v) : r;
    // A drag in world units: a fifth of a voxel step per pixel, Shift 10x coarser, Alt 100x
    // finer (ImGui's drag modifiers), so 100 pixels move r by 20 voxel steps at most.
    const double speed = 0.2 * v.voxel_step(), r_min = 0.5 * v.voxel_step(), r_max = box_diagonal(v);
    if (ImGui::DragScalar("r", ImGuiDataType_Double, &shown, float(speed), &r_min, &r_max, "%.1f",
                          ImGuiSliderFlags_AlwaysClamp) && shown != r) {
        r = shown;
        changed = true;
    }
    record_rect(rects, "r_field");
    tooltip("Seed radius (world units): the matte falls off as cos^2 to zero at r. Applies to the selected seed and "
            "to new seeds.\nDrag: 0.2 voxel per pixel; Shift: coarse (x10); Alt: fine (x0.01); Ctrl-click to type.");
    if (infinite) ImGui::EndDisabled();
    ImGui::SameLine();
    bool inf = infinite;
    if (checkbox("inf", inf, "Infinite radius: the seed covers the whole volume (with the cut: a half-space cut).")) {
        r = inf ? kInf : box_diagonal(v) * 0.25;
        changed = true;
    }
    if (changed) set_radius(s, tool, r);
    changed |= slider("mn", m.mn, 0.0, 1.0, "Opacity scale far from every seed (gamma at B = 0).");
    changed |= slider("mx", m.mx, 0.0, 4.0, "Opacity scale at a seed (gamma at B = 1); above 1 enhances.");
    changed |= checkbox("Matte", m.enabled, "Apply the seed matte; off renders as if there were no seeds.");
    ImGui::SameLine();
    changed |= checkbox("Enhance opacity", m.enhance_opacity, "Scale opacity by gamma = mn + (mx - mn) B near seeds.");
    changed |= checkbox("Desaturate", m.desaturate, "Fade colour to grey away from the seeds.");
    return changed;
}

bool cut_controls(Scene& s, const Volume& v, PaneRects& rects) {
    CutSettings& c = s.cut;
    bool on = c.enabled;
    bool changed = checkbox("Cut Away", on, "Open each seed's sphere toward the viewer: take away what lies in front of a "
                            "plane through the seed (C; scene keys cut.*).") && set_cut_enabled(s, on);
    record_rect(rects, "cut_enabled");
    // What the front falls to: nothing (cut.floor 0), or the matte's mn, the paper's virtual cut.
    const char* removal = !c.floor ? "fade to mn (paper)" : (*c.floor == 0.0 ? "remove" : "fade to floor");
    if (ImGui::BeginCombo("removal", removal)) {
        if (ImGui::Selectable("remove", c.floor == 0.0)) c.floor = 0.0, changed = true;
        if (ImGui::Selectable("fade to mn (paper)", !c.floor)) c.floor.reset(), changed = true;
        ImGui::EndCombo();
    }
    record_rect(rects, "cut_removal");
    tooltip("remove: what lies in front of a seed's plane, inside its sphere, is taken away (cut.floor 0). fade to mn: "
            "it falls back to the opacity scale mn, de-emphasised but still there: the paper's virtual cut "
            "(cut.floor null).");
    constexpr const char* kFacing[] = {"slicer plane", "facing the viewer"};  // in CutFacing order
    static_assert(int(CutFacing::normal) == 0 && int(CutFacing::viewer) == 1);
    int facing = int(c.facing);
    if (ImGui::Combo("plane", &facing, kFacing, 2)) {
        c.facing = CutFacing(facing);
        changed = true;
    }
    record_rect(rects, "cut_plane");
    tooltip("facing the viewer: every seed's plane faces the camera, so the cut opens toward you from any side "
            "(cut.facing viewer). slicer plane: the selected seed cuts along the slicer's plane, and takes it again "
            "when the slicer turns; each seed keeps the plane it was given (matte.seeds[k].cut_normal).");
    double r_cut = c.r_cut.value_or(2.0 * v.voxel_step());
    if (slider("edge width", r_cut, 0.0, 20.0 * v.voxel_step(), "Width of the cut's soft edge in front of the plane, "
               "in world units (0: a sharp edge; cut.r_cut).", "%.2f")) {
        c.r_cut = r_cut;
        changed = true;
    }
    bool selective = c.values.has_value();
    const ValueRange range = v.range();
    if (checkbox("Only values in [lo, hi]", selective, "Cut only samples whose value lies in the range below (e.g. "
                 "skin, not bone; cut.values).")) {
        c.values = selective ? std::optional<std::array<double, 2>>({range.min, range.min + 0.5 * range.span()})
                             : std::nullopt;
        changed = true;
    }
    if (c.values) {
        const ValueFormat format = value_format(v);
        float lo = float((*c.values)[0]), hi = float((*c.values)[1]);
        const float speed = std::max(range.span() / 500.0f, 1e-6f);
        if (ImGui::DragFloatRange2("lo, hi", &lo, &hi, speed, range.min, range.max, format.printf.c_str(),
                                   format.printf.c_str())) {
            c.values = std::array<double, 2>{format.round(lo), format.round(std::max(lo, hi))};
            changed = true;
        }
        tooltip("Data values [lo, hi] the cut applies to.");
    }
    return changed;
}

bool render_controls(Scene& s, ViewToggles& view) {
    RenderSettings& r = s.render;
    bool changed = checkbox("Cache samples", r.cache, "Keep every ray's samples so map, seed and lighting edits re-composite "
                            "without re-sampling.");
    ImGui::SameLine();
    changed |= checkbox("Use overlays", r.overlay, "After a seed edit, re-composite only the pixels near the old and new seed.");
    changed |= checkbox("Progressive", r.progressive, "Show a coarse image first (every 4th, then 2nd pixel), then refine.");
    ImGui::SameLine();
    checkbox("Show Mapping", view.show_mapping, "Draw the colour and opacity maps over the render view.");
    changed |= slider("step", s.sampling.step, 0.1, 2.0, "Sample spacing along rays in voxel steps (smaller: finer, slower).",
                      "%.2f", true);
    changed |= checkbox("Pre-integrated", s.sampling.preintegrated,
                        "Classify each segment between two samples by both its end values, so thin opacity bands "
                        "show without slab rings at coarse steps (about half the error at the same step); toggling "
                        "re-composites from the cache (scene key sampling.preintegrated).");
    int bits = s.sampling.value_bits;
    ImGui::TextUnformatted("value bits");
    ImGui::SameLine();
    if (ImGui::RadioButton("8", &bits, 8)) changed = true;
    tooltip("Cache values with 8 bits: half the memory, coarser re-composites.");
    ImGui::SameLine();
    if (ImGui::RadioButton("16", &bits, 16)) changed = true;
    tooltip("Cache values with 16 bits: re-composites match fresh renders.");
    s.sampling.value_bits = bits;

    // Gradient estimate and where gradients come from: both resample, as the scene keys say.
    constexpr const char* kMethods[] = {"central", "Sobel"};
    int method = s.sampling.gradient == GradientMethod::sobel ? 1 : 0;
    if (ImGui::Combo("gradient", &method, kMethods, 2)) {
        s.sampling.gradient = method == 1 ? GradientMethod::sobel : GradientMethod::central;
        changed = true;
    }
    tooltip("Gradient for shading: central differences, or Sobel (smoother, for noisy data; slower on the fly) "
            "(scene key sampling.gradient).");
    constexpr const char* kStorage[] = {"auto", "cells", "on the fly"};  // in GradientStorage order
    static_assert(int(GradientStorage::automatic) == 0 && int(GradientStorage::on_the_fly) == 2);
    int storage = int(s.sampling.gradient_storage);
    if (ImGui::Combo("storage", &storage, kStorage, 3)) {
        s.sampling.gradient_storage = GradientStorage(storage);
        changed = true;
    }
    tooltip("Where gradients come from. cells: precomputed, 8 bytes per voxel, the fastest sampling; on the fly: computed from the voxels at "
            "every sample, no memory, about 1.5x the sampling time; auto: cells when they take at most 2 GiB and a "
            "quarter of the free memory (scene key sampling.gradient_storage).");

    constexpr int kSizes[] = {128, 192, 256, 384, 512, 768, 1024};
    const std::string current = std::to_string(s.image.width) + " x " + std::to_string(s.image.height);
    if (ImGui::BeginCombo("resolution", current.c_str())) {
        for (const int n : kSizes) {
            const std::string label = std::to_string(n) + " x " + std::to_string(n);
            if (ImGui::Selectable(label.c_str(), s.image.width == n && s.image.height == n)) {
                s.image.width = s.image.height = n;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    tooltip("Rendered image size in pixels (fresh renders cost in proportion to the pixel count).");
    changed |= colour3("background", s.image.background, "Colour behind the volume.");
    return changed;
}

bool lighting_controls(Scene& s) {
    LightingSettings& l = s.lighting;
    bool changed = slider("ka", l.ka, 0.0, 1.0, "Ambient coefficient.");
    changed |= slider("kd", l.kd, 0.0, 1.0, "Diffuse coefficient.");
    changed |= slider("ks", l.ks, 0.0, 1.0, "Specular coefficient.");
    changed |= slider("m", l.m, 1.0, 100.0, "Specular exponent (larger: smaller, sharper highlights).", "%.0f", true);
    changed |= direction("light", l.light_dir, "Light direction in camera space: azimuth and elevation from the viewer "
                         "(0, 0 is a headlight).");
    changed |= checkbox("Two-sided", l.two_sided, "Light both faces of a surface (|N.L|).");
    ImGui::SameLine();
    changed |= checkbox("Depth cue", l.depth_cue, "Darken with depth: shade / (d + k).");
    if (l.depth_cue)
        changed |= slider("k", l.k, 0.05, 4.0, "Depth-cue constant k (> 0): smaller darkens the back more.", "%.2f", true);
    return changed;
}

}  // namespace

bool controls_pane(EditedScene& st, SeedTool& seeds, const LabelTool& labels, ViewToggles& view, FileSession& files,
                   Message& message, PaneRects& rects, const WorkerLink& link) {
    bool changed = false;
    ImGui::PushItemWidth(-6.0f * ImGui::GetFontSize());
    frame_slider(st, files, rects);  // 4-D files only
    if (ImGui::CollapsingHeader("Seeds and matte", ImGuiTreeNodeFlags_DefaultOpen)) changed |= seed_controls(st.scene, *st.volume, seeds, rects);
    if (ImGui::CollapsingHeader("Cut-away", ImGuiTreeNodeFlags_DefaultOpen)) changed |= cut_controls(st.scene, *st.volume, rects);
    if (ImGui::CollapsingHeader("Seed list", ImGuiTreeNodeFlags_DefaultOpen)) changed |= seed_list(st.scene, *st.volume, *st.voxels, seeds, rects);
    if (ImGui::CollapsingHeader("Rendering", ImGuiTreeNodeFlags_DefaultOpen)) changed |= render_controls(st.scene, view);
    // Open by default: with it the pane is full at 1280 x 800 rather than half empty.
    if (ImGui::CollapsingHeader("Lighting", ImGuiTreeNodeFlags_DefaultOpen)) changed |= lighting_controls(st.scene);
    changed |= info_pane(st, labels, files, message, rects, link);
    ImGui::PopItemWidth();
    return changed;
}

}  // namespace vs::ui
