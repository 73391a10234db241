// Per-rank stats: the peak RSS, and a gather of each rank's JSON as text.
#include "rank_stats.h"

#include <string>
#include <vector>

#include <sys/resource.h>

namespace vs {

long long peak_rss_bytes() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
    return static_cast<long long>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

nlohmann::json gather_to_rank0(const nlohmann::json& mine, MPI_Comm comm) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    const std::string text = mine.dump();
    const int length = int(text.size());
    std::vector<int> lengths(rank == 0 ? static_cast<std::size_t>(size) : 0), offsets(lengths.size());
    MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm);
    std::string all;
    if (rank == 0) {
        int total = 0;
        for (int r = 0; r < size; ++r) {
            offsets[std::size_t(r)] = total;
            total += lengths[std::size_t(r)];
        }
        all.resize(std::size_t(total));
    }
    MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm);
    nlohmann::json list = nlohmann::json::array();
    if (rank == 0)
        for (int r = 0; r < size; ++r)
            list.push_back(nlohmann::json::parse(all.substr(std::size_t(offsets[std::size_t(r)]), std::size_t(lengths[std::size_t(r)]))));
    return list;
}

}  // namespace vs
