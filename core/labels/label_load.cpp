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

// A part of a data-parallel scan reads only its own held box of a label file on the whole
// scan's grid (as the part read its box of the scan), so no rank ever holds the whole map; a
// file of other dimensions is read whole and resampled onto the part. `boxed` says which.
LoadOptions part_options(const Volume& scan, const LoadOptions& options, bool& boxed) {
    LoadOptions o = options;
    if (const std::optional<VolumePart>& part = scan.part())
        o.box_of = [whole = part->whole_dims, held = part->held, &boxed](glm::ivec3 dims) {
            boxed = dims == whole;
            return boxed ? held : GridBox{glm::ivec3(0), dims};
        };
    return o;
}

VolumePtr load_label_file(const std::string& path, const LoadOptions& options) {
    try {
        return load_volume(path, options);
    } catch (const VolumeLoadError& e) {
        throw LabelError(e.what());  // the loader's message names the file already
    }
}

}  // namespace

std::string label_overlap_problem(const std::string& path) {
    return path + ": the label map does not overlap the scan: no voxel centre of the scan lies in its grid";
}

LabelVolume load_label_volume(const std::string& path, const Volume& scan, const LoadOptions& options) {
    const bool part = scan.part().has_value();
    bool boxed = false;
    VolumePtr file = load_label_file(path, part_options(scan, options, boxed));
    // A box of a file on the whole grid's dimensions but not on its space (another spacing,
    // origin or orientation) is no use: that file is resampled from the whole of it.
    if (boxed && !same_grid(*file, scan)) file = load_label_file(path, options);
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
    // A part that misses the map is no fault while the whole scan overlaps it: the caller sums
    // voxels_inside over the parts.
    if (resampled.inside == 0 && !part)
        throw LabelError(label_overlap_problem(path) + " (its first voxel is at " +
                         millimetres(file->physical_space().origin) + " LPS, the scan's at " +
                         millimetres(scan.physical_space().origin) +
                         "); check the two files' origins and orientations");
    LabelVolume map = map_of(std::move(resampled.labels));
    map.set_voxels_inside(resampled.inside);
    std::ostringstream note;
    note << "The label map's " << grid_size(*file) << " grid differs from the scan's " << grid_size(scan)
         << ": its labels were resampled into the scan's grid through physical space (nearest voxel); "
         << resampled.inside << " of the scan's " << scan.voxel_count() << " voxels lie inside it.";
    map.add_note(note.str());
    return map;
}

}  // namespace vs
