// The opacity map maker. Click the plot to add a point, drag to move it, right-click to delete
// it; the curve is drawn by evaluating the core's OpacityFunction, the very function the
// renderer tabulates, so the plot cannot disagree with the image.
#include "opacity_map_editor.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include <imgui.h>

#include "core/maps/histogram_log.h"
#include "core/maps/map_edit.h"
#include "core/maps/map_resolve.h"
#include "core/maps/opacity_presets.h"
#include "core/maps/opacity_templates.h"
#include "core/maps/paraview_json.h"
#include "core/maps/transfer_function.h"
#include "ui/histogram_plot.h"
#include "ui/panes.h"
#include "ui/widgets.h"

namespace vs::ui {

// The points as the renderer sees them (template or preset resolved, sorted, merged).
struct OpacityMapEditor::Edit {
    OpacityMapSettings& map;
    ValueRange range;
    const ValueFormat& format;
    PaneRects& rects;  // where its controls were drawn, for the state dump
    std::vector<OpacityPoint> points = OpacityFunction(map, range).points();
    bool changed = false;

    void commit() {
        map.source = points;
        changed = true;
    }
};

namespace {

constexpr float kMaxPlotHeight = 160.0f, kMinPlotHeight = 60.0f, kHitPixels = 7.0f, kPad = 6.0f;
// Rows under the plot (value labels, point fields, interpolation, preset and template, file):
// the plot gives up height to them so the presets are never below a scroll.
constexpr float kRowsUnderPlot = 5.0f;

void draw_plot(ImDrawList* draw, const PlotFrame& f, const OpacityFunction& opacity,
               const std::vector<float>& heights, int selected) {
    const ImVec2 tl(float(f.left), float(f.top)), br(float(f.right), float(f.bottom));
    draw->AddRectFilled(ImVec2(tl.x - kPad, tl.y - kPad), ImVec2(br.x + kPad, br.y + kPad), IM_COL32(25, 25, 28, 255));
    draw_histogram(draw, tl, br, heights, IM_COL32(90, 90, 100, 255));
    // Grid lines at quarters, or at decades where the log axis spreads out small opacities.
    const std::vector<double> grid = f.log_opacity ? std::vector<double>{0.001, 0.01, 0.1} : std::vector<double>{0.25, 0.5, 0.75};
    for (double a : grid) {
        const float y = float(f.y_of(a));
        draw->AddLine(ImVec2(tl.x, y), ImVec2(br.x, y), IM_COL32(60, 60, 70, 255));
    }
    std::vector<ImVec2> curve;
    for (double x = f.left; x <= f.right + 0.5; x += 2.0)
        curve.emplace_back(float(x), float(f.y_of(opacity(f.value_of(x)))));
    draw->AddPolyline(curve.data(), int(curve.size()), IM_COL32(255, 210, 90, 255), 0, 2.0f);
    const auto& points = opacity.points();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ImVec2 c(float(f.x_of(points[i].value)), float(f.y_of(points[i].alpha)));
        if (c.x < tl.x - 1 || c.x > br.x + 1) continue;
        draw->AddCircleFilled(c, 4.5f, int(i) == selected ? IM_COL32(255, 120, 40, 255) : IM_COL32(240, 240, 240, 255));
    }
}

// Widgets for the template's parameters; true when one changed.
bool edit_template_params(const OpacityTemplate& t, TemplateParams& params, ValueRange range, const ValueFormat& format) {
    bool changed = false;
    params = complete_params(t, params, range);
    for (const TemplateParam& p : t.params) {
        double& v = params[p.name];
        const double speed = p.kind == ParamKind::opacity ? 0.005 : std::max(double(range.span()) / 500.0, 1e-6);
        const double lo = p.kind == ParamKind::width ? speed * 0.01 : (p.kind == ParamKind::opacity ? 0.0 : -1e300);
        const double hi = p.kind == ParamKind::opacity ? 1.0 : 1e300;
        const char* shown = p.kind == ParamKind::opacity ? "%.3f" : format.printf.c_str();
        if (ImGui::DragScalar(p.name.c_str(), ImGuiDataType_Double, &v, float(speed), &lo, &hi, shown,
                              ImGuiSliderFlags_AlwaysClamp))
            changed = true;
    }
    return changed;
}

}  // namespace

bool OpacityMapEditor::draw(OpacityMapSettings& map, ValueRange range, const ValueFormat& format,
                            const std::vector<std::uint64_t>& histogram, PaneRects& rects) {
    ImGui::PushID(id_.c_str());
    Edit edit{map, range, format, rects};
    const float width = std::max(ImGui::GetContentRegionAvail().x, 50.0f);
    plot(edit, width, histogram);
    point_fields(edit, width);
    source_rows(edit, width);
    file_row(edit);
    ImGui::PopID();
    return edit.changed;
}

void OpacityMapEditor::plot(Edit& edit, float width, const std::vector<std::uint64_t>& histogram) {
    const ValueRange range = edit.range;
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float plot_height = std::clamp(ImGui::GetContentRegionAvail().y - 2 * kPad -
                                             kRowsUnderPlot * ImGui::GetFrameHeightWithSpacing(),
                                         kMinPlotHeight, kMaxPlotHeight);
    ImGui::InvisibleButton("plot", ImVec2(width, plot_height + 2 * kPad),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    record_rect(edit.rects, "opacity_plot");  // the plot is inset kPad on every side
    const PlotFrame frame{range, origin.x + kPad, origin.x + width - kPad, origin.y + kPad,
                          origin.y + kPad + plot_height, log_axis_};
    plot_mouse(edit, frame);
    draw_plot(ImGui::GetWindowDrawList(), frame, OpacityFunction(edit.map, range), log_histogram(histogram), selected_);
    const std::string lo = edit.format.text(range.min), hi = edit.format.text(range.max);
    ImGui::TextUnformatted(lo.c_str());
    ImGui::SameLine(std::max(width - ImGui::CalcTextSize(hi.c_str()).x, 0.0f));
    ImGui::TextUnformatted(hi.c_str());
}

void OpacityMapEditor::plot_mouse(Edit& edit, const PlotFrame& frame) {
    std::vector<OpacityPoint>& points = edit.points;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        if (auto hit = hit_point(points, frame, mouse.x, mouse.y, kHitPixels)) {
            selected_ = dragging_ = int(*hit);
        } else {
            const double v = edit.format.round(frame.value_of(mouse.x));
            const std::size_t i = insert_sorted(points, OpacityPoint{v, frame.alpha_of(mouse.y)});
            move_to(points, i, v, edit.range, edit.format.min_gap);
            selected_ = dragging_ = int(i);
            edit.commit();
        }
    }
    if (dragging_ >= 0 && dragging_ < int(points.size()) && ImGui::IsItemActive() &&
        ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        OpacityPoint& p = points[std::size_t(dragging_)];
        const OpacityPoint before = p;
        move_to(points, std::size_t(dragging_), edit.format.round(frame.value_of(mouse.x)), edit.range,
                edit.format.min_gap);
        p.alpha = frame.alpha_of(mouse.y);
        if (p.value != before.value || p.alpha != before.alpha) edit.commit();
    }
    if (!ImGui::IsItemActive()) dragging_ = -1;
    if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
        if (auto hit = hit_point(points, frame, mouse.x, mouse.y, kHitPixels); hit && erase_keeping_one(points, *hit)) {
            selected_ = -1;
            edit.commit();
        }
    if (ImGui::IsItemHovered() && dragging_ < 0) {
        char alpha[32];
        std::snprintf(alpha, sizeof alpha, "%.3f", frame.alpha_of(mouse.y));
        tooltip_above(("value " + edit.format.text(frame.value_of(mouse.x)) + ", opacity " + alpha +
                       "\nclick: add point, drag: move, right-click: delete")
                          .c_str());
    }
}

// The row is drawn whether a point is selected or not (disabled without one), so selecting a
// point moves nothing under the mouse.
void OpacityMapEditor::point_fields(Edit& edit, float width) {
    if (selected_ >= int(edit.points.size())) selected_ = -1;
    const bool none = selected_ < 0;
    OpacityPoint blank{0.0, 0.0};
    OpacityPoint& p = none ? blank : edit.points[std::size_t(selected_)];
    if (none) ImGui::BeginDisabled();
    double value = p.value, alpha = p.alpha;
    const double zero = 0.0, one = 1.0;
    const float speed = float(std::max(double(edit.range.span()) / 500.0, edit.format.step));
    ImGui::SetNextItemWidth(width * 0.35f);
    if (ImGui::DragScalar("value", ImGuiDataType_Double, &value, speed, nullptr, nullptr,
                          none ? "-" : edit.format.printf.c_str()) && !none) {
        move_to(edit.points, std::size_t(selected_), edit.format.round(value), edit.range, edit.format.min_gap);
        edit.commit();
    }
    record_rect(edit.rects, "opacity_point_value");
    tooltip(none ? "Select a point (click the plot) to edit its value and opacity." : nullptr);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(width * 0.35f);
    if (ImGui::DragScalar("opacity", ImGuiDataType_Double, &alpha, 0.002f, &zero, &one, none ? "-" : "%.3f",
                          ImGuiSliderFlags_AlwaysClamp) && !none) {
        p.alpha = alpha;
        edit.commit();
    }
    if (none) ImGui::EndDisabled();
}

void OpacityMapEditor::source_rows(Edit& edit, float width) {
    OpacityMapSettings& map = edit.map;
    const ValueRange range = edit.range;
    ImGui::Checkbox("log opacity axis", &log_axis_);
    ImGui::SameLine();
    int interpolation = map.interpolation == OpacityInterpolation::linear ? 0 : 1;
    const char* interpolations[] = {"linear", "monotone cubic"};
    ImGui::SetNextItemWidth(width * 0.3f);
    if (ImGui::Combo("interpolation", &interpolation, interpolations, 2)) {
        map.interpolation = interpolation == 0 ? OpacityInterpolation::linear : OpacityInterpolation::monotone_cubic;
        edit.changed = true;
    }
    record_rect(edit.rects, "opacity_interpolation");

    ImGui::SetNextItemWidth(width * 0.3f);
    const auto* preset = std::get_if<OpacityPresetSource>(&map.source);
    const std::string preset_name = preset ? preset->name : "";
    if (ImGui::BeginCombo("preset", preset ? preset_name.c_str() : "(none)")) {
        for (const OpacityPreset& p : opacity_presets())
            if (ImGui::Selectable(p.name.c_str(), p.name == preset_name)) {
                map.source = OpacityPresetSource{p.name};
                map.interpolation = p.interpolation;
                selected_ = -1;
                edit.changed = true;
            }
        ImGui::EndCombo();
    }
    same_line_if_room(width * 0.3f + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize("template").x);
    ImGui::SetNextItemWidth(width * 0.3f);
    auto* shape = std::get_if<OpacityTemplateSource>(&map.source);
    const std::string template_name = shape ? shape->name : "";
    if (ImGui::BeginCombo("template", shape ? template_name.c_str() : "(none)")) {
        for (const OpacityTemplate& t : opacity_templates())
            if (ImGui::Selectable(t.name.c_str(), t.name == template_name)) {
                map.source = OpacityTemplateSource{t.name, complete_params(t, {}, range)};
                selected_ = -1;
                edit.changed = true;
            }
        ImGui::EndCombo();
    }
    shape = std::get_if<OpacityTemplateSource>(&map.source);
    if (const OpacityTemplate* t = shape ? find_opacity_template(shape->name) : nullptr) {
        // The template stays the map's source while its parameters are edited; dragging a
        // point instead turns the map into explicit points.
        if (edit_template_params(*t, shape->params, range, edit.format)) edit.changed = true;
    }
}

void OpacityMapEditor::file_row(Edit& edit) {
    OpacityMapSettings& map = edit.map;
    const int pressed = path_row("##opacity_path", path_, "load", "save");
    try {
        if (pressed == 1) {
            const NamedOpacityMap m = read_paraview_opacity_map(path_);
            edit.points = m.points;
            edit.commit();
            map.interpolation = m.interpolation;
            selected_ = -1;
            status_ = "loaded \"" + m.name + "\" (" + std::to_string(m.points.size()) + " points)";
        } else if (pressed == 2) {
            write_paraview_opacity_map({std::filesystem::path(path_).stem().string(), map.interpolation, edit.points},
                                       path_);
            status_ = "saved " + std::to_string(edit.points.size()) + " points";
        }
    } catch (const MapFileError& e) {
        status_ = e.what();
    }
    if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
}

}  // namespace vs::ui
