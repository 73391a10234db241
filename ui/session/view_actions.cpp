// View, slicer and map actions behind the explorer's buttons and keys.
#include "view_actions.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/maps/map_choice.h"

namespace vs::ui {
namespace {

double aspect(const Scene& s) { return double(s.image.width) / double(std::max(s.image.height, 1)); }

}  // namespace

void show_standard_view(EditedScene& st, SlicerState& slicer, StandardView view) {
    Scene& s = st.scene;
    s.camera = standard_view(view, world_box(*st.volume), aspect(s), s.camera);
    if (slicer.look.orientation == SlicerOrientation::view) slicer.placed = false;
    st.edit();
}

void reset_to_opened_view(EditedScene& st, SlicerState& slicer) {
    st.scene.camera = st.opened_camera;
    slicer.placed = false;
    st.edit();
}

SlicePlane slicer_plane(const Scene& scene, const Volume& v, SlicerOrientation o) {
    const Box box = world_box(v);
    switch (o) {
        case SlicerOrientation::axial: return standard_slice_plane(SliceOrientation::axial, box);
        case SlicerOrientation::coronal: return standard_slice_plane(SliceOrientation::coronal, box);
        case SlicerOrientation::sagittal: return standard_slice_plane(SliceOrientation::sagittal, box);
        case SlicerOrientation::view: break;
    }
    return default_slice_plane(Camera(scene.camera, scene.image.width, scene.image.height, box), box);
}

std::optional<SlicerOrientation> shown_orientation(const Scene& scene, const Volume& v, const SlicePlane& plane,
                                                   std::optional<SlicerOrientation> preferred) {
    auto matches = [&](SlicerOrientation o) {
        return std::abs(glm::dot(slicer_plane(scene, v, o).normal, plane.normal)) > 1.0 - 1e-6;
    };
    if (preferred && matches(*preferred)) return preferred;
    for (const SlicerOrientation o : {SlicerOrientation::axial, SlicerOrientation::coronal, SlicerOrientation::sagittal,
                                      SlicerOrientation::view})
        if (matches(o)) return o;
    return std::nullopt;
}

void ensure_slicer_window(const EditedScene& st, SlicerState& slicer) {
    SlicerLook& look = slicer.look;
    // A correction of what the values measure (volume.units, or its undo) re-chooses the window.
    if (look.window_set && look.window_units == st.scene.volume.units) return;
    look.window = default_window(*st.volume, st.scene.volume.units);
    look.window_units = st.scene.volume.units;
    look.window_set = true;
    slicer.maps_changed = true;
}

std::string reset_maps(EditedScene& st) {
    MapChoice c = choose_maps(*st.volume, st.scene.volume.units);
    st.scene.colour_map = std::move(c.colour);
    st.scene.opacity_map = std::move(c.opacity);
    st.edit();
    return c.why;
}

std::string set_value_units(EditedScene& st, UnitsSetting units) {
    st.scene.volume.units = units;
    return reset_maps(st);
}

double scale_bar_length(double longest) {
    if (!(longest > 0.0) || !std::isfinite(longest)) return 0.0;
    const double decade = std::pow(10.0, std::floor(std::log10(longest)));
    for (const double m : {5.0, 2.0, 1.0})
        if (m * decade <= longest * (1.0 + 1e-12)) return m * decade;
    return decade;
}

}  // namespace vs::ui
