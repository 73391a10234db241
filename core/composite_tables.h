// Per-edit lookup tables over the cache's quantised values, so a re-composite does no pow().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "core/render_setup.h"

namespace vs {

// Everything a cached composite looks up by quantised value q. They depend only on the maps,
// the matte's mn/toggles, the step and the quantisation (never on seeds), so one set serves a
// whole series of overlays.
struct CompositeTables {
    std::string key;
    // (rgb, opacity per dt0) of the dequantised value: what the general per-sample path uses.
    std::vector<glm::vec4> classes;
    // For a full interior segment with B = 0: (rgb' * alpha, alpha), alpha already corrected for
    // the segment length and gamma = mn (or 1), rgb' desaturated where the matte says so.
    std::vector<glm::vec4> interior;
    // opaque_prefix[q] = number of values below q with non-zero opacity; a run of samples
    // whose values span [lo, hi] is transparent when the count over it is zero.
    std::vector<std::uint32_t> opaque_prefix;

    bool transparent_between(std::uint16_t lo, std::uint16_t hi) const {
        return opaque_prefix[std::size_t(hi) + 1] == opaque_prefix[lo];
    }
};

// The key under which tables can be reused: composite key, quantisation and step.
std::string composite_tables_key(const RenderSetup& setup, int value_bits, const std::string& composite_key);

// Builds the tables for quantised values q = 0 .. 2^bits - 1 decoding to min + q span / (2^bits - 1).
void build_composite_tables(const RenderSetup& setup, int value_bits, CompositeTables& tables);

}  // namespace vs
