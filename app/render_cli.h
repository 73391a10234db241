// The headless renderer's command line: scene, overrides, output, stats, sequences, --info.
#pragma once

namespace vs {

// Runs `vseeds-render` with the given arguments; returns the process exit code.
int run_render_cli(int argc, char** argv);

}  // namespace vs
