// The rows of the scene key table, and the text the reader, checks and README take from them.
#include "scene_fields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vs {
namespace {

// The cache stores a shade as unorm16 of S / max S, and max S = (ka + kd + ks) / k: with
// k >= 0.01 the far samples (S near (ka + kd + ks) / (1 + k)) keep 1/650 of relative precision,
// within the cached-against-fresh bound; k = 1e-6 left them all at 0 (a black image). Weights up
// to 1000 keep max S finite in float.
constexpr double kMinDepthCueK = 0.01;
constexpr double kMaxLightWeight = 1000;

}  // namespace

namespace {

// A plain field from an accessor lambda, e.g. member([](Scene& s) -> auto& { return s.image.width; }).
template <class F>
auto member(F f) {
    using T = std::remove_reference_t<decltype(f(std::declval<Scene&>()))>;
    return Member<T>{+f};
}

using I = Invalidates;

// `invalidates` follows the renderer's cache keys: the sample cache depends on the volume, the
// image size, camera, sampling and reference mode; a composite on the maps, matte (but its
// seeds), cut, background, ERT and lighting (the samples hold normal codes); seeds alone repaint an overlay; the rest changes
// how a render runs, not what it shows.
const SceneField kFields[] = {
    {"format", Composite{"\"vseeds-scene\""}, I::none, "identifies the file as a scene", nullptr},
    {"version", Composite{"1"}, I::none, "the format's version; only 1 exists", nullptr},
    {"volume.path", PathMember{[](Scene& s) -> auto& { return s.volume.path; }}, I::samples,
     "a volume file or folder, relative to the scene's folder; empty: the phantom", "\"v_16x16x16_uint8.raw\""},
    {"volume.phantom", member([](Scene& s) -> auto& { return s.volume.phantom; }), I::samples,
     "used when path is empty: uniform, sphere, marschner-lobb, head", "\"uniform\""},
    {"volume.size", member([](Scene& s) -> auto& { return s.volume.size; }), I::samples,
     "the phantom's size in voxels; null: each phantom's own", "[12, 12, 12]"},
    {"volume.value", member([](Scene& s) -> auto& { return s.volume.value; }), I::samples,
     "the uniform phantom's value", "0.5"},
    {"volume.raw", Composite{"string or null"}, I::samples,
     "layout of a headerless raw file: NX,NY,NZ:type[:le|be[:SX,SY,SZ]]", "\"16,16,16:uint8\""},
    {"volume.frame", member([](Scene& s) -> auto& { return s.volume.frame; }), I::samples,
     "which 3-D volume to read from a 4-D file: a time frame, or one component of multi-component data",
     "1", {.min = 0, .max = 1000000, .show_value = true}},
    {"volume.spacing", member([](Scene& s) -> auto& { return s.volume.spacing; }), I::samples,
     "voxel size in mm, overriding the file's; null: the file's (1 for TIFF stacks and images)", "[1, 1, 2.5]",
     {.min = 1e-6, .max = 1e6}},
    {"volume.origin", member([](Scene& s) -> auto& { return s.volume.origin; }), I::samples,
     "world (LPS mm) position of the first voxel's centre, overriding the file's; null: the file's", "[-90, -120, 40]"},
    {"volume.orientation", member([](Scene& s) -> auto& { return s.volume.orientation; }), I::samples,
     "where the grid axes i, j, k point, one letter each of L/R, P/A, S/I (LPS is the identity), overriding "
     "the file's; \"\": the file's own",
     "\"LPI\""},
    {"volume.units", member([](Scene& s) -> auto& { return s.volume.units; }), I::none,
     "what the values measure, for the maps and windows a volume opens with: auto believes the file's "
     "statement (a DICOM CT rescale, NRRD sample units, a NIfTI intent) and guesses from the value range only "
     "where it states none; hu: Hounsfield units; ct_stored: CT numbers stored from 0 (HU + 1024); relative: "
     "no fixed meaning. Changes no voxel",
     "\"hu\""},
    {"image.width", member([](Scene& s) -> auto& { return s.image.width; }), I::samples, "in pixels", "24",
     {.min = 1, .max = kMaxImageSide, .show_value = true}},
    {"image.height", member([](Scene& s) -> auto& { return s.image.height; }), I::samples, "in pixels", "24",
     {.min = 1, .max = kMaxImageSide, .show_value = true}},
    {"image.background", member([](Scene& s) -> auto& { return s.image.background; }), I::composite,
     "RGB behind the volume", "[0.5, 0.5, 0.5]", {.min = 0, .max = 1000}},
    {"camera.projection", member([](Scene& s) -> auto& { return s.camera.projection; }), I::samples,
     "parallel rays, or rays from an eye", "\"perspective\""},
    {"camera.target", member([](Scene& s) -> auto& { return s.camera.target; }), I::samples,
     "the point looked at, in world space; null: the centre of the world box", "[8, 8, 8]"},
    {"camera.eye_dir", member([](Scene& s) -> auto& { return s.camera.eye_dir; }), I::samples,
     "from the target toward the eye", "[1, -1, 0]"},
    {"camera.up", member([](Scene& s) -> auto& { return s.camera.up; }), I::samples,
     "the screen's up direction; not parallel to eye_dir", "[1, 0, 0]"},
    {"camera.height", member([](Scene& s) -> auto& { return s.camera.height; }), I::samples,
     "orthographic view height in world units; null: the world box diagonal", "10", {.min = 0, .min_open = true}},
    {"camera.fov_y_deg", member([](Scene& s) -> auto& { return s.camera.fov_y_deg; }), I::samples,
     "perspective vertical field of view, degrees", "40", {.min = 0, .max = 180, .min_open = true, .max_open = true}},
    {"camera.distance", member([](Scene& s) -> auto& { return s.camera.distance; }), I::samples,
     "perspective eye distance; null: 2 box diagonals", "50", {.min = 0, .min_open = true}},
    {"sampling.step", member([](Scene& s) -> auto& { return s.sampling.step; }), I::samples,
     "sample spacing in voxel steps", "0.25",
     {.min = kMinStep, .max = kMaxStep, .phrase = "must be between 1/256 and 10000 voxel steps", .show_value = true}},
    {"sampling.value_bits", member([](Scene& s) -> auto& { return s.sampling.value_bits; }), I::samples,
     "precision of the cached values", "8", {.one_of = {8, 16}}},
    {"sampling.gradient", member([](Scene& s) -> auto& { return s.sampling.gradient; }), I::samples,
     "gradient estimate for shading", "\"sobel\""},
    {"sampling.gradient_storage", member([](Scene& s) -> auto& { return s.sampling.gradient_storage; }), I::samples,
     "gradients from compact cells (8 B/voxel) or from the voxels at every sample; auto: cells when they fit "
     "(at most 2 GiB and a quarter of the available memory)",
     "\"on_the_fly\""},
    {"sampling.complete_when_idle", member([](Scene& s) -> auto& { return s.sampling.complete_when_idle; }),
     I::none,
     "after a final image, sample while idle what it did not need, so that reveals re-composite (vseeds-render: "
     "between the steps of a sequence, reported as idle_ms)",
     "true"},
    {"sampling.preintegrated", member([](Scene& s) -> auto& { return s.sampling.preintegrated; }), I::composite,
     "classify each segment by the values at its two ends (pre-integration): sharp maps at coarse steps",
     "true"},
    {"lighting.ka", member([](Scene& s) -> auto& { return s.lighting.ka; }), I::composite, "ambient weight", "0.2",
     {.min = 0, .max = kMaxLightWeight, .phrase = "ka, kd and ks must be between 0 and 1000", .reported_as = "lighting"}},
    {"lighting.kd", member([](Scene& s) -> auto& { return s.lighting.kd; }), I::composite, "diffuse weight", "0.5",
     {.min = 0, .max = kMaxLightWeight, .phrase = "ka, kd and ks must be between 0 and 1000", .reported_as = "lighting"}},
    {"lighting.ks", member([](Scene& s) -> auto& { return s.lighting.ks; }), I::composite, "specular weight", "0.3",
     {.min = 0, .max = kMaxLightWeight, .phrase = "ka, kd and ks must be between 0 and 1000", .reported_as = "lighting"}},
    {"lighting.m", member([](Scene& s) -> auto& { return s.lighting.m; }), I::composite, "specular exponent", "20",
     {.min = 0, .max = 1e6}},
    {"lighting.light_dir", member([](Scene& s) -> auto& { return s.lighting.light_dir; }), I::composite,
     "camera space: x right, y up, z toward the viewer", "[1, 0, 0]"},
    {"lighting.two_sided", member([](Scene& s) -> auto& { return s.lighting.two_sided; }), I::composite,
     "light back faces as front faces", "false"},
    {"lighting.depth_cue.enabled", member([](Scene& s) -> auto& { return s.lighting.depth_cue; }), I::composite,
     "dim with depth (the paper's eq. 3)", "false"},
    {"lighting.depth_cue.k", member([](Scene& s) -> auto& { return s.lighting.k; }), I::composite,
     "depth cue constant", "2",
     {.min = kMinDepthCueK, .max = 1e6,
      .phrase = "must be between 0.01 and 1e6 (it divides the shading; a smaller k leaves the cached shade too coarse)",
      .show_value = true}},
    {"colour_map.keys", Composite{"[[value, r, g, b], ...]"}, I::composite,
     "explicit keys; empty: a grey ramp over the value range", "[[0, 0, 0, 0], [1, 1, 1, 1]]"},
    {"colour_map.preset", Composite{"string"}, I::composite,
     "a built-in preset instead of keys, placed onto the value range", "\"grayscale\""},
    {"colour_map.file", Composite{"path"}, I::composite,
     "a ParaView colour map file instead of keys, relative to the scene's folder", "\"map.json\""},
    {"colour_map.space", member([](Scene& s) -> auto& { return s.colour_map.space; }), I::composite,
     "interpolation space; default: the preset's or file's", "\"oklab\""},
    {"opacity_map.points", Composite{"[[value, opacity], ...]"}, I::composite,
     "explicit points; empty: a linear ramp over the value range", "[[0, 0], [1, 1]]"},
    {"opacity_map.preset", Composite{"string"}, I::composite, "a built-in preset instead of points", "\"ct-bone\""},
    {"opacity_map.template", Composite{"string"}, I::composite, "a template shape instead of points", "\"tent\""},
    {"opacity_map.params", Composite{"{name: number}"}, I::composite,
     "the template's parameters in data units; missing ones default from the value range", "{\"opacity\": 0.5}"},
    {"opacity_map.interpolation", member([](Scene& s) -> auto& { return s.opacity_map.interpolation; }),
     I::composite, "default: the preset's", "\"linear\""},
    {"matte.enabled", member([](Scene& s) -> auto& { return s.matte.enabled; }), I::composite,
     "the volume seeds matte", "false"},
    {"matte.mn", member([](Scene& s) -> auto& { return s.matte.mn; }), I::composite,
     "matte weight far from every seed", "0.3", {.min = 0, .phrase = "mn and mx must be >= 0", .reported_as = "matte"}},
    {"matte.mx", member([](Scene& s) -> auto& { return s.matte.mx; }), I::composite,
     "matte weight at a seed", "2", {.min = 0, .phrase = "mn and mx must be >= 0", .reported_as = "matte"}},
    {"matte.enhance_opacity", member([](Scene& s) -> auto& { return s.matte.enhance_opacity; }), I::composite,
     "the matte scales opacity as well as colour", "false"},
    {"matte.desaturate", member([](Scene& s) -> auto& { return s.matte.desaturate; }), I::composite,
     "grey outside the seeds", "true"},
    {"matte.seeds",
     Composite{"[{\"position\": [x, y, z], \"radius\": number or \"inf\", \"opacity_map\": {...} or null, "
               "\"colour_map\": {...} or null, \"cut_normal\": [x, y, z] or null, \"label\": integer}, ...]"},
     I::seeds,
     "seed spheres in world units; a seed's own maps (read like the global ones) blend with the global maps "
     "inside its region; cut_normal: its own cut plane; label: the only label it acts on (labels.path; 0 or "
     "absent: any)",
     "[{\"position\": [4, 4, 4], \"radius\": 3}]"},
    {"cut.enabled", member([](Scene& s) -> auto& { return s.cut.enabled; }), I::composite,
     "cut away what lies in front of a plane through each seed, inside the seed's region", "true"},
    {"cut.facing", member([](Scene& s) -> auto& { return s.cut.facing; }), I::composite,
     "normal: the planes face along cut.normal (or a seed's cut_normal); viewer: they face the camera",
     "\"viewer\""},
    {"cut.normal", member([](Scene& s) -> auto& { return s.cut.normal; }), I::composite,
     "the cut plane's normal, pointing away from the viewer", "[1, 0, 0]"},
    {"cut.r_cut", member([](Scene& s) -> auto& { return s.cut.r_cut; }), I::composite,
     "width of the cut's soft edge in front of the plane, world units; null: 2 voxel steps", "3", {.min = 0}},
    {"cut.values", member([](Scene& s) -> auto& { return s.cut.values; }), I::composite,
     "selective cut: only values in [lo, hi] are cut; null: all", "[0.2, 0.8]"},
    {"cut.floor", member([](Scene& s) -> auto& { return s.cut.floor; }), I::composite,
     "what the matte's gamma falls to in front of the plane: 0 removes; null: matte.mn (the paper)", "0",
     {.min = 0}},
    {"cut.remove_labels", member([](Scene& s) -> auto& { return s.cut.remove_labels; }), I::composite,
     "selective cut by label: only voxels of these labels are cut (and only those in cut.values); empty: any",
     "[3, 4]", {.min = 0, .max = kMaxLabelValue, .show_value = true}},
    {"cut.keep_labels", member([](Scene& s) -> auto& { return s.cut.keep_labels; }), I::composite,
     "voxels of these labels are never cut; empty: none kept", "[5]",
     {.min = 0, .max = kMaxLabelValue, .show_value = true}},
    {"labels.path", PathMember{[](Scene& s) -> auto& { return s.labels.path; }}, I::samples,
     "a label map (integer volume: NRRD, .seg.nrrd, NIfTI, ...), relative to the scene's folder, resampled onto "
     "the volume's grid through physical space; empty: no labels",
     "\"labels.nrrd\""},
    // Samples, not composite: a new table reloads the map with it, and a reloaded map is another
    // map to the sample cache (LabelVolume::id).
    {"labels.table", PathMember{[](Scene& s) -> auto& { return s.labels.table; }}, I::samples,
     "label names and colours (ITK-SNAP, 3D Slicer, FreeSurfer, MRIcron .txt or .lut); empty: the label file's "
     "own (.seg.nrrd), MRIcron's .lut and .txt beside it, else generated colours; a change loads the map again",
     "\"labels.txt\""},
    {"labels.items", Composite{"[{\"value\": integer, \"name\": string, \"colour\": [r, g, b], \"opacity\": number, "
                               "\"visible\": boolean}, ...]"},
     I::composite, "per-label overrides of the table; a field left out keeps the table's",
     "[{\"value\": 1, \"visible\": false}]"},
    {"labels.unlabelled", member([](Scene& s) -> auto& { return s.labels.unlabelled; }), I::composite,
     "voxels of label 0 (or outside the label map): drawn as the maps say, or hidden", "\"hide\""},
    {"labels.colour_mode", member([](Scene& s) -> auto& { return s.labels.colour_mode; }), I::composite,
     "a label's colour replaces the colour map's, tints it (multiplies), or is not used", "\"tint\""},
    {"labels.slicer.style", member([](Scene& s) -> auto& { return s.labels.slicer_style; }), I::none,
     "how the explorer's slicer draws labels: outlines, translucent fills, or not at all", "\"fill\""},
    {"labels.slicer.opacity", member([](Scene& s) -> auto& { return s.labels.slicer_opacity; }), I::none,
     "opacity of the slicer's label outlines or fills", "0.3", {.min = 0, .max = 1}},
    {"render.cache", member([](Scene& s) -> auto& { return s.render.cache; }), I::samples,
     "keep the samples for re-composites", "false"},
    {"render.overlay", member([](Scene& s) -> auto& { return s.render.overlay; }), I::none,
     "seed edits repaint only the pixels they touch", "false"},
    {"render.progressive", member([](Scene& s) -> auto& { return s.render.progressive; }), I::none,
     "refine in strides 4, 2, 1", "false"},
    {"render.ert", member([](Scene& s) -> auto& { return s.render.ert; }), I::composite,
     "early ray termination threshold on transmittance; 0: off", "0.1", {.min = 0, .max = 1, .max_open = true}},
    {"render.cache_budget_mb", member([](Scene& s) -> auto& { return s.render.cache_budget_mb; }), I::none,
     "over it only the progressive base level is cached; null: half of the memory available when the render "
     "starts (plus what the cache already holds)", "100", {.min = 0}},
    {"render.reference", member([](Scene& s) -> auto& { return s.render.reference; }), I::samples,
     "double precision, 1/16 voxel steps, no cache, no ERT", "true"},
};

// Bounds as people write them: 8192, 1e6, 1/256.
std::string format_bound(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e5) return std::to_string(static_cast<long long>(v));
    const double e = std::round(std::log10(std::abs(v)));
    if (v > 0 && std::pow(10.0, e) == v) return "1e" + std::to_string(static_cast<int>(e));
    const double inverse = 1.0 / v;
    if (inverse == std::floor(inverse) && std::abs(inverse) < 1e9)
        return "1/" + std::to_string(static_cast<long long>(inverse));
    std::ostringstream out;
    out << v;
    return out.str();
}

constexpr std::pair<const char*, Projection> kProjections[] = {{"orthographic", Projection::orthographic},
                                                               {"perspective", Projection::perspective}};
constexpr std::pair<const char*, GradientMethod> kGradients[] = {{"central", GradientMethod::central},
                                                                 {"sobel", GradientMethod::sobel}};
constexpr std::pair<const char*, GradientStorage> kGradientStorages[] = {
    {"auto", GradientStorage::automatic}, {"cells", GradientStorage::cells}, {"on_the_fly", GradientStorage::on_the_fly}};
constexpr std::pair<const char*, ColourSpace> kSpaces[] = {{"rgb", ColourSpace::rgb}, {"oklab", ColourSpace::oklab}};
constexpr std::pair<const char*, OpacityInterpolation> kInterpolations[] = {
    {"linear", OpacityInterpolation::linear}, {"monotone-cubic", OpacityInterpolation::monotone_cubic}};
constexpr std::pair<const char*, CutFacing> kCutFacings[] = {{"normal", CutFacing::normal},
                                                             {"viewer", CutFacing::viewer}};

constexpr std::pair<const char*, UnitsSetting> kUnits[] = {{"auto", UnitsSetting::automatic},
                                                           {"hu", UnitsSetting::hounsfield},
                                                           {"ct_stored", UnitsSetting::ct_stored},
                                                           {"relative", UnitsSetting::relative}};

constexpr std::pair<const char*, UnlabelledDisplay> kUnlabelled[] = {{"show", UnlabelledDisplay::show},
                                                                   {"hide", UnlabelledDisplay::hide}};
constexpr std::pair<const char*, LabelColourMode> kLabelColourModes[] = {
    {"replace", LabelColourMode::replace}, {"tint", LabelColourMode::tint}, {"off", LabelColourMode::off}};
constexpr std::pair<const char*, SlicerLabelStyle> kSlicerLabelStyles[] = {
    {"outline", SlicerLabelStyle::outline}, {"fill", SlicerLabelStyle::fill}, {"off", SlicerLabelStyle::off}};

template <class E>
std::string names_text(EnumNames<E> names) {
    std::string text;
    for (const auto& [name, value] : names) text += (text.empty() ? "" : " | ") + std::string(name);
    return text;
}

template <class T>
struct TypeText;
template <> struct TypeText<bool> { static std::string get() { return "boolean"; } };
template <> struct TypeText<int> { static std::string get() { return "integer"; } };
template <> struct TypeText<double> { static std::string get() { return "number"; } };
template <> struct TypeText<std::string> { static std::string get() { return "string"; } };
template <> struct TypeText<glm::dvec3> { static std::string get() { return "[x, y, z]"; } };
template <> struct TypeText<std::optional<double>> { static std::string get() { return "number or null"; } };
template <> struct TypeText<std::optional<glm::dvec3>> { static std::string get() { return "[x, y, z] or null"; } };
template <> struct TypeText<std::optional<glm::ivec3>> { static std::string get() { return "[nx, ny, nz] or null"; } };
template <> struct TypeText<std::vector<int>> { static std::string get() { return "[integer, ...]"; } };
template <> struct TypeText<std::optional<std::array<double, 2>>> {
    static std::string get() { return "[lo, hi] or null"; }
};

}  // namespace

const char* invalidates_name(Invalidates what) {
    switch (what) {
        case Invalidates::samples: return "samples";
        case Invalidates::composite: return "composite";
        case Invalidates::seeds: return "seeds";
        case Invalidates::none: return "none";
    }
    return "?";
}

bool Range::admits(double v) const {
    if (!one_of.empty()) return std::find(one_of.begin(), one_of.end(), v) != one_of.end();
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

std::string Range::text() const {
    if (!one_of.empty()) {
        std::string t;
        for (std::size_t i = 0; i < one_of.size(); ++i)
            t += (i == 0 ? "" : (i + 1 == one_of.size() ? " or " : ", ")) + format_bound(one_of[i]);
        return t;
    }
    if (max == kInf) return (min_open ? "> " : ">= ") + format_bound(min);
    if (min == -kInf) return (max_open ? "< " : "<= ") + format_bound(max);
    return (min_open ? "(" : "[") + format_bound(min) + ", " + format_bound(max) + (max_open ? ")" : "]");
}

std::string Range::problem() const {
    if (phrase) return phrase;
    if (show_value && !min_open && !max_open && min > -kInf && max < kInf)
        return "must be between " + format_bound(min) + " and " + format_bound(max);
    const bool interval = one_of.empty() && min > -kInf && max < kInf;
    return (interval ? "must be in " : "must be ") + text();
}

std::span<const SceneField> scene_fields() { return kFields; }

const SceneField* find_scene_field(const std::string& key) {
    for (const SceneField& f : kFields)
        if (key == f.key) return &f;
    return nullptr;
}

std::vector<std::string> scene_section_children(const std::string& section) {
    const std::string prefix = section.empty() ? "" : section + ".";
    std::vector<std::string> children;
    for (const SceneField& f : kFields) {
        const std::string key = f.key;
        if (key.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string child = key.substr(prefix.size(), key.find('.', prefix.size()) - prefix.size());
        if (std::find(children.begin(), children.end(), child) == children.end()) children.push_back(child);
    }
    return children;
}

std::string field_type_text(const SceneField& field) {
    return std::visit(
        [](const auto& access) -> std::string {
            using A = std::decay_t<decltype(access)>;
            if constexpr (std::is_same_v<A, Composite>) return access.type;
            else if constexpr (std::is_same_v<A, PathMember>) return "path";
            else {
                using T = std::decay_t<decltype(access.get(std::declval<const Scene&>()))>;
                if constexpr (std::is_enum_v<T>) return names_text(enum_names(T{}));
                else return TypeText<T>::get();
            }
        },
        field.access);
}

EnumNames<Projection> enum_names(Projection) { return kProjections; }
EnumNames<GradientMethod> enum_names(GradientMethod) { return kGradients; }
EnumNames<GradientStorage> enum_names(GradientStorage) { return kGradientStorages; }
EnumNames<ColourSpace> enum_names(ColourSpace) { return kSpaces; }
EnumNames<OpacityInterpolation> enum_names(OpacityInterpolation) { return kInterpolations; }
EnumNames<CutFacing> enum_names(CutFacing) { return kCutFacings; }
EnumNames<UnitsSetting> enum_names(UnitsSetting) { return kUnits; }
EnumNames<UnlabelledDisplay> enum_names(UnlabelledDisplay) { return kUnlabelled; }
EnumNames<LabelColourMode> enum_names(LabelColourMode) { return kLabelColourModes; }
EnumNames<SlicerLabelStyle> enum_names(SlicerLabelStyle) { return kSlicerLabelStyles; }

}  // namespace vs
