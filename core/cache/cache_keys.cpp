// The keys of the sample cache and of composites, read off a scene.
#include "cache_keys.h"

#include "core/maps/map_resolve.h"

namespace vs {

SampleKey sample_key(const Scene& s, const Volume& volume, const LabelLayer* labels) {
    SampleKey key{volume.id(), s.image.width, s.image.height, s.camera, s.sampling, s.render.reference};
    key.labels_id = labels ? labels->map->id() : 0;
    key.sampling.preintegrated = false;
    key.sampling.complete_when_idle = false;  // when the cache fills, not what it holds
    return key;
}

CompositeKey composite_key(const Scene& s, const Volume& volume, const LabelLayer* labels) {
    const ValueRange range = volume.range();
    CompositeKey key{resolved_keys(s.colour_map, range), s.colour_map.space,
                     resolved_points(s.opacity_map, range), s.opacity_map.interpolation,
                     s.matte, s.cut, s.image.background, s.render.ert};
    key.matte.seeds.clear();
    key.preintegrated = s.sampling.preintegrated && !s.render.reference;
    key.lighting = s.lighting;
    if (labels) key.labels = labels->look;
    return key;
}

}  // namespace vs
