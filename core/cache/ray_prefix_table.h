// Where overlays start their walks: per ray, the composite its last walk kept in front of its seed span.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/cache/chunk_pool.h"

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
// once (a run is installed with a compare-and-swap); sizing and clearing may not overlap them.
class RayPrefixTable {
public:
    static constexpr std::size_t kRun = 64;

    RayPrefixTable() = default;
    RayPrefixTable(const RayPrefixTable&) = delete;
    RayPrefixTable& operator=(const RayPrefixTable&) = delete;
    ~RayPrefixTable() { reset(0); }

    // Room for `rays` rays, none kept (0: no table at all).
    void reset(std::size_t rays);
    std::size_t rays() const { return rays_; }

    // The ray's entry, or null where no walk kept a prefix in its run (an entry with chunk 0
    // holds none either).
    const RayPrefix* find(std::size_t ray) const {
        const Run* run = runs_[ray / kRun].load(std::memory_order_acquire);
        return run ? &run->prefix[ray % kRun] : nullptr;
    }
    void store(std::size_t ray, const RayPrefix& p);

    // Calls f(prefix) for every entry of every run allocated (not concurrently with store()).
    template <class F>
    void for_each(F&& f) {
        for (std::size_t i = 0; i < run_count(); ++i)
            if (Run* run = runs_[i].load(std::memory_order_relaxed))
                for (RayPrefix& p : run->prefix) f(p);
    }

    // What the table holds now, and the most it can hold for `rays` rays.
    std::size_t bytes() const;
    static std::size_t bytes_at_most(std::size_t rays);

private:
    struct Run {
        RayPrefix prefix[kRun];
    };
    std::size_t run_count() const { return (rays_ + kRun - 1) / kRun; }

    std::unique_ptr<std::atomic<Run*>[]> runs_;
    std::size_t rays_ = 0;
    std::atomic<std::size_t> allocated_{0};
};

}  // namespace vs
