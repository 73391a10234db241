// glibc's mmap and trim thresholds, raised so image-sized blocks are reused instead of re-faulted.
#include "allocator_policy.h"

#include <malloc.h>

namespace vs {

void keep_image_blocks_in_heap() {
    constexpr int kImageBlocks = 64 << 20;
    mallopt(M_MMAP_THRESHOLD, kImageBlocks);
    mallopt(M_TRIM_THRESHOLD, 2 * kImageBlocks);
}

}  // namespace vs
