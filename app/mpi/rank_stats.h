// Each rank's share of one render in the stats file: gathered to rank 0.
#pragma once

#include <nlohmann/json.hpp>
#include <mpi.h>

#include "core/util/memory_budget.h"  // peak_rss_bytes

namespace vs {

// Collective over `comm`: rank 0 gets every rank's `mine`, in rank order; the others an empty list.
nlohmann::json gather_to_rank0(const nlohmann::json& mine, MPI_Comm comm);

}  // namespace vs
