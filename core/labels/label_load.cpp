// load_label_volume: load, check the values, then take or resample onto the scan's grid.
#include "core/labels/label_load.h"

#include <filesystem>
#include <sstream>

#include "core/labels/label_resample.h"
#include "core/labels/label_values.h"

namespace vs {

namespace {

std::string millimetres(glm::dvec3 p) {
    std::ostringstream out;
    out.precision(6);
    out << "(" << p.x << ", " << p.y << ", " << p.z << ") mm";
    return out.str();
}

std::string grid_size(const Volume& v) {
    return std::to_string(v.nx()) + "x" + std::to_string(v.ny()) + "x" + std::to_string(v.nz());
}

}  // namespace

LabelVolume load_label_volume(const std::string& path, const Volume& scan, const LoadOptions& options) {
    VolumePtr file;
    try {
        file = load_volume(path, options);
    } catch (const VolumeLoadError& e) {
        throw LabelError(e.what());  // the loader's message names the file already
    }
    const VoxelStorage labels = integer_labels(*file, path);
    // The map on the scan's grid, with the loader's notes about the file.
    const auto map_of = [&](VoxelStorage on_scan) {
        LabelVolume map(scan.dims(), std::move(on_scan), std::filesystem::path(path).filename().string());
        for (const std::string& note : file->notes()) map.add_note(note);
        return map;
    };
    if (same_grid(*file, scan)) return map_of(labels);
    ResampledLabels resampled = resample_labels(labels, *file, scan, options.cancel);
    if (resampled.cancelled) throw LabelError(path + ": loading cancelled");
    if (resampled.inside == 0)
        throw LabelError(path + ": the label map does not overlap the scan: no voxel centre of the scan lies in "
                         "its grid (its first voxel is at " +
                         millimetres(file->physical_space().origin) + " LPS, the scan's at " +
                         millimetres(scan.physical_space().origin) +
                         "); check the two files' origins and orientations");
    LabelVolume map = map_of(std::move(resampled.labels));
    std::ostringstream note;
    note << "The label map's " << grid_size(*file) << " grid differs from the scan's " << grid_size(scan)
         << ": its labels were resampled into the scan's grid through physical space (nearest voxel); "
         << resampled.inside << " of the scan's " << scan.voxel_count() << " voxels lie inside it.";
    map.add_note(note.str());
    return map;
}

}  // namespace vs
