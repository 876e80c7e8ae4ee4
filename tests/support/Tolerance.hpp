#pragma once
// The one tolerance helper for floating-point tests (ARCHITECTURE.md §3.11).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace koppla::testing {

// |actual - expected| <= rel * max(|expected|, floor) : relative, with an absolute floor for
// values near zero.
inline ::testing::AssertionResult near(double actual, double expected, double rel,
                                       double floor = 0.0) {
    const double scale = std::max(std::fabs(expected), floor);
    const double err = std::fabs(actual - expected);
    if (std::isfinite(actual) && err <= rel * scale) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "actual " << actual << " vs expected " << expected << ": error " << err
           << " > " << rel << " * " << scale;
}

} // namespace koppla::testing

#define EXPECT_REL_NEAR(actual, expected, rel) \
    EXPECT_TRUE(::koppla::testing::near((actual), (expected), (rel)))
#define EXPECT_REL_NEAR_FLOOR(actual, expected, rel, floor) \
    EXPECT_TRUE(::koppla::testing::near((actual), (expected), (rel), (floor)))
