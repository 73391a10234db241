// Each rank's share of one render in the stats file: gathered to rank 0.
#pragma once

#include <nlohmann/json.hpp>
#include <mpi.h>

namespace vs {

// This process's peak resident memory in bytes (getrusage's ru_maxrss).
long long peak_rss_bytes();

// Collective over `comm`: rank 0 gets every rank's `mine`, in rank order; the others an empty list.
nlohmann::json gather_to_rank0(const nlohmann::json& mine, MPI_Comm comm);

}  // namespace vs
