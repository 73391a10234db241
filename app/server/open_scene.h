// The scene and volume a server opens from its VOLUME|SCENE argument, as vseeds-render opens them.
#pragma once

#include <string>

#include "core/scene_file/scene_labels.h"
#include "core/volume/volume.h"
#include "session.h"

namespace vs::server {

struct Opened {
    OpenedScene scene;
    VolumePtr volume;
    SceneLabelsPtr labels;  // the scene's label map (null: none); the renderer does not draw it yet
    std::string notes;  // what the loader and the map choice said, one line each
};

// A path ending in .json is a scene file; anything else a volume (file or folder), shown with
// the maps the explorer would choose for it. Paths become absolute, so the scene's JSON means
// the same wherever a client's edit re-reads it. Throws with a message naming the problem.
Opened open_scene(const std::string& path);

}  // namespace vs::server
