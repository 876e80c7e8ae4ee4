// The paper's Case 1 end to end over its first 20 ms (examples/percussion/case1: the reference
// model with both cylinders replaced by the generated FMU and the rigid FE deck of 17,267
// elements), against the 1D reference (examples/percussion/reference.hmf) run here too. The window
// holds the start-up, the valve's first two impacts on its end stops (at 1.0 and 11.5 ms, 10 and
// 2.3 m/s) and the first p_A peak (16.1 ms). Away from the end stops the EXACT coupling is the
// cylinders' algebra (CosimPiston), so what differs is the stops: the FE contacts (VDC 60, SFS 10)
// against the cylinder's inelastic stop. Measured over the full 0.3 s (case1/README.md): the
// second-last p_A peak 2.5 us early; here (1 us samples) x_piston to 2.8e-4 and p_A to 4.3e-4 of
// their ranges, the first p_A peak 0.47 us early.
#include "CoupledRun.hpp"

#include "cosim/config/CosimConfig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace koppla::cosim {
namespace {

using namespace testing;

// The time of the largest sample of `column` (the first p_A peak in the window), refined by the
// parabola through it and its neighbours.
double peakTime(const Table& t, const std::string& column) {
    const auto& time = t.column("time", "run");
    const auto& y = t.column(column, "run");
    const auto i = std::size_t(std::max_element(y.begin(), y.end()) - y.begin());
    if (i == 0 || i + 1 >= y.size()) return time[i];
    const double a = y[i - 1], b = y[i], c = y[i + 1];
    const double d = a - 2.0 * b + c;
    return time[i] + (d != 0.0 ? 0.5 * (a - c) / d : 0.0) * (time[i + 1] - time[i]);
}

TEST(CosimPercussion, Case1FollowsTheReferenceThroughItsFirstPeak) {
    const fs::path dir = fs::path(KOPPLA_SOURCE_DIR) / "examples" / "percussion";
    CosimConfig config = readCosimConfig(dir / "case1" / "cosim.k");
    config.control.stop = 0.02;
    config.control.historyInterval = 0.0;
    const CoupledRun run = runCoupled(dir / "case1" / "system.hmf", dir / "case1" / "case1.k",
                                      config, freshDir("percussion_case1"));
    EXPECT_EQ(run.fe.status, "completed");
    EXPECT_EQ(run.fe.steps, 20000);
    const Table reference = runSystem(dir / "reference.hmf", 1e-6, 0.02);
    const double dx = relativeDifference(reference, run.system, "x_piston#out#Value");
    const double dpA = relativeDifference(reference, run.system, "p_A#out#Value");
    const double shift = peakTime(run.system, "p_A#out#Value") - peakTime(reference, "p_A#out#Value");
    std::printf("case 1, 20 ms: x_piston %.3e, p_A %.3e of their ranges; first p_A peak %+.2f us\n",
                dx, dpA, 1e6 * shift);
    EXPECT_LT(dx, 1e-3);
    EXPECT_LT(dpA, 2e-3);
    EXPECT_LT(std::abs(shift), 5e-6); // the goal for the EXACT coupling
}

} // namespace
} // namespace koppla::cosim
