// A rank's part of a phantom: the box it holds, the whole volume's range and map-choice histogram by reduction.
#include <gtest/gtest.h>

#include "core/io/phantoms.h"
#include "core/parallel/volume_parts.h"
#include "core/volume/value_stats.h"
#include "mpi_ranks.h"

namespace vs {
namespace {

Scene phantom_scene(const char* name, glm::ivec3 size) {
    Scene scene;
    scene.volume.phantom = name;
    scene.volume.size = size;
    return scene;
}

TEST(MpiRanks, ARankHoldsItsBoxWithTheWholeRangeAndHistogram) {
    MpiRanks ranks;
    for (const char* name : {"head", "marschner-lobb"}) {
        const glm::ivec3 size{33, 28, 21};
        const VolumePtr whole = make_phantom(name, size, 0.0f);
        const VolumePtr part = ranks.load(phantom_scene(name, size), 0.5);
        ASSERT_TRUE(part->part());
        const VolumePart& p = *part->part();
        const GridSplit split = split_grid(size, ranks.count());
        EXPECT_EQ(p.owned, split.owned[std::size_t(ranks.rank())]);
        EXPECT_EQ(p.held, held_box(p.owned, size, VolumePart::ghost_needed(0.5)));
        EXPECT_GE(p.ghost(), VolumePart::ghost_needed(0.5));
        EXPECT_EQ(p.whole_space, whole->physical_space());
        // The voxels are the whole volume's at the held box.
        for (int k = 0; k < part->nz(); k += 3)
            for (int j = 0; j < part->ny(); j += 2)
                for (int i = 0; i < part->nx(); ++i)
                    ASSERT_EQ(part->at(i, j, k), whole->at(p.held.lo.x + i, p.held.lo.y + j, p.held.lo.z + k));
        EXPECT_EQ(part->range().min, whole->range().min) << name;
        EXPECT_EQ(part->range().max, whole->range().max) << name;
        const VolumeValues values = ranks.values(*part);
        EXPECT_EQ(values.histogram(), whole->histogram(kStatsBins)) << name;
        // So every rank chooses the maps one process chooses for the whole volume.
        EXPECT_EQ(choose_maps(values).why, choose_maps(*whole).why) << name;
    }
}

TEST(MpiRanks, AGridTooSmallToSplitFailsOnEveryRank) {
    MpiRanks ranks;
    if (ranks.count() == 1) GTEST_SKIP() << "one rank splits any grid";
    try {
        ranks.load(phantom_scene("uniform", {1, 1, 2}), 0.5);
        FAIL() << "a 1x1x2 grid split into " << ranks.count() << " parts";
    } catch (const RankFailure& e) {
        EXPECT_EQ(e.rank(), 0);
        EXPECT_NE(std::string(e.what()).find("use fewer ranks"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vs
