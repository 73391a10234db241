// Process-wide allocator tuning for programs that render images again and again.
#pragma once

namespace vs {

// glibc serves blocks above its mmap threshold (128 KB at start) with a fresh mmap and gives
// them back on free, so every new image of a few MB is faulted in again page by page; in a
// VM a 512x512 float image costs 9 ms of page faults to copy, half an overlay's time. Raising
// the threshold to 64 MB keeps image-sized blocks in the heap, warm, while the sample cache
// (hundreds of MB) is still mapped and returned. Call once at the start of main().
void keep_image_blocks_in_heap();

}  // namespace vs
