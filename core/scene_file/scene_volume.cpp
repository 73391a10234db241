// Volume resolution for scenes, and the built-in default scene.
#include "scene_volume.h"

#include "core/io/file_geometry.h"
#include "core/io/phantoms.h"
#include "core/scene_file/scene_json.h"
#include "core/volume/volume_box.h"

namespace vs {

namespace {

// A phantom, or the box of one whose first voxel is `box_lo`, with the scene's spacing / origin
// overrides: a new Volume sharing the voxels. A phantom's whole grid sits at the identity.
VolumePtr with_overrides(VolumePtr phantom, const LoadOptions& o, glm::ivec3 box_lo = glm::ivec3(0)) {
    if (!o.spacing && !o.origin && o.orientation.empty()) return phantom;
    std::vector<std::string> notes;
    const io::FileGeometry g =
        io::overridden_geometry({phantom->spacing(), PhysicalSpace{}}, o, "phantom " + phantom->name(), notes);
    auto copy = std::make_shared<Volume>(phantom->nx(), phantom->ny(), phantom->nz(), g.spacing, phantom->voxels(),
                                         phantom->source_type(), phantom->name());
    copy->set_physical_space(box_space(g.space, g.spacing, box_lo));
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
        const glm::ivec3 size = v.size.value_or(default_phantom_size(v.phantom));
        if (!o.box_of) return with_overrides(make_phantom(v.phantom, size, float(v.value)), o);
        // Only the box is evaluated (each voxel is a function of its index alone).
        const GridBox box = o.box_of(size);
        if (const auto problem = box_problem(box, size))
            throw VolumeLoadError("phantom " + v.phantom + ": " + *problem);
        return with_overrides(make_phantom_box(v.phantom, size, float(v.value), box), o, box.lo);
    } catch (const VolumeLoadError&) {
        throw;  // a box outside the phantom's grid
    } catch (const std::invalid_argument& e) {
        throw SceneError(std::string("scene key \"volume\": ") + e.what());
    } catch (const std::runtime_error& e) {  // too big for this machine's memory
        throw SceneError(std::string("scene key \"volume\": ") + e.what());
    }
}

LoadedScene load_scene(const Scene& scene, const LoadOptions& options) {
    VolumePtr volume = load_scene_volume(scene, options);
    SceneLabelsPtr labels = load_scene_labels(scene, *volume, options);
    return {scene, std::move(volume), std::move(labels)};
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
