// The Open dialog's model over this machine's folders: entries folders first with the files'
// sizes, the filter, Up to the parent and not above the file system's root, a folder that
// cannot be read refused while the one shown stays, and the selection's path.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "own_temp_folder.h"
#include "ui/session/browser_model.h"

namespace vs::ui {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names(const BrowserModel& m) {
    std::vector<std::string> out;
    for (const BrowserEntry& e : m.entries()) out.push_back(e.name);
    return out;
}

TEST(BrowserModel, ListsAFolderAtOnceAndGoesUpAndIntoFolders) {
    const fs::path dir = vs::testing::own_temp_folder("browser_model");
    fs::remove_all(dir);
    fs::create_directories(dir / "b_folder");
    std::ofstream(dir / "scan10.nrrd") << "12345";
    std::ofstream(dir / "scan9.nrrd") << "1";
    std::ofstream(dir / "notes.txt") << "x";
    BrowserModel model;
    EXPECT_TRUE(model.source().local());
    model.enter(dir.string());
    EXPECT_FALSE(model.listing()) << "this machine's folders are listed at once";
    EXPECT_EQ(model.folder(), dir.lexically_normal().string());
    EXPECT_EQ(names(model), (std::vector<std::string>{"b_folder", "scan9.nrrd", "scan10.nrrd"}));
    EXPECT_EQ(model.entries()[2].bytes, 5u);
    EXPECT_EQ(model.entries()[0].bytes, 0u);
    model.set_all_files(true);
    EXPECT_EQ(names(model).size(), 4u);

    model.select(0);
    EXPECT_EQ(model.chosen_path(), (dir / "b_folder").string());
    model.enter(model.chosen_path());
    EXPECT_TRUE(model.entries().empty());
    EXPECT_EQ(model.selected(), -1);
    ASSERT_TRUE(model.can_go_up());
    model.up();
    EXPECT_EQ(model.folder(), dir.lexically_normal().string());

    model.enter("/");
    EXPECT_FALSE(model.can_go_up()) << "nothing is above the root";
}

TEST(BrowserModel, AFolderThatCannotBeReadIsRefusedAndTheOneShownStays) {
    const fs::path dir = vs::testing::own_temp_folder("browser_model_refused");
    std::ofstream(dir / "scan.nrrd") << "1";
    BrowserModel model;
    model.enter(dir.string());
    model.enter((dir / "missing").string());
    EXPECT_NE(model.error().find("cannot read the folder"), std::string::npos) << model.error();
    EXPECT_EQ(model.folder(), dir.lexically_normal().string());
    EXPECT_EQ(names(model), std::vector<std::string>{"scan.nrrd"});
    model.enter(dir.string());
    EXPECT_TRUE(model.error().empty());
}

}  // namespace
}  // namespace vs::ui
