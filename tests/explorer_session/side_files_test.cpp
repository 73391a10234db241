// The explorer's side files (recent.txt, layout.json, NAME.explorer.json) as folders or FIFOs
// are ignored at once, and a scene naming a path that is not UTF-8 does not throw in the undo key.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>

#include "test_support.h"
#include "ui/session/pane_sizes.h"
#include "ui/session/recent_files.h"
#include "ui/session/session_files.h"
#include "ui/session/undo_history.h"

namespace vs::testing {
namespace {

namespace fs = std::filesystem;
using namespace vs::ui;

struct Folder {
    fs::path path = fs::temp_directory_path() / ("vseeds_side_files_" + std::to_string(::getpid()));
    Folder() { fs::create_directories(path); }
    ~Folder() { fs::remove_all(path); }
};

// Runs `read` on its own thread and expects it back within two seconds; a reader blocked on a
// FIFO is then released by opening the FIFO for writing, so the test fails instead of hanging.
void expect_returns_at_once(const std::function<void()>& read, const fs::path& fifo) {
    auto done = std::async(std::launch::async, read);
    if (done.wait_for(std::chrono::seconds(2)) != std::future_status::ready) {
        std::ofstream release(fifo);
        done.wait();
        FAIL() << "reading " << fifo << " blocked";
    }
    done.get();
}

TEST(SideFiles, FoldersInPlaceOfSideFilesAreIgnored) {
    Folder dir;
    fs::create_directories(dir.path / "layout.json");
    fs::create_directories(dir.path / "recent.txt");
    const std::string scene = (dir.path / "s.vseeds.json").string();
    fs::create_directories(session_view_path(scene));
    EXPECT_FALSE(load_pane_sizes(dir.path));
    EXPECT_TRUE(load_recent_files(dir.path).empty());
    EXPECT_FALSE(load_session_view(scene));
}

TEST(SideFiles, FifosInPlaceOfSideFilesAreIgnoredWithoutBlocking) {
    Folder dir;
    const std::string scene = (dir.path / "s.vseeds.json").string();
    for (const fs::path& fifo : {dir.path / "layout.json", dir.path / "recent.txt", fs::path(session_view_path(scene))})
        ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << fifo;
    expect_returns_at_once([&] { EXPECT_FALSE(load_pane_sizes(dir.path)); }, dir.path / "layout.json");
    expect_returns_at_once([&] { EXPECT_TRUE(load_recent_files(dir.path).empty()); }, dir.path / "recent.txt");
    expect_returns_at_once([&] { EXPECT_FALSE(load_session_view(scene)); }, session_view_path(scene));
}

TEST(SideFiles, AVolumePathThatIsNotUtf8DoesNotThrowInTheUndoHistory) {
    Scene s = small_head_scene(8);
    s.volume.path = "\xff\xfe_64x64x64_uint8.raw";
    UndoHistory h;
    EXPECT_NO_THROW(h.reset({std::make_shared<const Scene>(s)}));
    s.matte.mn = 0.3;
    EXPECT_NO_THROW(EXPECT_TRUE(h.commit({std::make_shared<const Scene>(s)})));
}

}  // namespace
}  // namespace vs::testing
