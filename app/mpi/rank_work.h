// Work handed from rank 0 to the other ranks of a long-running job (vseeds-server): a tag and a text, broadcast; the others wait for it without spinning.
#pragma once

#include <string>

#include <mpi.h>

namespace vs {

enum class WorkTag : int {
    render = 1,  // the text is a scene's JSON (scene_to_json): every rank renders its part of it
    stop = 2,    // the job is over: the other ranks leave their loop
    question = 3,  // the text is a client's question (app/server/mpi_questions.h): every rank answers its share
    complete = 4,  // the text is the last rendered scene's JSON: every rank completes its cache while the client is idle
};

struct Work {
    WorkTag tag = WorkTag::stop;
    std::string text;
};

// Rank 0: hands `work` to every rank of `comm` (collective with their wait_for_work).
void send_work(MPI_Comm comm, const Work& work);

// Every rank but 0: waits for rank 0's next send_work. A server's ranks may wait for hours
// between clients, so this sleeps between tests of the broadcast instead of spinning in it (a
// blocking broadcast would keep a core busy).
Work wait_for_work(MPI_Comm comm);

// Completes `request`, testing it every millisecond and sleeping in between.
void wait_sleeping(MPI_Request& request);

}  // namespace vs
