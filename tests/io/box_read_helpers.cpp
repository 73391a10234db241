// Box reads compared with the whole read's box (box_read_helpers.h).
#include "box_read_helpers.h"

#include <gtest/gtest.h>

#include <cstring>

#include "core/volume/grid_split.h"
#include "core/volume/volume_box.h"

namespace vs::test {

std::vector<GridBox> boxes_to_try(glm::ivec3 dims) {
    std::vector<GridBox> boxes;
    for (int parts : {2, 3, 4}) {
        const GridSplit split = split_grid(dims, parts);
        for (const GridBox& owned : split.owned) boxes.push_back(held_box(owned, dims, 3));
    }
    boxes.push_back({glm::ivec3(1), dims - 1});  // touches no border
    boxes.push_back({{0, 0, dims.z / 2}, {dims.x, dims.y, dims.z / 2 + 1}});  // one slab of z
    return boxes;
}

LoadOptions box_options(LoadOptions options, const GridBox& box, glm::ivec3 whole_dims) {
    auto calls = std::make_shared<int>(0);
    options.box_of = [box, whole_dims, calls](glm::ivec3 dims) {
        EXPECT_EQ(++*calls, 1) << "box_of is asked once";
        EXPECT_EQ(dims, whole_dims) << "box_of is given the file's grid";
        return box;
    };
    return options;
}

void expect_same_volume(const Volume& box_read, const Volume& expected) {
    ASSERT_EQ(box_read.dims(), expected.dims());
    ASSERT_EQ(box_read.voxels().type(), expected.voxels().type());
    EXPECT_EQ(box_read.source_type(), expected.source_type());
    const std::size_t bytes = expected.voxel_count() * storage_type_size(expected.voxels().type());
    EXPECT_EQ(std::memcmp(box_read.voxels().data(), expected.voxels().data(), bytes), 0) << "voxels differ";
    EXPECT_EQ(box_read.spacing(), expected.spacing());
    const PhysicalSpace& a = box_read.physical_space();
    const PhysicalSpace& b = expected.physical_space();
    for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(a.origin[r], b.origin[r], 1e-9);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.directions[c][r], b.directions[c][r], 1e-9);
    }
    EXPECT_EQ(a.anatomical, b.anatomical);
    EXPECT_EQ(box_read.range(), expected.range());
    EXPECT_EQ(box_read.notes(), expected.notes());
    EXPECT_EQ(box_read.modality(), expected.modality());
    EXPECT_EQ(box_read.value_calibration(), expected.value_calibration());
    EXPECT_EQ(box_read.frame_count(), expected.frame_count());
    EXPECT_EQ(box_read.name(), expected.name());
}

int expect_box_reads_match(const Loader& load, const LoadOptions& options) {
    const VolumePtr whole = load(options);
    int compared = 0;
    for (const GridBox& box : boxes_to_try(whole->dims())) {
        SCOPED_TRACE("box " + box_text(box));
        const VolumePtr read = load(box_options(options, box, whole->dims()));
        expect_same_volume(*read, *copy_box(*whole, box));
        ++compared;
    }
    return compared;
}

int expect_box_reads_match(const std::string& path, const LoadOptions& options) {
    SCOPED_TRACE(path);
    return expect_box_reads_match([&](const LoadOptions& o) { return load_volume(path, o); }, options);
}

}  // namespace vs::test
