// Holding back a library's stderr for a scope, and giving it back after.
#include <gtest/gtest.h>

#include <cstdio>

#include <unistd.h>

#include "core/util/held_stderr.h"

namespace vs {
namespace {

TEST(HeldStderr, WhatIsPrintedInsideIsHeldAndStderrComesBack) {
    if (!HeldStderr::holds()) GTEST_SKIP() << "a sanitizer build holds nothing back";
    ::testing::internal::CaptureStderr();
    std::string held;
    {
        const HeldStderr quiet;
        std::fprintf(stderr, "libpng error: IDAT: CRC error\n");
        EXPECT_EQ(::write(2, "** ERROR: bad dim[0]\n", 21), 21);
        {
            const HeldStderr nested;  // does nothing: the outer scope holds stderr
            std::fprintf(stderr, "nested\n");
        }
        held = quiet.text();
    }
    std::fprintf(stderr, "after\n");
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "after\n");
    EXPECT_EQ(held, "libpng error: IDAT: CRC error\n** ERROR: bad dim[0]\nnested\n");
}

}  // namespace
}  // namespace vs
