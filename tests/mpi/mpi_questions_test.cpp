// A client's questions answered by every rank's share (app/server/mpi_questions.h) against the same questions asked of the whole volume, at every rank count; a question one rank cannot read fails on every rank and the next is answered.
#include <gtest/gtest.h>

#include "app/server/mpi_questions.h"
#include "core/io/phantoms.h"
#include "core/render/picking.h"
#include "core/scene_file/scene_json.h"
#include "core/volume/value_stats.h"
#include "mpi_ranks.h"
#include "mpi_test_helpers.h"

namespace vs::server {
namespace {

using nlohmann::json;

// The head phantom at a size every rank count up to 4 splits along more than one axis, seen at
// an angle so the pick rays cross several parts.
json head_scene() {
    return json::parse(R"({
      "format": "vseeds-scene", "version": 1,
      "volume": {"phantom": "head", "size": [45, 38, 29]},
      "image": {"width": 40, "height": 36},
      "camera": {"eye_dir": [0.8, 0.5, 0.3]},
      "matte": {"enabled": true, "mn": 0.3, "mx": 1.0, "seeds": [{"position": [20, 18, 14], "radius": 9}]}
    })");
}

class MpiQuestions : public ::testing::Test {
protected:
    void SetUp() override {
        scene_ = scene_from_json(head_scene());
        whole_ = make_phantom("head", {45, 38, 29}, 0.0f);
        part_ = ranks_.load(scene_, 2.0);
    }
    RankAnswer ask(const std::string& question) { return answer_in_step(ranks_, ranks_.comm(), part_, "", question); }
    bool rank0() const { return ranks_.rank() == 0; }
    MpiRanks ranks_;
    Scene scene_;
    VolumePtr whole_, part_;
};

TEST_F(MpiQuestions, SlicesAndProbesAreTheWholeVolumesExactly) {
    // A tilted plane through the middle, and the whole grid's far x face (every point inside).
    const SlicePlane tilted = orthonormalised({{22.0, 18.5, 14.0}, {0.4, 0.3, 1.0}, {1.0, 0.0, 0.0}, {}, 50.0});
    const SlicePlane far = orthonormalised({{44.0, 18.5, 14.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {}, 50.0});
    for (const SlicePlane& p : {tilted, far}) {
        const SliceImage got = ask(slice_question({p, 53, 41})).slice;
        if (!rank0()) continue;
        const SliceImage want = sample_slice(*whole_, p, 53, 41);
        EXPECT_EQ(got.value, want.value);
        EXPECT_EQ(got.inside, want.inside);
    }
    for (const glm::dvec3 w : {glm::dvec3(22.5, 19.0, 14.5), glm::dvec3(44.0, 37.0, 28.0), glm::dvec3(11.3, 9.6, 7.2),
                               glm::dvec3(-3.0, 4.0, 5.0), glm::dvec3(0.0, 0.0, 0.0)}) {
        const ProbeSample got = ask(probe_question(w)).probe;
        if (!rank0()) continue;
        const ProbeSample want = probe_voxel(*whole_, w);
        EXPECT_EQ(got.inside, want.inside);
        EXPECT_EQ(got.voxel, want.voxel);
        EXPECT_EQ(got.value, want.value);
    }
}

TEST_F(MpiQuestions, PicksFocusMapsAndTheFineHistogramAreTheWholeVolumes) {
    int hits = 0;
    for (const double x : {8.5, 15.0, 20.0, 24.5, 31.0})
        for (const double y : {10.5, 18.0, 27.0})
            for (const bool displayed : {true, false}) {
                const PickRequest r{x, y, displayed, 0.5, 0.02, 0.3};
                const std::optional<glm::dvec3> got = ask(pick_question(scene_, r)).pick;
                if (!rank0()) continue;
                const std::optional<glm::dvec3> want =
                    displayed ? pick_displayed_surface(scene_, whole_, x, y, r.fraction, r.min_alpha)
                              : pick_surface(scene_, whole_, x, y, r.threshold);
                ASSERT_EQ(got.has_value(), want.has_value()) << x << ", " << y;
                if (want) {
                    EXPECT_EQ(*got, *want) << x << ", " << y;
                    ++hits;
                }
            }
    if (rank0()) {
        EXPECT_GT(hits, 10);  // the picks find the head, not only empty rays
    }
    for (const FocusRequest& r : {FocusRequest{{22.0, 19.0, 14.0}, 0.0, 0}, FocusRequest{{30.0, 10.0, 20.0}, 4.0, 2},
                                  FocusRequest{{22.5, 19.0, 14.5}, 0.3, 1}}) {
        const FocusMaps got = ask(focus_question(r)).focus;
        if (!rank0()) continue;
        const FocusMaps want = seed_focus_maps(*whole_, r.position, r.radius, r.seed_index);
        EXPECT_EQ(got.opacity, want.opacity);
        EXPECT_EQ(got.colour, want.colour);
        EXPECT_EQ(got.centre, want.centre);
        EXPECT_EQ(got.half_width, want.half_width);
    }
    const std::vector<std::uint64_t> fine = ask(fine_histogram_question()).fine_histogram;
    EXPECT_EQ(fine, whole_->histogram(kStatsBins));
}

TEST_F(MpiQuestions, AQuestionOneRankCannotReadFailsOnEveryRankAndTheNextIsAnswered) {
    const int last = ranks_.count() - 1;
    // The last rank is handed a question it cannot read (a slice without its fields): were it
    // left out of step, the probe after would hang or mix with the slice's reduction.
    const std::string question = ranks_.rank() == last ? std::string(R"({"question": "slice"})")
                                                        : slice_question({SlicePlane{}, 8, 8});
    try {
        ask(question);
        FAIL() << "a question rank " << last << " could not read was answered";
    } catch (const RankFailure& e) {
        EXPECT_EQ(e.rank(), last);
        EXPECT_NE(std::string(e.what()).find("\"centre\""), std::string::npos) << e.what();
    }
    const glm::dvec3 w{22.0, 18.0, 14.0};
    const ProbeSample got = ask(probe_question(w)).probe;
    if (rank0()) {
        EXPECT_EQ(got.value, probe_voxel(*whole_, w).value);
    }
}

}  // namespace
}  // namespace vs::server
