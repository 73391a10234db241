// Building the seeds' own classifications and the coverage table of their opaque values.
#include "seed_maps.h"

namespace vs {

SeedMaps build_seed_maps(const Matte& matte, const Scene& scene, const ClassificationTable& global, ValueRange range,
                         bool preintegrated, float gamma0, float exponent, bool grey) {
    SeedMaps out;
    if (!matte.active || !matte.seed_maps) return out;
    out.of_seed.resize(matte.seeds.size());
    out.coverage = global;
    for (std::size_t k = 0; k < matte.seeds.size(); ++k) {
        const Seed& seed = matte.seeds[k];
        if (!seed.opacity_map && !seed.colour_map) continue;
        ColourFunction colour(seed.colour_map.value_or(scene.colour_map), range);
        OpacityFunction opacity(seed.opacity_map.value_or(scene.opacity_map), range);
        ClassificationTable table(colour, opacity, range);
        auto c = std::make_shared<SeedClassification>(
            SeedClassification{std::move(colour), std::move(opacity), std::move(table), {}});
        if (preintegrated) build_preintegration(c->table, range, gamma0, exponent, grey, c->pairs);
        out.coverage->cover_opaque_of(c->table);
        out.of_seed[k] = std::move(c);
    }
    return out;
}

}  // namespace vs
