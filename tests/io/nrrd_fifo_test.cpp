// An NRRD whose detached data file is a FIFO is refused at once instead of blocking in teem.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <utility>

#include "core/io/load_volume.h"
#include "io_test_helpers.h"

namespace vs {
namespace {

TEST(NrrdBadInput, ADetachedDataFileThatIsAFifoIsRefusedWithoutBlocking) {
    test::TempDir dir;
    for (const char* name : {"data.raw", "d0.raw"}) ASSERT_EQ(::mkfifo(dir.file(name).c_str(), 0600), 0);
    const std::pair<std::string, std::string> cases[] = {
        {"data file: data.raw", "data.raw"}, {"data file: LIST\ndata.raw", "data.raw"}, {"data file: d%d.raw 0 0 1", "d0.raw"}};
    for (const auto& [data_line, fifo_name] : cases) {
        const std::string fifo = dir.file(fifo_name);
        const std::string header = dir.file("fifo.nhdr");
        test::write_file(header, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n" + data_line + "\n");
        // Should the load block in open(), a writer that comes and goes lets it return, late.
        std::atomic<bool> done{false};
        std::thread unblock([&] {
            for (int n = 0; n < 50 && !done; ++n) std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (done) return;
            const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
            if (fd >= 0) ::close(fd);
        });
        const auto start = std::chrono::steady_clock::now();
        test::expect_load_error(header, {fifo_name, "not a regular file"});
        done = true;
        unblock.join();
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3)) << data_line;
    }
}

}  // namespace
}  // namespace vs
