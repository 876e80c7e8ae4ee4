#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kD = 0.01;

struct Valve22 {
    TlmHarness h;
    Valve22(double pP, double pA, double in,
            std::initializer_list<std::pair<const char*, double>> extra = {}) {
        h.add("HydraulicTankC", "TP", {{"p", pP}});
        h.add("HydraulicTankC", "TA", {{"p", pA}});
        auto& v = h.add("Hydraulic22Valve", "V", {{"in#Value", in}});
        for (const auto& [key, value] : extra) v.setValue(key, value);
        h.connect("TP", "P1", "V", "PP");
        h.connect("TA", "P1", "V", "PA");
    }
};

// Between tanks (Zc = 0): q = Cq f pi d xv sqrt(2 dp/rho), signed with dp; no overlap.
double flow(double xv, double f, double pFrom, double pTo) {
    const double dp = pFrom - pTo;
    const double K = kCq * f * std::numbers::pi * kD * xv * std::sqrt(2.0 / kRho);
    return dp >= 0.0 ? K * std::sqrt(dp) : -K * std::sqrt(-dp);
}

} // namespace

TEST(Hydraulic22Valve, FlowFromPToA) {
    const double pP = 100e5, pA = 30e5, xv = 0.004;
    Valve22 v(pP, pA, xv, {{"f#Value", 0.25}});
    v.h.run(0.2, 1e-4);
    EXPECT_REL_NEAR(v.h.last("V#xv#Value"), xv, 1e-7);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), flow(xv, 0.25, pP, pA), 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -flow(xv, 0.25, pP, pA), 1e-6);
}

TEST(Hydraulic22Valve, ReverseFlowFromAToP) {
    const double pP = 10e5, pA = 60e5, xv = 0.002;
    Valve22 v(pP, pA, xv);
    v.h.run(0.2, 1e-4);
    EXPECT_LT(v.h.last("V#PA#Flow"), 0.0);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), flow(xv, 1.0, pP, pA), 1e-6);
}

// The spool lives on [0, x_vmax]: a negative demand closes the valve, a large one stops at
// x_vmax even with an overshooting filter.
TEST(Hydraulic22Valve, SpoolIsLimitedToZeroAndXvmax) {
    {
        Valve22 v(100e5, 30e5, -0.005);
        v.h.run(0.1, 1e-4);
        for (double x : v.h.series("V#xv#Value")) EXPECT_EQ(x, 0.0);
        EXPECT_EQ(v.h.last("V#PA#Flow"), 0.0);
    }
    {
        Valve22 v(100e5, 30e5, 0.05, {{"x_vmax#Value", 0.006}, {"delta_h", 0.2}});
        v.h.run(0.5, 1e-4);
        for (double x : v.h.series("V#xv#Value")) EXPECT_LE(x, 0.006);
        EXPECT_REL_NEAR(v.h.last("V#xv#Value"), 0.006, 1e-6);
        EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), flow(0.006, 1.0, 100e5, 30e5), 1e-6);
    }
}

// Critically damped spool: X (1 - (1 + w t) e^(-w t)). Like Hopsan's, this valve already takes
// one filter step during initialisation, so at the k-th step the filter has seen k + 1 inputs:
// the response is half a step early (one step early, minus the half step of the Tustin filter).
TEST(Hydraulic22Valve, SpoolFollowsSecondOrderStepResponse) {
    const double X = 0.003, w = 200.0, dt = 1e-5;
    Valve22 v(100e5, 30e5, X, {{"omega_h", w}});
    v.h.run(0.04, dt);
    const auto xv = v.h.series("V#xv#Value");
    const auto& t = v.h.time();
    for (std::size_t k = 0; k < xv.size(); k += 200) {
        const double s = t[k] + 0.5 * dt;
        EXPECT_REL_NEAR_FLOOR(xv[k], X * (1.0 - (1.0 + w * s) * std::exp(-w * s)), 1e-6, X)
            << "t = " << t[k];
    }
}

// Port A at -1 bar is held at p = 0 and the flow is that of the full supply pressure.
TEST(Hydraulic22Valve, CavitatingPortIsHeldAtZeroPressure) {
    const double pP = 100e5, xv = 0.004;
    Valve22 v(pP, -1e5, xv);
    v.h.run(0.2, 1e-4);
    EXPECT_EQ(v.h.last("V#PA#Pressure"), 0.0);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), flow(xv, 1.0, pP, 0.0), 1e-6);
}
