// Missing, looping and unreachable paths each get their own reason; an unreadable file names errno.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/util/path_status.h"
#include "core/util/text_file.h"

namespace vs {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("vseeds-path-status-" + std::to_string(::getpid()) + "-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// `check` run as an unprivileged user, so that permission bits apply even when the tests run
// as root: in a forked child that gives up root first. True when the check returned true.
bool as_unprivileged_user(const std::function<bool()>& check) {
    const pid_t child = ::fork();
    if (child == 0) {
        if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(2);
        ::_exit(check() ? 0 : 1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(PathStatus, MissingPathsDoNotExist) {
    const fs::path dir = scratch("missing");
    std::ofstream(dir / "file") << "x";
    EXPECT_FALSE(unreachable_reason((dir / "file").string()));
    EXPECT_EQ(unreachable_reason((dir / "none").string()), "does not exist");
    EXPECT_EQ(unreachable_reason((dir / "file" / "below").string()), "does not exist");  // ENOTDIR
    fs::remove_all(dir);
}

TEST(PathStatus, ALinkLoopSaysSo) {
    const fs::path dir = scratch("loop");
    fs::create_symlink("b", dir / "a");
    fs::create_symlink("a", dir / "b");
    EXPECT_EQ(unreachable_reason((dir / "a").string()), "cannot be reached: Too many levels of symbolic links");
    const TextFile text = read_text_file((dir / "a").string(), 1000);
    EXPECT_NE(text.problem.find("Too many levels of symbolic links"), std::string::npos) << text.problem;
    fs::remove_all(dir);
}

TEST(PathStatus, AFolderWithoutSearchPermissionIsNotMissing) {
    const fs::path dir = scratch("noexec");
    fs::create_directories(dir / "closed");
    std::ofstream(dir / "closed" / "v.nrrd") << "x";
    std::ofstream(dir / "unreadable.json") << "{}";
    ::chmod((dir / "closed").c_str(), 0600);
    ::chmod((dir / "unreadable.json").c_str(), 0);
    ::chmod(dir.c_str(), 0755);
    const std::string inside = (dir / "closed" / "v.nrrd").string(), unreadable = (dir / "unreadable.json").string();
    EXPECT_TRUE(as_unprivileged_user([&] {
        return unreachable_reason(inside) == "cannot be reached: Permission denied";
    }));
    EXPECT_TRUE(as_unprivileged_user([&] {
        return read_text_file(unreadable, 1000).problem == "cannot be opened: Permission denied";
    }));
    ::chmod((dir / "closed").c_str(), 0755);
    fs::remove_all(dir);
}

TEST(PathStatus, AFileThatSaysItIsEmptyIsReadAsEmptyWithoutWaitingOnIt) {
    const fs::path dir = scratch("empty_text");
    fs::create_directories(dir);
    std::ofstream(dir / "empty.json").close();
    const TextFile empty = read_text_file((dir / "empty.json").string(), 1000);
    ASSERT_TRUE(empty.text.has_value()) << empty.problem;
    EXPECT_TRUE(empty.text->empty());
    // The kernel's pseudo-files claim 0 bytes; a read of /proc/kmsg would wait for the kernel.
    if (fs::exists("/proc/kmsg") && ::getuid() == 0) {
        const TextFile kmsg = read_text_file("/proc/kmsg", 1000);
        ASSERT_TRUE(kmsg.text.has_value()) << kmsg.problem;
        EXPECT_TRUE(kmsg.text->empty());
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace vs
