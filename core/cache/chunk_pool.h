// The sample cache's storage: slots of one chunk's samples and composite, handed out as sampling proceeds.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include <glm/vec3.hpp>

#include "core/util/lazy_blocks.h"

namespace vs {

// What a chunk composited on its own with B = 0 gives: the colour it adds in front of
// transmittance 1 and the transmittance it leaves; a ray applies it as
// colour += trans * colour_c, trans *= trans_c.
struct ChunkComposite {
    glm::vec3 colour;
    float trans;
    // Composites `behind` after this (front to back): the one combining step of every walk.
    void apply(const ChunkComposite& behind) {
        colour += behind.colour * trans;
        trans *= behind.trans;
    }
};

// Only the chunks a render actually sampled take memory: a slot holds one chunk's samples
// (kChunk of them, `sample_bytes` each). Slots come in blocks (kMinBlockShift), allocated when first
// needed; each thread takes runs of kRun slots under a lock and hands them out alone, so a
// chunk store takes no lock. A reset keeps the blocks (a re-fill after a camera move writes
// into pages already mapped), and a destroyed pool gives its blocks to a process-wide free
// list that the next pool draws from first: a fresh block costs the kernel a page-zeroing pass
// over it, which made the first render after RenderCaches::clear() slow.
// A slot's stored composite (and its epoch: valid while it is the cache's, see SampleCache)
// lives apart, in a block of composites allocated when a walk first stores one for a slot of
// that block: only overlays store them, so they take memory where the seeds are.
class ChunkPool {
public:
    static constexpr std::uint32_t kNone = 0xFFFFFFFFu;  // "no slot": the chunk is not sampled
    // Blocks of samples hold 2^10 to 2^14 slots: the largest size of which the pool's capacity
    // spans at least kMinBlocks blocks. At 2^14, a block of 16-bit samples is one 2 MB huge
    // page (allocate_on_huge_pages): a walk reads chunks scattered over the whole pool, and in
    // 128 KB blocks of 4 KB pages nearly every chunk was a TLB miss (on huge pages the reveals
    // measured 2-3% less CPU time, the other paths within their noise, on Marschner-Lobb 256^3
    // at 512^2). The floor of kMinBlocks keeps what a new view's fill gives back (trim) from
    // being coarser than a sixteenth of the pool.
    static constexpr int kMinBlockShift = 10, kMaxBlockShift = 14;
    static constexpr std::uint64_t kMinBlocks = 16;
    // Stored composites come in blocks of their own, of 2^10 slots whatever the samples' blocks:
    // only overlays store them, and small blocks keep their memory where the seeds are.
    static constexpr int kCompositeShift = 10;
    static constexpr std::uint32_t kCompositeSlots = 1u << kCompositeShift;
    static constexpr std::uint32_t kRun = 64;
    static_assert((1u << kMinBlockShift) % kRun == 0, "a run lies in one block");

    ChunkPool() = default;
    ChunkPool(const ChunkPool&) = delete;
    ChunkPool& operator=(const ChunkPool&) = delete;
    ~ChunkPool();

    // The most bytes a pool reset for `max_slots` slots can hold: whole blocks, and a part-used
    // run per thread.
    static std::size_t bytes_for(std::uint64_t max_slots, std::size_t sample_bytes, std::size_t chunk_samples);

    // Room for up to `max_slots` slots of chunks of `chunk_samples` samples of `sample_bytes`
    // each; nothing is allocated until slots are taken. Forgets every slot handed out.
    void reset(std::uint64_t max_slots, std::size_t sample_bytes, std::size_t chunk_samples);

    // Gives every block back (to the free list) and forgets every slot.
    void release();
    // Gives back the blocks no slot handed out since the last reset lies in: after a fill of a
    // new view, what an earlier view (or its idle-time completion) needed beyond this one's.
    void trim();

    // A slot for the calling thread (safe to call from several threads at once).
    std::uint32_t take();

    // The slot's stored composite if it was stored in `epoch`, else null.
    const ChunkComposite* composite(std::uint32_t slot, std::uint8_t epoch) const {
        const CompositeBlock* b = composites_.find(slot >> kCompositeShift);
        const std::uint32_t i = slot & (kCompositeSlots - 1);
        return b && b->epoch[i] == epoch ? &b->composite[i] : nullptr;
    }
    // Stores it (safe to call from several threads at once, for distinct slots).
    void set_composite(std::uint32_t slot, const ChunkComposite& cc, std::uint8_t epoch) {
        CompositeBlock& b = composites_.get(slot >> kCompositeShift);
        const std::uint32_t i = slot & (kCompositeSlots - 1);
        b.composite[i] = cc;
        b.epoch[i] = epoch;
    }
    void prefetch_composite(std::uint32_t slot) const {
        if (const CompositeBlock* b = composites_.find(slot >> kCompositeShift)) {
            __builtin_prefetch(&b->composite[slot & (kCompositeSlots - 1)]);
            __builtin_prefetch(&b->epoch[slot & (kCompositeSlots - 1)]);
        }
    }
    // The slot's first sample; a slot holds chunk_samples records of sample_bytes (a sample,
    // and what the cache keeps beside it: SampleCache, labels), so the samples of a chunk are
    // followed by whatever else the cache keeps for it.
    template <class Sample>
    Sample* samples(std::uint32_t slot) {
        return reinterpret_cast<Sample*>(blocks_[slot >> block_shift_] +
                                         std::size_t(slot & ((1u << block_shift_) - 1)) * slot_bytes_);
    }
    template <class Sample>
    const Sample* samples(std::uint32_t slot) const {
        return const_cast<ChunkPool*>(this)->samples<Sample>(slot);
    }

    // Calls f(epoch) for the epoch of every stored composite's block (not concurrently with
    // set_composite()).
    template <class F>
    void for_each_epoch(F&& f) {
        composites_.for_each([&](CompositeBlock& b) {
            for (std::uint8_t& e : b.epoch) f(e);
        });
    }

    std::size_t bytes() const;            // blocks held
    std::size_t block_bytes() const { return block_bytes(block_shift_, sample_bytes_, chunk_samples_); }
    std::uint64_t slots_taken() const { return next_; }

private:
    struct Cursor {
        std::uint64_t next = 0, end = 0;
        std::uint64_t generation = 0;  // runs of an earlier reset are void
    };
    // A block's slots' composites, then their epochs: one byte a slot, where beside each
    // composite padding made it four. Value-initialised, so every epoch starts at 0 (none).
    struct CompositeBlock {
        ChunkComposite composite[kCompositeSlots];
        std::uint8_t epoch[kCompositeSlots];
    };
    static std::size_t block_bytes(int shift, std::size_t sample_bytes, std::size_t chunk_samples) {
        return (std::size_t(1) << shift) * chunk_samples * sample_bytes;
    }
    static std::uint64_t capacity_for(std::uint64_t max_slots);
    // The shift of the sample blocks for a capacity (see kMinBlockShift).
    static int block_shift_for(std::uint64_t capacity);
    // Blocks of 2^shift slots that hold `capacity` slots.
    static std::size_t blocks_for(std::uint64_t capacity, int shift) {
        return std::size_t((capacity + (std::uint64_t(1) << shift) - 1) >> shift);
    }
    void release_blocks();

    std::vector<char*> blocks_;  // sized at reset; null until a run first reaches the block
    LazyBlocks<CompositeBlock> composites_;  // one per block of slots; emptied at every reset
    std::size_t sample_bytes_ = 0, chunk_samples_ = 0;
    std::size_t slot_bytes_ = 0;  // chunk_samples_ * sample_bytes_
    int block_shift_ = kMinBlockShift;  // a block of samples holds 2^block_shift_ slots
    std::uint64_t next_ = 0, capacity_ = 0, generation_ = 0;
    std::mutex mutex_;  // guards next_ and block allocation
    tbb::enumerable_thread_specific<Cursor> cursors_;
};

}  // namespace vs
