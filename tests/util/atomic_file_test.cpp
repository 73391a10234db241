// The atomic writer and the image writer on full disks, links, read-only files, long names and
// temporaries left by a killed writer: the old file survives every failure, nothing half-written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/util/atomic_file.h"
#include "core/util/image_io.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Files in `folder` other than `keep`: a failed write must leave no temporary behind.
int stray_files(const fs::path& folder, const std::set<std::string>& keep) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(folder))
        if (!keep.count(e.path().filename().string())) ++n;
    return n;
}

// Noisy, so that no format compresses it to a few bytes.
Image noise_image(int w, int h) {
    Image im(w, h);
    std::uint32_t state = 12345;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / float(1u << 24);
    };
    for (glm::vec3& p : im.pixels) p = {next(), next(), next()};
    return im;
}

class ScratchFolder : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("vseeds-atomic-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override {
        if (mounted_) ::umount(dir_.c_str());
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    // A tmpfs of `kb` kilobytes over the folder, so the disk really fills (needs root).
    bool mount_small_disk(int kb) {
        const std::string opts = "size=" + std::to_string(kb) + "k";
        mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, opts.c_str()) == 0;
        return mounted_;
    }
    void fill_disk() {
        std::ofstream filler(dir_ / "filler", std::ios::binary);
        const std::string block(4096, 'x');
        for (int i = 0; i < 1 << 16 && filler.write(block.data(), block.size()); ++i) {
        }
    }
    fs::path dir_;
    bool mounted_ = false;
};

TEST_F(ScratchFolder, EveryImageFormatOnAFullDiskFailsAndKeepsTheOldFile) {
    for (int kb : {100, 64}) {
        if (!mount_small_disk(kb)) GTEST_SKIP() << "mounting a tmpfs needs root";
        for (const char* name : {"v.png", "v.exr", "v.tif"}) {
            const fs::path target = dir_ / name;
            write_image(noise_image(8, 8), target.string());
            const std::string before = read_all(target);
            fill_disk();
            EXPECT_THROW(write_image(noise_image(160, 160), target.string()), ImageWriteError) << name;
            EXPECT_TRUE(read_all(target) == before) << name << " on a " << kb << " KB disk was damaged";
            EXPECT_EQ(stray_files(dir_, {name, "filler"}), 0) << "a temporary was left behind";
            fs::remove(dir_ / "filler");
            fs::remove(target);
        }
        ::umount(dir_.c_str());
        mounted_ = false;
    }
}

TEST_F(ScratchFolder, TextOnAFullDiskFailsNamingTheCause) {
    if (!mount_small_disk(64)) GTEST_SKIP() << "mounting a tmpfs needs root";
    const fs::path target = dir_ / "scene.json";
    write_file_atomically(target.string(), "{\"old\": true}\n");
    fill_disk();
    try {
        write_file_atomically(target.string(), std::string(200000, ' '));
        FAIL() << "a write onto a full disk succeeded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read_all(target), "{\"old\": true}\n");
}

// Without root: a file-size limit makes write() fail with EFBIG part way, as a full disk would.
TEST_F(ScratchFolder, AWriteCutShortByAFileSizeLimitFails) {
    const fs::path target = dir_ / "limited.png";
    write_image(noise_image(8, 8), target.string());
    const std::string before = read_all(target);
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    auto* previous = ::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = 1000;
    ::setrlimit(RLIMIT_FSIZE, &small);
    bool threw = false;
    try {
        write_image(noise_image(128, 128), target.string());
    } catch (const ImageWriteError&) {
        threw = true;
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    ::signal(SIGXFSZ, previous);
    EXPECT_TRUE(threw);
    EXPECT_TRUE(read_all(target) == before) << "the old file was damaged";
    EXPECT_EQ(stray_files(dir_, {"limited.png"}), 0);
}

TEST_F(ScratchFolder, ALinkIsFollowedAndKept) {
    const fs::path real = dir_ / "real.json", link = dir_ / "link.json";
    write_file_atomically(real.string(), "old\n");
    fs::create_symlink("real.json", link);
    write_file_atomically(link.string(), "new\n");
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(read_all(real), "new\n");
}

TEST_F(ScratchFolder, AnExistingFileKeepsItsPermissions) {
    const fs::path target = dir_ / "mode.json";
    for (fs::perms p : {fs::perms(0640), fs::perms(0444)}) {
        write_file_atomically(target.string(), "a\n");
        fs::permissions(target, p);
        write_file_atomically(target.string(), "b\n");
        EXPECT_EQ(fs::status(target).permissions(), p);
        fs::permissions(target, fs::perms(0644));
    }
}

TEST_F(ScratchFolder, ATemporaryOfAKilledWriterIsRemovedOnTheNextWrite) {
    const fs::path target = dir_ / "session.vseeds.json";
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);  // its pid now names no process: a writer killed mid-write
    const std::string stale = atomic_temporary_name(target.string(), child);
    std::ofstream(stale) << "half a sess";
    write_file_atomically(target.string(), "whole\n");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_EQ(stray_files(dir_, {"session.vseeds.json"}), 0);
}

TEST_F(ScratchFolder, NamesUpToTheFileSystemLimitCanBeWritten) {
    for (std::size_t length : {200u, 245u, 251u}) {
        const std::string name = std::string(length - 4, 'n') + ".png";
        write_image(noise_image(4, 4), (dir_ / name).string());
        EXPECT_TRUE(fs::exists(dir_ / name)) << length;
        EXPECT_LE(fs::path(atomic_temporary_name((dir_ / name).string(), 4194304)).filename().string().size(), 255u);
    }
}

TEST_F(ScratchFolder, AFolderIsNotOverwritten) {
    fs::create_directory(dir_ / "isdir.png");
    try {
        write_image(noise_image(4, 4), (dir_ / "isdir.png").string());
        FAIL() << "wrote over a folder";
    } catch (const ImageWriteError& e) {
        EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
    }
}

// A set of files is all or none: a failure while staging leaves every target as it was.
TEST_F(ScratchFolder, AStagedSetThatIsNotCommittedLeavesNothing) {
    write_file_atomically((dir_ / "old.txt").string(), "old\n");
    {
        StagedFiles files;
        files.stage((dir_ / "new.txt").string(), "new\n");
        files.stage((dir_ / "old.txt").string(), "replaced\n");
        EXPECT_THROW(files.stage((dir_ / "sub").string() + "/x.txt", "no folder\n"), FileWriteError);
    }
    EXPECT_FALSE(fs::exists(dir_ / "new.txt"));
    EXPECT_EQ(read_all(dir_ / "old.txt"), "old\n");
    EXPECT_EQ(stray_files(dir_, {"old.txt"}), 0) << "a temporary was left behind";
}

// A rename that fails part way through a commit undoes the renames before it: the new file is
// removed, the replaced one has its old content again, and the error names the file that failed.
TEST_F(ScratchFolder, ACommitThatFailsPartWayPutsEveryFileBack) {
    const fs::path replaced = dir_ / "replaced.txt", fresh = dir_ / "fresh.txt", blocked = dir_ / "blocked.txt";
    write_file_atomically(replaced.string(), "old\n");
    StagedFiles files;
    files.stage(replaced.string(), "new\n");
    files.stage(fresh.string(), "fresh\n");
    files.stage(blocked.string(), "blocked\n");
    fs::create_directories(blocked / "inside");  // a folder that is not empty cannot be renamed over
    try {
        files.commit();
        FAIL() << "the commit renamed a file over a folder";
    } catch (const FileWriteError& e) {
        EXPECT_EQ(e.path(), blocked.string());
        EXPECT_NE(std::string(e.what()).find("cannot be replaced"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read_all(replaced), "old\n");
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_EQ(stray_files(dir_, {"replaced.txt", "blocked.txt"}), 0) << "a temporary or a kept old file was left";
}

// The same file staged twice, under two spellings of its path, keeps the last content.
TEST_F(ScratchFolder, AFileStagedTwiceKeepsTheLastContent) {
    StagedFiles files;
    files.stage((dir_ / "twice.txt").string(), "first\n");
    files.stage((dir_ / "." / "twice.txt").string(), "second\n");
    files.commit();
    EXPECT_EQ(read_all(dir_ / "twice.txt"), "second\n");
    EXPECT_EQ(stray_files(dir_, {"twice.txt"}), 0);
}

// A link loop is refused with errno's text, and the links stay as they were.
TEST_F(ScratchFolder, ALinkLoopIsRefusedAndKept) {
    const fs::path a = dir_ / "a.json", b = dir_ / "b.json";
    fs::create_symlink("b.json", a);
    fs::create_symlink("a.json", b);
    try {
        write_file_atomically(a.string(), "{}\n");
        FAIL() << "wrote through a link loop";
    } catch (const FileWriteError& e) {
        EXPECT_NE(std::string(e.what()).find("Too many levels of symbolic links"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(a)));
    EXPECT_EQ(fs::read_symlink(a), "b.json");
    EXPECT_EQ(stray_files(dir_, {"a.json", "b.json"}), 0);
}

}  // namespace
}  // namespace vs
