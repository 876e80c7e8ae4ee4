// HydraulicOrificeG against the limits of its flow law (laminar, turbulent) and the blend between.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
constexpr double kRho = 870.0, kAo = 1e-7, kDh = 0.0025, kLo = 0.001, kCdt = 0.611, kDel = 0.157;

// The orifice between two pressure sources (Zc = 0): the ports sit at the set pressures and the
// flow converges (two Newton iterations a step) to the law's value.
double flow(double p1, double p2, double visc, double sf) {
    TlmHarness h;
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicOrificeG", "O", {{"visc#Value", visc}, {"sf#Value", sf}});
    h.connect("S1", "P1", "O", "P1");
    h.connect("O", "P2", "S2", "P1");
    h.run(0.01, 1e-4);
    EXPECT_EQ(h.last("O#P1#Flow"), -h.last("O#P2#Flow"));
    EXPECT_EQ(h.last("O#P1#Pressure"), p1);
    return h.last("O#P2#Flow");
}
} // namespace

// Nearly inviscid: the turbulent orifice q = Cdt Ao sqrt(2 dp/rho), in both directions.
TEST(HydraulicOrificeG, TurbulentLimit) {
    const double dp = 50e5;
    const double q = kCdt * kAo * std::sqrt(2.0 * dp / kRho);
    EXPECT_REL_NEAR(flow(51e5, 1e5, 1e-12, 0.0), q, 1e-9);
    EXPECT_REL_NEAR(flow(1e5, 51e5, 1e-12, 0.0), -q, 1e-9);
}

// Very viscous at a small pressure drop: laminar, q = 2 Ao del^2 dh^2 dp/(visc (dh + 32 del^2 lo
// (3 - sf))) (the laminar term dominates the law's root by 10^4 here).
TEST(HydraulicOrificeG, LaminarLimit) {
    const double dp = 1e5, visc = 100.0;
    for (const double sf : {0.0, 1.0}) {
        const double q = 2.0 * kAo * kDel * kDel * kDh * kDh * dp /
                         (visc * (kDh + 32.0 * kDel * kDel * kLo * (3.0 - sf)));
        EXPECT_REL_NEAR(flow(2e5, 1e5, visc, sf), q, 1e-4) << sf;
    }
}

// Between the limits the law blends them as q = qt/sqrt(1 + (qt/ql)^2) (qt, ql the turbulent
// and laminar flows at the same pressure drop); the discharge coefficient output is
// |q|/(sqrt(2) Ao sqrt((0.1 + dp)/rho)).
TEST(HydraulicOrificeG, BlendAndDischargeCoefficient) {
    const double dp = 10e5, visc = 0.12;
    const double qt = kCdt * kAo * std::sqrt(2.0 * dp / kRho);
    const double ql =
        2.0 * kAo * kDel * kDel * kDh * kDh * dp / (visc * (kDh + 32.0 * kDel * kDel * kLo * 3.0));
    const double q = qt / std::sqrt(1.0 + (qt / ql) * (qt / ql));
    EXPECT_REL_NEAR(flow(11e5, 1e5, visc, 0.0), q, 1e-9);

    TlmHarness h;
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", 11e5}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", 1e5}});
    h.add("HydraulicOrificeG", "O");
    h.connect("S1", "P1", "O", "P1");
    h.connect("O", "P2", "S2", "P1");
    h.run(0.01, 1e-4);
    EXPECT_REL_NEAR(h.last("O#Cd#Value"), q / (std::sqrt(2.0) * kAo * std::sqrt((0.1 + dp) / kRho)),
                    1e-9);
    EXPECT_REL_NEAR(h.last("O#Ro#Value"), kDh * kRho * q / (kAo * visc), 1e-9);
}
