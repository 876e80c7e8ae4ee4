#include "core/analysis/Convergence.hpp"
#include "core/Error.hpp"

#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace koppla::analysis;

TEST(Convergence, DecadeExponents) {
    EXPECT_EQ(decadeExponents(1e-3, 1e-7), (std::vector<int>{3, 4, 5, 6, 7}));
    EXPECT_EQ(decadeExponents(1e-4, 1e-5), (std::vector<int>{4, 5}));
    EXPECT_EQ(decadeExponents(1.0, 1e-1), (std::vector<int>{0, 1}));
    EXPECT_THROW(decadeExponents(2e-3, 1e-7), koppla::Error);
    EXPECT_THROW(decadeExponents(1e-7, 1e-3), koppla::Error);
    EXPECT_THROW(decadeExponents(1e-5, 1e-5), koppla::Error);
    EXPECT_THROW(decadeExponents(0.0, 1e-5), koppla::Error);
    try {
        decadeExponents(1e-3, 3e-6, "--from", "--to");
        FAIL();
    } catch (const koppla::Error& e) {
        EXPECT_STREQ(e.what(), "--to: expected a power of ten such as 1e-6, got 3e-06");
    }
}

// A first-order method: u_rms(T) = U (1 + 50 T). Then eps_i = (1 + 50e-i) / (1 + 5e-i), so
// eps_4 - 1 = 4.5e-3 / 1.0005 = 4.498e-3 (not yet) and eps_5 - 1 = 4.5e-4 / 1.00005 = 4.49978e-4
// (< 1e-3): converged at i = 5.
TEST(Convergence, FirstOrderSeriesConvergesAtTheRightDecade) {
    const std::vector<int> i{3, 4, 5, 6, 7};
    std::vector<double> rms;
    for (int e : i) rms.push_back(0.05 * (1 + 50 * std::pow(10.0, -e)));
    const ConvergenceStudy s = assessConvergence(i, rms, 1e-3);
    ASSERT_EQ(s.rows.size(), 5u);
    EXPECT_REL_NEAR(*s.rows[1].ratio - 1, 4.5e-3 / 1.0005, 1e-9);
    EXPECT_REL_NEAR(*s.rows[2].ratio - 1, 4.5e-4 / 1.00005, 1e-8);
    EXPECT_FALSE(s.rows[4].ratio.has_value());
    EXPECT_DOUBLE_EQ(s.rows[2].timestep, 1e-5);
    ASSERT_TRUE(s.converged.has_value());
    EXPECT_EQ(s.rows[*s.converged].exponent, 5);
    // A tolerance of 0.01 % rejects i = 5 (0.045 %) and takes i = 6 (0.0045 %).
    EXPECT_EQ(s.rows[*assessConvergence(i, rms, 1e-4).converged].exponent, 6);
}

TEST(Convergence, NotConvergedWithinTheRange) {
    const std::vector<int> i{3, 4};
    const std::vector<double> rms{1.1, 1.0};
    const ConvergenceStudy s = assessConvergence(i, rms);
    EXPECT_FALSE(s.converged.has_value());
    EXPECT_REL_NEAR(*s.rows[0].ratio, 1.1, 1e-15);
}

TEST(Convergence, ZeroReferenceHasNoRatio) {
    const std::vector<int> i{3, 4};
    const std::vector<double> rms{1.0, 0.0};
    EXPECT_FALSE(assessConvergence(i, rms).rows[0].ratio.has_value());
}
