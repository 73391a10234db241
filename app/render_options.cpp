// vseeds-render's scene and output options on a CLI11 parser.
#include "render_options.h"

namespace vs {

void add_render_options(CLI::App& app, RenderOptions& o) {
    app.add_option("scene", o.scene_path, "scene file (.vseeds.json); default: the built-in head phantom scene");
    app.add_option("-o,--output", o.output, "output image: .png (8-bit), .tif/.tiff (16-bit), .exr (float)");
    // One value per --set, so a scene file after "--set KEY=VALUE" is the scene, not an override.
    app.add_option("--set", o.overrides, "override a scene key: key.path=JSON (repeatable)")->allow_extra_args(false);
    app.add_option("--stats", o.stats_path, "write render statistics (JSON) to this file");
    app.add_option("--volume", o.volume_path, "render this volume file or folder instead of the scene's");
    app.add_option("--raw", o.raw, "layout of a headerless raw volume: NX,NY,NZ:type[:le|be[:SX,SY,SZ]]");
    app.add_option("--sequence", o.sequence_path, "JSON list of {\"set\": {...}, \"out\": FILE} steps rendered in order");
    app.add_option("--slice-out", o.slice_output, "also write the slicer's view: the cut plane through the first seed");
    app.add_flag("--reference", o.reference, "reference mode: double precision, 1/16 voxel steps, no cache");
}

}  // namespace vs
