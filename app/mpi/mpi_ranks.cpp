// One rank's load, reductions, failure agreement, compositing and stats.
#include "mpi_ranks.h"

#include <algorithm>
#include <optional>

#include "core/march/gradient_slices.h"
#include "core/util/elapsed.h"
#include "core/march/gradient_volume.h"
#include "core/parallel/part_order.h"
#include "core/parallel/partial_images.h"
#include "core/parallel/volume_parts.h"
#include "core/volume/box_values.h"
#include "core/volume/value_stats.h"
#include "behind_opaque.h"
#include "direct_send.h"
#include "rank_agreement.h"
#include "rank_stats.h"

namespace vs {
namespace {

// Rank 0's part starts at voxel 0 on every axis (the split puts part 0 lowest), so its physical
// space is the whole grid's, bit for bit; the others take it from rank 0.
PhysicalSpace whole_space_from_rank0(const PhysicalSpace& mine, MPI_Comm comm) {
    double values[13];
    for (int c = 0; c < 3; ++c) {
        values[c] = mine.origin[c];
        for (int r = 0; r < 3; ++r) values[3 + 3 * c + r] = mine.directions[c][r];
    }
    values[12] = mine.anatomical ? 1.0 : 0.0;
    MPI_Bcast(values, 13, MPI_DOUBLE, 0, comm);
    PhysicalSpace space;
    for (int c = 0; c < 3; ++c) {
        space.origin[c] = values[c];
        for (int r = 0; r < 3; ++r) space.directions[c][r] = values[3 + 3 * c + r];
    }
    space.anatomical = values[12] != 0.0;
    return space;
}

}  // namespace

Rect rect_changed_by(const RenderResult& r) {
    if (r.stats.path == RenderPath::unchanged) return {};
    if (r.stats.levels.empty()) return r.image.bounds();
    Rect changed;
    for (const LevelReport& level : r.stats.levels) changed = changed.united(level.dirty);
    return changed;
}

MpiRanks::MpiRanks() {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
}

void MpiRanks::agree(std::exception_ptr failure, bool name_rank) { agree_across_ranks(comm_, failure, name_rank); }

std::uint64_t MpiRanks::sum(std::uint64_t mine) {
    std::uint64_t all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_SUM, comm_);
    return all;
}

void MpiRanks::abort_run() { MPI_Abort(comm_, 1); }

VolumePtr MpiRanks::load(const Scene& scene, double max_step_voxels) {
    const int ghost = VolumePart::ghost_needed(max_step_voxels);
    std::optional<GridSplit> split;
    LoadOptions options;
    // The file's grid is known only inside the load: the box is chosen there.
    options.box_of = [&](glm::ivec3 dims) {
        split = split_grid(dims, size_);
        return held_box(split->owned[std::size_t(rank_)], dims, ghost);
    };
    VolumePtr loaded;
    together(true, [&] {
        loaded = load_scene_volume(scene, options);
        if (!split) throw std::logic_error("the loader never asked which box to load");
    });
    const glm::ivec3 dims = split->dims;
    const GridBox& owned = split->owned[std::size_t(rank_)];
    const GridBox held = held_box(owned, dims, ghost);
    // The whole range is the range of the owned voxels of every rank (the held boxes overlap).
    const ValueRange mine = box_range(*loaded, owned_voxels(describe_part(dims, owned, held, {}, {})));
    float lo = mine.min, hi = mine.max;
    MPI_Allreduce(&mine.min, &lo, 1, MPI_FLOAT, MPI_MIN, comm_);
    MPI_Allreduce(&mine.max, &hi, 1, MPI_FLOAT, MPI_MAX, comm_);
    const PhysicalSpace whole_space = whole_space_from_rank0(loaded->physical_space(), comm_);
    VolumePart part = describe_part(dims, owned, held, whole_space, ValueRange{lo, hi});
    together(true, [&] {
        // The loader made this volume for us alone and nothing shares it yet, so describing it
        // as a part (which only set_part may do, before sharing) is safe.
        std::const_pointer_cast<Volume>(loaded)->set_part(part);
    });
    // Compact cells are quantised by the whole grid's measure: each rank measures its owned
    // voxels and the ranks combine them (on-the-fly gradients quantise nothing, and Sobel is
    // measured only when the scene asks for it: it costs a pass of the operator per voxel).
    if (GradientVolume::resolve_storage(scene.sampling.gradient_storage, loaded->voxel_count()) ==
        GradientStorage::cells) {
        WholeCells mine_cells;
        together(true, [&] {
            const CellMeasure central = measure_gradients(*loaded, GradientMethod::central);
            mine_cells.max_central = central.max_gradient;
            mine_cells.integral = central.integral;
            if (scene.sampling.gradient == GradientMethod::sobel)
                mine_cells.max_sobel = measure_gradients(*loaded, GradientMethod::sobel).max_gradient;
        });
        float maxima[2] = {mine_cells.max_central, mine_cells.max_sobel}, all[2];
        int integral = mine_cells.integral ? 1 : 0, all_integral = 1;
        MPI_Allreduce(maxima, all, 2, MPI_FLOAT, MPI_MAX, comm_);
        MPI_Allreduce(&integral, &all_integral, 1, MPI_INT, MPI_LAND, comm_);
        part.cells = {all[0], all[1], all_integral != 0};
        together(true, [&] { std::const_pointer_cast<Volume>(loaded)->set_part(part); });
    }
    return loaded;
}

std::vector<std::uint64_t> MpiRanks::whole_histogram(const Volume& volume, int bins) {
    if (!volume.part()) return volume.histogram(bins);
    std::vector<std::uint64_t> mine = box_histogram(volume, owned_voxels(*volume.part()), volume.range(), bins);
    std::vector<std::uint64_t> all(mine.size());
    MPI_Allreduce(mine.data(), all.data(), int(mine.size()), MPI_UINT64_T, MPI_SUM, comm_);
    return all;
}

VolumeValues MpiRanks::values(const Volume& volume) {
    VolumeValues values = volume_values(volume);
    if (!volume.part()) return values;
    // Every rank asks for the histogram alike (the choice reads the same reduced values), so the
    // reduction inside is reached by all of them or by none.
    values.histogram = [this, &volume] { return whole_histogram(volume, kStatsBins); };
    return values;
}

Image MpiRanks::finish(const Scene& scene, const VolumePtr& volume, RenderResult& result) {
    return composite(scene, volume, result.image, rect_changed_by(result), nullptr, true);
}

Image MpiRanks::composite(const Scene& scene, const VolumePtr& volume, const Image& partial, const Rect& changed_here,
                          Rect* united_out, bool count_behind_opaque) {
    const auto start = SteadyClock::now();
    together(true, [&] {
        if (!volume->part() || !partial.partial())
            throw std::runtime_error("the renderer returned a whole image, not a partial one: this build's renderer "
                                     "does not render parts of a volume");
    });
    // A frame of another size starts a new composite (every rank sees the same sizes).
    const bool new_frame = composite_.width != partial.width || composite_.height != partial.height;
    if (new_frame) composite_ = empty_partial(partial.width, partial.height);
    const Rect mine = new_frame ? partial.bounds() : changed_here;
    // The union of every rank's changed rectangle: MIN of (x0, y0, -x1, -y1); an empty one
    // is (width, height, 0, 0) so that it never widens the union.
    int corners[4] = {mine.empty() ? partial.width : mine.x0, mine.empty() ? partial.height : mine.y0,
                      mine.empty() ? 0 : -mine.x1, mine.empty() ? 0 : -mine.y1};
    int united[4];
    MPI_Allreduce(corners, united, 4, MPI_INT, MPI_MIN, comm_);
    const Rect changed{united[0], united[1], -united[2], -united[3]};
    if (united_out) *united_out = changed.empty() ? Rect{} : changed;
    const std::vector<int> order = scene_visibility_order(split_grid(volume->part()->whole_dims, size_), scene, volume);
    if (!count_behind_opaque) {
        bytes_sent_ += direct_send(partial, changed, order, comm_, rank_ == 0 ? &composite_ : nullptr);
    } else {
        // Each rank counts in its own strip; rank 0 sums the strips.
        BehindOpaque behind(scene, volume, size_);
        bytes_sent_ += direct_send(partial, changed, order, comm_, rank_ == 0 ? &composite_ : nullptr,
                                   [&behind](int part, const Image& front, const Rect& strip) {
                                       behind.before_part(part, front, strip);
                                   });
        behind_opaque_.assign(std::size_t(size_), 0);
        MPI_Reduce(behind.counts().data(), behind_opaque_.data(), size_, MPI_UINT64_T, MPI_SUM, 0, comm_);
    }
    Image out = rank_ == 0 ? over_background(composite_, glm::vec3(scene.image.background)) : Image{};
    const double ms = ms_since(start);
    composite_ms_ += ms;
    // The final composite follows the render; a preview's is made inside it, from its levels.
    if (!count_behind_opaque) preview_composite_ms_ += ms;
    return out;
}

void MpiRanks::add_rank_stats(nlohmann::json& stats, const RenderStats& mine, double wall_ms) {
    const nlohmann::json entry = {{"rank", rank_},
                                  {"path", to_string(mine.path)},
                                  {"ms", mine.ms},
                                  {"samples", mine.samples},
                                  {"samples_visited", mine.samples_visited},
                                  {"bytes_sent", bytes_sent_},
                                  {"composite_ms", composite_ms_},
                                  {"render_ms", std::max(0.0, mine.ms - preview_composite_ms_)},
                                  {"peak_rss_bytes", peak_rss_bytes()}};
    bytes_sent_ = 0;
    composite_ms_ = preview_composite_ms_ = 0.0;
    nlohmann::json per_rank = gather_to_rank0(entry, comm_);
    if (rank_ != 0) return;
    // Every sample belongs to one rank, so the run's samples are the sum; the time is rank 0's
    // render with the compositing, which waits for the slowest rank.
    std::uint64_t samples = 0, visited = 0;
    for (const nlohmann::json& r : per_rank) {
        samples += r.at("samples").get<std::uint64_t>();
        visited += r.at("samples_visited").get<std::uint64_t>();
    }
    // Rank 0 alone has the sums of every strip's count.
    std::uint64_t behind = 0;
    for (std::size_t r = 0; r < per_rank.size() && r < behind_opaque_.size(); ++r) {
        per_rank[r]["samples_behind_opaque"] = behind_opaque_[r];
        behind += behind_opaque_[r];
    }
    behind_opaque_.clear();
    stats["ms"] = wall_ms;
    stats["samples"] = samples;
    stats["samples_behind_opaque"] = behind;
    stats["samples_visited"] = visited;
    stats["ranks"] = size_;
    stats["per_rank"] = std::move(per_rank);
}

}  // namespace vs
