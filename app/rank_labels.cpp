// Every process loads the label map onto what it holds of the scan; the overlap is judged over all of them.
#include "rank_labels.h"

#include "core/labels/label_load.h"
#include "core/scene/scene_validation.h"

namespace vs {

SceneLabelsPtr load_labels_on_ranks(const Scene& scene, const Volume& volume, RenderRanks& ranks, bool name_rank,
                                    const SceneLabelsPtr& kept, std::exception_ptr failed_here) {
    SceneLabelsPtr labels;
    bool loaded = false;
    // What to load is decided inside the agreed step, so that every process meets in it even
    // when one of them cannot say (failed_here).
    ranks.together(name_rank, [&] {
        if (failed_here) std::rethrow_exception(failed_here);
        if (kept && kept->loaded_for(scene.labels) && kept->scan == volume.id()) {
            labels = kept;
            return;
        }
        labels = load_scene_labels(scene, volume);
        loaded = labels != nullptr;
    });
    // Every process got here with the same scene and the same kept map, so all take part in
    // the sum or none does; all refuse alike, in an agreed step, so that rank 0 alone says why.
    if (ranks.count() > 1 && loaded) {
        const std::uint64_t inside = ranks.sum(labels->map.voxels_inside());
        ranks.together(false, [&] {
            if (inside == 0) throw SceneError("scene key \"labels.path\": " + label_overlap_problem(scene.labels.path));
        });
    }
    return labels;
}

}  // namespace vs
