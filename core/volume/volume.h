// A scalar volume on a regular grid: voxel values, spacing, and derived statistics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "core/volume/physical_space.h"
#include "core/volume/scalar_type.h"
#include "core/volume/value_calibration.h"
#include "core/volume/volume_part.h"
#include "core/volume/voxel_storage.h"

namespace vs {

struct ValueRange {
    float min = 0.0f;
    float max = 0.0f;
    float span() const { return max - min; }
    bool operator==(const ValueRange&) const = default;
};

// Immutable once built; shared between the scene, caches and worker threads.
class Volume {
public:
    // Refuses (throws std::invalid_argument) dimensions <= 0, a voxel count above kMaxVoxels,
    // a data size that does not match, a spacing outside [1e-6, 1e6] or more anisotropic than
    // 1e4, values whose range the float kernels cannot difference without overflow, and
    // borrowed (mapped) float voxels that are not all finite (they cannot be replaced in place:
    // the loader copies such data into owned storage first).
    Volume(int nx, int ny, int nz, glm::dvec3 spacing, VoxelStorage voxels, ScalarType source_type,
           std::string name);
    // The same with float voxels (phantoms, tests), kept as f32.
    Volume(int nx, int ny, int nz, glm::dvec3 spacing, std::vector<float> values,
           ScalarType source_type, std::string name);

    // A volume described but not held: its voxels live in another process (a render server's),
    // which renders, slices and probes it; this one has the facts (dims, spacing, name, source
    // type, range) and the histograms it is given, so panes that show facts, maps and geometry
    // work over it. It holds no voxels (holds_voxels() false): every voxel reader refuses it
    // through require_voxels(), and histogram() gives only the bin counts given.
    static std::shared_ptr<Volume> described(glm::ivec3 dims, glm::dvec3 spacing, ScalarType source_type,
                                             std::string name, ValueRange range,
                                             std::map<int, std::vector<std::uint64_t>> histograms);
    bool holds_voxels() const { return holds_voxels_; }
    // Throws std::invalid_argument naming `what` and the volume when holds_voxels() is false.
    void require_voxels(const char* what) const;

    // 2^34 voxels (a 2048^3 scan; 4096x4096x1024): every voxel index is a std::size_t.
    static constexpr std::int64_t kMaxVoxels = std::int64_t(1) << 34;

    int nx() const { return dims_[0]; }
    int ny() const { return dims_[1]; }
    int nz() const { return dims_[2]; }
    glm::ivec3 dims() const { return {dims_[0], dims_[1], dims_[2]}; }
    std::size_t voxel_count() const { return std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]); }
    glm::dvec3 spacing() const { return spacing_; }
    // One voxel step dt0 = min(spacing), in world units (core/README.md, Coordinates).
    double voxel_step() const;
    // Grid-space extent of the data box [0, n-1] * spacing (the same lengths in world space).
    glm::dvec3 world_extent() const;

    // Where the grid sits in physical space (identity unless the file said otherwise).
    const PhysicalSpace& physical_space() const { return physical_; }
    // Set by loaders before the volume is shared; throws std::invalid_argument naming the
    // problem when PhysicalSpace::problem() finds one.
    void set_physical_space(const PhysicalSpace& space);
    // The file's modality code where it has one ("CT", "MR", ...), else empty.
    const std::string& modality() const { return modality_; }
    void set_modality(std::string modality) { modality_ = std::move(modality); }
    // What the file states the values measure (core/volume/value_calibration.h); set by loaders.
    const ValueCalibration& value_calibration() const { return calibration_; }
    void set_value_calibration(ValueCalibration c) { calibration_ = std::move(c); }

    ScalarType source_type() const { return source_type_; }
    const std::string& name() const { return name_; }
    // A process-unique id: caches keyed on it are never reused for another volume.
    std::uint64_t id() const { return id_; }

    // The voxels at their own width (x fastest). Loops over them use voxels().visit.
    const VoxelStorage& voxels() const { return voxels_; }
    float at(int i, int j, int k) const { return voxels_.at(index(i, j, k)); }
    std::size_t index(int i, int j, int k) const {
        return (std::size_t(k) * std::size_t(dims_[1]) + std::size_t(j)) * std::size_t(dims_[0]) +
               std::size_t(i);
    }

    ValueRange range() const { return range_; }

    // Set when this volume holds one box of a larger grid (a rank of a data-parallel render,
    // core/volume/volume_part.h), before the volume is shared: range() becomes the whole grid's
    // (the renderer classifies and quantises over it). Throws std::invalid_argument when the part
    // does not describe this volume (dims, a held box outside the whole grid, an owned box
    // outside the held one, or a whole range that does not contain this volume's values).
    void set_part(const VolumePart& part);
    const std::optional<VolumePart>& part() const { return part_; }
    // Sentences for the user about how the file was read (an ignored scale, an inverted
    // photometric, a chosen frame), added by the loader before the volume is shared; --info,
    // the CLI and the explorer show them.
    const std::vector<std::string>& notes() const { return notes_; }
    void add_note(std::string note) { notes_.push_back(std::move(note)); }
    // How many 3-D volumes the file holds along a fourth axis (time frames or components; 1 for
    // a 3-D file); this is one of them (the scene key volume.frame chose which).
    int frame_count() const { return frame_count_; }
    void set_frame_count(int frames) { frame_count_ = frames; }

    // How many non-finite voxels were replaced by the range minimum when the volume was built.
    std::size_t non_finite_count() const { return non_finite_; }

    // Counts of voxel values in `bins` equal bins over range(); computed once, then cached. A
    // described volume throws std::invalid_argument for a bin count it was not given.
    std::vector<std::uint64_t> histogram(int bins = 256) const;

private:
    int dims_[3];
    glm::dvec3 spacing_;
    VoxelStorage voxels_;
    ScalarType source_type_;
    std::string name_;
    PhysicalSpace physical_;
    std::string modality_;
    ValueCalibration calibration_;
    std::vector<std::string> notes_;
    int frame_count_ = 1;
    std::uint64_t id_;
    ValueRange range_;
    std::optional<VolumePart> part_;
    std::size_t non_finite_ = 0;
    bool holds_voxels_ = true;
    struct Described {};
    Volume(Described, glm::ivec3 dims, glm::dvec3 spacing, ScalarType source_type, std::string name);
    struct HistogramCache;
    std::shared_ptr<HistogramCache> histogram_cache_;
};

using VolumePtr = std::shared_ptr<const Volume>;

}  // namespace vs
