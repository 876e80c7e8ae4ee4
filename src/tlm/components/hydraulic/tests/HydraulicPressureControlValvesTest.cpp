// The first-order pressure valves (pressure controlled, compensating, over-centre, reducing, drop)
// against the static characteristic of Hopsan's notes: the opening x0 = q/sqrt(p1 - p2) balances
// the control pressure against the spring and flow-force stiffness
//     b1 = sqrt(pnom)/k_cs + (p1 - p2)/(k_cf sqrt(pnom)),   x0 = (control pressure excess) / b1,
// clamped to [0, q_nom/sqrt(pnom)].
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

using koppla::testing::TlmHarness;

namespace {

constexpr double kPnom = 7e6, kKcs = 1e-8, kKcf = 1e-8, kQnom = 0.01;

double stiffness(double p1, double p2) {
    return std::sqrt(kPnom) / kKcs + std::max(p1 - p2, 0.0) / (kKcf * std::sqrt(kPnom));
}
double x0Max(double qNom = kQnom) {
    return qNom / std::sqrt(kPnom);
}

// The valve `type` between tanks on P1 and P2 (Zc = 0: the node pressures are the tank
// pressures); `pilots` are tanks on the named pilot ports.
struct Bench {
    TlmHarness h;
    Bench(const std::string& type, double p1, double p2,
          std::initializer_list<std::pair<const char*, double>> pilots,
          std::initializer_list<std::pair<const char*, double>> values = {}) {
        h.add("HydraulicTankC", "T1", {{"p", p1}});
        h.add("HydraulicTankC", "T2", {{"p", p2}});
        auto& v = h.add(type, "V", {{"q_nom", kQnom}, {"p_h#Value", 0.0}});
        for (const auto& [key, value] : values) v.setValue(key, value);
        h.connect("T1", "P1", "V", "P1");
        h.connect("V", "P2", "T2", "P1");
        for (const auto& [port, p] : pilots) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        }
    }
    double q2() const { return h.last("V#P2#Flow"); }
};

// After 50 time constants (tao = 0.01 s) the opening has settled; P1's flow mirrors P2's.
void expectSettledFlow(Bench& b, double x0, double p1, double p2, const char* out = "xv") {
    b.h.run(0.5, 1e-4);
    const double q = x0 * std::sqrt(p1 - p2);
    EXPECT_REL_NEAR_FLOOR(b.q2(), q, 1e-9, 1e-12);
    EXPECT_EQ(b.h.last("V#P1#Flow"), -b.q2());
    EXPECT_REL_NEAR_FLOOR(b.h.last(std::string("V#") + out + "#Value"), x0, 1e-9, 1e-15);
}

} // namespace

// ---- HydraulicPressureControlledValve: x0 = (p_open - p_ref - p_close) / b1 -------------------

TEST(HydraulicPressureControlledValve, StaticCharacteristicOfThePilotPressures) {
    const double p1 = 100e5, p2 = 10e5, pRef = 20e5;
    for (const double pOpen : {25e5, 30e5, 40e5}) {
        const double pClose = 3e5;
        Bench b("HydraulicPressureControlledValve", p1, p2,
                {{"P_OPEN", pOpen}, {"P_CLOSE", pClose}}, {{"p_ref#Value", pRef}});
        const double x0 = std::clamp((pOpen - pRef - pClose) / stiffness(p1, p2), 0.0, x0Max());
        EXPECT_GT(x0, 0.0);
        expectSettledFlow(b, x0, p1, p2, "x0");
        // The pilots take no flow and show their pressures.
        EXPECT_EQ(b.h.last("V#P_OPEN#Flow"), 0.0);
        EXPECT_EQ(b.h.last("V#P_OPEN#Pressure"), pOpen);
        EXPECT_EQ(b.h.last("V#P_CLOSE#Pressure"), pClose);
    }
}

TEST(HydraulicPressureControlledValve, ClosedWhileTheClosingPilotWins) {
    Bench b("HydraulicPressureControlledValve", 100e5, 10e5, {{"P_OPEN", 30e5}, {"P_CLOSE", 15e5}});
    b.h.run(0.2, 1e-4);
    for (double q : b.h.series("V#P2#Flow")) EXPECT_EQ(q, 0.0);
}

// Approached from closed, the opening stops p_h/2 short of the characteristic.
TEST(HydraulicPressureControlledValve, HysteresisShiftsTheOpeningCharacteristic) {
    const double p1 = 100e5, p2 = 10e5, pOpen = 30e5, pH = 4e5;
    Bench b("HydraulicPressureControlledValve", p1, p2, {{"P_OPEN", pOpen}, {"P_CLOSE", 0.0}},
            {{"p_h#Value", pH}});
    const double x0 = (pOpen - 20e5 - 0.5 * pH) / stiffness(p1, p2);
    expectSettledFlow(b, x0, p1, p2, "x0");
}

// Between tanks the lag has the fixed time constant tao: x0 = xs (1 - e^(-t/tao)), the Tustin
// filter seeing the step half a step late (the tanks set the node pressures at initialization).
TEST(HydraulicPressureControlledValve, OpeningFollowsFirstOrderLag) {
    const double p1 = 100e5, p2 = 10e5, pOpen = 30e5, tao = 0.004, dt = 1e-5;
    Bench b("HydraulicPressureControlledValve", p1, p2, {{"P_OPEN", pOpen}, {"P_CLOSE", 0.0}},
            {{"tao", tao}});
    b.h.run(0.03, dt);
    const double xs = (pOpen - 20e5) / stiffness(p1, p2);
    const auto x = b.h.series("V#x0#Value");
    const auto& t = b.h.time();
    for (std::size_t k = 20; k < x.size(); k += 170) {
        const double s = t[k] - 0.5 * dt;
        EXPECT_REL_NEAR_FLOOR(x[k], xs * (1.0 - std::exp(-s / tao)), 1e-6, xs) << t[k];
    }
}

TEST(HydraulicPressureControlledValve, FullyOpenPassesQnomAtPnom) {
    const double p2 = 5e5, p1 = p2 + kPnom, qNom = 1e-4;
    Bench b("HydraulicPressureControlledValve", p1, p2, {{"P_OPEN", 300e5}, {"P_CLOSE", 0.0}},
            {{"q_nom", qNom}});
    b.h.run(0.2, 1e-4);
    EXPECT_REL_NEAR(b.q2(), qNom, 1e-9);
}

// ---- HydraulicPressureCompensatingValve: x0 = x0_max - (p_open - p_ref - p_close) / b1 -------

TEST(HydraulicPressureCompensatingValve, OpenInNeutralAndClosedByThePilots) {
    const double p1 = 100e5, p2 = 10e5, pRef = 20e5;
    {
        // Pilot excess below p_ref: fully open from the start, q = q_nom sqrt(dp/pnom).
        Bench b("HydraulicPressureCompensatingValve", p1, p2, {{"P_OPEN", 10e5}, {"P_CLOSE", 0.0}});
        b.h.run(0.05, 1e-4);
        const auto q = b.h.series("V#P2#Flow"); // [0] is the start value
        for (std::size_t k = 1; k < q.size(); ++k)
            EXPECT_REL_NEAR(q[k], kQnom * std::sqrt((p1 - p2) / kPnom), 1e-12);
    }
    for (const double pOpen : {21e5, 23e5}) {
        const double pClose = 0.5e5;
        Bench b("HydraulicPressureCompensatingValve", p1, p2,
                {{"P_OPEN", pOpen}, {"P_CLOSE", pClose}}, {{"p_ref#Value", pRef}});
        const double x0 =
            std::clamp(x0Max() - (pOpen - pRef - pClose) / stiffness(p1, p2), 0.0, x0Max());
        EXPECT_GT(x0, 0.0);
        EXPECT_LT(x0, x0Max());
        expectSettledFlow(b, x0, p1, p2);
    }
    // A large pilot excess closes it.
    Bench b("HydraulicPressureCompensatingValve", p1, p2, {{"P_OPEN", 80e5}, {"P_CLOSE", 0.0}});
    b.h.run(0.2, 1e-4);
    EXPECT_EQ(b.q2(), 0.0);
}

// ---- HydraulicOverCenterValve: x0 = (p1 - p_ref + a_ratio p_control) / b1 ---------------------

TEST(HydraulicOverCenterValve, OpenedByLoadPressureAndControlPressure) {
    const double p2 = 5e5, pRef = 200e5, a = 5.0;
    // The load alone below p_ref: held; the control pressure opens it.
    Bench held("HydraulicOverCenterValve", 150e5, p2, {{"P_CONTROL", 5e5}},
               {{"p_ref#Value", pRef}});
    held.h.run(0.2, 1e-4);
    EXPECT_EQ(held.q2(), 0.0);
    EXPECT_EQ(held.h.last("V#P_CONTROL#Pressure"), 5e5);
    for (const double pc : {12e5, 15e5}) {
        const double p1 = 150e5;
        Bench b("HydraulicOverCenterValve", p1, p2, {{"P_CONTROL", pc}},
                {{"p_ref#Value", pRef}, {"a_ratio#Value", a}});
        const double x0 = std::clamp((p1 - pRef + a * pc) / stiffness(p1, p2), 0.0, x0Max());
        EXPECT_GT(x0, 0.0);
        expectSettledFlow(b, x0, p1, p2);
    }
    // The load pressure alone above p_ref opens it too (a relief function).
    Bench relief("HydraulicOverCenterValve", 210e5, p2, {{"P_CONTROL", 0.0}},
                 {{"p_ref#Value", pRef}});
    expectSettledFlow(relief, (210e5 - pRef) / stiffness(210e5, p2), 210e5, p2);
}

// ---- HydraulicPressureDropValve: x0 = (p1 - p2 - p_ref) / b1 ----------------------------------

TEST(HydraulicPressureDropValve, OpensAboveTheReferenceDrop) {
    const double p2 = 50e5, pRef = 20e5;
    Bench closed("HydraulicPressureDropValve", p2 + 15e5, p2, {});
    closed.h.run(0.2, 1e-4);
    EXPECT_EQ(closed.q2(), 0.0);
    for (const double dp : {22e5, 30e5}) {
        Bench b("HydraulicPressureDropValve", p2 + dp, p2, {}, {{"p_ref#Value", pRef}});
        expectSettledFlow(b, std::min((dp - pRef) / stiffness(p2 + dp, p2), x0Max()), p2 + dp, p2);
    }
}

// ---- HydraulicPressureReducingValve: x0 = (p_ref - p2) / b1 -----------------------------------

TEST(HydraulicPressureReducingValve, ClosesAsTheOutletReachesTheReference) {
    const double p1 = 100e5, pRef = 20e5;
    Bench closed("HydraulicPressureReducingValve", p1, 21e5, {});
    closed.h.run(0.2, 1e-4);
    EXPECT_EQ(closed.q2(), 0.0);
    for (const double p2 : {10e5, 19e5}) {
        Bench b("HydraulicPressureReducingValve", p1, p2, {}, {{"p_ref#Value", pRef}});
        expectSettledFlow(b, std::min((pRef - p2) / stiffness(p1, p2), x0Max()), p1, p2);
    }
}

// Supply tank -> valve -> volume -> a flow source drawing q: the outlet settles where the
// characteristic passes q, (p_ref - p2)/b1(p2) sqrt(p1 - p2) = q (solved here by bisection). The
// valve sees the volume through its impedance Zc2, which shifts the balance by at most
// Zc2 q (1 + p2/(p1 - p2)); the volume's flows balance.
TEST(HydraulicPressureReducingValve, RegulatesTheOutletPressure) {
    const double p1 = 100e5, pRef = 20e5, q = 1e-3, V = 1e-2, beta = 1e9, alpha = 0.1, dt = 1e-5;
    TlmHarness h;
    h.add("HydraulicTankC", "T1", {{"p", p1}});
    h.add("HydraulicPressureReducingValve", "V", {{"q_nom", kQnom}, {"p_h#Value", 0.0}});
    h.add("HydraulicVolume", "Vol", {{"V", V}, {"Beta_e", beta}, {"alpha#Value", alpha}});
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", -q}});
    h.connect("T1", "P1", "V", "P1");
    h.connect("V", "P2", "Vol", "P1");
    h.connect("Vol", "P2", "Q", "P1");
    h.run(0.4, dt);

    auto excess = [&](double p2) {
        return (pRef - p2) / stiffness(p1, p2) * std::sqrt(p1 - p2) - q;
    };
    double lo = 0.0, hi = pRef;
    for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const double p2 = 0.5 * (lo + hi);
    const double Zc2 = beta / V * dt / (1.0 - alpha);
    const double bound = Zc2 * q * (1.0 + p2 / (p1 - p2));
    EXPECT_NEAR(h.last("V#P2#Pressure"), p2, bound);
    EXPECT_LT(bound, 1e-3 * p2);
    EXPECT_REL_NEAR(h.last("V#P2#Flow"), q, 1e-6);
    EXPECT_EQ(h.last("V#P1#Flow"), -h.last("V#P2#Flow"));
}

TEST(HydraulicPressureReducingValve, RejectsBadParameters) {
    Bench b("HydraulicPressureReducingValve", 1e5, 1e5, {}, {{"tao", 0.0}});
    EXPECT_THROW(b.h.run(0.01, 1e-4), koppla::Error);
}

// initialize() resets the opening and the filter: a second run is identical.
TEST(HydraulicOverCenterValve, SecondRunRepeatsTheFirst) {
    Bench b("HydraulicOverCenterValve", 150e5, 5e5, {{"P_CONTROL", 15e5}}, {{"p_h#Value", 5e5}});
    b.h.run(0.05, 1e-4);
    const auto first = b.h.series("V#xv#Value");
    b.h.run(0.05, 1e-4);
    EXPECT_EQ(b.h.series("V#xv#Value"), first);
}
