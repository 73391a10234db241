// The brick cache file: a mapped volume's bricks written once into the user's cache folder, mapped again on the next open.
#pragma once

#include <cstdint>
#include <string>

#include "core/volume/volume.h"
#include "core/volume/voxel_bricks.h"

namespace vs::io {

// Where brick cache files live (core/README.md, Volumes): $VSEEDS_BRICK_CACHE when set (tests
// and users who want them elsewhere), else $XDG_CACHE_HOME/vseeds/bricks, else
// ~/.cache/vseeds/bricks; empty when none of these is known (no cache file then).
std::string brick_cache_folder();

// The cache file name for a source file (a hash of its absolute path and the byte offset of
// its voxels), inside `folder`.
std::string brick_cache_path(const std::string& folder, const std::string& source, std::uint64_t offset);

struct CachedBricks {
    VoxelBricks bricks;
    bool reused = false;  // mapped from a cache file whose header matched the source
    bool mapped = false;  // the bricks live in a cache file map (else in memory)
    std::string note;     // a sentence for the user when the cache file could not be used; else empty
};

// The bricks of `volume`. For voxels mapped from a file: a cache file in `folder` whose header
// (magic, version, dims, element type, B, and the source's size, modification time in ns and
// inode) matches is mapped as it is; otherwise the bricks are built into a temporary file that
// is renamed over the cache file, then mapped. A full disk, an unwritable folder or a corrupt
// file is never fatal: the bricks are built in memory, and `note` says why. Voxels in memory
// (not mapped), or an empty `folder`, get in-memory bricks with no note.
CachedBricks cached_bricks(const Volume& volume, const std::string& folder, const BrickBuildControl& control = {});

}  // namespace vs::io
