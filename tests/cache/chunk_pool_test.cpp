// The chunk pool's blocks: their size follows the pool's capacity, and slots keep their samples across blocks.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include "core/cache/chunk_pool.h"

namespace vs {
namespace {

constexpr std::size_t kSampleBytes = 4, kChunkSamples = 32;  // 16-bit samples: 128 bytes a slot
constexpr std::size_t kSlotBytes = kSampleBytes * kChunkSamples;

std::size_t block_slots(const ChunkPool& pool) { return pool.block_bytes() / kSlotBytes; }

TEST(ChunkPool, BlocksGrowWithTheCapacityToOneHugePageOfSamples) {
    ChunkPool pool;
    pool.reset(1000, kSampleBytes, kChunkSamples);
    EXPECT_EQ(block_slots(pool), std::size_t(1) << ChunkPool::kMinBlockShift) << "a small pool keeps small blocks";
    pool.reset(std::uint64_t(1) << 24, kSampleBytes, kChunkSamples);
    EXPECT_EQ(block_slots(pool), std::size_t(1) << ChunkPool::kMaxBlockShift);
    EXPECT_EQ(pool.block_bytes(), std::size_t(2) << 20) << "one 2 MB huge page of 16-bit samples";
    // In between, the largest blocks of which the pool holds at least kMinBlocks.
    for (int shift = ChunkPool::kMinBlockShift; shift <= ChunkPool::kMaxBlockShift; ++shift) {
        const std::uint64_t slots = ChunkPool::kMinBlocks << shift;
        pool.reset(slots, kSampleBytes, kChunkSamples);
        EXPECT_EQ(block_slots(pool), std::size_t(1) << shift) << slots << " slots";
        EXPECT_GE(pool.bytes_for(slots, kSampleBytes, kChunkSamples), ChunkPool::kMinBlocks * pool.block_bytes());
    }
    EXPECT_LT(pool.bytes(), pool.block_bytes()) << "no block is allocated before a slot is taken";
}

TEST(ChunkPool, SlotsKeepTheirSamplesAcrossBlocksAndATrimGivesBackWhatANewFillDoesNotReach) {
    ChunkPool pool;
    const std::uint64_t capacity = ChunkPool::kMinBlocks << ChunkPool::kMaxBlockShift;
    pool.reset(capacity, kSampleBytes, kChunkSamples);
    const std::size_t per_block = block_slots(pool);
    const std::size_t empty = pool.bytes();  // the table of composite blocks, none allocated
    // Three and a half blocks' worth, each slot's samples stamped with its own number.
    const std::size_t taken = per_block * 7 / 2;
    std::vector<std::uint32_t> slots(taken);
    for (std::uint32_t& slot : slots) {
        slot = pool.take();
        std::uint32_t* s = pool.samples<std::uint32_t>(slot);
        for (std::size_t j = 0; j < kChunkSamples; ++j) s[j] = slot * 64 + std::uint32_t(j);
    }
    for (std::uint32_t slot : slots) {
        const std::uint32_t* s = pool.samples<std::uint32_t>(slot);
        for (std::size_t j = 0; j < kChunkSamples; ++j) ASSERT_EQ(s[j], slot * 64 + std::uint32_t(j)) << "slot " << slot;
    }
    EXPECT_EQ(pool.bytes() - empty, 4 * pool.block_bytes()) << "whole blocks, taken as slots reach them";
    EXPECT_LE(pool.bytes(), pool.bytes_for(capacity, kSampleBytes, kChunkSamples));
    // A new fill that needs one block keeps it and gives the other three back.
    pool.reset(capacity, kSampleBytes, kChunkSamples);
    for (std::size_t i = 0; i < per_block / 2; ++i) pool.take();
    pool.trim();
    EXPECT_EQ(pool.bytes() - empty, pool.block_bytes());
}

}  // namespace
}  // namespace vs
