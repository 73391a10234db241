// The one entry point that reads a volume file or folder in any supported format.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/volume/volume.h"
#include "core/volume/volume_part.h"

namespace vs {

// Every loader failure: the message names the file and the problem, ready to show a user.
class VolumeLoadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Explicit layout for headerless raw files (`--raw 256,256,113:uint16:be:1,1,2`).
struct RawLayout {
    int nx = 0, ny = 0, nz = 0;
    ScalarType type = ScalarType::u8;
    bool big_endian = false;
    glm::dvec3 spacing{1.0, 1.0, 1.0};
    std::size_t header_bytes = 0;
};

// Parses "NX,NY,NZ:type[:le|be[:SX,SY,SZ]]"; throws VolumeLoadError naming what is wrong.
RawLayout parse_raw_layout(const std::string& text);

struct LoadOptions {
    std::optional<RawLayout> raw;              // forces the raw reader with this layout
    std::function<void(double)> progress;      // fraction done in [0,1]; may be empty
    const std::atomic<bool>* cancel = nullptr;  // set to true to abandon the load
    // For 4-D files (a time series, or several components per voxel): which 3-D volume along
    // the fourth axis to read. Files with three axes accept only 0.
    int frame = 0;
    // Replace what the file says (scene keys volume.spacing / volume.origin /
    // volume.orientation); each override that changes the file's value becomes one of the
    // volume's notes. `orientation` is a code such as "LPI" (directions_from_code), "" for the
    // file's own; it makes the volume anatomically oriented.
    std::optional<glm::dvec3> spacing;
    std::optional<glm::dvec3> origin;
    std::string orientation;
    // Map uncompressed data files into memory where their layout allows (core/README.md,
    // Loading); false reads them into memory instead (tests compare the two).
    bool map_files = true;
    // Read only a box of the grid (a rank of a data-parallel render, core/volume/grid_split.h):
    // called once the file's grid of `dims` voxels is known (after `frame` and the overrides),
    // it returns the box to keep. The volume is then that box (Volume::dims() its size, its
    // physical space where the box sits); a box outside the grid is a VolumeLoadError.
    // Memory: where the format allows only the box is read; otherwise the file is read whole
    // and the box copied out (core/io/README.md says which formats do which).
    std::function<GridBox(glm::ivec3 dims)> box_of;
};

// Reads `path` (a file, or a folder of DICOM slices or numbered 2D images), choosing the
// format from the extension and contents. Throws VolumeLoadError on any failure.
VolumePtr load_volume(const std::string& path, const LoadOptions& options = {});

}  // namespace vs
