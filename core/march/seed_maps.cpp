// Building the seeds' own classifications (or reusing the last frame's) and the coverage table of their opaque values.
#include "seed_maps.h"

namespace vs {

std::shared_ptr<const SeedClassification> SeedMapsCache::find(const SeedClassificationKey& key) const {
    for (const auto& [k, c] : entries_)
        if (k == key) return c;
    return nullptr;
}

SeedMaps build_seed_maps(const Matte& matte, const Scene& scene, const ClassificationTable& global, ValueRange range,
                         bool preintegrated, float gamma0, float exponent, bool grey, SeedMapsCache* cache) {
    SeedMaps out;
    if (!matte.active || !matte.seed_maps) return out;
    out.of_seed.resize(matte.seeds.size());
    out.coverage = global;
    std::vector<std::pair<SeedClassificationKey, std::shared_ptr<const SeedClassification>>> kept;
    for (std::size_t k = 0; k < matte.seeds.size(); ++k) {
        const Seed& seed = matte.seeds[k];
        if (!seed.opacity_map && !seed.colour_map) continue;
        SeedClassificationKey key{seed.colour_map.value_or(scene.colour_map),
                                  seed.opacity_map.value_or(scene.opacity_map),
                                  range,
                                  preintegrated,
                                  preintegrated ? gamma0 : 1.0f,
                                  preintegrated ? exponent : 1.0f,
                                  preintegrated && grey};
        // Seeds sharing their maps share one classification within the frame too.
        std::shared_ptr<const SeedClassification> c;
        for (std::size_t i = 0; !c && i < kept.size(); ++i)
            if (kept[i].first == key) c = kept[i].second;
        const bool new_here = !c;
        if (!c && cache) c = cache->find(key);
        if (!c) {
            ColourFunction colour(key.colour, range);
            OpacityFunction opacity(key.opacity, range);
            ClassificationTable table(colour, opacity, range);
            auto built = std::make_shared<SeedClassification>(
                SeedClassification{std::move(colour), std::move(opacity), std::move(table), {}});
            if (preintegrated) build_preintegration(built->table, range, gamma0, exponent, grey, built->pairs);
            c = std::move(built);
        }
        out.coverage->cover_opaque_of(c->table);
        out.of_seed[k] = c;
        if (new_here) kept.emplace_back(std::move(key), std::move(c));
    }
    if (cache) cache->keep(std::move(kept));
    return out;
}

}  // namespace vs
