// The protocol's questions about the volume that only the server can answer (it holds the
// voxels): slices for the slicer, the data probe, surface picks and the information pane's
// facts. Each request and answer as JSON fields, read back with every field checked; both ends
// use these, so the wire's format is written once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "core/maps/map_choice.h"
#include "core/scene/scene.h"
#include "core/seeds/focus_maps.h"
#include "core/view/data_probe.h"
#include "core/view/slice.h"
#include "core/volume/physical_space.h"
#include "core/volume/value_calibration.h"
#include "core/volume/volume.h"

namespace vs::server {

// A message the peer got wrong: what() names the field.
class QueryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The slicer's picture: `plane` sampled at width x height pixel centres (sample_slice).
struct SliceRequest {
    SlicePlane plane;
    int width = 0, height = 0;
};
inline constexpr int kMaxSliceSide = 8192;
nlohmann::json slice_request_json(const SliceRequest& request);
SliceRequest parse_slice_request(const nlohmann::json& fields);

// The slice answer's header fields (width, height, compression, raw_bytes) and payload:
// width * height little-endian floats (values over the volume's range, 0..1) then as many
// bytes (1 inside the data box, 0 outside), zlib-compressed.
struct EncodedSlice {
    nlohmann::json fields;
    std::vector<std::uint8_t> payload;
};
EncodedSlice encode_slice(const SliceImage& slice);
SliceImage decode_slice(const nlohmann::json& header, const std::vector<std::uint8_t>& payload);

// The data probe at a world point (probe_voxel).
nlohmann::json probe_request_json(glm::dvec3 world);
glm::dvec3 parse_probe_request(const nlohmann::json& fields);
nlohmann::json probe_answer_json(const ProbeSample& sample);
ProbeSample parse_probe_answer(const nlohmann::json& fields);

// A surface pick along the ray of image point (x, y) of the session's current scene:
// pick_displayed_surface (`displayed`) or pick_surface at `threshold`.
struct PickRequest {
    double x = 0.0, y = 0.0;
    bool displayed = true;
    double fraction = 0.5, min_alpha = 0.02;  // for displayed
    double threshold = 0.5;                   // for the first surface
};
nlohmann::json pick_request_json(const PickRequest& request);
PickRequest parse_pick_request(const nlohmann::json& fields);
nlohmann::json pick_answer_json(const std::optional<glm::dvec3>& point);
std::optional<glm::dvec3> parse_pick_answer(const nlohmann::json& fields);

// A new seed's focus maps (seed_focus_maps) at `position` with `radius` (not positive and
// finite: the default spread) for the seed numbered `seed_index` (its palette colour).
struct FocusRequest {
    glm::dvec3 position{0.0};
    double radius = 0.0;
    int seed_index = 0;
};
nlohmann::json focus_request_json(const FocusRequest& request);
FocusRequest parse_focus_request(const nlohmann::json& fields);
// The answer carries the maps as a seed of the scene file (matte.seeds' entry) holding them:
// the scene file's own writer and reader, so the wire needs no map format of its own.
// `scene_json`: any complete scene (the seed is read as one of its seeds).
nlohmann::json focus_answer_json(const Scene& scene, const FocusRequest& request, const FocusMaps& maps);
FocusMaps parse_focus_answer(const nlohmann::json& fields, const nlohmann::json& scene_json);

// What the information pane shows of a volume, beyond volume_info's name, dims, range and
// histogram; the units as decided under the session's scene's volume.units.
struct VolumeDescription {
    std::string name;
    glm::ivec3 dims{0};
    glm::dvec3 spacing{1.0};
    PhysicalSpace space;
    std::string source_type;  // scalar_type_name
    std::string modality;     // empty when the file has none
    int frames = 1;
    ValueRange range;
    double p1 = 0.0, p50 = 0.0, p99 = 0.0;  // percentiles of the values
    std::uint64_t bytes = 0;                // the voxels at their own width
    std::string units;                      // value_units_name
    std::string units_why;
    ValueCalibration calibration;           // what the file states the values measure
    std::vector<std::uint64_t> fine_histogram;  // kStatsBins counts over the range (the percentiles' and map choice's)
};
nlohmann::json description_json(const VolumeDescription& d);
VolumeDescription parse_description(const nlohmann::json& fields);

}  // namespace vs::server
