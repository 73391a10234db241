// The walk of one cached ray: its steps (enter a chunk, sample it, keep its range, composite it) as one type.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>

#include "core/cache/sample_cache.h"
#include "core/march/chunk_lanes.h"
#include "core/march/chunk_range.h"
#include "core/march/chunk_visibility.h"
#include "core/march/ray_march.h"
#include "core/march/ray_sampler.h"
#include "core/march/seed_span_chunk.h"
#include "core/render/frame.h"

namespace vs {

// A chunk whose whole value range classifies transparent adds nothing, whatever the matte
// (gamma multiplies a zero opacity); for a chunk not sampled the range is the conservative one.
// Pre-integrated, its first segment starts at the value before it, which lies in
// [front_lo, front_hi], so the range tested includes that.
// Where the chunk reaches a seed's own maps (`seed_maps`), the test is theirs and the global
// map's together (SeedMaps::coverage): a chunk the global maps hide is sampled once a seed's map
// shows it.
inline bool transparent(const Frame& f, const ChunkEntry& chunk, float front_lo, float front_hi, bool seed_maps) {
    const SampleCache& cache = f.caches.samples;
    float lo = cache.decode(chunk.min), hi = cache.decode(chunk.max);
    if (f.tables->preintegrated) lo = std::min(lo, front_lo), hi = std::max(hi, front_hi);
    return f.tables->transparent_between(visibility_table(*f.setup, seed_maps), lo, hi);
}

#if defined(__AVX2__) && defined(__FMA__)
// interior_chunk_composite out of the walk, for the chunks the walk's inlined kernel does not
// serve: shaded with the depth cue, or with their rows changed (UniformLabelRows, a chunk inside
// one label shown in its colour). Inlined beside the uncued kernel, the cued one made the walk's
// re-composites 3-5% slower.
template <class RowChange = TableRowsAsTheyAre>
[[gnu::noinline]] ChunkComposite interior_chunk_apart(const Frame& f, const RaySampler& sampler,
                                                      const CachedSample16* samples, int k0,
                                                      const RowChange& change = {}) {
    const lanes::EntryShades shades = lanes::EntryShades::of_ray(*f.setup->shade_table, sampler.depth());
    const SampleCache& cache = f.caches.samples;
    return f.depth_cued ? interior_chunk_composite<true>(cache, samples, *f.tables, shades, sampler.state(), k0, change)
                        : interior_chunk_composite<false>(cache, samples, *f.tables, shades, sampler.state(), k0, change);
}
#endif

// Whether a plain chunk of n samples composites in one pass, its labels needing no mixes: the
// frame allows it and the chunk is whole, of 16-bit samples.
template <class Sample>
[[gnu::always_inline]] inline bool plain_in_one_pass(const Frame& f, int n) {
    if constexpr (!std::is_same_v<Sample, CachedSample16>) return false;
    return f.interior_in_one_pass && n == int(SampleCache::kChunk);
}

// The B = 0 composite of the sampled plain chunk `e` of n samples: the stored one, or built
// from its samples through the interior table (the identity where `clear()` says it is
// transparent, which applies exactly as a no-op: c + 0 t, t x 1), in one pass where the frame
// allows (Frame::interior_in_one_pass) and the chunk is whole and its samples' labels need no
// mixes (`labels` null; a non-zero `uniform_label`, only given where the one pass is taken:
// the one label it lies in, shown whole in its colour). With `reuse` a
// stored one is used, and with `keep` a built one is stored, so that later walks neither read
// its samples nor test its range again. The chunk holds samples [k0, k0 + n) of `sampler`'s
// ray. `front(shade)` gives the value and shade before the chunk (pre-integrated), asked only
// when the samples are read. Counts the samples it reads into `visited`. Inlined by force, as
// are the walk's other steps: GCC's size limits otherwise leave it, and then
// RaySampler::positions and SampleCache::store_chunk, out of line in the fill's copy of the
// walk (a reveal then measured 12% more CPU time).
template <class Sample, class Clear, class Front>
[[gnu::always_inline]] inline ChunkComposite plain_chunk(Frame& f, const RaySampler& sampler, const ChunkEntry& e,
                                                         int k0, int n, bool reuse, bool keep, const Clear& clear,
                                                         const Front& front, ChunkLanes& lanes,
                                                         std::uint64_t& visited, const LabelMixes* labels,
                                                         std::uint16_t uniform_label) {
    SampleCache& cache = f.caches.samples;
    if (reuse)
        if (const ChunkComposite* stored = cache.chunk_composite(e)) return *stored;
    ChunkComposite cc{glm::vec3(0.0f), 1.0f};
    if (!clear()) {
        bool one_pass = false;
#if defined(__AVX2__) && defined(__FMA__)
        if constexpr (std::is_same_v<Sample, CachedSample16>) {
            one_pass = plain_in_one_pass<Sample>(f, n) && !labels;
            if (one_pass) {
                const Sample* samples = cache.chunk_samples<Sample>(e);
                const lanes::EntryShades entries{f.shade_entries};
                cc = uniform_label ? interior_chunk_apart(f, sampler, samples, k0,
                                                          UniformLabelRows::of(f.setup->labels->look, uniform_label))
                     : f.depth_cued
                         ? interior_chunk_apart(f, sampler, samples, k0)
                         : interior_chunk_composite<false>(cache, samples, *f.tables, entries, sampler.state(), k0);
            }
        }
#endif
        if (!one_pass) {
            float prev = 0.0f, prev_shade = 0.0f;
            if (f.tables->preintegrated) prev = front(prev_shade);
            plain_lanes(cache, sampler, cache.chunk_samples<Sample>(e), k0, n, *f.tables, prev, prev_shade, lanes,
                        f.setup.get(), labels);
            cc = lanes.composite();
        }
        visited += std::uint64_t(n);
    }
    if (keep) cache.set_chunk_composite(e, cc);
    return cc;
}

// What a cached ray's walk hands to the sampler and the lane kernels. Their addresses go into
// calls that are not inlined, so they live in an object of their own, apart from the walk's
// running composite (CachedWalk), which then stays in registers instead of being stored and
// reloaded around every chunk.
struct CachedRay {
    CachedRay(Frame& frame, const Ray& ray, std::size_t index)
        : f(frame), cache(frame.caches.samples), tables(*frame.tables), r(index), g(cache.geometry(index)),
          st(begin_ray<float>(*frame.setup, ray, g)), sampler(*frame.setup, frame.grad, ray, st) {}
    Frame& f;
    SampleCache& cache;
    const CompositeTables& tables;
    const std::size_t r;
    const RayGeometry& g;
    RayState<float> st;
    const RaySampler sampler;
    ChunkLanes lanes;
    SampleCache::QuantisedChunk taken;  // a chunk's samples, sampled and quantised by the walk
};

// The walk of one cached ray, chunk by chunk (see chunk_lanes.h), front to back until the
// composite is opaque. The cache is lazy (core/README.md, Sample cache): a chunk the ray
// reaches for the first time gets its entry with a conservative value range (enter), and a
// chunk not sampled yet is sampled, stored and kept the first time a walk finds its range
// visible (sample; plain, a chunk whose samples then all classify transparent keeps only their
// range, keep_range). So a fill is this walk on an empty ray, and a re-composite or overlay
// samples exactly what the new maps, matte, seeds or cut newly reach: chunks of a range made
// visible, and tails behind what used to be opaque; the test is the walk itself, so nothing
// that scales opacity needs predicting. Every cached path composites with one rule
// (composite), and a chunk's samples do not depend on when they were taken, so an overlay
// pixel equals the full re-composite's exactly.
template <class Sample>
class CachedWalk {
public:
    static constexpr std::uint32_t kChunk = SampleCache::kChunk;
    static_assert(int(kChunk) <= RaySampler::kLanes, "a chunk is sampled in one call");

    explicit CachedWalk(CachedRay& ray)
        : ray_(ray), ert_(ray.f.composite_ert()), last_(int(ray.g.n) - 1), reuse_(ray.f.scene.render.overlay),
          keep_(reuse_ && ray.f.overlay_pass), acc_{ray.st.colour, ray.st.trans} {}

    // The pixel: every chunk's steps in order, then the ray's finish.
    [[gnu::always_inline]] glm::vec4 run() {
        SampleCache& cache = ray_.cache;
        cache.prefetch_directory(ray_.r);
        const std::uint32_t start = resume();
        for (std::uint32_t c = start, c0 = start * kChunk; c0 < ray_.g.n && acc_.trans >= ert_; ++c, c0 += kChunk) {
            if (prefixes_ && c == keep_at_ && c > start) keep_prefix(c);
            if (const std::uint32_t v = next_visible(c); v != c) {
                // Chunks [c, v) add nothing: the loop goes on from v.
                c = v - 1, c0 = c * kChunk;
                continue;
            }
            Chunk k;
            k.c = c;
            k.c0 = c0;
            k.end = std::min<std::uint32_t>(c0 + kChunk, ray_.g.n);
            k.n = int(k.end - c0);
            enter(k);
            if (!cache.entry(ray_.r, c).sampled()) {
                if (!k.to_sample && transparent(ray_.f, cache.entry(ray_.r, c), front_lo_, front_hi_, seed_maps(k))) {
                    next_front(k);
                    continue;
                }
                sample(k);
                if (keep_range(k)) continue;
                cache.store_chunk(ray_.r, c, ray_.taken);
            }
            composite(k);
            next_front(k);
        }
        return finish();
    }

private:
    // One chunk of the walk: samples [c0, end) of the ray, chunk c, and their sample positions
    // (found once for a chunk met for the first time, else only when it is sampled).
    struct Chunk {
        std::uint32_t c = 0, c0 = 0, end = 0;
        int n = 0;
        bool first_visit = false;
        // Met for the first time and known visible before its range was found (enter).
        bool to_sample = false;
        // Sampled by this step with its samples' range found visible (keep_range): the
        // composite need not test that range again.
        bool visible = false;
        alignas(64) float qx[kChunk], qy[kChunk], qz[kChunk], d[kChunk];
    };

    // The chunks in front of the seed span do not depend on the seeds: with composites kept,
    // the walk starts from the ray's kept prefix where that lies in front of this span (and
    // this walk would have reached it: the transmittance only falls), and keeps its own
    // prefix kPrefixMargin chunks in front of the span, so that a seed moved a little toward
    // the eye still finds it. The prefix is this same walk's composite up to there, so the
    // pixel is the same bits. Returns the chunk the walk starts at.
    [[gnu::always_inline]] std::uint32_t resume() {
        const RayState<float>& st = ray_.st;
        span_chunk_ = st.seed_hi > st.seed_lo ? std::uint32_t(st.seed_lo) / kChunk : kNoSpan;
        keep_at_ = span_chunk_ == kNoSpan || span_chunk_ <= kPrefixMargin ? 0 : span_chunk_ - kPrefixMargin;
        prefixes_ = reuse_ && ray_.cache.keeps_ray_prefixes();
        if (prefixes_)
            if (const RayPrefix* p = ray_.cache.ray_prefix(ray_.r); p && p->chunk <= span_chunk_ && p->acc.trans >= ert_) {
                acc_ = p->acc;
                front_lo_ = p->front_lo, front_hi_ = p->front_hi, front_shade_ = p->front_shade;
                front_known_ = p->front_known;
                return p->chunk;
            }
        return 0;
    }

    // The chunk at or after c the walk steps into next: c, or past chunks with an entry whose
    // range the frame's maps classify transparent (ChunkVisibility), which add nothing. Never
    // past the chunk where the walk keeps its prefix. Only where `passes_` allows.
    [[gnu::always_inline]] std::uint32_t next_visible(std::uint32_t c) {
#if defined(__AVX2__) && defined(__FMA__)
        if (!passes_) return c;
        std::uint32_t v = c;
        while (true) {
            if (!visibility_.covers(v)) {
                if (v >= ray_.cache.known(ray_.r)) break;
                const RayState<float>& st = ray_.st;
                const bool maps = st.maps_hi > st.maps_lo;
                visibility_ = ChunkVisibility::of(
                    ray_.cache, ray_.r, v, kVisibilityWindow, ray_.f.setup->table,
                    maps ? std::uint32_t(std::max(st.maps_lo, 0)) / kChunk : 0,
                    maps ? (std::uint32_t(std::max(st.maps_hi, 0)) + kChunk - 1) / kChunk : 0);
            }
            v = visibility_.next(v);
            if (v < visibility_.end) break;
        }
        if (prefixes_ && keep_at_ > c && v > keep_at_) v = keep_at_;
        return v;
#else
        return c;
#endif
    }

    // Keeps the composite in front of chunk c as the ray's prefix.
    [[gnu::always_inline]] void keep_prefix(std::uint32_t c) {
        RayPrefix p;
        p.acc = acc_;
        p.front_lo = front_lo_, p.front_hi = front_hi_, p.front_shade = front_shade_;
        p.front_known = front_known_;
        p.chunk = c;
        ray_.cache.set_ray_prefix(ray_.r, p);
    }

    // Enters chunk k: met for the first time, its positions and conservative value range give
    // it an entry; else the next chunk's samples are prefetched. The first chunk's first
    // segment has no front: pre-integrated, it classifies as its own value alone.
    [[gnu::always_inline]] void enter(Chunk& k) {
        SampleCache& cache = ray_.cache;
        const std::size_t r = ray_.r;
        k.first_visit = k.c == cache.known(r);
        if (k.first_visit) {
            ray_.sampler.positions(int(k.c0), k.n, k.qx, k.qy, k.qz, k.d);
            k.to_sample = visible_by_its_ends(k);
            if (k.to_sample) {
                cache.add_to_sample(r);
            } else {
                float lo, hi;
                chunk_value_range(*ray_.f.ranges, k.qx, k.qy, k.qz, k.n, lo, hi);
                cache.add_unsampled(r, lo, hi);
            }
        } else {
            // The next chunk the walk steps into, not one it will pass over.
            const std::uint32_t next = visibility_.covers(k.c + 1) ? visibility_.next(k.c + 1) : k.c + 1;
            if (next < cache.known(r) && cache.entry(r, next).sampled()) cache.prefetch_chunk(cache.entry(r, next));
        }
        if (k.c == 0 && ray_.tables.preintegrated)
            front_lo_ = cache.decode(cache.entry(r, 0).min), front_hi_ = cache.decode(cache.entry(r, 0).max);
    }

    // Whether chunk k, met for the first time, is visible by the skip grid's flags for the
    // blocks of its first and last samples. Its conservative range holds both blocks' ranges,
    // so it is then visible too, under the global maps and any wider test (a seed's maps); it
    // will be sampled, which writes its entry, and its range need not be found (in a fill that
    // took a sixth of the time, spent mostly on the chunks that are sampled). Not
    // pre-integrated, where the range also decides the next chunk's first segment, and only
    // where the frame has a skip grid (fills).
    [[gnu::always_inline]] bool visible_by_its_ends(const Chunk& k) const {
        const SkipGrid* skip = ray_.f.skip.get();
        if (!skip || ray_.tables.preintegrated) return false;
        const BlockRanges& ranges = *ray_.f.ranges;
        const int last = k.n - 1;
        return !skip->transparent_block(ranges.index_of(k.qx[0], k.qy[0], k.qz[0])) ||
               !skip->transparent_block(ranges.index_of(k.qx[last], k.qy[last], k.qz[last]));
    }

    // Whether chunk k reaches where a seed's own maps apply (its transparency is then theirs too).
    [[gnu::always_inline]] bool seed_maps(const Chunk& k) const {
        return ray_.st.touches_seed_maps(int(k.c0), int(k.end));
    }

    // Samples n positions and quantises them into ray_.taken (values and normal codes: the
    // depth cue, like the rest of the shading, is applied when the samples are composited).
    [[gnu::always_inline]] void take(const float* qx, const float* qy, const float* qz, int n) {
        alignas(64) float value[kChunk];
        alignas(64) std::uint16_t code[kChunk];
        ray_.sampler.sample_codes(qx, qy, qz, n, value, code);
        ray_.cache.quantise_chunk(value, code, n, ray_.taken);
        if (labelled_) ray_.sampler.label_codes_at(qx, qy, qz, n, ray_.taken.labels);
        sampled_ += std::uint64_t(n);
    }

    // Samples chunk k, whose range was found visible.
    [[gnu::always_inline]] void sample(Chunk& k) {
        if (!k.first_visit) ray_.sampler.positions(int(k.c0), k.n, k.qx, k.qy, k.qz, k.d);
        take(k.qx, k.qy, k.qz, k.n);
    }

    // The conservative range let through a chunk whose samples all classify transparent
    // (mostly the skip grid's apron at surfaces): plain, it needs only its exact range, which is
    // kept (true: the chunk adds nothing), and a later walk that finds that visible samples it
    // again. Pre-integrated its samples are kept, as the next chunk's first segment starts at
    // its last one.
    [[gnu::always_inline]] bool keep_range(Chunk& k) {
        const SampleCache::QuantisedChunk& taken = ray_.taken;
        if (ray_.tables.preintegrated) return false;
        if (!transparent(ray_.f, ChunkEntry{ChunkPool::kNone, taken.min, taken.max}, front_lo_, front_hi_,
                         seed_maps(k))) {
            k.visible = true;
            return false;
        }
        ray_.cache.keep_range_only(ray_.r, k.c, taken);
        return true;
    }

    // The value and shade of chunk c's last sample.
    [[gnu::always_inline]] float last_sample(std::uint32_t c, float& shade) const {
        const SampleCache& cache = ray_.cache;
        const Sample last_one = cache.chunk_samples<Sample>(cache.entry(ray_.r, c))[kChunk - 1];
        // Copied out of the sample: in an 8-bit cache the code sits unaligned in a packed record.
        const std::uint16_t code = last_one.code;
        ray_.sampler.shade_codes(int(c * kChunk + kChunk - 1), &code, 1, &shade);
        return cache.decode(last_one.value);
    }

    // Pre-integrated, a chunk's first segment starts at the last sample of the chunk before:
    // known when that chunk is sampled, else its value range stands in for the transparency
    // test, and a chunk that is composited after one never sampled has that one sampled and
    // stored first (so the value before is always the cached one, whatever the walk). The value
    // and shade before chunk k (k.c > 0).
    [[gnu::always_inline]] float front(const Chunk& k, float& shade) {
        if (!front_known_) {
            SampleCache& cache = ray_.cache;
            if (!cache.entry(ray_.r, k.c - 1).sampled()) {
                alignas(64) float px[kChunk], py[kChunk], pz[kChunk], pd[kChunk];
                ray_.sampler.positions(int(k.c0 - kChunk), int(kChunk), px, py, pz, pd);
                take(px, py, pz, int(kChunk));
                cache.store_chunk(ray_.r, k.c - 1, ray_.taken);
            }
            front_lo_ = front_hi_ = last_sample(k.c - 1, front_shade_);
            front_known_ = true;
        }
        shade = front_shade_;
        return front_lo_;
    }

    // Ends chunk k's step: what the next chunk's segments start from.
    [[gnu::always_inline]] void next_front(const Chunk& k) {
        if (!ray_.tables.preintegrated) return;
        const ChunkEntry& e = ray_.cache.entry(ray_.r, k.c);
        front_known_ = e.sampled() && k.n == int(kChunk);
        if (front_known_) front_lo_ = front_hi_ = last_sample(k.c, front_shade_);
        else front_lo_ = ray_.cache.decode(e.min), front_hi_ = ray_.cache.decode(e.max);
    }

    // Composites the sampled chunk k. A chunk outside the ray's seed span and away from its cut
    // end segments has B = 0 and is applied as a unit from its ChunkComposite, built from the
    // interior table the first time and, by overlays, stored for the later ones (only overlays
    // store them, so their memory follows the seeds; any walk uses those still valid). Other
    // chunks go through the general per-sample matte and opacity correction. With overlays
    // off, no chunk composite is kept or reused: every pixel is composited from its samples
    // (the same arithmetic, so the same bits). Pre-integrated, chunks drawn with labels are plain
    // only where each sample lies inside one label shown whole or hidden
    // (labels_fit_interior_table); plain samples make entries of their own where not.
    [[gnu::always_inline]] void composite(const Chunk& k) {
        SampleCache& cache = ray_.cache;
        const ChunkEntry& e = cache.entry(ray_.r, k.c);
        const bool in_seed_span = ray_.st.touches_seeds(int(k.c0), int(k.end));
        const bool plain_here = k.c0 > 0 && int(k.end) <= last_ && !in_seed_span;
        LabelMixes mixes;
        const LabelMixes* labels = nullptr;
        std::uint16_t uniform_label = 0;
        if (labelled_) {
            const bool one_pass = plain_here && plain_in_one_pass<Sample>(ray_.f, k.n);
            const LabelsHere here = labels_here(e, k, in_seed_span, one_pass, mixes, uniform_label);
            if (here == LabelsHere::nothing) return;
            if (here == LabelsHere::mixes) labels = &mixes;
        }
        const bool plain = plain_here && (!labels || !ray_.tables.preintegrated ||
                                          labels_fit_interior_table(ray_.f.setup->labels->look, mixes, k.n));
        // The chunk stored just now has e's range, tested already (k.visible).
        auto clear = [&]() { return !k.visible && transparent(ray_.f, e, front_lo_, front_hi_, seed_maps(k)); };
        if (plain) {
            auto before = [&](float& shade) { return front(k, shade); };
            acc_.apply(plain_chunk<Sample>(ray_.f, ray_.sampler, e, int(k.c0), k.n, reuse_, keep_, clear, before,
                                           ray_.lanes, visited_, labels, uniform_label));
        } else if (!clear()) {
            if (seed_span_chunk(k, in_seed_span, labels)) {
#if defined(__AVX2__) && defined(__FMA__)
                if constexpr (std::is_same_v<Sample, CachedSample16>)
                    acc_.apply(seed_span_chunk_composite(
                        cache, cache.chunk_samples<Sample>(e), *ray_.f.setup, ray_.st, ray_.tables,
                        lanes::EntryShades::of_ray(*ray_.f.setup->shade_table, ray_.sampler.depth()), int(k.c0)));
#endif
            } else {
                float prev = 0.0f, prev_shade = 0.0f;
                if (ray_.tables.preintegrated && k.c0 > 0) prev = front(k, prev_shade);
                general_lanes(*ray_.f.setup, ray_.st, cache, ray_.sampler, cache.chunk_samples<Sample>(e), int(k.c0),
                              k.n, ray_.tables, last_, in_seed_span, prev, prev_shade, ray_.lanes, labels);
                acc_.apply(ray_.lanes.composite());
            }
            visited_ += std::uint64_t(k.n);
        }
    }

    // Whether chunk k, not plain, composites in one pass (seed_span_chunk_composite): a whole
    // chunk of 16-bit samples in the seed span, away from the ray's end segments, without
    // labels, on a ray whose matte has a form on eight lanes, in a frame that allows it.
    [[gnu::always_inline]] bool seed_span_chunk(const Chunk& k, bool in_seed_span, const LabelMixes* labels) const {
        if constexpr (!std::is_same_v<Sample, CachedSample16>) return false;
        return ray_.f.seed_span_in_one_pass && in_seed_span && k.n == int(kChunk) && k.c0 > 0 &&
               int(k.end) <= last_ && !labels && ray_.st.matte.weights_in_lanes();
    }

    // What chunk k's labels make of it in a labelled cache. Most chunks lie inside one label:
    // hidden, the chunk adds nothing; shown whole with the colour map's colours, it composites
    // as without labels, unless the matte's label rules (a seed's label, a cut by labels) reach
    // it; else its samples' mixes are decoded into `mixes`. Not inlined: unlabelled walks, the
    // common case, keep the step they had (inlined, their re-composites measured 6% slower).
    // Where the chunk is plain and will take the one pass (`one_pass`), one label shown whole in
    // its own colour needs no mixes either: its rows are changed as they are read
    // (UniformLabelRows; that label into `uniform_label`).
    enum class LabelsHere { nothing, none, uniform, mixes };
    [[gnu::noinline]] LabelsHere labels_here(const ChunkEntry& e, const Chunk& k, bool in_seed_span, bool one_pass,
                                             LabelMixes& mixes, std::uint16_t& uniform_label) const {
        const ChunkLabels& kept = ray_.cache.chunk_labels(e);
        const LabelLookup& look = ray_.f.setup->labels->look;
        const std::uint16_t only = kept.palette[0];
        const float opacity = kept.single() ? look.look(only).opacity : -1.0f;
        if (opacity == 0.0f) return LabelsHere::nothing;
        const bool rules_here = in_seed_span && ray_.f.setup->matte.label_rules();
        if (!rules_here && opacity == 1.0f && (only == 0 || look.colour_mode() == LabelColourMode::off))
            return LabelsHere::none;
        if (!rules_here && opacity == 1.0f && one_pass) {
            uniform_label = only;
            return LabelsHere::uniform;
        }
        ray_.sampler.expand_labels(int(k.c0), k.n, kept, mixes);
        return LabelsHere::mixes;
    }

    // The ray's colour from the running composite, and the frame's counters.
    [[gnu::always_inline]] glm::vec4 finish() {
        ray_.st.colour = acc_.colour;
        ray_.st.trans = acc_.trans;
        ray_.f.counters.add(sampled_ > 0 ? 1 : 0, sampled_, visited_);
        return finish_ray(*ray_.f.setup, ray_.st);
    }

    static constexpr std::uint32_t kNoSpan = ~std::uint32_t(0), kPrefixMargin = 1;
    // Chunks whose ranges are tested at once: a re-composite's ray walks about ten.
    static constexpr std::uint32_t kVisibilityWindow = 16;
    ChunkVisibility visibility_;
    CachedRay& ray_;
    const float ert_;
    const int last_;
    const bool reuse_, keep_;
    // Whether the walk passes over transparent chunks a window at a time (next_visible). Not
    // pre-integrated, where a chunk's range also decides the next one's first segment, and not
    // in overlays: their walks from the kept prefix through the seed span meet about one
    // transparent chunk a ray, and the windows made them 5% slower.
    const bool passes_ = !ray_.tables.preintegrated && !ray_.f.overlay_pass;
    const bool labelled_ = ray_.cache.labelled();
    bool prefixes_ = false;
    std::uint32_t span_chunk_ = kNoSpan, keep_at_ = 0;
    std::uint64_t visited_ = 0, sampled_ = 0;
    // The running composite (starting from the ray state's).
    ChunkComposite acc_;
    // Pre-integrated: the range of the value before the chunk (one value, with its shade, when
    // it is known). Four scalars, not one struct shared with RayPrefix: grouped, with the steps
    // taking the struct by reference, re-composites measured 5-8% slower.
    float front_lo_ = 0.0f, front_hi_ = 0.0f, front_shade_ = 0.0f;
    bool front_known_ = false;
};

}  // namespace vs
