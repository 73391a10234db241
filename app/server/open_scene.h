// The scene and volume a server opens from its VOLUME|SCENE argument, as vseeds-render opens them.
#pragma once

#include <string>

#include "app/render_ranks.h"
#include "core/scene_file/scene_labels.h"
#include "core/volume/volume.h"
#include "session.h"

namespace vs::server {

struct Opened {
    OpenedScene scene;
    VolumePtr volume;
    SceneLabelsPtr labels;  // the scene's label map (null: none), under mpirun on this rank's part
    std::string notes;  // what the loader and the map choice said, one line each
};

// Under mpirun each rank holds a ghost layer wide enough for steps up to this many voxel steps
// (or the opening scene's step, if longer): the server does not know its clients' steps in
// advance, and a longer one is refused, by every rank alike, as the renderer refuses it.
inline constexpr double kRankStepAllowance = 2.0;

// A path ending in .json is a scene file; anything else a volume (file or folder), shown with
// the maps the explorer would choose for it. Paths become absolute, so the scene's JSON means
// the same wherever a client's edit re-reads it. Throws with a message naming the problem.
// `ranks` loads the volume and reads its values as vseeds-render does: the whole volume in this
// process, or under mpirun this rank's box with whole-volume reductions (collective; a failure
// on some ranks throws RankFailure on all, app/render_ranks.h).
Opened open_scene(const std::string& path, RenderRanks& ranks);

}  // namespace vs::server
