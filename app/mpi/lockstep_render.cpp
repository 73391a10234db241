// The ranks meet once per progressive level (and, once ended, until all have): one reduction says whether any stopped, whether all ended and the coarsest level, then a preview is composited.
#include "lockstep_render.h"

#include <chrono>
#include <exception>

#include "cancel_relay.h"
#include "core/scene/scene_validation.h"
#include "core/util/elapsed.h"

namespace vs {
namespace {

using Clock = SteadyClock;

// The path names order the paths from the costliest to the cheapest, so the run's path (the
// costliest any rank took) is a MIN reduction; the reference mode is every rank's or none's.
static_assert(int(RenderPath::fresh) < int(RenderPath::recomposite) &&
              int(RenderPath::recomposite) < int(RenderPath::overlay) &&
              int(RenderPath::overlay) < int(RenderPath::unchanged));

// What a rank says when the ranks meet.
enum class Report {
    level,    // it finished a progressive level
    ended,    // its render is over (it meets with its final image until every rank's is)
    stopped,  // its render was cancelled or failed, or rank 0's client is gone
};

class Lockstep {
public:
    Lockstep(MpiRanks& ranks, const Scene& scene, const VolumePtr& volume, const CompositeCallback& on_composite,
             Clock::time_point start)
        : ranks_(ranks), scene_(scene), volume_(volume), on_composite_(on_composite), start_(start) {}

    // One meeting of every rank: true when every rank has ended. Throws on every rank alike when
    // any rank stopped: RankFailure when a render failed somewhere, else RenderCancelled (or,
    // on rank 0, what its callback threw).
    bool meet(Report mine, const Image& image, const Rect& dirty, int stride, std::exception_ptr failure = nullptr) {
        if (callback_failure_) mine = Report::stopped;
        const int here[3] = {mine == Report::stopped ? 1 : 0, mine == Report::ended ? 0 : 1,
                             mine == Report::level ? stride : 0};
        int all[3];
        MPI_Allreduce(here, all, 3, MPI_INT, MPI_MAX, ranks_.comm());
        if (all[0]) {
            stop();
            ranks_.agree(failure, false);
            if (callback_failure_) std::rethrow_exception(callback_failure_);
            throw RenderCancelled{};
        }
        if (!all[1]) return true;
        // A preview level is composited at once; the full-resolution level waits for the final
        // composite, which covers it.
        if (all[2] > 1) {
            Rect united;
            Image composite;
            try {
                composite = ranks_.composite(scene_, volume_, image, mine == Report::level ? dirty : Rect{}, &united);
            } catch (...) {  // agreed on every rank
                stop();
                throw;
            }
            if (ranks_.rank() == 0 && !united.empty()) show(composite, {all[2], ms_since(start_), united});
        }
        return false;
    }

    bool stopped() const { return stopped_; }
    const std::vector<LevelReport>& levels() const { return levels_; }

private:
    void stop() {
        stopped_ = true;
        ranks_.forget_composite();  // it may hold an abandoned preview
    }

    // Rank 0: what the callback throws stops every rank at the next meeting.
    void show(const Image& composite, const LevelReport& level) {
        levels_.push_back(level);
        if (!on_composite_) return;
        try {
            on_composite_(composite, level);
        } catch (...) {
            callback_failure_ = std::current_exception();
        }
    }

    MpiRanks& ranks_;
    const Scene& scene_;
    const VolumePtr& volume_;
    const CompositeCallback& on_composite_;
    Clock::time_point start_;
    bool stopped_ = false;
    std::exception_ptr callback_failure_;
    std::vector<LevelReport> levels_;
};

}  // namespace

InStepResult render_in_step(MpiRanks& ranks, MPI_Comm cancel_comm, const Scene& scene, const VolumePtr& volume,
                            RenderCaches& caches, const CancelToken& cancel, const CompositeCallback& on_composite,
                            std::exception_ptr failed_here, const RenderPolicy& policy) {
    const auto start = Clock::now();
    InStepResult out;
    RenderResult& r = out.result;
    Image composite;
    Rect united;
    RenderPath costliest = RenderPath::fresh;
    std::vector<LevelReport> levels;
    {
        CancelToken relayed;  // the other ranks' token, cancelled by the relay
        CancelRelay relay(cancel_comm, cancel, relayed);
        Lockstep step(ranks, scene, volume, on_composite, start);
        std::exception_ptr failure = failed_here;
        bool cancelled = false;
        try {
            if (failure) std::rethrow_exception(failure);
            r = render(scene, volume, caches, ranks.rank() == 0 ? cancel : relayed,
                       [&step](const Image& image, const LevelReport& level) {
                           step.meet(Report::level, image, level.dirty, level.stride);
                       },
                       policy);
        } catch (const RenderCancelled&) {
            if (step.stopped()) throw;
            cancelled = true;
        } catch (...) {
            if (step.stopped()) throw;
            failure = std::current_exception();
        }
        if (cancelled || failure) step.meet(Report::stopped, {}, {}, 0, failure);  // throws
        while (!step.meet(Report::ended, r.image, {}, 0)) {
        }
        int path = int(r.stats.path), run_path = path;
        MPI_Allreduce(&path, &run_path, 1, MPI_INT, MPI_MIN, ranks.comm());
        costliest = RenderPath(run_path);
        composite = ranks.composite(scene, volume, r.image, rect_changed_by(r), &united, true);
        ranks.add_rank_stats(out.rank_stats, r.stats, ms_since(start));
        levels = step.levels();
    }
    if (ranks.rank() != 0) {
        r.image = {};
        return out;
    }
    const LevelReport last{1, ms_since(start), united};
    if (!united.empty()) levels.push_back(last);
    r.image = std::move(composite);
    r.stats.path = costliest;
    r.stats.levels = std::move(levels);
    r.stats.ms = last.ms;
    if (on_composite && !united.empty()) on_composite(r.image, last);
    return out;
}

}  // namespace vs
