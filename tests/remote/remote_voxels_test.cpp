// The explorer's VoxelSource over a connection (RemoteVoxels) against the local one, asked the
// way the panes ask: again each frame until the answer comes.
#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "remote_test_helpers.h"
#include "ui/remote/remote_voxels.h"

namespace vs::remote_test {
namespace {

using nlohmann::json;

class RemoteVoxelsTest : public server_test::ServerTest {
protected:
    void SetUp() override {
        ServerTest::SetUp();
        if (!server_->started()) return;
        worker_ = std::make_shared<ui::RemoteWorker>(ui::RemoteTarget{"127.0.0.1", server_->port(), ""});
        remote_ = std::make_unique<ui::RemoteVoxels>(worker_);
    }
    std::shared_ptr<ui::RemoteWorker> worker_;
    std::unique_ptr<ui::RemoteVoxels> remote_;
    ui::LocalVoxels local_source_;
};

TEST_F(RemoteVoxelsTest, SlicesPicksAndHoverProbesComeAsTheLocalOnes) {
    SlicePlane plane;
    plane.centre = {31.5, 31.5, 30.0};
    plane.normal = {0.0, 0.0, -1.0};
    plane.u = {1.0, 0.0, 0.0};
    plane.v = {0.0, 1.0, 0.0};
    plane.height = 64.0;
    std::optional<ui::SliceAnswer> slice;
    ASSERT_TRUE(wait_until([&] {
        slice = remote_->slice(*local_, plane, 50, 30);
        return slice && slice->exact;
    }));
    EXPECT_EQ(slice->image.value, local_source_.slice(*local_, plane, 50, 30)->image.value);

    const json side = edited(test_scene(), {{"camera.eye_dir", {1, 0, 0}}});
    const Scene scene = scene_from_json(side);
    worker_->submit(request_from(side, 3));
    const glm::dvec2 at{31.0, 33.0};
    std::optional<std::optional<glm::dvec3>> pick;
    ASSERT_TRUE(wait_until([&] { return (pick = remote_->pick_displayed(scene, local_, 3, at)).has_value(); }));
    const auto local_pick = local_source_.pick_displayed(scene, local_, 3, at);
    ASSERT_TRUE(pick->has_value() && local_pick->has_value());
    EXPECT_LE(glm::length(**pick - **local_pick), 1e-9);

    ui::ProbeCache remote_cache, local_cache;
    std::optional<std::optional<ProbeSample>> hover;
    ASSERT_TRUE(wait_until([&] { return (hover = remote_->surface_probe(remote_cache, scene, local_, at, 3)).has_value(); }));
    const auto local_hover = local_source_.surface_probe(local_cache, scene, local_, at, 3);
    ASSERT_TRUE(hover->has_value() && local_hover->has_value());
    EXPECT_EQ((*hover)->voxel, (*local_hover)->voxel);
    EXPECT_EQ((*hover)->value, (*local_hover)->value);
    // A corner ray misses the sphere: nothing visible there, as locally.
    ASSERT_TRUE(wait_until([&] {
        hover = remote_->surface_probe(remote_cache, scene, local_, {0.5, 0.5}, 3);
        return hover && !*hover;
    }));
    EXPECT_FALSE(*local_source_.surface_probe(local_cache, scene, local_, {0.5, 0.5}, 3));
}

TEST_F(RemoteVoxelsTest, FocusMapsComeLaterAsTheLocalOnes) {
    const glm::dvec3 p{30.0, 31.0, 33.0};
    EXPECT_FALSE(remote_->focus_maps(*local_, p, 7.0, 2).has_value());  // asked: it comes later
    EXPECT_TRUE(remote_->focus_pending());
    std::optional<std::pair<server::FocusRequest, FocusMaps>> came;
    ASSERT_TRUE(wait_until([&] { return (came = remote_->take_focus_maps()).has_value(); }));
    EXPECT_FALSE(remote_->focus_pending());
    EXPECT_EQ(came->first.position, p);
    EXPECT_EQ(came->first.seed_index, 2);
    const FocusMaps local = *local_source_.focus_maps(*local_, p, 7.0, 2);
    EXPECT_EQ(came->second.opacity, local.opacity);
    EXPECT_EQ(came->second.colour, local.colour);
}

}  // namespace
}  // namespace vs::remote_test
