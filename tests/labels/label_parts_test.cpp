// Label maps onto the parts of a data-parallel scan: each part's map is the whole map's held box, read or resampled.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/labels/label_load.h"
#include "core/parallel/volume_parts.h"
#include "core/volume/grid_split.h"
#include "io_test_helpers.h"
#include "label_fixture_helpers.h"

namespace vs {
namespace {

using test::StoredGrid;

constexpr int kParts = 3, kGhost = 2;

// Every part's map equals the whole scan's map over the part's held box, voxel for voxel.
void expect_parts_match_whole(const std::string& path, const Volume& scan) {
    const LabelVolume whole = load_label_volume(path, scan);
    const GridSplit split = split_grid(scan.dims(), kParts);
    std::size_t inside = 0;
    for (int p = 0; p < kParts; ++p) {
        SCOPED_TRACE("part " + std::to_string(p));
        const VolumePtr part = extract_part(scan, split, p, kGhost);
        const LabelVolume map = load_label_volume(path, *part);
        ASSERT_EQ(map.dims(), part->dims());
        const glm::ivec3 lo = part->part()->held.lo;
        for (int k = 0; k < part->nz(); ++k)
            for (int j = 0; j < part->ny(); ++j)
                for (int i = 0; i < part->nx(); ++i)
                    ASSERT_EQ(map.at(part->index(i, j, k)), whole.at(scan.index(lo.x + i, lo.y + j, lo.z + k)))
                        << "voxel " << i << ", " << j << ", " << k;
        inside += map.voxels_inside();
    }
    EXPECT_GE(inside, whole.voxels_inside());  // the held boxes overlap by their ghosts
}

TEST(LabelParts, APartReadsItsBoxOfAMapOnTheScansGrid) {
    test::TempDir dir;
    const StoredGrid g = test::label_scan_grid();
    const VolumePtr scan = test::scan_volume(g);
    StoredGrid labels = g;
    for (std::size_t n = 0; n < labels.values.size(); ++n) labels.values[n] = float((n * 7) % 13);
    for (const char* name : {"same.nrrd", "same.nii.gz"}) {
        SCOPED_TRACE(name);
        const std::string path = dir.file(name);
        if (std::string(name).find(".nrrd") != std::string::npos)
            test::write_nrrd_oriented(path, labels, "RAS", ScalarType::u8);
        else
            test::write_nifti_oriented(path, labels, false, ScalarType::u16);
        expect_parts_match_whole(path, *scan);
    }
}

TEST(LabelParts, AMapOnAnotherGridIsResampledOntoEachPart) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    glm::dmat3 permuted;  // every axis moved
    permuted[0] = {0, -1, 0};
    permuted[1] = {0, 0, 1};
    permuted[2] = {-1, 0, 0};
    const StoredGrid grid = test::placed_grid({29, 33, 21}, {0.8, 0.7, 1.1}, permuted, {40.0, 27.0, 5.0});
    const std::string path = dir.file("ball.nrrd");
    test::write_nrrd_oriented(path, test::with_ball(grid, test::Ball{}, 5.0f), "LPS", ScalarType::u8);
    expect_parts_match_whole(path, *scan);
}

// A map over one corner of the scan: a part that misses it is no fault (its caller sums the
// parts' overlap), but a whole scan that misses a map is refused.
TEST(LabelParts, APartOutsideTheMapIsNotRefusedButAScanOutsideItIs) {
    test::TempDir dir;
    const VolumePtr scan = test::scan_volume(test::label_scan_grid());
    // Near the scan's first voxel (world 49, -5, 3; i runs toward -x).
    StoredGrid corner = test::placed_grid({6, 6, 6}, {1.0, 1.0, 1.0}, glm::dmat3(1.0), {44.0, -5.0, 3.0});
    for (float& v : corner.values) v = 4.0f;
    const std::string path = dir.file("corner.nrrd");
    test::write_nrrd_oriented(path, corner, "LPS", ScalarType::u8);
    const GridSplit split = split_grid(scan->dims(), kParts);
    std::vector<std::size_t> inside;
    for (int p = 0; p < kParts; ++p) inside.push_back(load_label_volume(path, *extract_part(*scan, split, p, kGhost)).voxels_inside());
    EXPECT_GT(inside.front() + inside.back() + inside[1], 0u);
    EXPECT_EQ(std::count(inside.begin(), inside.end(), 0u), kParts - 1) << "only the part holding the corner overlaps";

    StoredGrid far = test::placed_grid({6, 6, 6}, {1.0, 1.0, 1.0}, glm::dmat3(1.0), {500.0, 500.0, 500.0});
    for (float& v : far.values) v = 4.0f;
    const std::string far_path = dir.file("far.nrrd");
    test::write_nrrd_oriented(far_path, far, "LPS", ScalarType::u8);
    test::expect_label_error([&] { load_label_volume(far_path, *scan); }, {"far.nrrd", "does not overlap the scan"});
    for (int p = 0; p < kParts; ++p)
        EXPECT_EQ(load_label_volume(far_path, *extract_part(*scan, split, p, kGhost)).voxels_inside(), 0u);
}

}  // namespace
}  // namespace vs
