// Big volumes: a phantom written to a raw file, opened and rendered by vseeds-render in a child process whose peak RSS is measured.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vs::bench {

struct BigVolumeRow {
    glm::ivec3 size{0};
    std::string file;           // the raw file rendered (under the bench's output folder)
    double file_gb = 0.0;       // its size, GB
    double write_s = 0.0;       // writing it, when it was not there yet (0 when reused)
    int image = 0;              // image width and height
    bool cache = true;          // render.cache
    double wall_s = 0.0;        // vseeds-render from start to exit: open, build, render, write
    double peak_rss_gb = 0.0;   // the child's peak resident set (getrusage ru_maxrss)
    double bytes_per_voxel = 0; // peak RSS over the voxel count
    int exit_code = 0;
    std::string error;          // the child's last stderr line when it failed
};

// Writes head_<size>_uint16.raw into `folder` unless it is there, then renders it with
// `render_exe` at image x image, with and without the sample cache.
std::vector<BigVolumeRow> run_big_volume(const std::string& render_exe, const std::string& folder, glm::ivec3 size,
                                         int image);

}  // namespace vs::bench
