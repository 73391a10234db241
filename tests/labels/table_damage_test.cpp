// Damaged label tables: seeded random byte changes to each format's sample give a table or a LabelError.
#include <gtest/gtest.h>

#include <random>

#include "core/labels/label_table_load.h"
#include "io_test_helpers.h"
#include "label_fixture_helpers.h"

namespace vs {
namespace {

// Reads `path`: a table, or a LabelError naming the file; any other outcome fails.
void expect_table_or_refusal(const std::string& path, const std::string& round) {
    try {
        load_label_table(path);
    } catch (const LabelError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << round << ": " << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << round << ": not a LabelError: " << e.what();
    }
}

TEST(TableDamage, SeededRandomByteChangesGiveATableOrARefusal) {
    test::TempDir dir;
    const std::vector<std::pair<std::string, std::string>> samples = {
        {"snap.txt", "# ITK-SnAP Label Description File\n    0     0    0    0        0  0  0    \"Clear Label\"\n"
                     "    1   255    0    0        1  1  1    \"Label 1\"\n    2     0  255  0     0.5  1  1    \"Two\"\n"},
        {"slicer.ctbl", "# Color table file\n0 Background 0 0 0 0\n1 tissue 128 174 128 255\n2 bone 241 214 145 255\n"},
        {"FreeSurferColorLUT.txt", "#No. Label Name: R G B A\n0 Unknown 0 0 0 0\n4 Left-Lateral-Ventricle 120 18 134 0\n"},
        {"atlas.txt", "1 Precentral_L 2001\n2 Precentral_R 2002\n3 Frontal_Sup_L 2101\n"},
    };
    std::mt19937 random(51);
    for (const auto& [name, text] : samples) {
        const std::string path = dir.file("mutated-" + name);
        const std::vector<unsigned char> bytes(text.begin(), text.end());
        for (int round = 0; round < 300; ++round) {
            test::write_file(path, test::with_random_bytes(bytes, 3, 0, bytes.size() - 1, random));
            expect_table_or_refusal(path, name + " round " + std::to_string(round));
        }
    }
    // A .seg.nrrd whose header is damaged.
    test::StoredGrid g = test::placed_grid({4, 4, 4}, glm::dvec3(1.0), glm::dmat3(1.0), glm::dvec3(0.0));
    const std::string seg = dir.file("good.seg.nrrd");
    test::write_nrrd_oriented(seg, g, "LPS", ScalarType::u8,
                              {{"Segment0_Name", "a"}, {"Segment0_Color", "0.1 0.2 0.3"}, {"Segment0_LabelValue", "1"}});
    const std::vector<unsigned char> bytes = test::read_file(seg);
    const std::size_t header = bytes.size() - 64;
    const std::string mutated = dir.file("mutated.seg.nrrd");
    for (int round = 0; round < 300; ++round) {
        test::write_file(mutated, test::with_random_bytes(bytes, 2, 4, header - 1, random));
        expect_table_or_refusal(mutated, "seg.nrrd round " + std::to_string(round));
    }
}

}  // namespace
}  // namespace vs
