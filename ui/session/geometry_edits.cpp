// Geometry corrections from the information pane, and the scene carried onto the corrected grid.
#include "geometry_edits.h"

#include <algorithm>

#include <glm/geometric.hpp>

#include "core/view/standard_views.h"

namespace vs::ui {

VolumeSettings with_flipped_axis(const VolumeSettings& open, const Volume& volume, int pair) {
    constexpr char kPairs[3][2] = {{'L', 'R'}, {'P', 'A'}, {'S', 'I'}};
    std::string code = orientation_code(volume.physical_space());
    for (char& c : code)
        if (c == kPairs[pair][0] || c == kPairs[pair][1]) c = c == kPairs[pair][0] ? kPairs[pair][1] : kPairs[pair][0];
    VolumeSettings v = open;
    v.orientation = code;
    return v;
}

const Flip kFlips[3] = {
    {"Flip L-R", "Mirror the volume left to right: the grid axis pointing left is taken to point right."},
    {"Flip A-P", "Turn the volume front to back: the grid axis pointing posterior is taken to point anterior."},
    {"Flip S-I", "Turn the volume upside down: for files that state no orientation and store slices from the "
                 "crown down (the CT head), this puts the head upright."},
};

void request_flip(const EditedScene& st, FileSession& files, int pair) {
    VolumeSettings fixed = with_flipped_axis(st.scene.volume, *st.volume, pair);
    std::string label = "orientation " + fixed.orientation;
    files.requested_volume = VolumeRequest{std::move(fixed), std::move(label)};
}

bool carry_scene_to_geometry(Scene& scene, const Volume& old, const Volume& reloaded) {
    if (old.physical_space() == reloaded.physical_space() && old.spacing() == reloaded.spacing()) return false;
    const PhysicalSpace& from = old.physical_space();
    const PhysicalSpace& to = reloaded.physical_space();
    // Through voxel indices, so a spacing change moves seeds with their voxels.
    auto carry_point = [&](glm::dvec3 p) {
        return to.world_from_grid(from.grid_from_world(p) / old.spacing() * reloaded.spacing());
    };
    for (Seed& seed : scene.matte.seeds) seed.position = carry_point(seed.position);
    scene.cut.normal = glm::normalize(to.world_direction(from.grid_direction(scene.cut.normal)));
    const double aspect = double(scene.image.width) / double(std::max(scene.image.height, 1));
    scene.camera = default_view(reloaded, aspect, scene.camera);
    return true;
}

}  // namespace vs::ui
