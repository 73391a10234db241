// Helpers every format reader shares: error wording, progress/cancel, safe sizes, sample conversion.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/io/load_volume.h"
#include "core/volume/voxel_storage.h"

namespace vs::io {

// What one load is doing: the file it names in errors and how it reports progress / cancels.
class LoadContext {
public:
    LoadContext(std::string path, const LoadOptions& options);

    const std::string& path() const { return path_; }
    // Which 3-D volume of a 4-D file to read (LoadOptions::frame).
    int frame() const { return options_.frame; }
    const LoadOptions& options() const { return options_; }

    // Throws VolumeLoadError("<path>: <problem>"); every reader words its errors through this.
    [[noreturn]] void fail(const std::string& problem) const;
    // Like fail(), for a problem in a file other than the one being loaded (a detached data file).
    [[noreturn]] void fail_in(const std::string& file, const std::string& problem) const;

    // Reports `fraction` (clamped to [0,1], never going backwards) and throws if cancelled.
    void progress(double fraction) const;
    void throw_if_cancelled() const;

    // A sentence for the user about how the file was read (an ignored scale, an inverted
    // photometric, a chosen frame); make_volume hands them to the Volume.
    void note(std::string sentence) const { notes_.push_back(std::move(sentence)); }
    const std::vector<std::string>& notes() const { return notes_; }
    // The frames check_frame found (1 until then); make_volume hands it to the Volume.
    int frames() const { return frames_; }
    void set_frames(int frames) const { frames_ = frames; }

    // For a reader that reads only a box (LoadOptions::box_of), once the grid's `dims` are known:
    // the box to read, or nothing when the options ask for none. Fails naming the file and the
    // box when it is empty or outside the grid, and checks the box (the grid was not: see
    // checked_grid_count) against the memory at the storage width of `source`. The box is then
    // the reader's: make_volume builds the box, and load_volume copies nothing out.
    std::optional<GridBox> read_box(glm::ivec3 dims, ScalarType source) const;
    // The box read_box handed out, if it did.
    const std::optional<GridBox>& box() const { return box_; }

private:
    std::string path_;
    const LoadOptions& options_;
    mutable std::vector<std::string> notes_;
    mutable int frames_ = 1;
    mutable double last_fraction_ = 0.0;
    mutable std::optional<GridBox> box_;
};

// nx*ny*nz as a voxel count, refusing (with a clear error) non-positive or overflowing
// dimensions, anything above Volume::kMaxVoxels and volumes the machine's available memory
// cannot hold at the storage width of `source` (see resident_bytes_per_voxel), before anything
// is allocated. Callers that do not know the type yet get the widest storage, f32.
std::size_t checked_voxel_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny,
                                std::int64_t nz, ScalarType source = ScalarType::f32);
// checked_voxel_count for readers that read only a box when LoadOptions::box_of asks for one:
// with box_of the grid is never held, so it is checked only for sane dimensions (up to
// kMaxBoxedGridVoxels) and not against the memory, which LoadContext::read_box checks for the
// box; without box_of it is checked_voxel_count. A reader that then reads the whole after all
// (a layout it cannot read a box of) calls checked_voxel_count first.
std::size_t checked_grid_count(const LoadContext& ctx, std::int64_t nx, std::int64_t ny, std::int64_t nz,
                               ScalarType source = ScalarType::f32);
// The largest grid a box may be read from: 2^40 voxels (4 TiB of float32), far beyond what one
// machine holds, so that each rank of a data-parallel render can read its part of it.
inline constexpr std::int64_t kMaxBoxedGridVoxels = std::int64_t(1) << 40;

// The compact cells of four 16-bit integers (value, gradient) the kernels sample where they are
// kept (core/march/gradient_volume.h; the skip grid's block ranges add 1/64 byte, within the
// rounding of the memory check).
inline constexpr std::uint64_t kCellBytesPerVoxel = 8;
// What a volume of `voxels` voxels stored as `storage` costs resident once it renders, besides
// the sample cache: the voxels at their own width, plus the cells when gradient_cells_fit says
// they are kept (core/util/memory_budget.h). A mapped file counts at full width too: rendering
// reads every voxel, so all its pages become resident, and though the page cache may drop them
// again under pressure, a volume whose pages keep being dropped renders at disk speed.
std::uint64_t resident_bytes_per_voxel(StorageType storage, std::uint64_t voxels,
                                       std::optional<std::uint64_t> available);
// "a 2048x2048x512 volume needs about 26 GB of memory to load and render ..." when the machine
// has less memory available than that (core/util/memory_budget.h), else nothing.
std::optional<std::string> volume_memory_shortfall(std::int64_t nx, std::int64_t ny, std::int64_t nz,
                                                   ScalarType source = ScalarType::f32);

// Checks the requested frame against the `frames` a file holds along its fourth axis (`what`:
// "time frames", "components"), failing with a message that names both; for a file with more
// than one, notes which was read.
void check_frame(const LoadContext& ctx, std::int64_t frames, const std::string& what);

// count * element bytes, which cannot overflow once the count has passed checked_voxel_count.
std::size_t byte_count(std::size_t voxels, ScalarType type);

// Scalar types by the names the raw convention and the --raw flag use ("uint16", "float32").
bool scalar_type_from_name(std::string_view name, ScalarType& type);

// Converts `count` samples of `type` from `bytes` into `out` (resized), swapping byte order
// when `swap_bytes`; reports progress over [from, to] and honours cancellation on the way.
void convert_samples(const LoadContext& ctx, const void* bytes, std::size_t count,
                     ScalarType type, bool swap_bytes, std::vector<float>& out,
                     double from = 0.0, double to = 1.0);

// The same samples into owned storage at the data's own width (storage_type_for(type)):
// u8, i8, u16, i16 and f32 as they are (swapped when `swap_bytes`), u32, i32 and f64 converted
// to f32 with a note saying so and what precision was lost (core/README.md, Loading).
VoxelStorage owned_voxels(const LoadContext& ctx, const void* bytes, std::size_t count, ScalarType type,
                          bool swap_bytes, double from = 0.0, double to = 1.0);
// The same for samples of `type` already copied as they are into `storage` (which
// storage_type_for(type) must describe; not f64, whose samples are wider): swaps and converts
// them where they lie, so a big file is never held twice. Throws std::logic_error otherwise.
void convert_in_place(const LoadContext& ctx, VoxelStorage& storage, ScalarType type, bool swap_bytes,
                      double from = 0.0, double to = 1.0);
// The note owned_voxels leaves for u32, i32 and f64 data held as f32, `inexact` being how many
// integers lay beyond 2^24 (float's exact range); readers that convert on their own path use it too.
void note_float32_storage(const LoadContext& ctx, ScalarType type, std::size_t inexact);

constexpr bool host_is_big_endian() {
    return std::endian::native == std::endian::big;
}

// Builds the Volume with the identity physical space (and the overrides the options carry),
// turning the constructor's std::invalid_argument into a VolumeLoadError. file_geometry.h has
// the overload for files that say where they sit. The context's notes go with it.
VolumePtr make_volume(const LoadContext& ctx, int nx, int ny, int nz, glm::dvec3 spacing,
                      VoxelStorage voxels, ScalarType source_type);

// value = slope * v + intercept for every voxel, failing (naming `file`) when a finite voxel
// would land beyond float's range: the Inf would pass for a non-finite voxel and blank the
// volume. `slope_key` and `intercept_key` are the header's names for the two.
void rescale_values(const LoadContext& ctx, const std::string& file, std::vector<float>& values, double slope,
                    double intercept, const char* slope_key, const char* intercept_key);

// The file name without folders, used as the volume's display name.
std::string display_name(const std::string& path);

// Size of a regular file; fails (naming `file`) if it is missing or not a regular file, so a
// header can never point a reader at a device, a pipe or a folder.
std::uintmax_t regular_file_size(const LoadContext& ctx, const std::string& file);

}  // namespace vs::io
