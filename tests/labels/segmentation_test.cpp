// 3D Slicer's .seg.nrrd: the label map and its segments' names, colours and values from one file.
#include <gtest/gtest.h>
#include <teem/nrrd.h>

#include "core/labels/label_load.h"
#include "core/labels/label_table_load.h"
#include "io_test_helpers.h"
#include "label_fixture_helpers.h"

namespace vs {
namespace {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

test::StoredGrid small_grid() {
    test::StoredGrid g = test::placed_grid({6, 5, 4}, {0.5, 0.5, 1.0}, glm::dmat3(1.0), {-3.0, 2.0, 7.0});
    for (std::size_t n = 0; n < g.values.size(); ++n) g.values[n] = float(n % 3 == 0 ? 0 : n % 3 == 1 ? 5 : 12);
    return g;
}

// Slicer's keys for two segments on layer 0 and one on layer 1, as Slicer 5 writes them.
KeyValues slicer_keys() {
    return {{"Segmentation_MasterRepresentation", "Binary labelmap"},
            {"Segment0_ID", "Segment_1"},
            {"Segment0_Name", "liver"},
            {"Segment0_Color", "0.866667 0.509804 0.396078"},
            {"Segment0_LabelValue", "5"},
            {"Segment0_Layer", "0"},
            {"Segment1_ID", "Segment_2"},
            {"Segment1_Name", "portal vein"},
            {"Segment1_Color", "0 0.5 1"},
            {"Segment1_LabelValue", "12"},
            {"Segment1_Layer", "0"},
            {"Segment2_ID", "Segment_3"},
            {"Segment2_Name", "tumour"},
            {"Segment2_Color", "1 1 0"},
            {"Segment2_LabelValue", "1"},
            {"Segment2_Layer", "1"}};
}

TEST(Segmentation, HeaderSegmentsAreTheTable) {
    test::TempDir dir;
    const std::string path = dir.file("organs.seg.nrrd");
    test::write_nrrd_oriented(path, small_grid(), "RAS", ScalarType::u8, slicer_keys());
    LabelTableFormat format{};
    const LabelTable table = load_label_table(path, 0, &format);
    EXPECT_EQ(format, LabelTableFormat::segmentation);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(table.find(5)->name, "liver");
    EXPECT_FLOAT_EQ(table.find(5)->colour.x, 0.866667f);
    EXPECT_FLOAT_EQ(table.find(5)->colour.z, 0.396078f);
    EXPECT_EQ(table.find(12)->name, "portal vein");
    EXPECT_EQ(table.find(12)->colour, glm::vec3(0.0f, 0.5f, 1.0f));
    EXPECT_EQ(table.find(1), nullptr);  // on layer 1
    ASSERT_FALSE(table.notes().empty());
    EXPECT_NE(table.notes()[0].find("1 segment lies on other layers"), std::string::npos) << table.notes()[0];
    const LabelTable layer1 = load_label_table(path, 1);
    ASSERT_EQ(layer1.size(), 1u);
    EXPECT_EQ(layer1.find(1)->name, "tumour");

    // The same file is the label map, on the scan's grid as it is.
    const VolumePtr scan = test::scan_volume(small_grid());
    const LabelVolume map = load_label_volume(path, *scan);
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{5, 12}));
    EXPECT_EQ(complete_label_table(table, map).size(), 2u);
}

// Slicer's layered file: overlapping segments on two layers along a first "list" axis, the three
// spatial axes after it. Layer 0 holds labels 1 and 2 (by x), layer 1 label 1 where x >= 3.
void write_layered(const std::string& path, bool name_layer_1 = true) {
    const std::size_t sizes[4] = {2, 6, 5, 4};
    std::vector<std::uint8_t> data;
    for (std::size_t k = 0; k < sizes[3]; ++k)
        for (std::size_t j = 0; j < sizes[2]; ++j)
            for (std::size_t i = 0; i < sizes[1]; ++i) {
                data.push_back(i < 3 ? 1 : 2);
                data.push_back(i >= 3 ? 1 : 0);
            }
    Nrrd* nrrd = nrrdNew();
    ASSERT_EQ(nrrdWrap_nva(nrrd, data.data(), nrrdTypeUChar, 4, sizes), 0);
    ASSERT_EQ(nrrdSpaceSet(nrrd, nrrdSpaceLeftPosteriorSuperior), 0);
    double none[NRRD_SPACE_DIM_MAX] = {AIR_NAN, AIR_NAN, AIR_NAN};
    double x[NRRD_SPACE_DIM_MAX] = {0.5, 0, 0}, y[NRRD_SPACE_DIM_MAX] = {0, 0.5, 0}, z[NRRD_SPACE_DIM_MAX] = {0, 0, 1};
    nrrdAxisInfoSet_va(nrrd, nrrdAxisInfoSpaceDirection, none, x, y, z);
    nrrdAxisInfoSet_va(nrrd, nrrdAxisInfoKind, nrrdKindList, nrrdKindDomain, nrrdKindDomain, nrrdKindDomain);
    const double origin[3] = {-3.0, 2.0, 7.0};
    ASSERT_EQ(nrrdSpaceOriginSet(nrrd, origin), 0);
    std::vector<std::pair<const char*, const char*>> keys = {
        {"Segment0_Name", "left"},  {"Segment0_LabelValue", "1"}, {"Segment0_Layer", "0"},
        {"Segment1_Name", "right"}, {"Segment1_LabelValue", "2"}, {"Segment1_Layer", "0"}};
    if (name_layer_1)
        keys.insert(keys.end(), {{"Segment2_Name", "overlap"}, {"Segment2_LabelValue", "1"}, {"Segment2_Layer", "1"}});
    for (const auto& [key, value] : keys) ASSERT_EQ(nrrdKeyValueAdd(nrrd, key, value), 0);
    const int status = nrrdSave(path.c_str(), nrrd, nullptr);
    nrrdNix(nrrd);
    ASSERT_EQ(status, 0);
}

TEST(Segmentation, OneLayerIsReadWhenNamed) {
    test::TempDir dir;
    const std::string path = dir.file("layered.seg.nrrd");
    write_layered(path);
    const VolumePtr scan = test::scan_volume(small_grid());
    for (int layer = 0; layer < 2; ++layer) {
        SCOPED_TRACE("layer " + std::to_string(layer));
        const LabelVolume map = load_label_volume(path, *scan, {}, layer);
        const LabelTable table = load_label_table(path, layer);
        const std::vector<std::uint16_t> present = layer == 0 ? std::vector<std::uint16_t>{1, 2}
                                                              : std::vector<std::uint16_t>{1};
        EXPECT_EQ(map.present(), present);
        EXPECT_EQ(table.find(1)->name, layer == 0 ? "left" : "overlap");
        EXPECT_EQ(table.size(), layer == 0 ? 2u : 1u);
        for (int i = 0; i < 6; ++i)
            EXPECT_EQ(map.at(std::size_t(i)), layer == 0 ? (i < 3 ? 1 : 2) : (i >= 3 ? 1 : 0)) << "x " << i;
    }
}

// By default every layer is read and merged: "overlap" (layer 1's label 1) collides with
// layer 0's "left" and takes label 3, the first above every value the file uses; where it
// overlaps "right" (x >= 3), the later layer's segment is drawn.
TEST(Segmentation, LayersAreMergedIntoOneMap) {
    test::TempDir dir;
    const std::string path = dir.file("layered.seg.nrrd");
    write_layered(path);
    const VolumePtr scan = test::scan_volume(small_grid());
    const LabelVolume map = load_label_volume(path, *scan);
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{1, 3}));
    for (int i = 0; i < 6; ++i) EXPECT_EQ(map.at(std::size_t(i)), i < 3 ? 1 : 3) << "x " << i;
    std::string notes;
    for (const std::string& note : map.notes()) notes += note + "\n";
    EXPECT_NE(notes.find("2 layers"), std::string::npos) << notes;
    EXPECT_NE(notes.find("60 voxels lie in segments of more than one layer"), std::string::npos) << notes;
    EXPECT_EQ(notes.find("frame 0 was read"), std::string::npos) << notes;

    const LabelTable table = load_label_table(path);
    ASSERT_EQ(table.size(), 3u);
    EXPECT_EQ(table.find(1)->name, "left");
    EXPECT_EQ(table.find(2)->name, "right");
    EXPECT_EQ(table.find(3)->name, "overlap");
    EXPECT_EQ(complete_label_table(table, map).size(), 3u);
}

// A fourth axis the header names no segments on is not one of Slicer's layers: only the first
// is read, and the note says so (not the loader's, which names a scene key for scans).
TEST(Segmentation, FramesTheHeaderNamesNoSegmentOnAreNotMerged) {
    test::TempDir dir;
    const std::string path = dir.file("unnamed.seg.nrrd");
    write_layered(path, false);
    const VolumePtr scan = test::scan_volume(small_grid());
    const LabelVolume map = load_label_volume(path, *scan);
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{1, 2}));
    std::string notes;
    for (const std::string& note : map.notes()) notes += note + "\n";
    EXPECT_NE(notes.find("first layer only"), std::string::npos) << notes;
    EXPECT_EQ(notes.find("volume.frame"), std::string::npos) << notes;
}

// Merged labels run out where a layer's values already reach the top of 16 bits.
TEST(Segmentation, MergedLabelsThatDoNotFitAreRefused) {
    test::TempDir dir;
    const std::string path = dir.file("full.seg.nrrd");
    test::write_nrrd_oriented(path, small_grid(), "LPS", ScalarType::u8,
                              {{"Segment0_Name", "top"}, {"Segment0_LabelValue", "65535"}, {"Segment0_Layer", "0"},
                               {"Segment1_Name", "again"}, {"Segment1_LabelValue", "65535"}, {"Segment1_Layer", "1"}});
    test::expect_label_error([&] { load_label_table(path); }, {path, "below 65536"});
}

TEST(Segmentation, OlderFilesWithoutLabelValuesAreOneLayerPerSegment) {
    test::TempDir dir;
    const std::string path = dir.file("old.seg.nrrd");
    test::write_nrrd_oriented(path, small_grid(), "LPS", ScalarType::u8,
                              {{"Segment0_ID", "a"}, {"Segment0_Name", "first"}, {"Segment1_ID", "b"},
                               {"Segment1_Name", "second"}});
    const LabelTable table = load_label_table(path, 1);
    ASSERT_EQ(table.size(), 1u);
    EXPECT_EQ(table.find(1)->name, "second");
    EXPECT_EQ(table.find(1)->colour, generated_label_colour(1));
}

TEST(Segmentation, BadHeadersNameTheKey) {
    test::TempDir dir;
    const auto with = [&](const std::string& name, KeyValues keys) {
        const std::string path = dir.file(name);
        test::write_nrrd_oriented(path, small_grid(), "LPS", ScalarType::u8, keys);
        return path;
    };
    const auto expect_error = [](const std::string& path, const std::vector<std::string>& parts) {
        SCOPED_TRACE(path);
        test::expect_label_error([&] { load_label_table(path); }, parts);
    };
    const std::string colour = with("colour.seg.nrrd", {{"Segment0_Name", "a"}, {"Segment0_Color", "0.5 1.5 0"},
                                                        {"Segment0_LabelValue", "1"}});
    expect_error(colour, {colour, "Segment0_Color", "outside 0..1"});
    const std::string short_colour = with("short.seg.nrrd", {{"Segment0_Name", "a"}, {"Segment0_Color", "0.5 1"},
                                                             {"Segment0_LabelValue", "1"}});
    expect_error(short_colour, {short_colour, "Segment0_Color", "three numbers"});
    const std::string value = with("value.seg.nrrd", {{"Segment0_Name", "a"}, {"Segment0_LabelValue", "one"}});
    expect_error(value, {value, "Segment0_LabelValue", "not an integer"});
    const std::string twice = with("twice.seg.nrrd", {{"Segment0_Name", "a"}, {"Segment0_LabelValue", "3"},
                                                      {"Segment1_Name", "b"}, {"Segment1_LabelValue", "3"}});
    expect_error(twice, {twice, "Segment1_LabelValue", "label 3"});
    const std::string none = with("plain.nrrd", {});
    expect_error(none, {none, "no segments"});
    const std::string not_nrrd = dir.file("fake.nrrd");
    test::write_file(not_nrrd, std::string("hello\n"));
    expect_error(not_nrrd, {not_nrrd});
}

}  // namespace
}  // namespace vs
