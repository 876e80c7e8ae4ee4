// Hopsan's generated pressure valves (relief, reducing, counterbalance) against the closed form of
// their equations: the spool force balance Bv xv' + ke xv = Av (opening pressure) with the
// flow-force stiffness ke = ks + 2 Cq (p1 - p2) w cos(phi), and the orifice
// q = Cq w xv sqrt(2/rho) signedSquareL(p1 - p2, p0), signedSquareL(x, x0) = x (x0^2 + x^2)^(-1/4).
// Av = pi Dv^2/4 and w = pi Dv frac sin(phi) are taken with the exact pi here; Hopsan's code
// rounds pi to six digits, hence the 1e-5 tolerances.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

struct Spool {
    double Dv, frac, phi, ks, Cq = 0.67, rho = 870.0, p0 = 1e5;
    double Av() const { return std::numbers::pi * Dv * Dv / 4.0; }
    double w() const { return std::numbers::pi * Dv * frac * std::sin(phi); }
    double ke(double dp) const { return ks + 2.0 * Cq * dp * w() * std::cos(phi); }
    double flow(double xv, double dp) const {
        return Cq * w() * xv * std::sqrt(2.0 / rho) * dp / std::pow(p0 * p0 + dp * dp, 0.25);
    }
};

const Spool kRelief{0.01, 0.1, 1.17, 1e4};    // HydraulicPressureReliefValveG defaults
const Spool kReducing{0.01, 0.1, 1.17, 1e4};  // HydraulicPressureReducingValveG defaults
const Spool kBalance{0.03, 0.1, 0.03, 100.0}; // HydraulicCounterBalanceValveG defaults

// The valve between tanks on P1, P2 (and P3 when p3 >= 0).
struct Bench {
    TlmHarness h;
    Bench(const std::string& type, double p1, double p2, double p3 = -1.0,
          std::initializer_list<std::pair<const char*, double>> values = {}) {
        auto& v = h.add(type, "V");
        for (const auto& [key, value] : values) v.setValue(key, value);
        h.add("HydraulicTankC", "T1", {{"p", p1}});
        h.add("HydraulicTankC", "T2", {{"p", p2}});
        h.connect("T1", "P1", "V", "P1");
        h.connect("T2", "P1", "V", "P2");
        if (p3 >= 0.0) {
            h.add("HydraulicTankC", "T3", {{"p", p3}});
            h.connect("T3", "P1", "V", "P3");
        }
    }
};

void expectSettled(Bench& b, const Spool& s, double xv, double dp, double stop, double dt) {
    b.h.run(stop, dt);
    EXPECT_REL_NEAR_FLOOR(b.h.last("V#xv#Value"), xv, 1e-5, 1e-15);
    EXPECT_REL_NEAR_FLOOR(b.h.last("V#P2#Flow"), s.flow(xv, dp), 1e-5, 1e-15);
    EXPECT_EQ(b.h.last("V#P1#Flow"), -b.h.last("V#P2#Flow"));
}

} // namespace

// Opens when p1 - p2 exceeds pref: xv = Av (dp - pref)/ke(dp), clamped to [0, Xvmax].
TEST(HydraulicPressureReliefValveG, StaticCharacteristic) {
    const double pref = 1e7, p2 = 2e5;
    for (const double dp : {0.95e7, 1.02e7, 1.05e7, 1.2e7}) {
        Bench b("HydraulicPressureReliefValveG", p2 + dp, p2);
        const double xv = std::clamp(kRelief.Av() * (dp - pref) / kRelief.ke(dp), 0.0, 0.002);
        expectSettled(b, kRelief, xv, dp, 1.0, 1e-4);
        EXPECT_EQ(b.h.last("V#P1#Pressure"), p2 + dp);
    }
}

// Between tanks the stiffness is constant: a first-order lag with tau = Bv/ke,
// xv = xs (1 - e^(-t/tau)) (the trapezoidal integrator starts from the step at t = 0).
TEST(HydraulicPressureReliefValveG, SpoolFollowsFirstOrderLag) {
    const double pref = 1e7, dp = 1.05e7, dt = 1e-4;
    Bench b("HydraulicPressureReliefValveG", 1e5 + dp, 1e5);
    b.h.run(0.2, dt);
    const double ke = kRelief.ke(dp), xs = kRelief.Av() * (dp - pref) / ke, tau = 1000.0 / ke;
    const auto x = b.h.series("V#xv#Value");
    const auto& t = b.h.time();
    for (std::size_t k = 1; k < x.size(); k += 50)
        EXPECT_REL_NEAR_FLOOR(x[k], xs * (1.0 - std::exp(-t[k] / tau)), 1e-4, xs) << t[k];
}

// Closes as p2 reaches pref: xv = Av (pref - p2)/ke(p1 - p2).
TEST(HydraulicPressureReducingValveG, StaticCharacteristic) {
    const double pref = 1e7, p1 = 2e7;
    for (const double p2 : {1.01e7, 0.99e7, 0.95e7, 0.5e7}) {
        Bench b("HydraulicPressureReducingValveG", p1, p2);
        const double dp = p1 - p2;
        const double xv = std::clamp(kReducing.Av() * (pref - p2) / kReducing.ke(dp), 0.0, 0.002);
        expectSettled(b, kReducing, xv, dp, 1.0, 1e-4);
    }
}

// Supply tank -> valve -> volume -> a flow source drawing q: the outlet settles where the
// characteristic passes q (solved by bisection here); the volume's flows balance.
TEST(HydraulicPressureReducingValveG, RegulatesTheOutletPressure) {
    const double p1 = 2e7, pref = 1e7, q = 2e-4;
    TlmHarness h;
    h.add("HydraulicTankC", "T1", {{"p", p1}});
    h.add("HydraulicPressureReducingValveG", "V");
    h.add("HydraulicVolume", "Vol", {{"V", 1e-3}});
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", -q}});
    h.connect("T1", "P1", "V", "P1");
    h.connect("V", "P2", "Vol", "P1");
    h.connect("Vol", "P2", "Q", "P1");
    h.run(2.0, 1e-5);
    auto excess = [&](double p2) {
        const double xv = kReducing.Av() * (pref - p2) / kReducing.ke(p1 - p2);
        return kReducing.flow(std::clamp(xv, 0.0, 0.002), p1 - p2) - q;
    };
    double lo = 0.0, hi = pref;
    for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    EXPECT_GT(lo, 0.9 * pref);
    EXPECT_REL_NEAR(h.last("V#P2#Pressure"), 0.5 * (lo + hi), 1e-6);
    EXPECT_REL_NEAR(h.last("V#P2#Flow"), q, 1e-6);
}

// Opened by p1 - p2 + kappa p3 > pref; the pilot takes no flow and shows its pressure.
TEST(HydraulicCounterBalanceValveG, OpenedByLoadAndPilotPressure) {
    const double pref = 1e6, p2 = 1e5, kappa = 0.1;
    for (const double p3 : {0.0, 2e5, 4e5}) {
        const double p1 = p2 + 0.99e6;
        Bench b("HydraulicCounterBalanceValveG", p1, p2, p3, {{"Bv#Value", 10.0}});
        const double dp = p1 - p2;
        const double xv =
            std::clamp(kBalance.Av() * (dp + kappa * p3 - pref) / kBalance.ke(dp), 0.0, 0.03);
        expectSettled(b, kBalance, xv, dp, 1.0, 1e-4);
        EXPECT_EQ(b.h.last("V#P3#Pressure"), p3);
        EXPECT_EQ(b.h.last("V#P3#Flow"), 0.0);
    }
}

namespace {
const Spool kCompensating{0.03, 0.1, 1.17, 1e4}; // HydraulicPressureCompensatingValveG defaults
const Spool kControl{0.01, 0.1, 1.17, 1e4};      // HydraulicPressureControlValveG defaults
} // namespace

// Open while p2 - p3 < pref: xv = Av (pref + p3 - p2)/ke(|p1 - p2|), clamped to [0, Xvmax].
TEST(HydraulicPressureCompensatingValveG, StaticCharacteristic) {
    const double pref = 1e6, p1 = 50e5, p3 = 20e5;
    for (const double p2 : {30.5e5, 29.5e5, 29e5}) {
        Bench b("HydraulicPressureCompensatingValveG", p1, p2, p3);
        const double dp = p1 - p2;
        const double xv =
            std::clamp(kCompensating.Av() * (pref + p3 - p2) / kCompensating.ke(dp), 0.0, 0.01);
        expectSettled(b, kCompensating, xv, dp, 1.0, 1e-4);
        EXPECT_EQ(b.h.last("V#P3#Pressure"), p3);
        EXPECT_EQ(b.h.last("V#P3#Flow"), 0.0);
    }
}

// Opened by p3 - p4 > pref: xv = Av (p3 - p4 - pref)/ke(|p1 - p2|).
TEST(HydraulicPressureControlValveG, StaticCharacteristic) {
    const double pref = 1e6, p1 = 60e5, p2 = 10e5, p4 = 2e5;
    for (const double p3 : {11e5, 13e5, 14e5}) {
        TlmHarness h;
        h.add("HydraulicPressureControlValveG", "V");
        const std::pair<const char*, double> tanks[] = {
            {"P1", p1}, {"P2", p2}, {"P3", p3}, {"P4", p4}};
        for (const auto& [port, p] : tanks) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        }
        h.run(1.5, 1e-4);
        const double dp = p1 - p2;
        const double xv =
            std::clamp(kControl.Av() * (p3 - p4 - pref) / kControl.ke(dp), 0.0, 0.002);
        EXPECT_REL_NEAR_FLOOR(h.last("V#xv#Value"), xv, 1e-5, 1e-15) << p3;
        EXPECT_REL_NEAR_FLOOR(h.last("V#P2#Flow"), kControl.flow(xv, dp), 1e-5, 1e-15);
        EXPECT_EQ(h.last("V#P1#Flow"), -h.last("V#P2#Flow"));
        EXPECT_EQ(h.last("V#P4#Pressure"), p4);
    }
}

// The pilot p4 against pref moves the spool: xv = Av (p4 - pref)/(ks + kf) with the flow-force
// stiffness kf = 2 pi Cq Sd cos(phi) Fr |dp| of the open edge; P-A (P1-P3) opens for xv > 0,
// T-A (P2-P3) for xv < 0, q = pi Fr Ks Sd x signedSquareL(dp, plam).
TEST(HydraulicPressureControlValve33, SpoolBalanceAndEdgeFlows) {
    const double p1 = 100e5, p2 = 1e5, p3 = 50e5, pref = 1e6, Sd = 0.01, ks = 100.0;
    const double Cq = 0.67, phi = 0.03, plam = 1e4, Av = std::numbers::pi * Sd * Sd / 4.0;
    const double Ks = Cq * std::sqrt(2.0 / 870.0);
    auto sSL = [&](double x) { return x / std::pow(plam * plam + x * x, 0.25); };
    for (const double dp4 : {1e5, -1e5, 3e5}) {
        TlmHarness h;
        h.add("HydraulicPressureControlValve33", "V");
        const std::pair<const char*, double> tanks[] = {
            {"P1", p1}, {"P2", p2}, {"P3", p3}, {"P4", pref + dp4}};
        for (const auto& [port, p] : tanks) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        }
        h.run(0.02, 1e-5);
        const double edgeDp = dp4 > 0.0 ? p1 - p3 : p3 - p2;
        const double kf = 2.0 * std::numbers::pi * Cq * Sd * std::cos(phi) * edgeDp;
        const double xv = Av * dp4 / (ks + kf);
        EXPECT_REL_NEAR(h.last("V#xv#Value"), xv, 1e-5) << dp4;
        const double qpa = std::numbers::pi * Ks * Sd * std::max(xv, 0.0) * sSL(p1 - p3);
        const double qta = std::numbers::pi * Ks * Sd * std::max(-xv, 0.0) * sSL(p2 - p3);
        EXPECT_REL_NEAR_FLOOR(h.last("V#P1#Flow"), -qpa, 1e-5, 1e-15) << dp4;
        EXPECT_REL_NEAR_FLOOR(h.last("V#P2#Flow"), -qta, 1e-5, 1e-15) << dp4;
        EXPECT_NEAR(h.last("V#P1#Flow") + h.last("V#P2#Flow") + h.last("V#P3#Flow"), 0.0, 1e-15);
        EXPECT_EQ(h.last("V#P4#Flow"), 0.0);
    }
}

// With a spool mass: the same static balance xv = Av (dp - pref)/ke (w without an opening
// fraction), and with little damping Mv x'' + Bv x' + ke x = Av (dp - pref) rings with the
// damped period 2 pi/wd, wd = wn sqrt(1 - z^2), each overshoot e^(-z wn 2 pi/wd) of the last
// (the peaks found by parabolic interpolation); the whole curve follows
// xs (1 - e^(-z wn t) (cos wd t + z/sqrt(1 - z^2) sin wd t)) up to the start's discretisation.
TEST(HydraulicPressureRelief2ValveG, SecondOrderSpool) {
    const double pref = 1e7, dp = 1.03e7, p2 = 1e5, Mv = 0.03, Bv = 10.0, dt = 1e-5;
    const Spool s{0.01, 1.0, 1.17, 1e4};
    Bench b("HydraulicPressureRelief2ValveG", p2 + dp, p2, -1.0, {{"Bv#Value", Bv}});
    b.h.run(0.3, dt);
    const double ke = s.ke(dp), xs = s.Av() * (dp - pref) / ke;
    ASSERT_LT(2.0 * xs, 0.03);
    const double wn = std::sqrt(ke / Mv), z = Bv / (2.0 * std::sqrt(ke * Mv));
    const double wd = wn * std::sqrt(1.0 - z * z);
    const auto x = b.h.series("V#xv#Value");
    const auto& t = b.h.time();
    for (std::size_t k = 1; k < x.size(); k += 173) {
        const double e = std::exp(-z * wn * t[k]);
        const double expected =
            xs *
            (1.0 - e * (std::cos(wd * t[k]) + z / std::sqrt(1.0 - z * z) * std::sin(wd * t[k])));
        EXPECT_REL_NEAR_FLOOR(x[k], expected, 0.05, xs) << t[k];
    }
    std::vector<std::pair<double, double>> peaks; // (time, value)
    for (std::size_t k = 1; k + 1 < x.size() && peaks.size() < 3; ++k) {
        if (x[k] > x[k - 1] && x[k] >= x[k + 1]) {
            const double a = 0.5 * (x[k - 1] - 2.0 * x[k] + x[k + 1]),
                         c = 0.5 * (x[k + 1] - x[k - 1]);
            const double u = -c / (2.0 * a);
            peaks.emplace_back(t[k] + u * dt, x[k] + c * u + a * u * u);
        }
    }
    ASSERT_EQ(peaks.size(), 3u);
    const double period = 2.0 * std::numbers::pi / wd;
    EXPECT_REL_NEAR(peaks[2].first - peaks[1].first, period, 1e-3);
    EXPECT_REL_NEAR((peaks[2].second - xs) / (peaks[1].second - xs), std::exp(-z * wn * period),
                    1e-3);
    EXPECT_REL_NEAR(b.h.last("V#xv#Value"), xs, 1e-5);
    EXPECT_REL_NEAR(b.h.last("V#P2#Flow"), s.flow(xs, dp), 1e-5);
    EXPECT_NEAR(b.h.last("V#dxv#Value"), 0.0, 1e-9);
}

// The flow Pp -> Pc is 2 A (pp - pc)/sqrt(S) with A = Ab forward and Ao backward,
// S = (Cdt^2 (dh + 96 del^2 lo)^2 visc^2 + 2 del^4 dh^4 rho |dp|)/(Cdt^2 del^4 dh^4): laminar for
// small dp, Cdt A sqrt(2 |dp|/rho) for large.
TEST(HydraulicOrificeCheckValveG, FlowBothWays) {
    const double Ao = 3e-4, Ab = 1e-4, dh = 0.3, lo = 1e-3, rho = 870.0, visc = 0.12, Cdt = 0.67;
    const double del = 0.02;
    auto flow = [&](double pp, double pc) {
        const double A = pc >= pp ? Ao : Ab, d4 = std::pow(del, 4) * std::pow(dh, 4);
        const double lam = Cdt * (dh + 96.0 * del * del * lo) * visc;
        const double S = (lam * lam + 2.0 * d4 * rho * std::fabs(pc - pp)) / (Cdt * Cdt * d4);
        return 2.0 * A * (pp - pc) / std::sqrt(S);
    };
    for (const auto& [pp, pc] : {std::pair{50e5, 10e5}, {10e5, 50e5}, {10e5, 10.001e5}}) {
        TlmHarness h;
        h.add("HydraulicOrificeCheckValveG", "V");
        h.add("HydraulicTankC", "TP", {{"p", pp}});
        h.add("HydraulicTankC", "TC", {{"p", pc}});
        h.connect("TP", "P1", "V", "Pp");
        h.connect("TC", "P1", "V", "Pc");
        h.run(0.01, 1e-4);
        EXPECT_REL_NEAR(h.last("V#Pc#Flow"), flow(pp, pc), 1e-12) << pp << " " << pc;
        EXPECT_EQ(h.last("V#Pp#Flow"), -h.last("V#Pc#Flow"));
    }
    // The turbulent limit.
    EXPECT_REL_NEAR(flow(50e5, 10e5), Cdt * Ab * std::sqrt(2.0 * 40e5 / rho), 1e-3);
}
