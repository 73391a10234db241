// Allocation on transparent huge pages where the kernel allows it: for the renderer's big, randomly read arrays.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace vs {

inline constexpr std::size_t kHugePage = std::size_t(2) << 20;

// `bytes` of uninitialised memory, free()d by the caller. From one huge page up it is aligned
// to huge pages and the whole huge pages it spans are advised onto them (Debian's default THP
// policy is madvise): rays jump between distant pages of such arrays, and with 4 KB pages
// nearly every jump is a TLB miss. A partial last page is not advised, since a huge page
// faults in whole and would make the unused rest resident.
inline void* allocate_on_huge_pages(std::size_t bytes) {
    const std::size_t align = bytes >= kHugePage ? kHugePage : 64;
    const std::size_t rounded = (bytes + align - 1) / align * align;  // aligned_alloc takes whole alignments
    void* p = std::aligned_alloc(align, rounded);
    if (!p) throw std::bad_alloc();
    if (align == kHugePage) madvise(p, bytes / kHugePage * kHugePage, MADV_HUGEPAGE);  // advice: ignored without THP
    return p;
}

}  // namespace vs
