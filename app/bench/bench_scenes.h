// The benchmark's scenes (volume, maps, camera, one seed) and the edits that toggle them.
#pragma once

#include <optional>
#include <string>

#include "core/scene/scene.h"
#include "core/volume/volume.h"

namespace vs::bench {

struct BenchScene {
    std::string name;  // e.g. "marschner-lobb-256", used in tables and file names
    Scene scene;       // the base state every edit toggles away from and back to
    VolumePtr volume;  // the volume scene.volume names
};

// A built-in phantom at `size` with maps that show its structure.
BenchScene make_phantom_scene(const std::string& name, const std::string& phantom, glm::ivec3 size);
// A volume file through load_scene_volume; nullopt (and `why_not`) when it cannot be loaded.
std::optional<BenchScene> load_file_scene(const std::string& name, const std::string& path,
                                          std::string& why_not);

void set_image_size(Scene& s, int width, int height);

// Each toggle switches one part of `s` between its value in `base` and a nearby alternative,
// so two consecutive renders never see the same scene (no "unchanged" path by accident).
void toggle_camera(Scene& s, const Scene& base);   // eye direction rotated by 4 degrees
void toggle_opacity(Scene& s, const Scene& base);  // every opacity scaled by 0.9
void toggle_colour(Scene& s, const Scene& base);   // every colour scaled by 0.9
void toggle_lighting(Scene& s, const Scene& base); // the light turned by 10 degrees about the camera's up
void toggle_seed(Scene& s, const Scene& base);     // the seed moved by a quarter of its radius

// True when the colour and opacity maps are those of `base` (the reference's maps).
// The reveal edit: material in front of the bone (or, on Marschner-Lobb, the shell) made
// transparent, and on Marschner-Lobb a band of values hidden until now shown.
void reveal_bone(Scene& s, const Scene& base, const Volume& volume);
bool maps_at_base(const Scene& s, const Scene& base);

}  // namespace vs::bench
