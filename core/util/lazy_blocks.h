// A fixed number of blocks, each allocated the first time a thread stores into it.
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>

namespace vs {

// `count` blocks of type Block (value-initialised when allocated), for data kept only where
// parallel work actually writes some: a block is installed with a compare-and-swap, so threads
// may get() at once; reset() and for_each() may not overlap them.
template <class Block>
class LazyBlocks {
public:
    LazyBlocks() = default;
    LazyBlocks(const LazyBlocks&) = delete;
    LazyBlocks& operator=(const LazyBlocks&) = delete;
    ~LazyBlocks() { reset(0); }

    // Frees every block; room for `count`, none allocated.
    void reset(std::size_t count) {
        for (std::size_t i = 0; i < count_; ++i) delete blocks_[i].load(std::memory_order_relaxed);
        blocks_.reset();
        count_ = count;
        allocated_.store(0, std::memory_order_relaxed);
        if (count == 0) return;
        blocks_ = std::make_unique<std::atomic<Block*>[]>(count);
        for (std::size_t i = 0; i < count; ++i) blocks_[i].store(nullptr, std::memory_order_relaxed);
    }

    // Block i, or null where none was allocated.
    Block* find(std::size_t i) const { return blocks_[i].load(std::memory_order_acquire); }
    // Block i, allocated now if it was not.
    Block& get(std::size_t i) {
        if (Block* b = find(i)) return *b;
        auto fresh = std::make_unique<Block>();
        Block* expected = nullptr;
        if (blocks_[i].compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel)) {
            allocated_.fetch_add(1, std::memory_order_relaxed);
            return *fresh.release();
        }
        return *expected;  // another thread installed it first
    }

    // Calls f(block) for every block allocated.
    template <class F>
    void for_each(F&& f) {
        for (std::size_t i = 0; i < count_; ++i)
            if (Block* b = blocks_[i].load(std::memory_order_relaxed)) f(*b);
    }

    // What the blocks and their pointers take now, and at most.
    std::size_t bytes() const {
        return count_ * sizeof(std::atomic<Block*>) + allocated_.load(std::memory_order_relaxed) * sizeof(Block);
    }
    static std::size_t bytes_at_most(std::size_t count) { return count * (sizeof(std::atomic<Block*>) + sizeof(Block)); }

private:
    std::unique_ptr<std::atomic<Block*>[]> blocks_;
    std::size_t count_ = 0;
    std::atomic<std::size_t> allocated_{0};
};

}  // namespace vs
