// A rigid piston between two chambers, against a spring (tests/data/cosim/piston*): once with
// Hopsan's HydraulicCylinderQ (piston_1d.hmf), once with the generated FMU and the FE deck's rigid
// part of the same mass and areas (piston_cosim.hmf, piston.k, piston_cosim.k), both sides in this
// process over loopback TCP.
//
// What is known independently: with the exact coupling the two velocity recurrences are the same
// algebra. The cylinder's bilinear (trapezoidal) velocity and the FE side's central difference
// with the dashpot solved inside the step give
//   m (v_n - v_{n-1}) / dt = (u_n + u_{n-1}) / 2 - Z (v_n + v_{n-1}) / 2,   v_n = (v^{n-1/2} +
//   v^{n+1/2}) / 2,
// for both (docs/theory/cosim.md §6), so the flows, and with them both pressures, agree to
// round-off; only the positions differ (the cylinder integrates x with a transfer function of its
// own, the FE side by central difference): second order in dt. The lagged coupling (the paper's
// Eq. 4) applies p = c + Zc q(t - dt) and differs at every step.

#include "CoupledRun.hpp"

#include "Tolerance.hpp"
#include "cosim/config/CosimConfig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace koppla::cosim {
namespace {

using namespace testing;

struct Difference {
    double x = 0.0, pA = 0.0, pB = 0.0;
};

Difference pistonDifference(Scheme scheme, double dt, const std::string& name) {
    CosimConfig config = readCosimConfig(dataDir() / "piston_cosim.k");
    config.control.dt = dt;
    config.control.scheme = scheme;
    const CoupledRun run =
        runCoupled(dataDir() / "piston_cosim.hmf", dataDir() / "piston.k", config, freshDir(name));
    EXPECT_EQ(run.fe.status, "completed");
    EXPECT_EQ(run.fe.steps, std::llround(config.control.stop / dt));
    const Table reference = runSystem(dataDir() / "piston_1d.hmf", dt, config.control.stop);
    return {relativeDifference(reference, run.system, "x_piston#out#Value"),
            relativeDifference(reference, run.system, "p_A#out#Value"),
            relativeDifference(reference, run.system, "p_B#out#Value")};
}

TEST(CosimPiston, ExactCouplingEqualsTheCylinderAndConvergesAtSecondOrder) {
    const Difference coarse = pistonDifference(Scheme::Exact, 1e-5, "piston_exact_1");
    const Difference fine = pistonDifference(Scheme::Exact, 5e-6, "piston_exact_2");
    std::printf("exact: x %.3e -> %.3e, p_A %.3e -> %.3e, p_B %.3e -> %.3e\n", coarse.x, fine.x,
                coarse.pA, fine.pA, coarse.pB, fine.pB);
    EXPECT_LT(coarse.pA, 1e-12);
    EXPECT_LT(coarse.pB, 1e-12);
    EXPECT_LT(fine.pA, 1e-12);
    EXPECT_LT(coarse.x, 2e-5);
    EXPECT_NEAR(std::log2(coarse.x / fine.x), 2.0, 0.15);
}

TEST(CosimPiston, LaggedCouplingDiffersAtEveryStep) {
    const Difference coarse = pistonDifference(Scheme::Lagged, 1e-5, "piston_lagged_1");
    const Difference fine = pistonDifference(Scheme::Lagged, 5e-6, "piston_lagged_2");
    std::printf("lagged: x %.3e -> %.3e, p_A %.3e -> %.3e, p_B %.3e -> %.3e\n", coarse.x, fine.x,
                coarse.pA, fine.pA, coarse.pB, fine.pB);
    EXPECT_GT(coarse.pA, 1e-4); // measured 3.8e-4 of the pressure's range (docs/theory/cosim.md)
    EXPECT_GT(coarse.x, 5.0 * 6e-6);
    EXPECT_NEAR(std::log2(coarse.pA / fine.pA), 2.0, 0.2);
    EXPECT_NEAR(std::log2(coarse.x / fine.x), 2.0, 0.2);
}

// Cavitation: from the equilibrium start, twice the supply through a 50 times wider inlet drives
// the piston against a 10 times stiffer spring so hard that chamber B cannot follow: the cylinder
// holds B at p = 0 for most of the run, and the FE port does the same (CAV 1, the default): a
// cavitating chamber has c = Zc = 0 for that step on both sides. Where B starts or stops
// cavitating the two integrators differ (the cylinder's trapezoidal filter averages its force over
// the step's two ends, the FE side takes the impulse at t^n), so the runs agree to first order in
// dt there, not to round-off.
struct CavitationRun {
    long zeros = 0;
    double pFeMin = 0.0, dpA = 0.0, dpB = 0.0, dx = 0.0;
};

CavitationRun cavitationRun(double dt, bool cavitation, const std::string& name) {
    CosimConfig config = readCosimConfig(dataDir() / "piston_cosim.k");
    config.control.dt = dt;
    config.ports[1].cavitation = cavitation;
    const std::vector<std::pair<std::string, std::string>> set = {
        {"p_s", "2e7"}, {"Kc_in", "1e-9"}, {"k_spring", "1e7"}};
    const CoupledRun run = runCoupled(dataDir() / "piston_cosim.hmf", dataDir() / "piston.k", config,
                                      freshDir(name), "Link", set);
    EXPECT_EQ(run.fe.status, "completed");
    const Table reference = runSystem(dataDir() / "piston_1d.hmf", dt, config.control.stop, set);
    const auto& pB = reference.column("p_B#out#Value", "reference");
    const auto& pFe = run.system.column("p_B#out#Value", "coupled");
    CavitationRun r;
    r.zeros = long(std::count_if(pB.begin(), pB.end(), [](double p) { return p <= 0.0; }));
    r.pFeMin = *std::min_element(pFe.begin(), pFe.end());
    r.dpA = relativeDifference(reference, run.system, "p_A#out#Value");
    r.dpB = relativeDifference(reference, run.system, "p_B#out#Value");
    r.dx = relativeDifference(reference, run.system, "x_piston#out#Value");
    return r;
}

TEST(CosimPiston, ACavitatingChamberIsHeldAtZeroAsInTheCylinder) {
    const CavitationRun coarse = cavitationRun(1e-5, true, "piston_cavitation_1");
    const CavitationRun fine = cavitationRun(5e-6, true, "piston_cavitation_2");
    std::printf("cavitation: %ld of 2001 samples at 0; p_A %.3e -> %.3e, p_B %.3e -> %.3e, "
                "x %.3e -> %.3e\n",
                coarse.zeros, coarse.dpA, fine.dpA, coarse.dpB, fine.dpB, coarse.dx, fine.dx);
    EXPECT_GT(coarse.zeros, 1000); // the reference cavitates (1568 of 2001 samples measured)
    EXPECT_GE(coarse.pFeMin, 0.0);
    EXPECT_LT(coarse.dpB, 1e-4);
    EXPECT_LT(coarse.dx, 2e-3);
    EXPECT_GT(std::log2(coarse.dx / fine.dx), 0.8); // converges (first order or better)
    EXPECT_GT(std::log2(coarse.dpB / fine.dpB), 0.8);
    // Without cavitation the FE port pulls: p_B goes negative.
    const CavitationRun pulling = cavitationRun(1e-5, false, "piston_no_cavitation");
    EXPECT_LT(pulling.pFeMin, -1e5);
}

} // namespace
} // namespace koppla::cosim
