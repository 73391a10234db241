// The big-volume case: a slab-written phantom, rendered by a child vseeds-render, timed and its peak RSS read from wait4.
#include "bench_big.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "bench_child.h"
#include "core/io/phantom_writer.h"

namespace vs::bench {

std::vector<BigVolumeRow> run_big_volume(const std::string& render_exe, const std::string& folder, glm::ivec3 size,
                                         int image) {
    namespace fs = std::filesystem;
    fs::create_directories(folder);
    const std::string file = (fs::path(folder) / io::phantom_raw_name("head", size, ScalarType::u16)).string();
    double write_s = 0.0;
    if (!fs::exists(file)) {
        std::printf("  writing %s\n", file.c_str());
        std::fflush(stdout);
        const auto start = std::chrono::steady_clock::now();
        io::write_phantom_raw(phantom_field("head", size), size, ScalarType::u16, file);
        write_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    const double voxels = double(size.x) * double(size.y) * double(size.z);
    std::vector<BigVolumeRow> rows;
    for (const bool cache : {true, false}) {
        BigVolumeRow row;
        row.size = size;
        row.file = file;
        row.file_gb = double(fs::file_size(file)) / 1e9;
        row.write_s = rows.empty() ? write_s : 0.0;
        row.image = image;
        row.cache = cache;
        const std::string dim = std::to_string(image);
        const std::string out = (fs::path(folder) / ("big_" + std::string(cache ? "cached" : "uncached") + ".png")).string();
        const std::string err = out + ".stderr";
        // The raw name gives no spacing: the head's own (a 256 mm cube) keeps it a head in the default view.
        const glm::dvec3 sp = phantom_field("head", size).spacing;
        const std::string spacing = "volume.spacing=[" + std::to_string(sp.x) + "," + std::to_string(sp.y) + "," +
                                    std::to_string(sp.z) + "]";
        row.exit_code = run_child({render_exe, "--volume", file, "--set", spacing, "--set", "image.width=" + dim, "--set", "image.height=" + dim,
                                   "--set", std::string("render.cache=") + (cache ? "true" : "false"), "-o", out},
                                  err, row.wall_s, row.peak_rss_gb);
        row.bytes_per_voxel = row.peak_rss_gb * 1e9 / voxels;
        if (row.exit_code != 0) row.error = last_line(err);
        std::printf("  %dx%dx%d at %d^2, cache %s: %.1f s, peak RSS %.2f GB (%.2f B/voxel)%s%s\n", size.x, size.y, size.z,
                    image, cache ? "on" : "off", row.wall_s, row.peak_rss_gb, row.bytes_per_voxel,
                    row.error.empty() ? "" : ": ", row.error.c_str());
        std::fflush(stdout);
        rows.push_back(row);
    }
    return rows;
}

}  // namespace vs::bench
