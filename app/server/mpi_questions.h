// A client's questions about the voxels answered by every rank of a data-parallel server: each rank reads the share its box owns, the shares reduce to rank 0.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <mpi.h>
#include <nlohmann/json.hpp>

#include "app/mpi/mpi_ranks.h"
#include "core/scene/scene.h"
#include "ui/remote/query_messages.h"

namespace vs::server {

// What rank 0 hands out (the text of a WorkTag::question): the question's kind and its fields,
// as the protocol's own request messages write them (a pick carries the session's scene too).
std::string slice_question(const SliceRequest& request);
std::string probe_question(glm::dvec3 world);
std::string pick_question(const Scene& scene, const PickRequest& request);
std::string focus_question(const FocusRequest& request);
std::string fine_histogram_question();

// Rank 0's answer; only the member of the question's kind is filled.
struct RankAnswer {
    SliceImage slice;
    ProbeSample probe;
    std::optional<glm::dvec3> pick;
    FocusMaps focus;
    std::vector<std::uint64_t> fine_histogram;  // kStatsBins counts over the whole range
};

// Collective over `comm` and ranks.comm(): every rank, rank 0 included, reads `question` (rank
// 0's text), works out its part's share (each point, sample or voxel is exactly one part's:
// VolumePart::owns) and the shares are reduced to rank 0 (app/server/README.md, Render
// backends). A question that fails on any rank (unreadable, or refused by the core as a scene
// the renderer refuses) throws RankFailure on every rank, so none is left in a reduction.
// `base_dir` resolves a pick's scene paths.
RankAnswer answer_in_step(MpiRanks& ranks, MPI_Comm comm, const VolumePtr& volume, const std::string& base_dir,
                          const std::string& question);

}  // namespace vs::server
