// Where overlays start their walks: per ray, the composite its last walk kept in front of its seed span.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/cache/chunk_pool.h"
#include "core/util/lazy_blocks.h"

namespace vs {

// Where a walk of one ray stood in front of chunk `chunk`: its running composite and, pre-
// integrated, the value before that chunk. Kept per ray so that a walk whose seed span starts
// further back can begin there (core/README.md, Overlay).
struct RayPrefix {
    ChunkComposite acc{glm::vec3(0.0f), 1.0f};
    float front_lo = 0.0f, front_hi = 0.0f, front_shade = 0.0f;
    std::uint32_t chunk = 0;  // 0: none kept
    std::uint8_t epoch = 0;   // valid iff the sample cache's chunk-composite epoch
    bool front_known = false;
};

// One RayPrefix per ray, held in runs of kRun consecutive rays, each allocated when a walk
// first keeps a prefix in it. Only rays with a seed span keep one, so the memory follows the
// seeds' footprint on the screen rather than the image. Walks of distinct rays may store at
// once; sizing and clearing may not overlap them.
class RayPrefixTable {
public:
    static constexpr std::size_t kRun = 64;

    // Room for `rays` rays, none kept (0: no table at all).
    void reset(std::size_t rays) {
        rays_ = rays;
        runs_.reset((rays + kRun - 1) / kRun);
    }
    std::size_t rays() const { return rays_; }

    // The ray's entry, or null where no walk kept a prefix in its run (an entry with chunk 0
    // holds none either).
    const RayPrefix* find(std::size_t ray) const {
        const Run* run = runs_.find(ray / kRun);
        return run ? &run->prefix[ray % kRun] : nullptr;
    }
    void store(std::size_t ray, const RayPrefix& p) { runs_.get(ray / kRun).prefix[ray % kRun] = p; }

    // Calls f(prefix) for every entry of every run allocated (not concurrently with store()).
    template <class F>
    void for_each(F&& f) {
        runs_.for_each([&](Run& run) {
            for (RayPrefix& p : run.prefix) f(p);
        });
    }

    // What the table holds now, and the most it can hold for `rays` rays.
    std::size_t bytes() const { return runs_.bytes(); }
    static std::size_t bytes_at_most(std::size_t rays) { return LazyBlocks<Run>::bytes_at_most((rays + kRun - 1) / kRun); }

private:
    struct Run {
        RayPrefix prefix[kRun];  // value-initialised: every entry holds none (chunk 0)
    };
    LazyBlocks<Run> runs_;
    std::size_t rays_ = 0;
};

}  // namespace vs
