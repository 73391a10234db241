// The headless renderer's command line: scene, overrides, output, stats, sequences, --info.
#pragma once

namespace vs {

class RenderRanks;

// Runs `vseeds-render` with the given arguments as `ranks` says (one process, or one rank of a
// data-parallel run: app/render_ranks.h); returns the process exit code.
int run_render_cli(int argc, char** argv, RenderRanks& ranks);

}  // namespace vs
