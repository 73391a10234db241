// Orientation codes read back into directions: the inverse of orientation_code for signed
// permutations, and the refusals that name what is wrong.
#include <string>

#include <gtest/gtest.h>

#include "core/volume/physical_space.h"

namespace vs {
namespace {

TEST(OrientationCode, EverySignedPermutationReadsBackToItsDirections) {
    const std::string pairs[3] = {"LR", "PA", "SI"};
    int checked = 0;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& perm : perms)
        for (int signs = 0; signs < 8; ++signs) {
            std::string code;
            for (int a = 0; a < 3; ++a) code += pairs[perm[a]][(signs >> a) & 1];
            std::string problem;
            const auto d = directions_from_code(code, &problem);
            ASSERT_TRUE(d) << code << ": " << problem;
            PhysicalSpace space;
            space.directions = *d;
            EXPECT_EQ(orientation_code(space), code);
            EXPECT_EQ(space.problem(), nullptr) << code;
            for (int a = 0; a < 3; ++a) EXPECT_EQ(std::abs((*d)[a][perm[a]]), 1.0) << code;
            ++checked;
        }
    EXPECT_EQ(checked, 48);
}

TEST(OrientationCode, LowerCaseIsAccepted) {
    const auto d = directions_from_code("lpi");
    ASSERT_TRUE(d);
    EXPECT_EQ((*d)[2], glm::dvec3(0, 0, -1));
}

TEST(OrientationCode, BadCodesAreRefusedWithTheReason) {
    auto problem_of = [](const std::string& code) {
        std::string problem;
        EXPECT_FALSE(directions_from_code(code, &problem)) << code;
        return problem;
    };
    EXPECT_NE(problem_of("LLS").find("L-R axis twice"), std::string::npos);
    EXPECT_NE(problem_of("LPX").find("not one of L, R, P, A, S, I"), std::string::npos);
    EXPECT_NE(problem_of("").find("one letter per grid axis"), std::string::npos);
    EXPECT_NE(problem_of("LPSI").find("one letter per grid axis"), std::string::npos);
    EXPECT_NE(problem_of("RAR").find("\"RAR\""), std::string::npos);
}

}  // namespace
}  // namespace vs
