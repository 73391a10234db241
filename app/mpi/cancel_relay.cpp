// Rank 0's watcher thread sends the cancel; the other ranks' listener threads test for it.
#include "cancel_relay.h"

#include <chrono>

namespace vs {
namespace {

constexpr int kTag = 1;
constexpr int kOver = 0, kCancel = 1;
// How often the threads look: a cancel reaches the other ranks within about this.
constexpr auto kPoll = std::chrono::milliseconds(1);

}  // namespace

CancelRelay::CancelRelay(MPI_Comm comm, const CancelToken& source, CancelToken& target)
    : comm_(comm), source_(source), target_(target) {
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    if (size_ == 1) return;
    if (rank_ == 0) {
        thread_ = std::thread([this] { watch_source(); });
    } else {
        MPI_Irecv(&received_, 1, MPI_INT, 0, kTag, comm_, &request_);
        thread_ = std::thread([this] { listen(); });
    }
}

CancelRelay::~CancelRelay() {
    if (size_ == 1) return;
    over_.store(true);
    thread_.join();
    if (rank_ == 0) {
        if (!sent_) send_to_others(kOver);
    } else {
        MPI_Wait(&request_, MPI_STATUS_IGNORE);  // null already when the listener saw it complete
    }
}

void CancelRelay::send_to_others(int message) {
    for (int r = 1; r < size_; ++r) MPI_Send(&message, 1, MPI_INT, r, kTag, comm_);
}

void CancelRelay::watch_source() {
    while (!over_.load()) {
        if (source_.cancelled()) {
            send_to_others(kCancel);
            sent_ = true;
            return;
        }
        std::this_thread::sleep_for(kPoll);
    }
}

void CancelRelay::listen() {
    while (!over_.load()) {
        int done = 0;
        MPI_Test(&request_, &done, MPI_STATUS_IGNORE);
        if (done) {
            if (received_ == kCancel) target_.cancel();
            return;
        }
        std::this_thread::sleep_for(kPoll);
    }
}

}  // namespace vs
