// A scene's label map loaded by every process of a run onto the volume (or the part of it) each one holds.
#pragma once

#include <exception>

#include "core/scene_file/scene_labels.h"
#include "render_ranks.h"

namespace vs {

// The label map `scene` names, on `volume` as this process holds it (under mpirun its part of
// the scan, of which it reads only its held box of a map on the scan's grid:
// core/labels/README.md). Collective: every process of `ranks` calls it with the same scene.
// `kept` is returned when it was loaded for the scene's label settings over this volume; else the
// map is loaded. A failure on any process throws on all (RenderRanks::together, `name_rank` as
// there), as does a map that no part overlaps (their voxels_inside summed), with the scene key's
// message; `failed_here` is a failure this process had before (it could not read the scene) and
// fails them all the same way. Null when the scene names no map.
SceneLabelsPtr load_labels_on_ranks(const Scene& scene, const Volume& volume, RenderRanks& ranks, bool name_rank,
                                    const SceneLabelsPtr& kept = nullptr, std::exception_ptr failed_here = nullptr);

}  // namespace vs
