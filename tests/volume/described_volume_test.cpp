// A volume described but not held (its voxels in a render server): its facts and given
// histograms are there, and every voxel reader refuses it with a message instead of reading.
#include <gtest/gtest.h>

#include "core/render/picking.h"
#include "core/render/renderer.h"
#include "core/scene/scene.h"
#include "core/view/data_probe.h"
#include "core/view/slice.h"
#include "core/volume/volume.h"

namespace vs {
namespace {

std::shared_ptr<Volume> described_head() {
    std::vector<std::uint64_t> coarse(256, 10);
    return Volume::described({40, 30, 20}, {0.5, 0.5, 2.0}, ScalarType::i16, "head", {-1024.0f, 3071.0f},
                             {{256, coarse}});
}

TEST(DescribedVolume, HasItsFactsAndTheHistogramsGiven) {
    const auto v = described_head();
    EXPECT_FALSE(v->holds_voxels());
    EXPECT_EQ(v->dims(), glm::ivec3(40, 30, 20));
    EXPECT_EQ(v->spacing(), glm::dvec3(0.5, 0.5, 2.0));
    EXPECT_EQ(v->range(), (ValueRange{-1024.0f, 3071.0f}));
    EXPECT_EQ(v->world_extent(), glm::dvec3(19.5, 14.5, 38.0));
    EXPECT_EQ(v->voxel_count(), 40u * 30u * 20u);
    EXPECT_EQ(v->voxels().count(), 0u);
    EXPECT_EQ(v->histogram(256), std::vector<std::uint64_t>(256, 10));
    EXPECT_THROW(v->histogram(4096), std::invalid_argument);
    EXPECT_NE(v->id(), described_head()->id());
}

TEST(DescribedVolume, VoxelReadersRefuseIt) {
    const VolumePtr v = described_head();
    try {
        sample_slice(*v, SlicePlane{}, 4, 4);
        FAIL() << "a slice of a volume not held was sampled";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("held by another process"), std::string::npos) << e.what();
    }
    EXPECT_THROW(probe_voxel(*v, {1, 1, 1}), std::invalid_argument);
    Scene scene;
    scene.image.width = scene.image.height = 8;
    RenderCaches caches;
    const CancelToken never;
    EXPECT_THROW(render(scene, v, caches, never, {}, {}), std::invalid_argument);
    EXPECT_THROW(pick_surface(scene, v, 4, 4), std::invalid_argument);
}

TEST(DescribedVolume, BadDescriptionsAreRefused) {
    EXPECT_THROW(Volume::described({0, 1, 1}, glm::dvec3(1.0), ScalarType::u8, "x", {0, 1}, {}), std::invalid_argument);
    EXPECT_THROW(Volume::described({2, 2, 2}, glm::dvec3(-1.0), ScalarType::u8, "x", {0, 1}, {}), std::invalid_argument);
    EXPECT_THROW(Volume::described({2, 2, 2}, glm::dvec3(1.0), ScalarType::u8, "x", {2, 1}, {}), std::invalid_argument);
    EXPECT_THROW(Volume::described({2, 2, 2}, glm::dvec3(1.0), ScalarType::u8, "x", {0, 1}, {{256, {1, 2}}}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace vs
