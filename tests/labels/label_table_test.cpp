// Label tables: each format read from a small sample in its documented layout, and every refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/labels/label_table_load.h"
#include "io_test_helpers.h"
#include "label_fixture_helpers.h"

namespace vs {
namespace {

using test::write_file;

void expect_colour(const LabelEntry& e, glm::vec3 rgb255) {
    for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(e.colour[c], rgb255[c] / 255.0f) << e.name << " channel " << c;
}

// The table's entry for `value` has these fields.
void expect_entry(const LabelTable& table, std::uint16_t value, const std::string& name, glm::vec3 rgb255,
                  float opacity, bool visible) {
    const LabelEntry* e = table.find(value);
    ASSERT_NE(e, nullptr) << "no entry for " << value;
    EXPECT_EQ(e->name, name);
    expect_colour(*e, rgb255);
    EXPECT_FLOAT_EQ(e->opacity, opacity) << name;
    EXPECT_EQ(e->visible, visible) << name;
}

// The table at `path`, expecting it to be read as `format`.
LabelTable table_read_as(const std::string& path, LabelTableFormat format) {
    LabelTableFormat read{};
    LabelTable table = load_label_table(path, 0, &read);
    EXPECT_EQ(read, format) << path;
    return table;
}

void expect_table_error(const std::string& path, const std::vector<std::string>& parts) {
    SCOPED_TRACE(path);
    test::expect_label_error([&] { load_label_table(path); }, parts);
}

TEST(LabelTable, ItkSnapLabelDescription) {
    test::TempDir dir;
    const std::string path = dir.file("labels.txt");
    write_file(path, std::string("################################################\n"
                                 "# ITK-SnAP Label Description File\n"
                                 "# IDX   -R-  -G-  -B-  -A--  VIS MSH  LABEL\n"
                                 "################################################\n"
                                 "    0     0    0    0        0  0  0    \"Clear Label\"\n"
                                 "    1   255    0    0        1  1  1    \"Left ventricle\"\n"
                                 "\r\n"
                                 "   12     0  128  255     0.25  0  1    \"Tumour core\"\r\n"));
    const LabelTable table = table_read_as(path, LabelTableFormat::itksnap);
    ASSERT_EQ(table.size(), 3u);
    expect_entry(table, 1, "Left ventricle", {255, 0, 0}, 1.0f, true);
    expect_entry(table, 12, "Tumour core", {0, 128, 255}, 0.25f, false);
    EXPECT_EQ(table.find(2), nullptr);
    ASSERT_FALSE(table.notes().empty());
    EXPECT_NE(table.notes().back().find("ITK-SNAP"), std::string::npos);
}

TEST(LabelTable, SlicerColourTableAlphaIsOpacity) {
    test::TempDir dir;
    const std::string path = dir.file("GenericColors.ctbl");
    write_file(path, std::string("# Color table file GenericColors.ctbl\n# 3 values\n"
                                 "0 Background 0 0 0 0\n1 tissue 128 174 128 255\n7 vessel 216 101 79 51\n"));
    const LabelTable table = table_read_as(path, LabelTableFormat::slicer);
    ASSERT_EQ(table.size(), 3u);
    expect_entry(table, 0, "Background", {0, 0, 0}, 0.0f, true);
    expect_entry(table, 1, "tissue", {128, 174, 128}, 1.0f, true);
    expect_entry(table, 7, "vessel", {216, 101, 79}, 51.0f / 255.0f, true);
}

TEST(LabelTable, FreeSurferColourLutFourthNumberIsTransparency) {
    test::TempDir dir;
    const std::string text = "#$Id: FreeSurferColorLUT.txt,v 1.1 example\n\n"
                             "#No. Label Name:                            R   G   B   A\n\n"
                             "0   Unknown                                 0   0   0   0\n"
                             "2   Left-Cerebral-White-Matter            245 245 245   0\n"
                             "17  Left-Hippocampus                      220 216  20 102\n";
    const std::string path = dir.file("lut.txt");
    write_file(path, text);
    const LabelTable table = table_read_as(path, LabelTableFormat::freesurfer);
    expect_entry(table, 2, "Left-Cerebral-White-Matter", {245, 245, 245}, 1.0f, true);
    expect_entry(table, 17, "Left-Hippocampus", {220, 216, 20}, 1.0f - 102.0f / 255.0f, true);
    // The file's name says FreeSurfer too; and a headerless table whose fourth numbers are all 0.
    const std::string named = dir.file("FreeSurferColorLUT.txt");
    write_file(named, std::string("5 Left-Inf-Lat-Vent 196 58 250 200\n"));
    table_read_as(named, LabelTableFormat::freesurfer);
    const std::string zeros = dir.file("zeros.txt");
    write_file(zeros, std::string("1 a 1 2 3 0\n2 b 4 5 6 0\n"));
    expect_entry(table_read_as(zeros, LabelTableFormat::freesurfer), 1, "a", {1, 2, 3}, 1.0f, true);
}

// MRIcron's planar LUT: 256 reds, then greens, then blues.
std::string planar_lut() {
    std::string bytes(768, '\0');
    for (int v = 0; v < 256; ++v) {
        bytes[std::size_t(v)] = char(v);
        bytes[std::size_t(256 + v)] = char(255 - v);
        bytes[std::size_t(512 + v)] = char((v * 3) % 256);
    }
    return bytes;
}

TEST(LabelTable, MricronNamesWithTheLutBeside) {
    test::TempDir dir;
    const std::string names = dir.file("atlas.nii.txt");
    write_file(names, std::string("1 Precentral_L 2001\r\n2 Precentral_R 2002\r\n300 Deep_Region\r\n"));
    write_file(dir.file("atlas.nii.lut"), planar_lut());
    for (const std::string& path : {names, dir.file("atlas.nii.lut")}) {
        SCOPED_TRACE(path);
        const LabelTable table = table_read_as(path, LabelTableFormat::mricron);
        ASSERT_EQ(table.size(), 3u);
        expect_entry(table, 1, "Precentral_L", {1, 254, 3}, 1.0f, true);
        expect_entry(table, 2, "Precentral_R", {2, 253, 6}, 1.0f, true);
        // Beyond the LUT's 256 entries: a generated colour.
        EXPECT_EQ(table.find(300)->colour, generated_label_colour(300));
    }
    // Names alone: generated colours.
    const std::string alone = dir.file("alone.txt");
    write_file(alone, std::string("0\tUnclassified\n4\tCorpus_callosum_(body)\n"));
    EXPECT_EQ(load_label_table(alone).find(4)->colour, generated_label_colour(4));
    EXPECT_EQ(load_label_table(alone).find(4)->name, "Corpus_callosum_(body)");
}

TEST(LabelTable, BadTablesNameTheFileAndLine) {
    struct Bad {
        const char* name;
        std::string text;
        std::vector<std::string> parts;  // besides the file's path, which every message names
    };
    const std::vector<Bad> bad = {
        {"garbage.txt", "this is not a label table at all\n", {"line 1", "not a label table line"}},
        {"columns.ctbl", "# c\n1 a 1 2 3 255\n2 b 1 2 3\n", {"line 3", "6 fields", "has 5"}},
        {"colour.ctbl", "1 a 1 2 3 255\n2 b 1 256 3 255\n", {"line 2", "256", "0..255"}},
        {"word.ctbl", "1 a 1 2 3 255\n2 b 1 x 3 255\n", {"line 2", "\"x\" is not an integer"}},
        {"opacity.txt", "1 1 2 3 1.5 1 1 \"a\"\n", {"line 1", "opacity 1.5"}},
        {"snap.txt", "1 1 2 3 1 1 1 \"a\"\n2 1 2 3 1 1 \"b\"\n", {"line 2", "8 fields"}},
        {"quote.txt", "1 1 2 3 1 1 1 \"open\n", {"line 1", "not closed"}},
        {"twice.txt", "4 a\n5 b\n4 c\n", {"line 3", "label 4", "first on line 1"}},
        {"value.txt", "70000 big\n", {"line 1", "70000", "0..65535"}},
        {"negative.txt", "-1 below\n", {"line 1", "-1"}},
        {"empty.txt", "# nothing\n\n", {"no labels"}},
        {"binary.txt", "1 a\n2 \x01 b\n", {"line 2", "control character"}},
        {"short.lut", std::string(700, '\0'), {"768 bytes", "700"}},
    };
    test::TempDir dir;
    for (const Bad& b : bad) {
        const std::string path = dir.file(b.name);
        write_file(path, b.text);
        std::vector<std::string> parts = b.parts;
        parts.push_back(path);
        expect_table_error(path, parts);
    }
    expect_table_error(dir.file("absent.txt"), {dir.file("absent.txt")});
    expect_table_error(dir.path().string(), {dir.path().string(), "folder"});
}

TEST(LabelTable, CompletedAgainstAMap) {
    VoxelStorage labels = VoxelStorage::allocate(StorageType::u8, 8);
    const std::uint8_t values[8] = {0, 1, 1, 3, 9, 9, 0, 1};
    std::copy(values, values + 8, labels.mutable_as<std::uint8_t>());
    const LabelVolume map({2, 2, 2}, labels, "map.nii");
    EXPECT_EQ(map.present(), (std::vector<std::uint16_t>{1, 3, 9}));
    const LabelTable table({{0, "background"}, {1, "one", {1, 0, 0}}, {2, "two"}, {4, "four"}, {5, "five"}});
    const LabelTable complete = complete_label_table(table, map);
    EXPECT_EQ(complete.size(), 7u);
    EXPECT_EQ(complete.find(1)->name, "one");
    EXPECT_EQ(complete.find(1)->colour, glm::vec3(1, 0, 0));
    EXPECT_EQ(complete.find(3)->name, "label 3");
    EXPECT_EQ(complete.find(3)->colour, generated_label_colour(3));
    EXPECT_EQ(complete.find(9)->colour, generated_label_colour(9));
    ASSERT_EQ(complete.notes().size(), 2u);
    EXPECT_NE(complete.notes()[0].find("names 3 labels that map.nii does not hold"), std::string::npos)
        << complete.notes()[0];
    EXPECT_NE(complete.notes()[1].find("2 labels of map.nii have no entry"), std::string::npos) << complete.notes()[1];
}

TEST(LabelTable, GeneratedColoursAreDistinctAndRepeatable) {
    for (int a = 1; a <= 64; ++a) {
        const glm::vec3 ca = generated_label_colour(std::uint16_t(a));
        EXPECT_EQ(ca, generated_label_colour(std::uint16_t(a)));
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(ca[c], 0.0f);
            EXPECT_LE(ca[c], 1.0f);
        }
        // Neighbouring values are far apart in colour; no two of the first 64 coincide.
        EXPECT_GT(glm::length(ca - generated_label_colour(std::uint16_t(a + 1))), 0.3f) << a;
        for (int b = 1; b < a; ++b)
            EXPECT_GT(glm::length(ca - generated_label_colour(std::uint16_t(b))), 0.01f) << a << " and " << b;
    }
}

}  // namespace
}  // namespace vs
