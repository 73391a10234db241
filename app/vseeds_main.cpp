// vseeds: the interactive explorer. `vseeds [VOLUME | SCENE.json]`, or `vseeds --connect HOST:PORT`
// on a vseeds-server's volume; the headless options drive it
// from tests (replayed input, a screenshot, a state dump).
#include <cstdio>

#include <CLI/CLI.hpp>

#include "core/util/allocator_policy.h"
#include "ui/app.h"

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
    vs::ui::AppOptions o;
    std::string size;
    CLI::App app{"VolumeSeeds explorer: plant seeds on a slice, cut away, explore a volume."};
    app.add_option("file", o.explorer.open, "a volume or a scene file (.json); default: the built-in head phantom");
    app.add_option("--connect", o.explorer.connect, "explore the volume of the vseeds-server at HOST:PORT "
                   "(it renders, slices and probes; nothing is loaded here)");
    app.add_option("--token", o.explorer.token, "the token the server was started with (--connect)");
    app.add_option("--size", size, "window size WxH in screen coordinates (default 1400x900)");
    app.add_option("--render-size", o.explorer.render_size, "rendered image side for new scenes (default 384)")
        ->check(CLI::Range(16, 4096));
    app.add_option("--replay", o.replay, "play recorded input events from this JSON file, then exit");
    app.add_option("--screenshot", o.screenshot, "write the window to this image once the replay ends or the "
                   "renderer goes idle, then exit");
    app.add_option("--state", o.state, "write seeds, messages, render status and the scene as JSON at exit");
    app.add_option("--config-dir", o.explorer.config_dir, "keep recent files and pane sizes in this folder "
                   "(default: $XDG_CONFIG_HOME/vseeds; headless runs keep none unless given one)");
    app.add_option("--ui-scale", o.ui_scale, "text and widget scale, e.g. 1.5 (default: the monitor's content scale)")
        ->check(CLI::Range(0.5f, 4.0f));
    app.add_option("--timeout", o.timeout_s, "headless runs give up after this many seconds (default 300)");
    CLI11_PARSE(app, argc, argv);
    if (!size.empty() && std::sscanf(size.c_str(), "%dx%d", &o.width, &o.height) != 2) {
        std::fprintf(stderr, "vseeds: --size wants WxH, e.g. 1200x800, not \"%s\"\n", size.c_str());
        return 1;
    }
    if (o.width < 320 || o.height < 240 || o.width > 16384 || o.height > 16384) {
        std::fprintf(stderr, "vseeds: the window must be between 320x240 and 16384x16384\n");
        return 1;
    }
    // Headless runs must not touch the user's recent-files list.
    o.explorer.remember_recent = o.replay.empty() && o.screenshot.empty();
    return vs::ui::run_app(o);
}
