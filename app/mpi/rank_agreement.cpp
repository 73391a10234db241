// A status reduction after each step that may fail: the lowest failed rank, then its message.
#include "rank_agreement.h"

#include <climits>
#include <string>

#include "core/util/memory_budget.h"
#include "render_ranks.h"

namespace vs {

void agree_across_ranks(MPI_Comm comm, std::exception_ptr failure, bool name_rank) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    std::string message;
    if (failure) {
        try {
            std::rethrow_exception(failure);
        } catch (const std::exception& e) {
            message = error_message(e);
        } catch (...) {
            message = "failed with an exception that is not a std::exception";
        }
    }
    // The lowest failed rank (INT_MAX: none); only a failure costs the further messages.
    const int mine = failure ? rank : INT_MAX;
    int first = INT_MAX;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
    if (first == INT_MAX) return;
    const int failed = failure ? 1 : 0;
    int failed_count = 0;
    MPI_Allreduce(&failed, &failed_count, 1, MPI_INT, MPI_SUM, comm);
    int length = int(message.size());
    MPI_Bcast(&length, 1, MPI_INT, first, comm);
    message.resize(std::size_t(length));
    MPI_Bcast(message.data(), length, MPI_CHAR, first, comm);
    throw RankFailure(first, name_rank || failed_count < size, message);
}

}  // namespace vs
