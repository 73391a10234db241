// The AAL atlas onto the Colin27 template, both from Debian's mricron-data (tests/labels/fetch_atlas_data.sh).
#include <gtest/gtest.h>

#include <filesystem>

#include "core/labels/label_load.h"
#include "core/labels/label_statistics.h"
#include "core/labels/label_table_load.h"
#include "core/volume/volume_box.h"

namespace vs {
namespace {

// The fetched copy, else the installed package's (mricron-data puts them in its templates folder).
std::string real_file(const std::string& name) {
    const std::string fetched = std::string(VSEEDS_REAL_DATA_DIR) + "/" + name;
    const std::string installed = "/usr/share/mricron/templates/" + name;
    return !std::filesystem::exists(fetched) && std::filesystem::exists(installed) ? installed : fetched;
}

TEST(AtlasRealData, AalOntoColin27EveryRegionNamedAndColoured) {
    for (const char* name : {"ch2.nii.gz", "aal.nii.gz", "aal.nii.txt", "aal.nii.lut"})
        if (!std::filesystem::exists(real_file(name)))
            GTEST_SKIP() << real_file(name) << " is absent: install mricron-data or run tests/labels/fetch_atlas_data.sh " << VSEEDS_REAL_DATA_DIR
                         << " (it needs apt-get download mricron-data)";
    const VolumePtr scan = load_volume(real_file("ch2.nii.gz"));
    const LabelVolume map = load_label_volume(real_file("aal.nii.gz"), *scan);
    LabelTableFormat format{};
    const LabelTable table = load_label_table(real_file("aal.nii.txt"), 0, &format);
    EXPECT_EQ(format, LabelTableFormat::mricron);
    EXPECT_EQ(table.size(), 116u);  // AAL's 116 regions
    const LabelTable complete = complete_label_table(table, map);
    for (const std::string& note : map.notes()) std::cout << "map: " << note << "\n";
    for (const std::string& note : complete.notes()) std::cout << "table: " << note << "\n";

    // Every region of the atlas lands on the template, and each has its own name and the LUT's colour.
    ASSERT_EQ(map.present().size(), 116u);
    for (const std::uint16_t value : map.present()) {
        const LabelEntry* e = complete.find(value);
        ASSERT_NE(e, nullptr) << value;
        EXPECT_EQ(e->name.rfind("label ", 0), std::string::npos) << value << " has no name";
        EXPECT_NE(e->colour, generated_label_colour(value)) << e->name << " has no colour from aal.nii.lut";
    }
    EXPECT_EQ(complete.find(1)->name, "Precentral_L");
    EXPECT_EQ(complete.find(116)->name, "Vermis_10");

    // Each region holds brain: some voxels, and the template's mean inside well above its background.
    const std::vector<LabelStatistics> stats = label_statistics(map, *scan);
    ASSERT_EQ(stats.size(), 116u);
    double total_mm3 = 0.0;
    for (const LabelStatistics& s : stats) {
        EXPECT_GT(s.voxels, 10u) << complete.find(s.value)->name;
        EXPECT_GT(s.mean, scan->range().min + 0.1 * scan->range().span()) << complete.find(s.value)->name;
        total_mm3 += s.volume_mm3;
    }
    // The atlas covers the grey matter of a brain: of the order of a litre.
    EXPECT_GT(total_mm3, 4e5);
    EXPECT_LT(total_mm3, 2e6);

    // A box of the template is a scan on another grid (other dimensions, another origin): the
    // atlas resampled onto it is the same-grid map's box, voxel for voxel.
    const GridBox box{{30, 41, 17}, {150, 190, 160}};
    const std::shared_ptr<Volume> part = copy_box(*scan, box);
    const LabelVolume on_part = load_label_volume(real_file("aal.nii.gz"), *part);
    bool resampled = false;
    for (const std::string& note : on_part.notes()) resampled |= note.find("resampled") != std::string::npos;
    EXPECT_TRUE(resampled);
    std::size_t n = 0, differ = 0;
    for (int k = box.lo.z; k < box.hi.z; ++k)
        for (int j = box.lo.y; j < box.hi.y; ++j)
            for (int i = box.lo.x; i < box.hi.x; ++i, ++n) differ += on_part.at(n) != map.at(scan->index(i, j, k));
    EXPECT_EQ(n, on_part.voxel_count());
    EXPECT_EQ(differ, 0u);
}

}  // namespace
}  // namespace vs
