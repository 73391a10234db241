// Image stacks through OIIO: multi-page TIFFs of every type OIIO writes, folders of numbered
// images in natural order, and mixed or unreadable folders.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/folder_listing.h"
#include "core/io/load_volume.h"
#include "format_writer_helpers.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

using OIIO::TypeDesc;
using test::Grid;
using test::offset_for;
using test::write_multipage_tiff;
using test::write_image;
using test::slice_samples;

TEST(TiffStack, MultiPageEveryType) {
    test::TempDir dir;
    const Grid grid;
    for (ScalarType type : test::all_scalar_types()) {
        const std::string path = dir.file(std::string(scalar_type_name(type)) + ".tif");
        SCOPED_TRACE(path);
        write_multipage_tiff(path, grid, type, offset_for(type));
        const VolumePtr volume = load_volume(path);
        EXPECT_EQ(volume->source_type(), type);
        EXPECT_EQ(volume->voxels().type(), storage_type_for(type)) << "held at the data's own width";
        test::expect_grid(*volume, grid, offset_for(type));
    }
}

TEST(ImageFolder, NumberedSlicesInNaturalOrder) {
    test::TempDir dir;
    Grid grid;
    grid.nz = 12;  // slice2 must come before slice10
    for (int k = 0; k < grid.nz; ++k)
        write_image(dir.file("slice" + std::to_string(k + 1) + ".png"), grid.nx, grid.ny,
                    ScalarType::u16, slice_samples(grid, k, ScalarType::u16, 0));
    test::write_file(dir.file("README.txt"), "notes that are not an image");
    const VolumePtr volume = load_volume(dir.path().string());
    EXPECT_EQ(volume->source_type(), ScalarType::u16);
    EXPECT_EQ(volume->voxels().type(), StorageType::u16);
    test::expect_grid(*volume, grid);
}

TEST(ImageFolder, ColourSlicesReadTheirFirstChannel) {
    test::TempDir dir;
    const Grid grid;
    for (int k = 0; k < grid.nz; ++k) {
        const auto grey = slice_samples(grid, k, ScalarType::u8, 0);
        std::vector<unsigned char> rgb;
        for (unsigned char v : grey) rgb.insert(rgb.end(), {v, 255, 0});
        write_image(dir.file("s" + std::to_string(k) + ".png"), grid.nx, grid.ny, ScalarType::u8, rgb, 3);
    }
    const VolumePtr volume = load_volume(dir.path().string());
    test::expect_grid(*volume, grid);
    ASSERT_EQ(volume->notes().size(), 1u);  // and the user is told which channel was read
    EXPECT_NE(volume->notes()[0].find("3 channels; the first was read"), std::string::npos) << volume->notes()[0];
}

TEST(NaturalSort, OrdersDigitRunsByValue) {
    std::vector<std::string> names = {"img10.tif", "img2.tif", "img1.tif", "img02b.tif", "a.tif"};
    std::sort(names.begin(), names.end(), io::natural_less);
    EXPECT_EQ(names, (std::vector<std::string>{"a.tif", "img1.tif", "img2.tif", "img02b.tif", "img10.tif"}));
}

TEST(ImageFolderBadInput, MixedImageSizes) {
    test::TempDir dir;
    write_image(dir.file("1.png"), 4, 4, ScalarType::u8, std::vector<unsigned char>(16, 1));
    write_image(dir.file("2.png"), 5, 4, ScalarType::u8, std::vector<unsigned char>(20, 1));
    test::expect_load_error(dir.path().string(), {"mixed image sizes", "4x4", "5x4"});
}

TEST(ImageFolderBadInput, EmptyFolderAndNoImages) {
    test::TempDir dir;
    test::expect_load_error(dir.path().string(), {"folder is empty"});
    test::write_file(dir.file("notes.txt"), "hello");
    test::write_file(dir.file("data.bin"), std::vector<unsigned char>(64, 7));
    test::expect_load_error(dir.path().string(), {"no readable images"});
}

TEST(TiffBadInput, TruncatedTiff) {
    test::TempDir dir;
    Grid grid;
    grid.nx = grid.ny = 64;
    const std::string path = dir.file("cut.tif");
    write_multipage_tiff(path, grid, ScalarType::u16, 0);
    auto bytes = test::read_file(path);
    bytes.resize(bytes.size() / 3);
    test::write_file(path, bytes);
    test::expect_load_error(path, {"truncated or corrupt image"});
}


// Every bad slice of a numbered folder is an error naming that slice: corrupt, empty, not an
// image though named like one, truncated; and a number missing from the series.
TEST(ImageFolderBadInput, ABadSliceIsAnErrorThatNamesIt) {
    Grid grid;
    grid.nx = grid.ny = 64;
    grid.nz = 32;
    using Damage = void (*)(const std::string&);
    const std::pair<const char*, Damage> damages[] = {
        {"corrupt", [](const std::string& p) {
             auto b = test::read_file(p);
             for (std::size_t i = 40; i < b.size(); ++i) b[i] = static_cast<unsigned char>(i * 31);
             test::write_file(p, b);
         }},
        {"empty", [](const std::string& p) { test::write_file(p, std::vector<unsigned char>{}); }},
        {"not an image", [](const std::string& p) { test::write_file(p, "plain text named like a slice"); }},
        {"truncated", [](const std::string& p) {
             auto b = test::read_file(p);
             b.resize(b.size() / 2);
             test::write_file(p, b);
         }},
    };
    for (const char* ext : {".png", ".tif"}) {
        for (const auto& [what, damage] : damages) {
            SCOPED_TRACE(std::string(what) + " " + ext);
            test::TempDir dir;
            for (int k = 0; k < grid.nz; ++k)
                write_image(dir.file("slice" + std::to_string(k + 1) + ext), grid.nx, grid.ny, ScalarType::u16,
                            slice_samples(grid, k, ScalarType::u16, 0));
            damage(dir.file(std::string("slice17") + ext));
            test::expect_load_error(dir.path().string(), {std::string("slice17") + ext});
        }
    }
}

TEST(ImageFolderBadInput, AMissingSliceIsAnError) {
    test::TempDir dir;
    for (int k : {1, 2, 3, 5, 6})
        write_image(dir.file("ct_" + std::to_string(k) + ".png"), 4, 4, ScalarType::u8, std::vector<unsigned char>(16, 1));
    test::expect_load_error(dir.path().string(), {"ct_3.png", "ct_5.png", "1 slice(s) missing"});
}

TEST(ImageFolderBadInput, TwoFilesClaimingOneSliceNumberAreAnError) {
    test::TempDir dir;
    for (const char* name : {"a_0.png", "a_1.png", "a_01.png", "a_2.png"})
        write_image(dir.file(name), 4, 4, ScalarType::u8, std::vector<unsigned char>(16, 1));
    test::expect_load_error(dir.path().string(), {"a_1.png", "a_01.png", "both claim slice number 1"});
}

}  // namespace
}  // namespace vs
