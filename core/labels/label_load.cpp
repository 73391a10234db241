// load_label_volume: load, check the values, then take or resample onto the scan's grid.
#include "core/labels/label_load.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "core/labels/label_resample.h"
#include "core/labels/label_values.h"
#include "core/labels/segment_layout.h"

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

// The start of the loader's note that a file of several frames had one of them read: for a
// segmentation whose layers are merged, the merge's note says what was read instead.
constexpr const char* kFramesNote = "the file holds ";

// A .seg.nrrd's layers merged into one map (labels::SegmentLayout): the layers its header names,
// of the file's `frames`; `first` is layer 0's labels, `read_layer(L)` reads layer L of the file.
// Frames past the named layers are not Slicer's and are left (a note says so): a 4-D file with a
// long fourth axis would otherwise be read again once per frame.
template <class ReadLayer>
VoxelStorage merged_layers(const std::string& path, int frames, VoxelStorage first, const ReadLayer& read_layer,
                           std::vector<std::string>& notes) {
    const labels::SegmentLayout layout = labels::read_segment_layout(path);
    const int layers = std::min(frames, layout.layers);
    if (layers <= 1) {
        notes.push_back("The file holds " + std::to_string(frames) +
                        " frames, but its header names segments on its first layer only: that layer was read.");
        return first;
    }
    VoxelStorage merged;
    std::size_t overlaps = 0;
    labels::merge_segment_layer(layout, 0, first, merged, overlaps);
    for (int l = 1; l < layers; ++l) labels::merge_segment_layer(layout, l, integer_labels(*read_layer(l), path), merged, overlaps);
    std::ostringstream note;
    note << "The segmentation keeps its segments on " << layers << " layers; they are merged into one map";
    if (layout.renumbered > 0)
        note << ", " << layout.renumbered << " segment" << (layout.renumbered == 1 ? "" : "s")
             << " taking a new label where an earlier layer uses its value";
    note << ".";
    if (overlaps > 0)
        note << " " << overlaps << " voxel" << (overlaps == 1 ? " lies" : "s lie")
             << " in segments of more than one layer; the later layer's segment is shown there.";
    if (frames > layers)
        note << " The file's other " << (frames - layers) << " frame" << (frames - layers == 1 ? "" : "s")
             << " hold no segment the header names and were not read.";
    notes.push_back(note.str());
    return merged;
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

LabelVolume load_label_volume(const std::string& path, const Volume& scan, const LoadOptions& options, int layer) {
    const bool part = scan.part().has_value();
    // One layer (frame) of the file: a box of it for a part of the scan, unless the file's grid
    // has the whole grid's dimensions but not its space (another spacing, origin or
    // orientation), when a box is no use and the file is resampled from the whole of it.
    const auto read_layer = [&](int frame) {
        bool boxed = false;
        LoadOptions o = part_options(scan, options, boxed);
        o.frame = frame;
        VolumePtr read = load_label_file(path, o);
        if (boxed && !same_grid(*read, scan)) {
            LoadOptions whole = options;
            whole.frame = frame;
            read = load_label_file(path, whole);
        }
        return read;
    };
    const bool merge = layer == labels::kMergedLayers;
    VolumePtr file = read_layer(merge ? 0 : layer);
    VoxelStorage values = integer_labels(*file, path);
    std::vector<std::string> merge_notes;
    if (merge && file->frame_count() > 1 && path.ends_with(".seg.nrrd"))
        values = merged_layers(path, file->frame_count(), std::move(values), read_layer, merge_notes);
    // The map on the scan's grid, with the loader's notes about the file.
    const auto map_of = [&](VoxelStorage on_scan) {
        LabelVolume map(scan.dims(), std::move(on_scan), std::filesystem::path(path).filename().string());
        for (const std::string& note : file->notes())
            if (merge_notes.empty() || note.rfind(kFramesNote, 0) != 0) map.add_note(note);
        for (const std::string& note : merge_notes) map.add_note(note);
        return map;
    };
    if (same_grid(*file, scan)) return map_of(std::move(values));
    ResampledLabels resampled = resample_labels(values, *file, scan, options.cancel);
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
