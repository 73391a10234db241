// Resident bytes per voxel: the objects a render builds, counted, not the constant the memory check uses.
#include "bench_memory.h"

#include "core/march/gradient_volume.h"
#include "core/march/skip_grid.h"
#include "core/render/render_caches.h"

namespace vs::bench {

MemoryRow measure_memory(const BenchScene& b) {
    const Volume& volume = *b.volume;
    MemoryRow row;
    row.scene = b.name;
    row.voxels = volume.voxel_count();
    row.values = volume.voxels().bytes();
    // Through the render caches, so the storage is decided as a render decides it.
    RenderCachesImpl caches;
    const GradientVolume& g = caches.gradient(volume, b.scene.sampling.gradient, b.scene.sampling.gradient_storage);
    row.cells = g.bytes();
    row.skip = BlockRanges(volume).bytes();
    if (const PreviewLevel* level = caches.preview_level(volume, b.scene.sampling.gradient, b.scene.sampling.gradient_storage))
        row.preview = level->bytes();
    return row;
}

}  // namespace vs::bench
