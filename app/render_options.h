// vseeds-render's scene and output options, declared once for it and for the tools that take
// its command line (tests/server's vseeds_server_render).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "scene_source.h"

namespace vs {

struct RenderOptions : SceneSource {
    std::string output, stats_path, sequence_path, slice_output;
};

// The scene, -o, --set, --stats, --volume, --raw, --sequence, --slice-out and --reference options.
void add_render_options(CLI::App& app, RenderOptions& o);

}  // namespace vs
