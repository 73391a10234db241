// Every rank's share of a question, agreed on and reduced: sums where each value is one rank's (exact), gathers where rank 0 needs every rank's values.
#include "mpi_questions.h"

#include <exception>
#include <stdexcept>

#include "app/mpi/gather_varying.h"
#include "app/mpi/rank_agreement.h"
#include "core/render/picking.h"
#include "core/scene_file/scene_json.h"
#include "core/volume/value_stats.h"

namespace vs::server {
namespace {

using nlohmann::json;

std::string question(const char* kind, json fields) {
    fields["question"] = kind;
    return fields.dump();
}

// One rank's share, before the reduction.
struct Share {
    std::string kind;
    SliceImage slice;
    ProbeSample probe;
    Scene scene;  // a pick's
    PickRequest pick;
    std::vector<float> ray;  // a pick's ray samples this rank owns, 0 elsewhere
    FocusReading focus;
    int seed_index = 0;
};

Share read_share(const VolumePtr& volume, const std::string& base_dir, const std::string& text) {
    const json q = json::parse(text);
    Share s;
    s.kind = q.at("question").get<std::string>();
    if (s.kind == "slice") {
        const SliceRequest r = parse_slice_request(q);
        s.slice = sample_slice(*volume, r.plane, r.width, r.height);
    } else if (s.kind == "probe") {
        s.probe = probe_voxel(*volume, parse_probe_request(q));
    } else if (s.kind == "pick") {
        s.scene = scene_from_json(q.at("scene"), base_dir);
        s.pick = parse_pick_request(q);
        s.ray = pick_ray_values(s.scene, volume, s.pick.x, s.pick.y);
    } else if (s.kind == "focus_maps") {
        const FocusRequest r = parse_focus_request(q);
        s.focus = read_focus(*volume, r.position, r.radius);
        s.seed_index = r.seed_index;
    } else if (s.kind != "fine_histogram") {
        throw std::invalid_argument("rank work: unknown question \"" + s.kind + "\"");
    }
    return s;
}

// Sums `values` over the ranks into rank 0's: each entry is at most one rank's (the others
// hold 0), so the float sums are exact.
void sum_to_rank0(MPI_Comm comm, std::vector<float>& values) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    if (rank == 0) MPI_Reduce(MPI_IN_PLACE, values.data(), int(values.size()), MPI_FLOAT, MPI_SUM, 0, comm);
    else MPI_Reduce(values.data(), nullptr, int(values.size()), MPI_FLOAT, MPI_SUM, 0, comm);
}

// The one value of the rank that has it (`mine` where this rank has one), on rank 0.
template <class T>
std::optional<T> the_one_on_rank0(MPI_Comm comm, const std::optional<T>& mine) {
    double sent[2] = {mine ? 1.0 : 0.0, mine ? double(*mine) : 0.0}, got[2] = {0.0, 0.0};
    MPI_Reduce(sent, got, 2, MPI_DOUBLE, MPI_SUM, 0, comm);
    if (got[0] != 1.0) return std::nullopt;  // none had it (or, impossibly, two)
    return T(got[1]);
}

// Every rank must hold `n` values for the reduction that follows; throws on every rank (so none
// waits in it) when they do not.
void agree_on_count(MPI_Comm comm, std::size_t n, const char* what) {
    long long mine[2] = {static_cast<long long>(n), -static_cast<long long>(n)}, all[2];
    MPI_Allreduce(mine, all, 2, MPI_LONG_LONG, MPI_MIN, comm);
    if (all[0] != -all[1]) throw std::runtime_error(std::string("the ranks disagree on the length of ") + what);
}

}  // namespace

std::string slice_question(const SliceRequest& r) { return question("slice", slice_request_json(r)); }
std::string probe_question(glm::dvec3 world) { return question("probe", probe_request_json(world)); }
std::string pick_question(const Scene& scene, const PickRequest& r) {
    json fields = pick_request_json(r);
    fields["scene"] = scene_to_json(scene);
    return question("pick", std::move(fields));
}
std::string focus_question(const FocusRequest& r) { return question("focus_maps", focus_request_json(r)); }
std::string fine_histogram_question() { return question("fine_histogram", json::object()); }

RankAnswer answer_in_step(MpiRanks& ranks, MPI_Comm comm, const VolumePtr& volume, const std::string& base_dir,
                          const std::string& text) {
    Share s;
    std::exception_ptr failure;
    try {
        s = read_share(volume, base_dir, text);
    } catch (...) {
        failure = std::current_exception();
    }
    agree_across_ranks(comm, failure, false);
    RankAnswer a;
    if (s.kind == "slice") {
        // Values and the inside mask in one reduction.
        const std::size_t n = s.slice.value.size();
        std::vector<float> both = std::move(s.slice.value);
        both.insert(both.end(), s.slice.inside.begin(), s.slice.inside.end());
        sum_to_rank0(comm, both);
        a.slice.width = s.slice.width;
        a.slice.height = s.slice.height;
        a.slice.value.assign(both.begin(), both.begin() + std::ptrdiff_t(n));
        a.slice.inside.assign(both.begin() + std::ptrdiff_t(n), both.end());
    } else if (s.kind == "probe") {
        std::vector<float> value{s.probe.value};
        sum_to_rank0(comm, value);
        a.probe = s.probe;  // the whole grid's voxel and inside, alike on every rank
        a.probe.value = value[0];
    } else if (s.kind == "pick") {
        agree_on_count(comm, s.ray.size(), "a pick's ray");
        sum_to_rank0(comm, s.ray);
        if (ranks.rank() == 0)
            a.pick = s.pick.displayed
                         ? pick_displayed_surface_along(s.scene, volume, s.pick.x, s.pick.y, s.ray, s.pick.fraction,
                                                        s.pick.min_alpha)
                         : pick_surface_along(s.scene, volume, s.pick.x, s.pick.y, s.ray, s.pick.threshold);
    } else if (s.kind == "focus_maps") {
        FocusReading whole;
        whole.around = gather_varying(comm, s.focus.around.data(), int(s.focus.around.size()), MPI_FLOAT).all;
        whole.centre = the_one_on_rank0(comm, s.focus.centre);
        whole.nearest = the_one_on_rank0(comm, s.focus.nearest);
        if (ranks.rank() == 0) a.focus = focus_maps_from(whole, volume->range(), s.seed_index);
    } else if (s.kind == "fine_histogram") {
        a.fine_histogram = ranks.whole_histogram(*volume, kStatsBins);
    }
    return a;
}

}  // namespace vs::server
