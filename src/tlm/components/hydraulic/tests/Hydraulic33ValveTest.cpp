#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kD = 0.01;

// Turbulent edge between two fixed pressures (tanks: Zc = 0): q = Cq f pi d x sqrt(2 dp/rho).
double edgeFlow(double opening, double pFrom, double pTo) {
    const double dp = pFrom - pTo;
    const double K = kCq * std::numbers::pi * kD * std::max(opening, 0.0) * std::sqrt(2.0 / kRho);
    return dp >= 0.0 ? K * std::sqrt(dp) : -K * std::sqrt(-dp);
}

struct Valve33 {
    TlmHarness h;
    Valve33(double pP, double pT, double pA, double in,
            std::initializer_list<std::pair<const char*, double>> extra = {}) {
        h.add("HydraulicTankC", "TP", {{"p", pP}});
        h.add("HydraulicTankC", "TT", {{"p", pT}});
        h.add("HydraulicTankC", "TA", {{"p", pA}});
        auto& v = h.add("Hydraulic33Valve", "V", {{"in#Value", in}});
        for (const auto& [key, value] : extra) v.setValue(key, value);
        h.connect("TP", "P1", "V", "PP");
        h.connect("TT", "P1", "V", "PT");
        h.connect("TA", "P1", "V", "PA");
    }
};

} // namespace

// Spool +5 mm (settled): only P-A is open, by xv + 1 um underlap.
TEST(Hydraulic33Valve, PositiveSpoolOpensPA) {
    const double pP = 100e5, pT = 1e5, pA = 40e5, xv = 0.005;
    Valve33 v(pP, pT, pA, xv);
    v.h.run(0.2, 1e-4);
    const double q = edgeFlow(xv + 1e-6, pP, pA);
    EXPECT_REL_NEAR(v.h.last("V#xv#Value"), xv, 1e-7);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), q, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -q, 1e-6);
    EXPECT_EQ(v.h.last("V#PT#Flow"), 0.0);
}

// Load pressure above supply: the open P-A edge carries flow backwards, A to P.
TEST(Hydraulic33Valve, ReverseFlowThroughPA) {
    const double pP = 50e5, pT = 1e5, pA = 80e5, xv = 0.003;
    Valve33 v(pP, pT, pA, xv, {{"x_pa#Value", 1e-3}});
    v.h.run(0.2, 1e-4);
    const double q = edgeFlow(xv - 1e-3, pP, pA);
    EXPECT_LT(q, 0.0);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), q, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -q, 1e-6);
}

// Spool -5 mm with a 1 mm A-T overlap: A drains to T through 4 mm.
TEST(Hydraulic33Valve, NegativeSpoolOpensATPastOverlap) {
    const double pP = 100e5, pT = 1e5, pA = 40e5, xv = -0.005;
    Valve33 v(pP, pT, pA, xv, {{"x_at#Value", 1e-3}, {"f_at#Value", 0.5}});
    v.h.run(0.2, 1e-4);
    const double q = 0.5 * edgeFlow(0.004, pA, pT);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), -q, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), q, 1e-6);
    EXPECT_EQ(v.h.last("V#PP#Flow"), 0.0);
}

// Centred: the underlap opens both edges by 1 um.
TEST(Hydraulic33Valve, NeutralUnderlapLeaks) {
    const double pP = 100e5, pT = 1e5, pA = 40e5;
    Valve33 v(pP, pT, pA, 0.0);
    v.h.run(0.01, 1e-4);
    const double qPA = edgeFlow(1e-6, pP, pA), qAT = edgeFlow(1e-6, pA, pT);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), qPA - qAT, 1e-9);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -qPA, 1e-9);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), qAT, 1e-9);
}

// Demand beyond x_vmax (default 10 mm): the spool stops at 10 mm.
TEST(Hydraulic33Valve, SpoolSaturatesAtXvmax) {
    const double pP = 100e5, pT = 1e5, pA = 40e5;
    Valve33 v(pP, pT, pA, -0.03, {{"delta_h", 0.2}});
    v.h.run(0.5, 1e-4);
    const auto xv = v.h.series("V#xv#Value");
    EXPECT_GE(*std::min_element(xv.begin(), xv.end()), -0.01);
    EXPECT_REL_NEAR(v.h.last("V#xv#Value"), -0.01, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), edgeFlow(0.01 + 1e-6, pA, pT), 1e-6);
}

// Critically damped spool: X (1 - (1 + w t) e^(-w t)), the step arriving half a step late in the
// Tustin filter.
TEST(Hydraulic33Valve, SpoolFollowsSecondOrderStepResponse) {
    const double X = 0.002, w = 300.0, dt = 1e-5;
    Valve33 v(100e5, 1e5, 40e5, X, {{"omega_h", w}});
    v.h.run(0.03, dt);
    const auto xv = v.h.series("V#xv#Value");
    const auto& t = v.h.time();
    for (std::size_t k = 50; k < xv.size(); k += 250) {
        const double s = t[k] - 0.5 * dt;
        EXPECT_REL_NEAR_FLOOR(xv[k], X * (1.0 - (1.0 + w * s) * std::exp(-w * s)), 1e-6, X);
    }
}

// Port A at -1 bar: held at p = 0 (c = Zc = 0). With the spool positive only P-A carries flow
// (from the full supply pressure), with it negative only A-T (T pushes into the empty port).
TEST(Hydraulic33Valve, CavitatingPortIsHeldAtZeroPressure) {
    const double pP = 100e5, pT = 2e5;
    {
        Valve33 v(pP, pT, -1e5, 0.005);
        v.h.run(0.2, 1e-4);
        const double q = edgeFlow(0.005 + 1e-6, pP, 0.0);
        EXPECT_EQ(v.h.last("V#PA#Pressure"), 0.0);
        EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), q, 1e-6);
        EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -q, 1e-6);
        EXPECT_EQ(v.h.last("V#PT#Flow"), 0.0);
    }
    {
        Valve33 v(pP, pT, -1e5, -0.005);
        v.h.run(0.2, 1e-4);
        const double q = edgeFlow(0.005 + 1e-6, 0.0, pT); // negative: T -> A
        EXPECT_EQ(v.h.last("V#PA#Pressure"), 0.0);
        EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), -q, 1e-6);
        EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), q, 1e-6);
        EXPECT_EQ(v.h.last("V#PP#Flow"), 0.0);
    }
}
