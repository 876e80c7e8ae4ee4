// Hydraulic22PoppetValve and Hydraulic33ShuttleValve between tanks (Zc = 0): the poppet settles
// where its force balance leaves the damping chamber at the chamber port's pressure; the shuttle
// spool moves at the speed its damping orifices allow, a ramp to the end stop.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>
#include <string>

using koppla::testing::TlmHarness;

namespace {
constexpr double kCq = 0.67, kRho = 870.0, pi = std::numbers::pi;

TlmHarness bench(const std::string& type,
                 std::initializer_list<std::pair<const char*, double>> tanks,
                 std::initializer_list<std::pair<const char*, double>> values = {}) {
    TlmHarness h;
    auto& v = h.add(type, "V");
    for (const auto& [key, value] : values) v.setValue(key, value);
    for (const auto& [port, p] : tanks) {
        const std::string name = std::string("T_") + port;
        h.add("HydraulicTankC", name, {{"p", p}});
        h.connect(name, "P1", "V", port);
    }
    return h;
}
} // namespace

// At rest no flow passes the damping orifice, so the chamber is at p_C and
// A_N p_N + A_S p_S - A_C p_C = F_0 + k x; the main flow S -> N is Cq pi d1 f x sqrt(2/rho dp).
TEST(Hydraulic22PoppetValve, SettlesAtTheForceBalance) {
    const double d1 = 8e-3, d2 = 10e-3, k = 1e4, F0 = 100.0;
    const double pN = 100e5, pS = 50e5, pC = 60e5;
    const double AN = pi * d1 * d1 / 4.0, AC = pi * d2 * d2 / 4.0, AS = AC - AN;
    auto h = bench("Hydraulic22PoppetValve", {{"PN", pN}, {"PS", pS}, {"PC", pC}},
                   {{"d_1#Value", d1}, {"d_2#Value", d2}});
    h.run(10.0, 1e-3);
    const double x = (AN * pN + AS * pS - AC * pC - F0) / k;
    ASSERT_GT(x, 0.0);
    ASSERT_LT(x, 0.01);
    EXPECT_REL_NEAR(h.last("V#xv_out#Value"), x, 1e-6);
    const double q = -kCq * pi * d1 * x * std::sqrt(2.0 / kRho * (pN - pS)); // N -> S
    EXPECT_REL_NEAR(h.last("V#PN#Flow"), q, 1e-6);
    EXPECT_EQ(h.last("V#PS#Flow"), -h.last("V#PN#Flow"));
    EXPECT_NEAR(h.last("V#PC#Flow"), 0.0, 1e-9);
}

// The chamber pressure closes the poppet against its stop when the force balance is negative.
TEST(Hydraulic22PoppetValve, ClosedWhenTheSpringWins) {
    auto h = bench("Hydraulic22PoppetValve", {{"PN", 10e5}, {"PS", 10e5}, {"PC", 10e5}});
    h.run(1.0, 1e-3);
    for (double x : h.series("V#xv_out#Value")) EXPECT_EQ(x, 0.0);
    EXPECT_EQ(h.last("V#PN#Flow"), 0.0);
}

// The end chamber between the orifices K1 (from P) and K2 (to T) sits where their flows balance,
// p = (K1^2 pP + K2^2 pT)/(K1^2 + K2^2); the spool moves at K1 sqrt(pP - p)/A until x_vmax, then
// A-T is open by x_vmax - x_at.
TEST(Hydraulic33ShuttleValve, SpoolRampsToTheStopAndOpensAT) {
    const double pP = 80e5, pT = 2e5, pA = 30e5, d1 = 1e-3, d2 = 2e-3, d = 0.01, dt = 1e-5;
    auto h = bench("Hydraulic33ShuttleValve", {{"PP", pP}, {"PT", pT}, {"PA", pA}}, {{"d_2", d2}});
    h.run(0.5, dt);
    const double root = std::sqrt(2.0 / kRho);
    const double K1 = kCq * pi * d1 * d1 / 4.0 * root, K2 = kCq * pi * d2 * d2 / 4.0 * root;
    const double p = (K1 * K1 * pP + K2 * K2 * pT) / (K1 * K1 + K2 * K2);
    const double v = K1 * std::sqrt(pP - p) / (pi * d * d / 4.0);
    const auto x = h.series("V#xv_out#Value");
    const auto& t = h.time();
    for (std::size_t i = 1; i < x.size(); i += 997) {
        const double expected = std::min(v * (t[i] - 0.5 * dt), 0.01);
        EXPECT_REL_NEAR_FLOOR(x[i], expected, 1e-9, 1e-12) << t[i];
    }
    ASSERT_EQ(x.back(), 0.01);
    const double qat = kCq * pi * d * (0.01 + 1e-6) * root * std::sqrt(pA - pT);
    EXPECT_REL_NEAR(h.last("V#PT#Flow"), qat, 1e-9);
    EXPECT_EQ(h.last("V#PP#Flow"), 0.0);
    EXPECT_EQ(h.last("V#PA#Flow"), -qat);
}
