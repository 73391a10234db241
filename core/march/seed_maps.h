// The seeds' own maps as the renderer reads them: exact functions, tables, pre-integrated pairs.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/maps/transfer_function.h"
#include "core/march/preintegration.h"
#include "core/matte/matte.h"

namespace vs {

// One seed's classification: its own map where it has one, the global one where not (a seed
// with only a colour map keeps the global opacity). The reference mode reads the functions, the
// float paths the table, and pre-integrated ones the pairs (core/README.md, "Seeds with their own
// maps").
struct SeedClassification {
    ColourFunction colour;
    OpacityFunction opacity;
    ClassificationTable table;
    PreintegrationTable pairs;  // built only when pre-integrated
};

struct SeedMaps {
    // Per seed of the matte: its classification, or null for a seed on the global maps.
    std::vector<std::shared_ptr<const SeedClassification>> of_seed;
    // The global table with every seed map's opaque entries counted as its own: a chunk within
    // some seed's span with its own maps is transparent only where this says so.
    std::optional<ClassificationTable> coverage;

    const SeedClassification* of(int seed) const {
        return seed >= 0 && std::size_t(seed) < of_seed.size() ? of_seed[std::size_t(seed)].get() : nullptr;
    }
};

// Everything one seed's classification is built from: its maps (the global one standing in for
// a map it lacks) and the tables' range, pre-integration, gamma0, step and desaturation.
struct SeedClassificationKey {
    ColourMapSettings colour;
    OpacityMapSettings opacity;
    ValueRange range;
    bool preintegrated = false;
    float gamma0 = 1.0f, exponent = 1.0f;
    bool grey = false;
    bool operator==(const SeedClassificationKey&) const = default;
};

// The seeds' classifications of the last frame, so that a frame whose seeds kept their maps
// (a seed moved, resized, planted or deleted) builds none again: a table costs about 0.5 ms,
// pre-integrated pairs about 10 ms. Holds only the last frame's, so its memory follows the seeds.
class SeedMapsCache {
public:
    std::shared_ptr<const SeedClassification> find(const SeedClassificationKey& key) const;
    void keep(std::vector<std::pair<SeedClassificationKey, std::shared_ptr<const SeedClassification>>> entries) {
        entries_ = std::move(entries);
    }

private:
    std::vector<std::pair<SeedClassificationKey, std::shared_ptr<const SeedClassification>>> entries_;
};

// The own maps of the matte's seeds over `range`, with pre-integrated pairs for segments of
// `exponent` dt0 when `preintegrated` (gamma0 and grey as the global pairs'); empty when no seed
// has maps of its own. Classifications in `cache` are reused, and this frame's are kept there.
SeedMaps build_seed_maps(const Matte& matte, const Scene& scene, const ClassificationTable& global, ValueRange range,
                         bool preintegrated, float gamma0, float exponent, bool grey, SeedMapsCache* cache = nullptr);

}  // namespace vs
