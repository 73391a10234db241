// The paper's sample cache: per ray its geometry, per sample the quantised value and normal code.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "core/cache/cache_keys.h"
#include "core/cache/chunk_pool.h"
#include "core/cache/ray_prefix_table.h"
#include "core/util/huge_page_array.h"
#include "core/view/ray_geometry.h"

namespace vs {

// One cached sample: quantised value and 16-bit normal code (core/march/normal_code.h) side by
// side, so a chunk of 32 is two 64-byte lines (16-bit values) or 96 bytes (8-bit), read
// together where the re-composite jumps into a ray. The code, not the shade, is stored, so the
// samples do not depend on the lighting: a composite shades them through the frame's table.
struct CachedSample16 {
    std::uint16_t value;
    std::uint16_t code;
};
#pragma pack(push, 1)
struct CachedSample8 {
    std::uint8_t value;
    std::uint16_t code;
};
#pragma pack(pop)
static_assert(sizeof(CachedSample8) == 3, "8-bit samples take three bytes");
static_assert(sizeof(CachedSample16) == 4, "16-bit samples take four bytes");

// The labels of one chunk's samples (their LabelMix: two labels and the first's share), 2 bytes
// a sample: in a cache drawn with a label map, each slot holds them after the chunk's samples
// (core/README.md, Labels). The labels of a chunk come from a palette of four; a sample keeps
// its two labels' places in it and its share. A chunk whose samples meet more labels keeps
// `too_many`, and its mixes are found again from the map when it is composited.
struct ChunkLabels {
    static constexpr int kSamples = 32;  // SampleCache::kChunk
    static constexpr int kPalette = 4;
    std::uint16_t palette[kPalette];
    std::uint8_t places[kSamples / 2];  // per sample 4 bits: first's place (low 2), second's (high 2)
    std::uint8_t share[kSamples];
    std::uint8_t too_many;
    std::uint8_t used;       // palette entries used: 1 when every sample lies inside palette[0]
    std::uint8_t unused[6];  // to 2 bytes a sample
    bool single() const { return !too_many && used == 1; }
};

// What the cache keeps per chunk of kChunk samples of one ray, in the ray's directory (one
// sequential stream per ray): the quantised value range, for the transparency test, and the
// pool slot of its samples. A chunk no walk needed (its range classified transparent) has no
// slot; its range is then the conservative one of the skip grid's blocks its samples fall in,
// apron included, or, where a walk sampled it and found every sample transparent, its samples'
// own quantised range; either way the transparency test holds for it under any later maps.
struct ChunkEntry {
    std::uint32_t slot;  // ChunkPool::kNone: not sampled
    std::uint16_t min, max;
    bool sampled() const { return slot != ChunkPool::kNone; }
};

// The lazy sample cache. Per ray: its geometry, where its directory starts, and how many of
// its chunks have an entry yet (`known`): a ray's walk stops where the composite became
// opaque, and the chunks behind have no entry until a later walk reaches them. A chunk gets
// an entry when a walk first reaches it (value range only), and samples when a walk finds it
// visible (plain, only if one of them is: else its exact range alone); either is written whole before it is published (the slot before the entry, the
// entry before `known`), and only the thread rendering the ray's pixel touches it, so a
// cancelled render leaves every ray consistent.
class SampleCache {
public:
    // What the cache was filled for, valid while `complete`: any difference means it cannot be reused.
    SampleKey key;
    int width = 0, height = 0;
    int value_bits = 16;
    int stride = 1;           // 1: every pixel cached; 4: only the progressive base level
    bool complete = false;    // false while filling or after a cancelled fill

    SampleCache() = default;
    SampleCache(const SampleCache&) = delete;
    SampleCache& operator=(const SampleCache&) = delete;
    // Forgets everything; the pool keeps its blocks for the next fill.
    void clear();
    // Gives back the pool's blocks that hold no stored chunk (ChunkPool::trim); not concurrently
    // with a walk.
    void trim() { pool_.trim(); }

    // The cache's worst-case size for the given ray geometries (only pixels on the `stride`
    // grid): every chunk of every ray sampled. The budget is held against this, so that no
    // later edit can make the cache outgrow it. Nothing is allocated.
    // `labelled`: the samples carry labels (ChunkLabels beside each chunk's samples).
    static std::size_t bytes_needed(const std::vector<RayGeometry>& rays, int width, int stride,
                                    int value_bits, bool labelled = false);
    // An empty cache for these rays: directories sized, no chunk known, no sample taken.
    void allocate(const std::vector<RayGeometry>& rays, int width, int height, int stride,
                  int value_bits, ValueRange range, bool labelled = false);
    // Whether each chunk's samples carry their labels.
    bool labelled() const { return labelled_; }

    bool has_pixel(int x, int y) const { return x % stride == 0 && y % stride == 0; }
    // The index of pixel (x, y)'s ray (it must be on the grid).
    std::size_t ray_index(int x, int y) const {
        return std::size_t(y / stride) * std::size_t((width + stride - 1) / stride) + x / stride;
    }
    const RayGeometry& geometry(int x, int y) const { return rays_[ray_index(x, y)]; }
    const RayGeometry& geometry(std::size_t ray) const { return rays_[ray]; }

    // 32 samples (16 voxels at the usual half step): against 16, fills are 15% and
    // re-composites 10% faster (per-chunk overhead, half the records) and overlays as fast
    // (Marschner-Lobb 256^3 and the CT head at 512^2); 64 makes re-composites and overlays
    // slower (coarser transparency tests and seed spans).
    static constexpr std::uint64_t kChunk = 32;
    static_assert(ChunkLabels::kSamples == int(kChunk), "a chunk's labels are as many as its samples");

    // The ray's chunks with an entry, and entry c (c < known(ray)).
    std::uint32_t known(std::size_t ray) const { return known_[ray]; }
    const ChunkEntry& entry(std::size_t ray, std::uint32_t c) const { return directory_[std::size_t(first_[ray]) + c]; }
    // Records chunk `known(ray)` as not sampled, with the conservative value range [lo, hi].
    void add_unsampled(std::size_t ray, float lo, float hi) {
        const std::uint16_t q_lo = quantise_floor(lo), q_hi = quantise_ceil(hi);
        directory_[std::size_t(first_[ray]) + known_[ray]] = ChunkEntry{ChunkPool::kNone, q_lo, q_hi};
        ++known_[ray];
    }

    // Records chunk `known(ray)` as not sampled, with the widest range: for a chunk the walk is
    // about to sample, whose entry store_chunk or keep_range_only then writes in full.
    void add_to_sample(std::size_t ray) {
        directory_[std::size_t(first_[ray]) + known_[ray]] =
            ChunkEntry{ChunkPool::kNone, 0, std::uint16_t(q_max_)};
        ++known_[ray];
    }

    // One chunk's samples quantised as the cache stores them, with their range.
    struct QuantisedChunk {
        alignas(64) std::uint16_t value[kChunk];
        alignas(64) std::uint16_t code[kChunk];
        std::uint16_t min, max;
        int n;
        ChunkLabels labels;  // written by the walk only when the cache is labelled()
    };
    // Quantises the values of the n samples (n <= kChunk: all the ray has there) of one chunk
    // and keeps their normal codes. Plain loops over the lanes, which vectorise.
    void quantise_chunk(const float* __restrict value, const std::uint16_t* __restrict code, int n,
                        QuantisedChunk& out) const {
        const double lo = value_min_, to_q = value_to_q_, top = q_max_;
        for (int j = 0; j < n; ++j) {
            double qd = (double(value[j]) - lo) * to_q;
            qd = qd > 0.0 ? qd : 0.0;  // NaN-safe: NaN becomes 0
            qd = qd < top ? qd : top;
            out.value[j] = std::uint16_t(qd + 0.5);
            out.code[j] = code[j];
        }
        std::uint16_t q_lo = 0xFFFF, q_hi = 0;
        for (int j = 0; j < n; ++j) {
            q_lo = out.value[j] < q_lo ? out.value[j] : q_lo;
            q_hi = out.value[j] > q_hi ? out.value[j] : q_hi;
        }
        out.min = q_lo;
        out.max = q_hi;
        out.n = n;
    }
    // Stores chunk c's (< known(ray)) quantised samples in a new slot and then points the
    // chunk's entry at it, with the samples' value range and no composite yet.
    void store_chunk(std::size_t ray, std::uint32_t c, const QuantisedChunk& q) {
        const std::uint32_t slot = pool_.take();
        if (value_bits == 8) {
            CachedSample8* out = pool_.samples<CachedSample8>(slot);
            for (int j = 0; j < q.n; ++j) out[j] = {std::uint8_t(q.value[j]), q.code[j]};
        } else {
            CachedSample16* out = pool_.samples<CachedSample16>(slot);
            for (int j = 0; j < q.n; ++j) out[j] = {q.value[j], q.code[j]};
        }
        if (labelled_) *chunk_labels_at(slot) = q.labels;
        directory_[std::size_t(first_[ray]) + c] = ChunkEntry{slot, q.min, q.max};
    }
    // Records chunk c (< known(ray)) as not sampled with its samples' exact range: sampling
    // is deterministic, so a walk that later samples it stores samples of this very range.
    void keep_range_only(std::size_t ray, std::uint32_t c, const QuantisedChunk& q) {
        directory_[std::size_t(first_[ray]) + c] = ChunkEntry{ChunkPool::kNone, q.min, q.max};
    }
    // The samples of a sampled chunk, of the cache's value width.
    template <class Sample>
    const Sample* chunk_samples(const ChunkEntry& e) const { return pool_.samples<Sample>(e.slot); }
    // The labels of a sampled chunk's samples (the cache must be labelled()).
    const ChunkLabels& chunk_labels(const ChunkEntry& e) const {
        return *const_cast<SampleCache*>(this)->chunk_labels_at(e.slot);
    }

    // Chunk composites are valid for one set of composite tables (their key; none after a
    // fill); a new key or a new fill forgets them all in O(1) by moving to the next epoch.
    const std::optional<CompositeTablesKey>& composites_key() const { return composites_key_; }
    void invalidate_chunk_composites(const CompositeTablesKey& tables_key);
    // The chunk's composite stored under the current tables, or null (at once where none is:
    // has_chunk_composites).
    const ChunkComposite* chunk_composite(const ChunkEntry& e) const {
        return has_chunk_composites() ? pool_.composite(e.slot, epoch_) : nullptr;
    }
    void set_chunk_composite(const ChunkEntry& e, const ChunkComposite& cc) {
        pool_.set_composite(e.slot, cc, epoch_);
        if (!composites_stored_.load(std::memory_order_relaxed))
            composites_stored_.store(true, std::memory_order_relaxed);
    }
    // Whether any chunk composite was stored in this epoch. Once overlays have stored some,
    // nearly every block of them exists, and looking one up reads its epoch byte: a cache miss
    // for every chunk a re-composite under new maps walks, for a composite it cannot use. So
    // chunk_composite and prefetch_chunk look only where this says there may be one (a walk
    // that finds it false while others store builds the composite from its samples: the same
    // bits).
    bool has_chunk_composites() const { return composites_stored_.load(std::memory_order_relaxed); }
    // Ray prefixes are kept only where overlays can use them (the matte on): a table for one
    // per ray, made before a walk (not concurrently with one) and forgotten by the next fill;
    // its memory is taken by the rays that keep one (RayPrefixTable).
    void keep_ray_prefixes() {
        if (prefixes_.rays() != rays_.size()) prefixes_.reset(rays_.size());
    }
    bool keeps_ray_prefixes() const { return prefixes_.rays() != 0; }
    // The ray's kept prefix, if one is valid for the current composite tables (else null;
    // keeps_ray_prefixes() must hold). The walks keep one only in front of their seed span,
    // where no seed reaches, so it holds for any later seeds whose span starts at or behind
    // its chunk.
    const RayPrefix* ray_prefix(std::size_t ray) const {
        const RayPrefix* p = prefixes_.find(ray);
        return p && p->chunk > 0 && p->epoch == epoch_ ? p : nullptr;
    }
    void set_ray_prefix(std::size_t ray, RayPrefix p) {
        p.epoch = epoch_;
        prefixes_.store(ray, p);
    }
    // Starts fetching the ray's directory, so that its misses overlap.
    void prefetch_directory(std::size_t ray) const;
    // Starts fetching what a walk of the ray reads first: the first `chunks` sampled chunks
    // from its kept prefix's chunk on (or from the first chunk). Reads its directory and
    // prefix, so only the thread that walks the ray may call it.
    void prefetch_ray_start(std::size_t ray, int chunks) const;
    // Starts fetching a sampled chunk's samples, and its composite where one may be stored.
    void prefetch_chunk(const ChunkEntry& e) const;

    // As one FMA where there is one, which kernels that dequantise eight at once repeat
    // (decode_min, decode_step) to the bit.
    float decode(std::uint16_t q) const {
#if defined(__FMA__)
        return std::fma(float(q), decode_step_, decode_min_);
#else
        return decode_min_ + float(q) * decode_step_;
#endif
    }
    float decode_min() const { return decode_min_; }
    float decode_step() const { return decode_step_; }

    // What the cache holds now: directories, rays and the pool's blocks.
    std::size_t bytes() const;
    // Samples stored so far, and the samples of every chunk of every ray.
    std::uint64_t samples_stored() const { return pool_.slots_taken() * kChunk; }
    std::uint64_t sample_capacity() const { return std::uint64_t(directory_.size()) * kChunk; }

private:
    // The labels sit after the slot's samples (alignment 2 suffices: they are 16- and 8-bit).
    ChunkLabels* chunk_labels_at(std::uint32_t slot) {
        char* samples = reinterpret_cast<char*>(pool_.samples<std::uint8_t>(slot));
        return reinterpret_cast<ChunkLabels*>(samples + kChunk * std::size_t(value_bits == 8 ? sizeof(CachedSample8)
                                                                                           : sizeof(CachedSample16)));
    }
    std::uint16_t quantise_floor(float v) const {
        const double q = std::floor((double(v) - value_min_) * value_to_q_);
        return std::uint16_t(q > 0.0 ? (q < q_max_ ? q : q_max_) : 0.0);
    }
    std::uint16_t quantise_ceil(float v) const {
        const double q = std::ceil((double(v) - value_min_) * value_to_q_);
        return std::uint16_t(q > 0.0 ? (q < q_max_ ? q : q_max_) : 0.0);
    }
    std::vector<RayGeometry> rays_;
    std::vector<std::uint32_t> first_;   // each ray's first directory entry (fewer than 2^32: see allocate)
    std::vector<std::uint32_t> known_;   // each ray's chunks with an entry
    RayPrefixTable prefixes_;            // each ray's kept prefix
    HugePageArray<ChunkEntry> directory_;
    ChunkPool pool_;
    bool labelled_ = false;
    std::uint8_t epoch_ = 1;  // a chunk's composite is valid iff its epoch equals this
    std::atomic<bool> composites_stored_{false};  // has_chunk_composites
    std::optional<CompositeTablesKey> composites_key_;
    double value_min_ = 0, value_to_q_ = 0, q_to_value_ = 0, q_max_ = 0;
    float decode_min_ = 0, decode_step_ = 0;
};

}  // namespace vs
