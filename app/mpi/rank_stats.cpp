// Per-rank stats: a gather of each rank's JSON as text.
#include "rank_stats.h"

#include <string>
#include <vector>

#include "gather_varying.h"

namespace vs {

nlohmann::json gather_to_rank0(const nlohmann::json& mine, MPI_Comm comm) {
    const std::string text = mine.dump();
    const Gathered<char> g = gather_varying(comm, text.data(), int(text.size()), MPI_CHAR);
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t r = 0; r < g.counts.size(); ++r)
        list.push_back(nlohmann::json::parse(g.all.begin() + g.offsets[r], g.all.begin() + g.offsets[r] + g.counts[r]));
    return list;
}

}  // namespace vs
