// The chunk pool's blocks: taken from the process-wide free list first, returned to it after use.
#include "chunk_pool.h"

#include <cstdlib>
#include <new>
#include <stdexcept>
#include <utility>

#include <tbb/task_arena.h>

#include "core/util/huge_pages.h"

namespace vs {
namespace {

// Blocks of pools that were reset to another block size or destroyed, kept for the next pool
// up to kKeepBytes: reusing one costs nothing, a new one costs page faults and zeroing.
class FreeBlocks {
public:
    static constexpr std::size_t kKeepBytes = std::size_t(256) << 20;
    char* take(std::size_t bytes) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (std::size_t i = 0; i < blocks_.size(); ++i)
                if (blocks_[i].first == bytes) {
                    char* p = blocks_[i].second;
                    blocks_[i] = blocks_.back();
                    blocks_.pop_back();
                    held_ -= bytes;
                    return p;
                }
        }
        return static_cast<char*>(allocate_on_huge_pages(bytes));
    }
    void give(char* p, std::size_t bytes) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (held_ + bytes <= kKeepBytes) {
                blocks_.emplace_back(bytes, p);
                held_ += bytes;
                return;
            }
        }
        std::free(p);
    }

private:
    std::mutex mutex_;
    std::vector<std::pair<std::size_t, char*>> blocks_;
    std::size_t held_ = 0;
};

FreeBlocks& free_blocks() {
    static FreeBlocks* blocks = new FreeBlocks;  // never destroyed: pools may outlive statics
    return *blocks;
}

}  // namespace

ChunkPool::~ChunkPool() { release_blocks(); }

std::uint64_t ChunkPool::capacity_for(std::uint64_t max_slots) {
    // Every thread may hold a part-used run besides the slots in use.
    const std::uint64_t threads = std::uint64_t(tbb::this_task_arena::max_concurrency()) + 1;
    return max_slots + threads * kRun;
}

int ChunkPool::block_shift_for(std::uint64_t capacity) {
    int shift = kMaxBlockShift;
    while (shift > kMinBlockShift && (capacity >> shift) < kMinBlocks) --shift;
    return shift;
}

std::size_t ChunkPool::bytes_for(std::uint64_t max_slots, std::size_t sample_bytes, std::size_t chunk_samples) {
    const std::uint64_t capacity = capacity_for(max_slots);
    const int shift = block_shift_for(capacity);
    return blocks_for(capacity, shift) * block_bytes(shift, sample_bytes, chunk_samples) +
           LazyBlocks<CompositeBlock>::bytes_at_most(blocks_for(capacity, kCompositeShift));
}

void ChunkPool::release_blocks() {
    for (char*& b : blocks_)
        if (b) {
            free_blocks().give(b, block_bytes());
            b = nullptr;
        }
}

void ChunkPool::release() {
    release_blocks();
    blocks_.clear();
    composites_.reset(0);
    next_ = capacity_ = 0;
    ++generation_;
}

void ChunkPool::reset(std::uint64_t max_slots, std::size_t sample_bytes, std::size_t chunk_samples) {
    const std::uint64_t capacity = capacity_for(max_slots);
    if (capacity >= kNone) throw std::length_error("sample cache: more chunks than a 32-bit slot index holds");
    const int shift = block_shift_for(capacity);
    if (sample_bytes != sample_bytes_ || chunk_samples != chunk_samples_ || shift != block_shift_) {
        release_blocks();  // blocks of another size
        sample_bytes_ = sample_bytes;
        chunk_samples_ = chunk_samples;
        slot_bytes_ = chunk_samples * sample_bytes;
        block_shift_ = shift;
    }
    capacity_ = capacity;
    const std::size_t blocks = blocks_for(capacity_, block_shift_);
    // Blocks past the new size go back to the free list; the others are kept for reuse.
    for (std::size_t b = blocks; b < blocks_.size(); ++b)
        if (blocks_[b]) free_blocks().give(blocks_[b], block_bytes());
    blocks_.resize(blocks, nullptr);
    // Stored composites of earlier slots must not outlive them.
    composites_.reset(blocks_for(capacity_, kCompositeShift));
    next_ = 0;
    ++generation_;
}

void ChunkPool::trim() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t b = blocks_for(next_, block_shift_); b < blocks_.size(); ++b)
        if (blocks_[b]) {
            free_blocks().give(blocks_[b], block_bytes());
            blocks_[b] = nullptr;
        }
}

std::uint32_t ChunkPool::take() {
    Cursor& c = cursors_.local();
    if (c.generation != generation_ || c.next == c.end) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (next_ + kRun > capacity_) throw std::logic_error("sample cache: chunk pool overrun");
        c.next = next_;
        c.end = next_ + kRun;
        c.generation = generation_;
        next_ += kRun;
        // A block holds a whole number of runs, so a run lies in one block.
        char*& block = blocks_[std::size_t(c.next >> block_shift_)];
        if (!block) block = free_blocks().take(block_bytes());
    }
    return std::uint32_t(c.next++);
}

std::size_t ChunkPool::bytes() const {
    std::size_t n = 0;
    for (const char* b : blocks_)
        if (b) n += block_bytes();
    return n + composites_.bytes();
}

}  // namespace vs
