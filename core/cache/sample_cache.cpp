// Sizing, allocation and quantisation scales of the sample cache, and its directory prefetch.
#include "sample_cache.h"

#include <algorithm>
#include <stdexcept>

namespace vs {

namespace {
std::uint64_t chunks_of(std::uint32_t n) { return (n + SampleCache::kChunk - 1) / SampleCache::kChunk; }
std::uint64_t cached_chunks(const std::vector<RayGeometry>& rays, int width, int stride) {
    std::uint64_t n = 0;
    const std::size_t per_row = std::size_t(width);
    for (std::size_t p = 0; p < rays.size(); ++p) {
        const int x = int(p % per_row), y = int(p / per_row);
        if (x % stride == 0 && y % stride == 0) n += chunks_of(rays[p].n);
    }
    return n;
}
// A sample's record in a slot: the sample, and its labels' share of ChunkLabels when labelled.
std::size_t sample_bytes(int value_bits, bool labelled) {
    static_assert(sizeof(ChunkLabels) % SampleCache::kChunk == 0, "labels take whole bytes per sample");
    return (value_bits == 8 ? sizeof(CachedSample8) : sizeof(CachedSample16)) +
           (labelled ? sizeof(ChunkLabels) / SampleCache::kChunk : 0);
}
constexpr std::size_t kPerRay = sizeof(RayGeometry) + 2 * sizeof(std::uint32_t);
}  // namespace

std::size_t SampleCache::bytes_needed(const std::vector<RayGeometry>& rays, int width, int stride,
                                      int value_bits, bool labelled) {
    const std::size_t pixels = rays.size() / std::size_t(stride * stride) + 1;
    const std::uint64_t chunks = cached_chunks(rays, width, stride);
    return std::size_t(chunks) * sizeof(ChunkEntry) + ChunkPool::bytes_for(chunks, sample_bytes(value_bits, labelled), kChunk) +
           pixels * kPerRay + RayPrefixTable::bytes_at_most(pixels);  // a prefix for every ray at worst
}

void SampleCache::clear() {
    key = {};
    complete = false;
    width = height = 0;
    rays_.clear();
    first_.clear();
    known_.clear();
    prefixes_.reset(0);
    directory_.reset(0);
    pool_.release();
    composites_key_.reset();
    composites_stored_.store(false, std::memory_order_relaxed);
}

void SampleCache::allocate(const std::vector<RayGeometry>& rays, int w, int h, int s, int bits,
                           ValueRange range, bool labelled) {
    width = w;
    height = h;
    stride = s;
    value_bits = bits;
    labelled_ = labelled;
    complete = false;
    const int cols = (w + s - 1) / s, rows = (h + s - 1) / s;
    rays_.assign(std::size_t(cols) * rows, RayGeometry{});
    first_.assign(rays_.size(), 0);
    known_.assign(rays_.size(), 0);
    prefixes_.reset(0);
    std::uint64_t total = 0;
    for (int y = 0; y < h; y += s) {
        for (int x = 0; x < w; x += s) {
            const std::size_t p = ray_index(x, y);
            rays_[p] = rays[std::size_t(y) * w + x];
            first_[p] = std::uint32_t(total);
            total += chunks_of(rays_[p].n);
            // The pool's slot indices are 32-bit too: it refuses such a cache as well.
            if (total >= ChunkPool::kNone) throw std::length_error("sample cache: more chunks than a 32-bit index holds");
        }
    }
    directory_.reset(total);  // entries are written as walks reach them
    pool_.reset(total, sample_bytes(bits, labelled), kChunk);
    epoch_ = 1;
    composites_key_.reset();
    composites_stored_.store(false, std::memory_order_relaxed);
    q_max_ = bits == 8 ? 255.0 : 65535.0;
    value_min_ = range.min;
    // A constant volume has no span: every value quantises to 0 and decodes to the minimum.
    value_to_q_ = range.span() > 0 ? q_max_ / double(range.span()) : 0.0;
    q_to_value_ = double(range.span()) / q_max_;
    decode_min_ = float(value_min_);
    decode_step_ = float(q_to_value_);
}

void SampleCache::invalidate_chunk_composites(const CompositeTablesKey& tables_key) {
    composites_key_ = tables_key;
    composites_stored_.store(false, std::memory_order_relaxed);
    if (++epoch_ == 0) {  // wrapped: old epochs would come back to life
        pool_.for_each_epoch([](std::uint8_t& e) { e = 0; });
        prefixes_.for_each([](RayPrefix& p) { p.epoch = 0; });
        epoch_ = 1;
    }
}

void SampleCache::prefetch_directory(std::size_t ray) const {
    constexpr std::uint64_t kLine = 64;
    const char* d = reinterpret_cast<const char*>(directory_.data() + std::size_t(first_[ray]));
    const std::uint64_t bytes = chunks_of(rays_[ray].n) * sizeof(ChunkEntry);
    for (std::uint64_t b = 0; b < bytes; b += kLine) __builtin_prefetch(d + b);
}

void SampleCache::prefetch_ray_start(std::size_t ray, int chunks) const {
    std::uint32_t c = 0;
    if (keeps_ray_prefixes())
        if (const RayPrefix* p = ray_prefix(ray)) c = p->chunk;
    const ChunkEntry* d = directory_.data() + std::size_t(first_[ray]);
    for (const std::uint32_t n = known_[ray]; c < n && chunks > 0; ++c)
        if (d[c].sampled()) prefetch_chunk(d[c]), --chunks;
}

void SampleCache::prefetch_chunk(const ChunkEntry& e) const {
    constexpr std::size_t kLine = 64;
    if (has_chunk_composites()) pool_.prefetch_composite(e.slot);
    const char* s = value_bits == 8 ? reinterpret_cast<const char*>(pool_.samples<CachedSample8>(e.slot))
                                    : reinterpret_cast<const char*>(pool_.samples<CachedSample16>(e.slot));
    for (std::size_t b = 0; b < kChunk * sample_bytes(value_bits, labelled_); b += kLine) __builtin_prefetch(s + b);
}

std::size_t SampleCache::bytes() const {
    return directory_.size() * sizeof(ChunkEntry) + pool_.bytes() + rays_.size() * kPerRay +
           prefixes_.bytes();
}

}  // namespace vs
