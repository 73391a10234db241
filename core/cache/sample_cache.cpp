// Sizing, allocation and quantisation scales of the sample cache.
#include "sample_cache.h"

#include <algorithm>

namespace vs {

namespace {
std::uint64_t padded(std::uint64_t n) { return (n + SampleCache::kChunk - 1) / SampleCache::kChunk * SampleCache::kChunk; }
std::uint64_t cached_samples(const std::vector<RayGeometry>& rays, int width, int stride) {
    std::uint64_t n = 0;
    const std::size_t per_row = std::size_t(width);
    for (std::size_t p = 0; p < rays.size(); ++p) {
        const int x = int(p % per_row), y = int(p / per_row);
        if (x % stride == 0 && y % stride == 0) n += padded(rays[p].n);
    }
    return n;
}
// Value, shade, and the chunk's min/max, composite and epoch spread over its samples.
double bytes_per_sample(int value_bits) {
    return double(value_bits == 8 ? sizeof(CachedSample8) : sizeof(CachedSample16)) +
           double(sizeof(ChunkRecord)) / SampleCache::kChunk;
}
}  // namespace

std::size_t SampleCache::bytes_needed(const std::vector<RayGeometry>& rays, int width, int stride,
                                      int value_bits) {
    const std::size_t pixels = rays.size() / std::size_t(stride * stride) + 1;
    return std::size_t(double(cached_samples(rays, width, stride)) * bytes_per_sample(value_bits)) +
           pixels * (sizeof(RayGeometry) + sizeof(std::uint64_t));
}

void SampleCache::allocate(const std::vector<RayGeometry>& rays, int w, int h, int s, int bits,
                           ValueRange range, double max_shade) {
    width = w;
    height = h;
    stride = s;
    value_bits = bits;
    complete = false;
    const int cols = (w + s - 1) / s, rows = (h + s - 1) / s;
    rays_.assign(std::size_t(cols) * rows, RayGeometry{});
    offsets_.assign(rays_.size(), 0);
    std::uint64_t total = 0;
    for (int y = 0; y < h; y += s) {
        for (int x = 0; x < w; x += s) {
            const std::size_t p = pixel(x, y);
            rays_[p] = rays[std::size_t(y) * w + x];
            offsets_[p] = total;
            total += padded(rays_[p].n);
        }
    }
    samples_ = total;
    samples8_.reset(bits == 8 ? total : 0);
    samples16_.reset(bits == 8 ? 0 : total);
    chunks_.reset(total / kChunk);  // written by store_chunk
    epoch_ = 1;
    composites_key_.reset();
    q_max_ = bits == 8 ? 255.0 : 65535.0;
    value_min_ = range.min;
    // A constant volume has no span: every value quantises to 0 and decodes to the minimum.
    value_to_q_ = range.span() > 0 ? q_max_ / double(range.span()) : 0.0;
    q_to_value_ = double(range.span()) / q_max_;
    shade_to_q_ = max_shade > 0 ? 65535.0 / max_shade : 0.0;
    q_to_shade_ = max_shade / 65535.0;
    decode_min_ = float(value_min_);
    decode_step_ = float(q_to_value_);
}

void SampleCache::invalidate_chunk_composites(const CompositeTablesKey& tables_key) {
    composites_key_ = tables_key;
    if (++epoch_ == 0) {  // wrapped: old epochs would come back to life
        for (std::size_t c = 0; c < chunks_.size(); ++c) chunks_[c].epoch = 0;
        epoch_ = 1;
    }
}

void SampleCache::prefetch(std::uint64_t offset, std::uint32_t lo, std::uint32_t hi, std::uint32_t n) const {
    constexpr std::uint64_t kLine = 64;
    const std::uint64_t size = value_bits == 8 ? sizeof(CachedSample8) : sizeof(CachedSample16);
    const char* s = value_bits == 8 ? reinterpret_cast<const char*>(samples8_.data() + offset)
                                    : reinterpret_cast<const char*>(samples16_.data() + offset);
    for (std::uint64_t b = lo * size; b < hi * size; b += kLine) __builtin_prefetch(s + b);
    const char* c = reinterpret_cast<const char*>(chunks_.data() + offset / kChunk);
    const std::uint64_t chunk_bytes = (n + kChunk - 1) / kChunk * sizeof(ChunkRecord);
    for (std::uint64_t b = 0; b < chunk_bytes; b += kLine) __builtin_prefetch(c + b);
}

std::size_t SampleCache::bytes() const {
    return samples8_.size() * sizeof(CachedSample8) + samples16_.size() * sizeof(CachedSample16) +
           chunks_.size() * sizeof(ChunkRecord) +
           rays_.size() * (sizeof(RayGeometry) + sizeof(std::uint64_t));
}

}  // namespace vs
