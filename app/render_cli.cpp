// Argument handling, scene assembly and the render/sequence loop of vseeds-render.
#include "render_cli.h"

#include <filesystem>
#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/image_io.h"
#include "core/io/load_volume.h"
#include "core/io/volume_info.h"
#include "core/render/renderer.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "slice_output.h"

namespace vs {
namespace {

using nlohmann::json;

struct CliOptions {
    std::string scene_path, output, stats_path, volume_path, raw, info_path, sequence_path, slice_output;
    std::vector<std::string> overrides;
    bool reference = false;
};

// Every error the CLI reports is one line on stderr.
class CliError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

json read_json_file(const std::string& path, const char* what) {
    std::ifstream in(path);
    if (!in) throw CliError(std::string("cannot open ") + what + " \"" + path + "\"");
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded()) throw CliError(std::string(what) + " \"" + path + "\" is not valid JSON");
    return j;
}

json stats_json(const RenderStats& s, const std::string& out) {
    json levels = json::array();
    for (const LevelReport& l : s.levels) levels.push_back({{"stride", l.stride}, {"ms", l.ms}});
    return {{"path", to_string(s.path)},
            {"ms", s.ms},
            {"rays", s.rays},
            {"samples", s.samples},
            {"samples_visited", s.samples_visited},
            {"pixels_recomputed", s.pixels_recomputed},
            {"cache_bytes", s.cache_bytes},
            {"cache_level", s.cache_stride == 0 ? "none" : (s.cache_stride == 1 ? "full" : "base")},
            {"levels", levels},
            {"out", out}};
}

void check_output_path(const std::string& path) {
    if (!is_supported_image_path(path))
        throw CliError("output \"" + path + "\" must end in .png, .exr, .tif or .tiff");
}

// Builds the scene: file (or the default), overrides, command-line volume; then validates it.
Scene assemble_scene(const CliOptions& o, json& scene_json, std::string& base_dir) {
    if (o.scene_path.empty()) {
        scene_json = scene_to_json(default_scene());
    } else {
        scene_json = read_json_file(o.scene_path, "scene file");
        base_dir = std::filesystem::path(o.scene_path).parent_path().string();
    }
    for (const std::string& s : o.overrides) apply_override(scene_json, s);
    Scene scene = scene_from_json(scene_json, base_dir);
    if (!o.volume_path.empty()) scene.volume.path = o.volume_path;
    if (!o.raw.empty()) scene.volume.raw = o.raw;
    if (o.reference) scene.render.reference = true;
    validate_scene(scene);
    return scene;
}

int run(const CliOptions& o) {
    if (!o.info_path.empty()) {
        LoadOptions lo;
        if (!o.raw.empty()) lo.raw = parse_raw_layout(o.raw);
        std::cout << describe_volume(*load_volume(o.info_path, lo));
        return 0;
    }
    if (o.output.empty() && o.sequence_path.empty() && o.slice_output.empty())
        throw CliError("no output: give -o OUT.png|.exr|.tiff");
    if (!o.output.empty()) check_output_path(o.output);
    if (!o.slice_output.empty()) check_output_path(o.slice_output);
    json scene_json;
    std::string base_dir;
    Scene scene = assemble_scene(o, scene_json, base_dir);

    // Check the whole sequence before rendering anything, so a typo in step 5 costs nothing.
    std::vector<Scene> steps;
    std::vector<std::string> outs;
    if (!o.sequence_path.empty()) {
        const json seq = read_json_file(o.sequence_path, "sequence file");
        if (!seq.is_array()) throw CliError("sequence file \"" + o.sequence_path + "\" must be a JSON list of steps");
        json current = scene_json;
        for (std::size_t i = 0; i < seq.size(); ++i) {
            const json& step = seq[i];
            const std::string where = "sequence step " + std::to_string(i + 1);
            if (!step.is_object()) throw CliError(where + " must be an object with \"set\" and \"out\"");
            for (const auto& item : step.items())
                if (item.key() != "set" && item.key() != "out")
                    throw CliError(where + ": unknown key \"" + item.key() + "\"");
            if (step.contains("set")) {
                if (!step["set"].is_object()) throw CliError(where + ": \"set\" must be an object");
                for (const auto& item : step["set"].items())
                    apply_override(current, item.key() + "=" + item.value().dump());
            }
            Scene next = scene_from_json(current, base_dir);
            if (!o.volume_path.empty()) next.volume.path = o.volume_path;
            if (!o.raw.empty()) next.volume.raw = o.raw;
            validate_scene(next);
            std::string out = step.value("out", std::string());
            if (!out.empty()) check_output_path(out);
            steps.push_back(std::move(next));
            outs.push_back(out);
        }
    }

    load_scene_volume(scene);
    if (scene.volume.data->non_finite_count() > 0)
        std::cerr << "vseeds-render: note: " << scene.volume.data->non_finite_count()
                  << " NaN/Inf voxels were set to the minimum value\n";
    if (!o.slice_output.empty()) write_image(render_slice_view(scene), o.slice_output);
    if (o.output.empty() && o.sequence_path.empty()) return 0;
    RenderCaches caches;
    CancelToken never;
    json stats = json::array();
    {
        // Scoped so its image is freed before the next render allocates one (see allocator_policy.h).
        const RenderResult first = render(scene, caches, never);
        if (!o.output.empty()) write_image(first.image, o.output);
        stats.push_back(stats_json(first.stats, o.output));
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
        Scene& step = steps[i];
        // The same loaded volume serves every step unless the step names another one.
        if (step.volume.path == scene.volume.path && step.volume.phantom == scene.volume.phantom &&
            step.volume.size == scene.volume.size && step.volume.value == scene.volume.value &&
            step.volume.raw == scene.volume.raw)
            step.volume.data = scene.volume.data;
        else
            load_scene_volume(step);
        RenderResult r = render(step, caches, never);
        if (!outs[i].empty()) write_image(r.image, outs[i]);
        stats.push_back(stats_json(r.stats, outs[i]));
    }
    if (!o.stats_path.empty())
        try {
            write_file_atomically(o.stats_path, (o.sequence_path.empty() ? stats[0] : stats).dump(2) + "\n");
        } catch (const std::runtime_error& e) {
            throw CliError("stats file \"" + o.stats_path + "\" " + e.what());
        }
    return 0;
}

}  // namespace

int run_render_cli(int argc, char** argv) {
    CLI::App app{"vseeds-render: render a VolumeSeeds scene headless (PNG, EXR or TIFF)"};
    CliOptions o;
    app.add_option("scene", o.scene_path, "scene file (.vseeds.json); default: the built-in head phantom scene");
    app.add_option("-o,--output", o.output, "output image: .png (8-bit), .tif/.tiff (16-bit), .exr (float)");
    app.add_option("--set", o.overrides, "override a scene key: key.path=JSON (repeatable)");
    app.add_option("--stats", o.stats_path, "write render statistics (JSON) to this file");
    app.add_option("--volume", o.volume_path, "render this volume file or folder instead of the scene's");
    app.add_option("--raw", o.raw, "layout of a headerless raw volume: NX,NY,NZ:type[:le|be[:SX,SY,SZ]]");
    app.add_option("--info", o.info_path, "print a summary of a volume file and exit");
    app.add_option("--sequence", o.sequence_path, "JSON list of {\"set\": {...}, \"out\": FILE} steps rendered in order");
    app.add_option("--slice-out", o.slice_output, "also write the slicer's view: the cut plane through the first seed");
    app.add_flag("--reference", o.reference, "reference mode: double precision, 1/16 voxel steps, no cache");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "vseeds-render: error: " << e.what() << " (see --help)\n";
        return 2;
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        std::cerr << "vseeds-render: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace vs
