// Argument handling, scene assembly and the render/sequence loop of vseeds-render.
#include "render_cli.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/elapsed.h"
#include "core/util/escaped_text.h"
#include "core/util/image_io.h"
#include "core/util/memory_budget.h"
#include "core/io/load_volume.h"
#include "core/io/mapped_voxels.h"
#include "core/io/volume_info.h"
#include "core/render/cache_completion.h"
#include "core/render/renderer.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_sequence.h"
#include "core/scene_file/scene_volume.h"
#include "render_options.h"
#include "rank_labels.h"
#include "render_ranks.h"
#include "render_stats_json.h"
#include "scene_source.h"
#include "slice_output.h"

namespace vs {
namespace {

using nlohmann::json;

struct CliOptions : RenderOptions {
    std::string info_path;
    bool list_keys = false;
};

void check_output_path(const std::string& path) {
    if (!is_supported_image_path(path))
        throw CliError("output \"" + path + "\" must end in .png, .exr, .tif or .tiff");
}

int print_volume_info(const CliOptions& o) {
    LoadOptions lo;
    if (!o.raw.empty()) lo.raw = parse_raw_layout(o.raw);
    std::cout << describe_volume(*load_volume(o.info_path, lo));
    return 0;
}

// An output's folder must exist and take files, checked before anything renders.
void check_destination(const std::string& path, const char* what) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw CliError(std::string(what) + " \"" + path + "\": folder \"" + folder.string() + "\" does not exist");
    if (fs::is_directory(path, ec)) throw CliError(std::string(what) + " \"" + path + "\" is a folder, not a file");
    if (::access(folder.c_str(), W_OK) != 0)
        throw CliError(std::string(what) + " \"" + path + "\": folder \"" + folder.string() + "\" is not writable");
}

// `folders`: whether this process writes, so the folders must exist where it runs.
void check_outputs(const CliOptions& o, bool folders) {
    if (o.output.empty() && o.sequence_path.empty() && o.slice_output.empty())
        throw CliError("no output: give -o OUT.png|.exr|.tiff");
    if (!o.output.empty()) check_output_path(o.output);
    if (!o.slice_output.empty()) check_output_path(o.slice_output);
    if (!folders) return;
    if (!o.output.empty()) check_destination(o.output, "output");
    if (!o.slice_output.empty()) check_destination(o.slice_output, "slice output");
    if (!o.stats_path.empty()) check_destination(o.stats_path, "stats file");
}

// The whole sequence, checked (outputs included) before anything renders.
std::vector<SequenceStep> read_sequence(const CliOptions& o, const json& scene_json, const std::string& base_dir,
                                        bool folders) {
    if (o.sequence_path.empty()) return {};
    std::vector<SequenceStep> steps = read_sequence_file(o, o.sequence_path, scene_json, base_dir);
    for (std::size_t i = 0; i < steps.size(); ++i) {
        if (steps[i].out.empty()) continue;
        check_output_path(steps[i].out);
        if (folders) check_destination(steps[i].out, ("sequence step " + std::to_string(i + 1) + " output").c_str());
    }
    return steps;
}

// Images waiting to be written, each with what it is for messages: nothing is written until
// every render has succeeded, so a failure in step 5 leaves no output of steps 1 to 4 behind.
struct PendingImage {
    std::string what, path;
    Image image;
};
using PendingImages = std::vector<PendingImage>;

// Every output of the run, written as one set (core/util/atomic_file.h): if any of them cannot be
// written (a full disk, a device, a rename that fails), none of them is left behind.
void write_outputs(const PendingImages& images, const std::string& stats_path, const std::string& stats_text) {
    StagedFiles files;
    auto stage = [&files](const std::string& what, const std::string& path, const std::string& bytes) {
        try {
            files.stage(path, bytes);
        } catch (const FileWriteError& e) {
            throw CliError(what + " \"" + path + "\" " + e.what());
        }
    };
    for (const PendingImage& p : images) stage(p.what, p.path, encode_image_file(p.image, p.path));
    if (!stats_path.empty()) stage("stats file", stats_path, stats_text);
    try {
        files.commit();
    } catch (const FileWriteError& e) {
        std::string what = "stats file";
        for (const PendingImage& p : images)
            if (p.path == e.path()) what = p.what;
        throw CliError(what + " \"" + e.path() + "\" " + e.what() + "; no output of this run was kept");
    }
}

void print_notes(const Volume& volume) {
    for (const std::string& note : volume.notes()) std::cerr << "vseeds-render: note: " << one_line(note) << "\n";
}

// What loading each label map and table noted (a table naming labels the map does not hold, a
// map resampled or merged from layers), once per map. Under mpirun a map's notes count the
// voxels of rank 0's part only, so there only the tables' are printed.
// The scene's seeds and selective cut naming labels its map does not hold (they then act on
// nothing, or on every voxel) are pointed out too.
void print_label_notes(const Scene& scene, const std::vector<SceneLabelsPtr>& labels, bool whole_volume) {
    if (whole_volume && !labels.empty() && labels.front()) {
        const std::vector<std::uint16_t>& present = labels.front()->map.present();
        const auto absent = [&](int label) {
            return label > 0 && !std::binary_search(present.begin(), present.end(), std::uint16_t(label));
        };
        const auto say = [](const std::string& key, int label, const char* effect) {
            std::cerr << "vseeds-render: note: " << key << ": label " << label << " is not in the label map, so "
                      << effect << "\n";
        };
        for (std::size_t k = 0; k < scene.matte.seeds.size(); ++k)
            if (absent(scene.matte.seeds[k].label))
                say("matte.seeds[" + std::to_string(k) + "].label", scene.matte.seeds[k].label,
                    "the seed emphasises nothing");
        for (const int label : scene.cut.remove_labels)
            if (absent(label)) say("cut.remove_labels", label, "the cut removes no voxel of it");
        for (const int label : scene.cut.keep_labels)
            if (absent(label)) say("cut.keep_labels", label, "the cut keeps no voxel of it");
    }
    const SceneLabels* before = nullptr;
    for (const SceneLabelsPtr& l : labels) {
        if (!l || l.get() == before) continue;
        before = l.get();
        if (whole_volume)
            for (const std::string& note : l->map.notes())
                std::cerr << "vseeds-render: note: labels: " << one_line(note) << "\n";
        for (const std::string& note : l->table.notes())
            std::cerr << "vseeds-render: note: labels: " << one_line(note) << "\n";
    }
}

// Every step's volume, loaded before anything renders (step_volumes says which reuse the
// scene's).
std::vector<VolumePtr> load_step_volumes(const Scene& scene, const VolumePtr& volume,
                                         const std::vector<SequenceStep>& steps, RenderRanks& ranks, double max_step) {
    return step_volumes(scene, volume, steps, [&ranks, max_step](const Scene& step) {
        VolumePtr loaded = ranks.load(step, max_step);
        if (ranks.writes_outputs()) print_notes(*loaded);
        return loaded;
    });
}

// The label map of the scene and of each step (null where none is named), loaded before
// anything renders, so a bad one fails the run with its key's message; a step naming the same
// map over the same volume shares the one before's. Under mpirun each rank loads the map onto
// its own part (load_labels_on_ranks).
std::vector<SceneLabelsPtr> load_labels(const Scene& scene, const VolumePtr& volume,
                                        const std::vector<SequenceStep>& steps, const std::vector<VolumePtr>& volumes,
                                        RenderRanks& ranks) {
    std::vector<SceneLabelsPtr> labels(steps.size() + 1);
    labels[0] = load_labels_on_ranks(scene, *volume, ranks, false);
    for (std::size_t i = 0; i < steps.size(); ++i)
        labels[i + 1] = load_labels_on_ranks(steps[i].scene, *volumes[i], ranks, false, labels[i]);
    return labels;
}

// With sampling.complete_when_idle, what the explorer does while the user looks at a final
// image, done between two renders of a sequence: the cache completed, its time the render's
// idle_ms (apart from its ms).
void complete_when_idle(const Scene& scene, const VolumePtr& volume, const SceneLabelsPtr& labels,
                        RenderCaches& caches, json& render_stats) {
    if (!scene.sampling.complete_when_idle) return;
    CancelToken never;
    const CompletionStats done = complete_sample_cache(scene, volume, caches, never, label_policy(labels, scene));
    render_stats["idle_ms"] = done.ms;
    render_stats["idle_samples"] = done.samples;
}

// The longest sampling step of the scene and its sequence, in voxels: a step of s voxel steps
// (the smallest spacing) moves at most s voxels along any axis.
double longest_step(const Scene& scene, const std::vector<SequenceStep>& steps) {
    double step = scene.sampling.step;
    for (const SequenceStep& s : steps) step = std::max(step, s.scene.sampling.step);
    return step;
}

// One render and its image as this process delivers it (RenderRanks::finish), with its stats.
RenderResult render_step(const Scene& scene, const VolumePtr& volume, const SceneLabelsPtr& labels,
                         RenderCaches& caches, RenderRanks& ranks, const std::string& out, json& stats) {
    const auto start = std::chrono::steady_clock::now();
    RenderResult r;
    CancelToken never;
    ranks.together(true, [&] { r = render(scene, volume, caches, never, {}, label_policy(labels, scene)); });
    r.image = ranks.finish(scene, volume, r);
    const double wall_ms = ms_since(start);
    json s = stats_json(r.stats, out);
    ranks.add_rank_stats(s, r.stats, wall_ms);
    stats.push_back(std::move(s));
    return r;
}

// Renders the scene, then each step on the same caches; returns the stats of every render.
// `labels`: the scene's label map, then each step's (load_labels).
json render_all(const CliOptions& o, const Scene& scene, const VolumePtr& volume, const std::vector<SequenceStep>& steps,
                const std::vector<VolumePtr>& volumes, const std::vector<SceneLabelsPtr>& labels, RenderRanks& ranks,
                PendingImages& pending) {
    RenderCaches caches;
    json stats = json::array();
    RenderResult first = render_step(scene, volume, labels[0], caches, ranks, o.output, stats);
    if (!o.output.empty() && ranks.writes_outputs()) pending.push_back({"output", o.output, std::move(first.image)});
    if (!steps.empty()) ranks.together(true, [&] { complete_when_idle(scene, volume, labels[0], caches, stats.back()); });
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const SequenceStep& step = steps[i];
        RenderResult r = render_step(step.scene, volumes[i], labels[i + 1], caches, ranks, step.out, stats);
        if (!step.out.empty() && ranks.writes_outputs())
            pending.push_back({"sequence step " + std::to_string(i + 1) + " output", step.out, std::move(r.image)});
        if (i + 1 < steps.size())
            ranks.together(true, [&] { complete_when_idle(step.scene, volumes[i], labels[i + 1], caches, stats.back()); });
    }
    return stats;
}

// Every step is the same for one process and for each rank of a data-parallel run, except
// those RenderRanks does; every step that can fail on some ranks only ends in `together`.
int run(const CliOptions& o, RenderRanks& ranks) {
    const bool writer = ranks.writes_outputs();
    if (o.list_keys) {
        if (writer) std::cout << scene_keys_markdown();
        return 0;
    }
    if (!o.info_path.empty()) return writer ? print_volume_info(o) : 0;
    json scene_json;
    std::string base_dir;
    Scene scene;
    std::vector<SequenceStep> steps;
    ranks.together(false, [&] {
        check_outputs(o, writer);
        if (ranks.count() > 1 && !o.slice_output.empty())
            throw CliError("--slice-out needs the whole volume in one process: give it to a run without mpirun");
        scene = assemble_scene(o, scene_json, base_dir);
        steps = read_sequence(o, scene_json, base_dir, writer);
    });

    const double max_step = longest_step(scene, steps);
    const VolumePtr volume = ranks.load(scene, max_step);
    // Ranks choose from the whole volume's values (RenderRanks::values), so all render the same maps.
    if (const std::string why = choose_maps_for_command_line_volume(o, scene, ranks.values(*volume));
        !why.empty() && writer)
        std::cerr << "vseeds-render: note: " << why << "\n";
    const std::vector<VolumePtr> volumes = load_step_volumes(scene, volume, steps, ranks, max_step);
    const std::vector<SceneLabelsPtr> labels = load_labels(scene, volume, steps, volumes, ranks);
    if (writer && volume->non_finite_count() > 0)
        std::cerr << "vseeds-render: note: " << volume->non_finite_count()
                  << " NaN/Inf voxels were set to the minimum value\n";
    if (writer) print_notes(*volume);
    if (writer) print_label_notes(scene, labels, ranks.count() == 1);
    PendingImages pending;
    if (!o.slice_output.empty()) pending.push_back({"slice output", o.slice_output, render_slice_view(scene, *volume)});
    json stats;
    if (!o.output.empty() || !o.sequence_path.empty()) stats = render_all(o, scene, volume, steps, volumes, labels, ranks, pending);
    // A mapped file that shrank under the render read as zeros there: the images are wrong.
    ranks.together(true, [&] {
        if (const auto change = io::mapped_file_change(*volume)) {
            if (const auto map = io::mapped_file_of(*volume); map && map->damaged()) throw CliError(*change);
            std::cerr << "vseeds-render: warning: " << one_line(*change) << "\n";
        }
    });
    const bool with_stats = !o.stats_path.empty() && !stats.is_null();
    ranks.together(false, [&] {
        if (writer)
            write_outputs(pending, with_stats ? o.stats_path : "",
                          with_stats ? (o.sequence_path.empty() ? stats[0] : stats).dump(2) + "\n" : "");
    });
    return 0;
}

}  // namespace

int run_render_cli(int argc, char** argv, RenderRanks& ranks) {
    CLI::App app{"vseeds-render: render a VolumeSeeds scene headless (PNG, EXR or TIFF)"};
    CliOptions o;
    add_render_options(app, o);
    app.add_option("--info", o.info_path, "print a summary of a volume file and exit");
    app.add_flag("--list-keys", o.list_keys, "print the scene file's keys as a markdown table and exit");
    // Every rank parses the same arguments alike; rank 0 alone speaks.
    const bool speaks = ranks.writes_outputs();
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return speaks ? app.exit(e) : 0;
    } catch (const CLI::ParseError& e) {
        if (speaks) std::cerr << "vseeds-render: error: " << one_line(e.what()) << " (see --help)\n";
        return 2;
    }
    try {
        return run(o, ranks);
    } catch (const RankFailure& e) {
        if (speaks) {
            std::cerr << "vseeds-render: ";
            if (e.name_rank()) std::cerr << "rank " << e.rank() << ": ";
            else std::cerr << "error: ";
            std::cerr << one_line(e.what()) << "\n";
        }
        return 1;
    } catch (const std::exception& e) {
        if (ranks.count() == 1) {
            std::cerr << "vseeds-render: error: " << one_line(error_message(e)) << "\n";
            return 1;
        }
        std::cerr << "vseeds-render: rank " << ranks.rank() << ": " << one_line(error_message(e)) << "\n";
        ranks.abort_run();
        return 1;
    }
}

}  // namespace vs
