// Carries a cancel from rank 0's token to every other rank's during one render, so that all ranks stop between tiles, not only rank 0.
#pragma once

#include <atomic>
#include <thread>

#include <mpi.h>

#include "core/util/cancel.h"

namespace vs {

// Made by every rank of `comm` at the start of one render, destroyed by all of them at its end
// (collective: `comm` must carry nothing else, MPI_THREAD_MULTIPLE is needed). On rank 0 a
// thread watches `source` and, when it fires, sends a cancel to every other rank; on the
// others a thread waits for it and cancels `target`, which their renderer polls between tiles.
// Each render's relay ends with exactly one message per rank (the cancel, or "over" sent by
// rank 0's destructor), so no message is left over for the next render's relay.
class CancelRelay {
public:
    CancelRelay(MPI_Comm comm, const CancelToken& source, CancelToken& target);
    ~CancelRelay();
    CancelRelay(const CancelRelay&) = delete;
    CancelRelay& operator=(const CancelRelay&) = delete;

private:
    void watch_source();   // rank 0
    void listen();         // the others
    void send_to_others(int message);

    MPI_Comm comm_;
    int rank_ = 0, size_ = 1;
    const CancelToken& source_;
    CancelToken& target_;
    std::atomic<bool> over_{false};
    bool sent_ = false;  // rank 0: the cancel went out (written by the watcher, read after its join)
    int received_ = 0;
    MPI_Request request_ = MPI_REQUEST_NULL;
    std::thread thread_;
};

}  // namespace vs
