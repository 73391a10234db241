// The paper's sample cache: per ray its geometry, per sample the quantised value and shade.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/cache/cache_keys.h"
#include "core/util/huge_page_array.h"
#include "core/view/ray_geometry.h"

namespace vs {

// One cached sample: quantised value and unorm16 shade side by side, so a chunk of 32 is two
// 64-byte lines (16-bit values) or 96 bytes (8-bit), read together where the re-composite
// jumps into a ray.
struct CachedSample16 {
    std::uint16_t value;
    std::uint16_t shade;
};
#pragma pack(push, 1)
struct CachedSample8 {
    std::uint8_t value;
    std::uint16_t shade;
};
#pragma pack(pop)
static_assert(sizeof(CachedSample8) == 3, "8-bit samples take three bytes");

// What the cache keeps per chunk of kChunk samples of one ray, side by side so that a ray's
// chunk records are one sequential stream: the quantised value range (for the transparency
// test), and the chunk's samples composited on their own with B = 0 through the interior table
// (the colour they add in front of transmittance 1, and the transmittance they leave; a ray
// applies it as colour += trans * colour_c, trans *= trans_c). The composite depends only on
// the samples and the maps, never on the seeds, so the chunks of a ray outside its seed span
// are composited once and reused by every overlay until the maps change; `epoch` says whether
// it was built under the current tables.
struct ChunkComposite {
    glm::vec3 colour;
    float trans;
    // Composites `behind` after this (front to back): the one combining step of every walk.
    void apply(const ChunkComposite& behind) {
        colour += behind.colour * trans;
        trans *= behind.trans;
    }
};
struct ChunkRecord {
    std::uint16_t min, max;
    std::uint8_t epoch;
    ChunkComposite composite;
};

class SampleCache {
public:
    // What the cache was filled for, valid while `complete`: any difference means it cannot be reused.
    SampleKey key;
    int width = 0, height = 0;
    int value_bits = 16;
    int stride = 1;           // 1: every pixel cached; 4: only the progressive base level
    bool complete = false;    // false while filling or after a cancelled fill

    // Sizes the cache for the given ray geometries (only pixels on the `stride` grid) and
    // returns its byte size; nothing is allocated.
    static std::size_t bytes_needed(const std::vector<RayGeometry>& rays, int width, int stride,
                                    int value_bits);
    void allocate(const std::vector<RayGeometry>& rays, int width, int height, int stride,
                  int value_bits, ValueRange range, double max_shade);

    bool has_pixel(int x, int y) const { return x % stride == 0 && y % stride == 0; }
    const RayGeometry& geometry(int x, int y) const { return rays_[pixel(x, y)]; }
    std::uint64_t offset(int x, int y) const { return offsets_[pixel(x, y)]; }

    // Ray offsets are multiples of kChunk, so every chunk belongs to one ray and the thread
    // filling that ray owns its record: no locking. 32 samples (16 voxels at the usual half
    // step): against 16, fills are 15% and re-composites 10% faster (per-chunk overhead, half
    // the records) and overlays as fast (Marschner-Lobb 256^3 and the CT head at 512^2); 64
    // made re-composites and overlays slower (coarser transparency tests and seed spans).
    static constexpr std::uint64_t kChunk = 32;

    // Stores samples [at, at + n) of one chunk (at a multiple of kChunk, n <= kChunk: all the
    // ray has there) and writes the chunk's record: its value range, and no composite yet.
    // Plain loops over the lanes, which vectorise. Each chunk is stored once, whole, so
    // allocate() leaves the records unwritten: initialising them first cost a pass over
    // ~100 MB before the first progressive level could start.
    void store_chunk(std::uint64_t at, const float* __restrict value, const float* __restrict shade, int n) {
        alignas(64) std::uint16_t q[kChunk], s[kChunk];
        const double lo = value_min_, to_q = value_to_q_, top = q_max_, to_s = shade_to_q_;
        for (int j = 0; j < n; ++j) {
            double qd = (double(value[j]) - lo) * to_q;
            qd = qd > 0.0 ? qd : 0.0;  // NaN-safe: NaN becomes 0
            qd = qd < top ? qd : top;
            double sd = double(shade[j]) * to_s;
            sd = sd > 0.0 ? sd : 0.0;
            sd = sd < 65535.0 ? sd : 65535.0;
            q[j] = std::uint16_t(qd + 0.5);
            s[j] = std::uint16_t(sd + 0.5);
        }
        std::uint16_t q_lo = 0xFFFF, q_hi = 0;
        for (int j = 0; j < n; ++j) {
            q_lo = q[j] < q_lo ? q[j] : q_lo;
            q_hi = q[j] > q_hi ? q[j] : q_hi;
        }
        if (value_bits == 8)
            for (int j = 0; j < n; ++j) samples8_[at + std::uint64_t(j)] = {std::uint8_t(q[j]), s[j]};
        else
            for (int j = 0; j < n; ++j) samples16_[at + std::uint64_t(j)] = {q[j], s[j]};
        chunks_[at / kChunk] = ChunkRecord{q_lo, q_hi, 0, {}};
    }
    // The record of chunk `at / kChunk`: value range, and the composite (see ChunkRecord).
    const ChunkRecord& chunk(std::uint64_t at) const { return chunks_[at / kChunk]; }
    // Chunk composites are valid for one set of composite tables (their key; none after a
    // fill); a new key or a new fill forgets them all in O(1) by moving to the next epoch.
    const std::optional<CompositeTablesKey>& composites_key() const { return composites_key_; }
    void invalidate_chunk_composites(const CompositeTablesKey& tables_key);
    const ChunkComposite* chunk_composite(const ChunkRecord& c) const {
        return c.epoch == epoch_ ? &c.composite : nullptr;
    }
    void set_chunk_composite(std::uint64_t at, const ChunkComposite& cc) {
        ChunkRecord& c = chunks_[at / kChunk];
        c.composite = cc;
        c.epoch = epoch_;
    }
    // Starts fetching samples [lo, hi) of the n-sample ray at `offset` and its chunk records,
    // so the misses of one ray overlap instead of following each other chunk by chunk.
    void prefetch(std::uint64_t offset, std::uint32_t lo, std::uint32_t hi, std::uint32_t n) const;

    const CachedSample8* samples8() const { return samples8_.data(); }
    const CachedSample16* samples16() const { return samples16_.data(); }
    float shade_scale() const { return float(q_to_shade_); }
    float decode(std::uint16_t q) const { return decode_min_ + float(q) * decode_step_; }

    std::size_t bytes() const;
    std::uint64_t sample_count() const { return samples_; }

private:
    std::size_t pixel(int x, int y) const {
        return std::size_t(y / stride) * std::size_t((width + stride - 1) / stride) + x / stride;
    }
    std::vector<RayGeometry> rays_;
    std::vector<std::uint64_t> offsets_;
    // Shades are unorm16 of S / max S: uniform precision over the whole range of S.
    HugePageArray<CachedSample8> samples8_;
    HugePageArray<CachedSample16> samples16_;
    HugePageArray<ChunkRecord> chunks_;
    std::uint8_t epoch_ = 1;  // a chunk's composite is valid iff its epoch equals this
    std::optional<CompositeTablesKey> composites_key_;
    std::uint64_t samples_ = 0;
    double value_min_ = 0, value_to_q_ = 0, q_to_value_ = 0, q_max_ = 0;
    double shade_to_q_ = 0, q_to_shade_ = 0;
    float decode_min_ = 0, decode_step_ = 0;
};

}  // namespace vs
