// After a step, every rank learns whether any rank failed, which failed first and its message.
#include <gtest/gtest.h>

#include <stdexcept>

#include "mpi_test_helpers.h"
#include "rank_agreement.h"
#include "render_ranks.h"

namespace vs {
namespace {

using mpi_test::world_rank;
using mpi_test::world_size;

std::exception_ptr failure(const std::string& what) { return std::make_exception_ptr(std::runtime_error(what)); }

TEST(RankAgreement, NoFailureReturnsEverywhere) { EXPECT_NO_THROW(agree_across_ranks(MPI_COMM_WORLD, nullptr, true)); }

TEST(RankAgreement, EveryRankLearnsTheLowestFailedRankAndItsMessage) {
    // The last two ranks fail (the last one alone with one or two ranks).
    const int n = world_size(), first = std::max(0, n - 2);
    const bool fails = world_rank() >= first;
    try {
        agree_across_ranks(MPI_COMM_WORLD, fails ? failure("box of rank " + std::to_string(world_rank())) : nullptr,
                           false);
        FAIL() << "rank " << world_rank() << " did not learn of the failure";
    } catch (const RankFailure& e) {
        EXPECT_EQ(e.rank(), first);
        EXPECT_STREQ(e.what(), ("box of rank " + std::to_string(first)).c_str());
        // Named unless every rank failed alike.
        EXPECT_EQ(e.name_rank(), first > 0);
    }
}

TEST(RankAgreement, AFailureOfEveryRankNamesTheRankOnlyWhenAsked) {
    for (const bool name : {false, true}) {
        try {
            agree_across_ranks(MPI_COMM_WORLD, failure("no such file"), name);
            FAIL() << "no failure thrown";
        } catch (const RankFailure& e) {
            EXPECT_EQ(e.rank(), 0);
            EXPECT_EQ(e.name_rank(), name);
            EXPECT_STREQ(e.what(), "no such file");
        }
    }
}

}  // namespace
}  // namespace vs
