#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kD = 0.01;

// Turbulent edge between two fixed pressures (tanks have Zc = 0, so the TLM solution is the
// orifice law itself): q = Cq f pi d x sqrt(2 dp / rho), signed with dp.
double edgeFlow(double opening, double pFrom, double pTo) {
    const double dp = pFrom - pTo;
    const double K = kCq * std::numbers::pi * kD * std::max(opening, 0.0) * std::sqrt(2.0 / kRho);
    return dp >= 0.0 ? K * std::sqrt(dp) : -K * std::sqrt(-dp);
}

// A 4/3 valve between four tanks with a constant spool demand.
struct Valve43 {
    TlmHarness h;
    Valve43(double pP, double pT, double pA, double pB, double in,
            std::initializer_list<std::pair<const char*, double>> extra = {}) {
        h.add("HydraulicTankC", "TP", {{"p", pP}});
        h.add("HydraulicTankC", "TT", {{"p", pT}});
        h.add("HydraulicTankC", "TA", {{"p", pA}});
        h.add("HydraulicTankC", "TB", {{"p", pB}});
        auto& v = h.add("Hydraulic43Valve", "V", {{"in#Value", in}});
        for (const auto& [key, value] : extra) v.setValue(key, value);
        h.connect("TP", "P1", "V", "PP");
        h.connect("TT", "P1", "V", "PT");
        h.connect("TA", "P1", "V", "PA");
        h.connect("TB", "P1", "V", "PB");
    }
};

} // namespace

// Spool to +5 mm (settled after 0.2 s = 20/omega_h): P-A and B-T open by xv - overlap with the
// default underlap of 1 um; P-B and A-T are closed.
TEST(Hydraulic43Valve, PositiveSpoolOpensPAandBT) {
    const double pP = 100e5, pT = 1e5, pA = 40e5, pB = 20e5, xv = 0.005;
    Valve43 v(pP, pT, pA, pB, xv);
    v.h.run(0.2, 1e-4);
    EXPECT_REL_NEAR(v.h.last("V#xv#Value"), xv, 1e-7);
    const double qPA = edgeFlow(xv + 1e-6, pP, pA), qBT = edgeFlow(xv + 1e-6, pB, pT);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), qPA, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -qPA, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PB#Flow"), -qBT, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), qBT, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PA#Pressure"), pA, 1e-12);
}

// Spool to -5 mm with positive overlaps on the P-B (1 mm) and A-T (2 mm) edges.
TEST(Hydraulic43Valve, NegativeSpoolOpensPBandATPastOverlap) {
    const double pP = 100e5, pT = 1e5, pA = 40e5, pB = 20e5, xv = -0.005;
    Valve43 v(pP, pT, pA, pB, xv, {{"x_pb#Value", 1e-3}, {"x_at#Value", 2e-3}});
    v.h.run(0.2, 1e-4);
    const double qPB = edgeFlow(0.005 - 1e-3, pP, pB), qAT = edgeFlow(0.005 - 2e-3, pA, pT);
    EXPECT_REL_NEAR(v.h.last("V#PB#Flow"), qPB, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), -qAT, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -qPB, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), qAT, 1e-6);
}

// Centred spool: the 1 um underlap leaves all four edges open; each port carries the sum of
// its two edges. A above P drives flow backwards through P-A.
TEST(Hydraulic43Valve, NeutralUnderlapLeaksThroughAllEdges) {
    const double pP = 100e5, pT = 1e5, pA = 120e5, pB = 30e5;
    Valve43 v(pP, pT, pA, pB, 0.0);
    v.h.run(0.01, 1e-4);
    const double u = 1e-6;
    const double qPA = edgeFlow(u, pP, pA), qPB = edgeFlow(u, pP, pB);
    const double qAT = edgeFlow(u, pA, pT), qBT = edgeFlow(u, pB, pT);
    EXPECT_LT(qPA, 0.0);
    EXPECT_REL_NEAR(v.h.last("V#PP#Flow"), -qPA - qPB, 1e-9);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), qPA - qAT, 1e-9);
    EXPECT_REL_NEAR(v.h.last("V#PB#Flow"), qPB - qBT, 1e-9);
    EXPECT_REL_NEAR(v.h.last("V#PT#Flow"), qAT + qBT, 1e-9);
}

// A demand five times x_vmax with light damping: the demand is clamped and the overshooting
// filter is held at x_vmax, so the spool never passes 10 mm and the flow is that of 10 mm.
TEST(Hydraulic43Valve, SpoolSaturatesAtXvmax) {
    const double pP = 100e5, pT = 1e5, pA = 40e5, pB = 20e5;
    Valve43 v(pP, pT, pA, pB, 0.05, {{"delta_h", 0.2}});
    v.h.run(0.5, 1e-4);
    const auto xv = v.h.series("V#xv#Value");
    EXPECT_LE(*std::max_element(xv.begin(), xv.end()), 0.01);
    EXPECT_REL_NEAR(v.h.last("V#xv#Value"), 0.01, 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), edgeFlow(0.01 + 1e-6, pP, pA), 1e-6);
}

// The spool follows xv = in/(s^2/w^2 + 2 d/w s + 1). Critically damped (d = 1) its step response
// is X (1 - (1 + w t) e^(-w t)); underdamped (d = 0.3) it is
// X (1 - e^(-d w t) (cos(wd t) + d/sqrt(1 - d^2) sin(wd t))), wd = w sqrt(1 - d^2). The Tustin
// filter sees the step arrive over the first step, i.e. half a step late.
TEST(Hydraulic43Valve, SpoolFollowsSecondOrderStepResponse) {
    const double X = 0.004, w = 100.0, dt = 1e-5;
    for (const double d : {1.0, 0.3}) {
        Valve43 v(100e5, 1e5, 40e5, 20e5, X, {{"delta_h", d}, {"omega_h", w}});
        v.h.run(0.08, dt);
        const auto xv = v.h.series("V#xv#Value");
        const auto& t = v.h.time();
        for (std::size_t k = 100; k < xv.size(); k += 500) {
            const double s = t[k] - 0.5 * dt;
            double expected;
            if (d == 1.0) {
                expected = X * (1.0 - (1.0 + w * s) * std::exp(-w * s));
            } else {
                const double wd = w * std::sqrt(1.0 - d * d);
                const double r = d / std::sqrt(1.0 - d * d);
                const double decay = std::exp(-d * w * s);
                expected = X * (1.0 - decay * (std::cos(wd * s) + r * std::sin(wd * s)));
            }
            EXPECT_REL_NEAR_FLOOR(xv[k], expected, 1e-6, X) << "d = " << d << ", t = " << t[k];
        }
    }
}

// Port A at -1 bar (c < 0): its pressure would go negative, so the valve holds it at p = 0
// (c = Zc = 0) and P-A carries the flow of the full supply pressure.
TEST(Hydraulic43Valve, CavitatingPortIsHeldAtZeroPressure) {
    const double pP = 100e5, pT = 1e5, pB = 20e5, xv = 0.005;
    Valve43 v(pP, pT, -1e5, pB, xv);
    v.h.run(0.2, 1e-4);
    EXPECT_EQ(v.h.last("V#PA#Pressure"), 0.0);
    EXPECT_REL_NEAR(v.h.last("V#PA#Flow"), edgeFlow(xv + 1e-6, pP, 0.0), 1e-6);
    EXPECT_REL_NEAR(v.h.last("V#PB#Flow"), -edgeFlow(xv + 1e-6, pB, pT), 1e-6);
}

TEST(Hydraulic43Valve, RejectsBadParameters) {
    Valve43 v(100e5, 1e5, 40e5, 20e5, 0.0, {{"omega_h", 0.0}});
    EXPECT_THROW(v.h.run(0.01, 1e-4), koppla::Error);
    Valve43 w(100e5, 1e5, 40e5, 20e5, 0.0, {{"rho#Value", -1.0}});
    EXPECT_THROW(w.h.run(0.01, 1e-4), koppla::Error);
}
