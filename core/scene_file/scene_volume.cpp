// Volume resolution for scenes, and the built-in default scene.
#include "scene_volume.h"

#include "core/io/file_geometry.h"
#include "core/io/phantoms.h"
#include "core/scene_file/scene_json.h"
#include "core/volume/volume_box.h"

namespace vs {

namespace {

// A phantom with the scene's spacing / origin overrides: a new Volume sharing the voxels.
VolumePtr with_overrides(VolumePtr phantom, const LoadOptions& o) {
    if (!o.spacing && !o.origin && o.orientation.empty()) return phantom;
    std::vector<std::string> notes;
    const io::FileGeometry g =
        io::overridden_geometry({phantom->spacing(), phantom->physical_space()}, o, "phantom " + phantom->name(), notes);
    auto copy = std::make_shared<Volume>(phantom->nx(), phantom->ny(), phantom->nz(), g.spacing, phantom->voxels(),
                                         phantom->source_type(), phantom->name());
    copy->set_physical_space(g.space);
    for (std::string& note : notes) copy->add_note(std::move(note));
    return copy;
}

}  // namespace

VolumePtr load_scene_volume(const Scene& scene, const LoadOptions& options) {
    const VolumeSettings& v = scene.volume;
    LoadOptions o = options;
    o.spacing = v.spacing;
    o.origin = v.origin;
    o.orientation = v.orientation;
    if (!v.path.empty()) {
        if (!v.raw.empty()) o.raw = parse_raw_layout(v.raw);
        o.frame = v.frame;
        return load_volume(v.path, o);
    }
    try {
        VolumePtr phantom = with_overrides(make_phantom(v.phantom, v.size.value_or(glm::ivec3(0)), float(v.value)), o);
        // A phantom is computed whole (it is small); a box asked of it is copied out, as the
        // generic file read does.
        if (o.box_of) phantom = copy_box(*phantom, o.box_of(phantom->dims()));
        return phantom;
    } catch (const std::invalid_argument& e) {
        throw SceneError(std::string("scene key \"volume\": ") + e.what());
    } catch (const std::runtime_error& e) {  // too big for this machine's memory
        throw SceneError(std::string("scene key \"volume\": ") + e.what());
    }
}

Scene default_scene() {
    Scene s;
    s.volume.phantom = "head";
    s.camera.eye_dir = glm::normalize(glm::dvec3(0.45, -1.0, 0.25));
    s.camera.up = {0.0, 0.0, 1.0};
    s.camera.height = 330.0;
    s.colour_map.source = ColourKeys{{0, {0, 0, 0}}, {400, {0.95, 0.7, 0.55}}, {1000, {0.95, 0.7, 0.55}}, {1250, {0.9, 0.3, 0.25}},
                         {1350, {0.95, 0.35, 0.3}}, {2000, {1.0, 0.93, 0.82}},  {3000, {1, 1, 1}}};
    // Skin shows as the air-tissue boundary (values between air and tissue occur only there),
    // vessels as a narrow band, bone as a ramp.
    // A wider vessel band would blur them; a narrower one aliases at half-voxel steps (RMSE
    // against the reference rises past 1/255 at 1240..1380).
    s.opacity_map.source = OpacityPoints{{0, 0},      {500, 0},    {800, 0.12}, {1000, 0.0}, {1100, 0.0},
                            {1300, 0.4}, {1500, 0.0}, {1600, 0.0}, {2400, 0.5}, {3272, 0.6}};
    s.matte.enabled = false;
    s.matte.mn = 0.15;
    return s;
}

}  // namespace vs
