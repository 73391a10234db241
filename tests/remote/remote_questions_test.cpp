// The questions only the server can answer, asked through the remote worker and compared with
// the same questions asked of a local volume: slices, probes, picks in the newest scene, facts.
#include <gtest/gtest.h>

#include "core/render/picking.h"
#include "core/scene_file/scene_json.h"
#include "core/scene_file/scene_volume.h"
#include "remote_test_helpers.h"
#include "server_process.h"
#include "server_test_helpers.h"
#include "ui/session/volume_facts.h"

namespace vs::remote_test {
namespace {

using nlohmann::json;

class RemoteQuestions : public server_test::ServerTest {
protected:
    void SetUp() override {
        ServerTest::SetUp();
        if (server_->started()) remote_ = std::make_unique<ui::RemoteWorker>(ui::RemoteTarget{"127.0.0.1", server_->port(), ""});
    }
    std::unique_ptr<ui::RemoteWorker> remote_;
};

TEST_F(RemoteQuestions, SlicesAtThePlanesTheSlicerShowsMatchLocalSampling) {
    const Scene scene = scene_from_json(test_scene());
    SlicePlane tilted;
    tilted.centre = {28.0, 35.0, 31.0};
    tilted.normal = glm::normalize(glm::dvec3(0.5, 1.0, -0.3));
    tilted.u = glm::normalize(glm::cross(glm::dvec3(0.0, 0.0, 1.0), tilted.normal));
    tilted.v = glm::cross(tilted.normal, tilted.u);
    tilted.height = 80.0;
    SlicePlane axial;
    axial.centre = {31.5, 31.5, 20.25};
    axial.normal = {0.0, 0.0, -1.0};
    axial.u = {1.0, 0.0, 0.0};
    axial.v = {0.0, 1.0, 0.0};
    axial.height = 64.0;
    for (const SlicePlane& plane : {orthonormalised(tilted), axial}) {
        const std::uint64_t id = remote_->ask_slice({plane, 60, 40});
        const auto a = wait_for_answer(*remote_, id);
        ASSERT_TRUE(a.has_value());
        ASSERT_TRUE(a->error.empty()) << a->error;
        const SliceImage local = sample_slice(*local_, plane, 60, 40);
        ASSERT_EQ(a->slice_image.value.size(), local.value.size());
        float worst = 0.0f;
        for (std::size_t i = 0; i < local.value.size(); ++i)
            worst = std::max(worst, std::abs(a->slice_image.value[i] - local.value[i]));
        EXPECT_LE(worst, 1.0f / 255.0f);
        EXPECT_EQ(a->slice_image.inside, local.inside);
    }
}

TEST_F(RemoteQuestions, ProbesPicksAndFactsMatchTheLocalOnes) {
    const glm::dvec3 point{33.4, 30.2, 29.9};
    const auto probe = wait_for_answer(*remote_, remote_->ask_probe(point));
    ASSERT_TRUE(probe && probe->error.empty());
    const ProbeSample local_probe = probe_voxel(*local_, point);
    EXPECT_EQ(probe->probe_sample.voxel, local_probe.voxel);
    EXPECT_NEAR(probe->probe_sample.value, local_probe.value, 1.0 / 255.0);

    // The pick sees the scene the worker sent last: a camera from the side.
    const json side = edited(test_scene(), {{"camera.eye_dir", {1, 0, 0}}});
    remote_->submit(request_from(side, 1));
    const auto pick = wait_for_answer(*remote_, remote_->ask_pick({30.0, 34.0, true, 0.5, 0.02, 0.5}));
    ASSERT_TRUE(pick && pick->error.empty());
    const auto local_pick = pick_displayed_surface(scene_from_json(side), local_, 30.0, 34.0);
    ASSERT_TRUE(local_pick.has_value());
    ASSERT_TRUE(pick->pick_point.has_value());
    EXPECT_LE(glm::length(*pick->pick_point - *local_pick), 1e-9);

    const auto focus = wait_for_answer(*remote_, remote_->ask_focus_maps({point, 6.0, 1}));
    ASSERT_TRUE(focus && focus->error.empty()) << (focus ? focus->error : "no answer");
    const FocusMaps local_focus = seed_focus_maps(*local_, point, 6.0, 1);
    EXPECT_EQ(focus->focus_maps.opacity, local_focus.opacity);
    EXPECT_EQ(focus->focus_maps.colour, local_focus.colour);

    const auto facts = wait_for_answer(*remote_, remote_->ask_facts());
    ASSERT_TRUE(facts && facts->error.empty());
    ui::VolumeFactsCache cache;
    const ui::VolumeFacts& f = cache.of(*local_, UnitsSetting::automatic);
    EXPECT_EQ(facts->facts_answer.dims, local_->dims());
    EXPECT_EQ(facts->facts_answer.p50, f.p50);
    EXPECT_EQ(facts->facts_answer.units, value_units_name(f.units));
}

}  // namespace
}  // namespace vs::remote_test
