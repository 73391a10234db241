// A tiny label map written as NRRD by hand (its header is text): for tests of scenes, the
// explorer's session and UI that need a label file but none of the loader tests' writers.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include <glm/vec3.hpp>

#include "core/scene/scene.h"
#include "own_temp_folder.h"

namespace vs::testing {


// A 4 x 4 x 4 uint8 label NRRD at `path`, its first voxel at `origin` (LPS mm), unit spacing:
// label 1 in the slices z = 0, 1 and label 2 in z = 2, 3. Returns the path.
inline std::string write_halves_label_nrrd(const std::filesystem::path& path, glm::dvec3 origin = glm::dvec3(0)) {
    std::ofstream out(path, std::ios::binary);
    out << "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\nsizes: 4 4 4\n"
        << "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (" << origin.x << "," << origin.y << ","
        << origin.z << ")\nencoding: raw\n\n";
    for (int z = 0; z < 4; ++z)
        for (int i = 0; i < 16; ++i) out.put(char(z < 2 ? 1 : 2));
    return path.string();
}

// The 4 x 4 x 4 uniform phantom (value 5) the halves map lies on voxel for voxel.
inline Scene halves_scan_scene() {
    Scene s;
    s.volume.phantom = "uniform";
    s.volume.size = glm::ivec3(4, 4, 4);
    s.volume.value = 5.0;
    return s;
}

}  // namespace vs::testing
