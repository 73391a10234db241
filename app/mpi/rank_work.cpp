// The work broadcast: a (tag, length) header by a non-blocking broadcast waited for sleeping, then the text.
#include "rank_work.h"

#include <chrono>
#include <stdexcept>
#include <thread>

namespace vs {
namespace {

// The header and the text travel in two broadcasts, the first non-blocking on every rank (a
// non-blocking collective matches only non-blocking ones).
void broadcast(MPI_Comm comm, long long header[2], std::string& text, bool sleep) {
    MPI_Request request;
    MPI_Ibcast(header, 2, MPI_LONG_LONG, 0, comm, &request);
    if (sleep) wait_sleeping(request);
    else MPI_Wait(&request, MPI_STATUS_IGNORE);
    if (header[1] < 0 || header[1] > (1LL << 30)) throw std::runtime_error("rank work: a text of impossible length");
    text.resize(std::size_t(header[1]));
    if (header[1] > 0) MPI_Bcast(text.data(), int(header[1]), MPI_CHAR, 0, comm);
}

}  // namespace

void wait_sleeping(MPI_Request& request) {
    for (;;) {
        int done = 0;
        MPI_Test(&request, &done, MPI_STATUS_IGNORE);
        if (done) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
}

void send_work(MPI_Comm comm, const Work& work) {
    long long header[2] = {static_cast<long long>(work.tag), static_cast<long long>(work.text.size())};
    std::string text = work.text;
    broadcast(comm, header, text, false);
}

Work wait_for_work(MPI_Comm comm) {
    long long header[2] = {0, 0};
    Work work;
    broadcast(comm, header, work.text, true);
    work.tag = static_cast<WorkTag>(header[0]);
    if (work.tag != WorkTag::render && work.tag != WorkTag::stop && work.tag != WorkTag::question &&
        work.tag != WorkTag::complete)
        throw std::runtime_error("rank work: unknown tag " + std::to_string(header[0]));
    return work;
}

}  // namespace vs
