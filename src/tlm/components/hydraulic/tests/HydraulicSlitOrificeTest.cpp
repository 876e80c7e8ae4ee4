// HydraulicSlitOrifice against the limits of its flow law and their fourth-power blend.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
constexpr double kRho = 870.0, kAo = 1e-7, kSo = 0.002, kLo = 0.001, kCd = 0.611, kDel = 0.157;

// Between two pressure sources (Zc = 0); the Newton iterations converge over the steps.
TlmHarness& slit(TlmHarness& h, double p1, double p2, double visc) {
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicSlitOrifice", "O", {{"visc#Value", visc}});
    h.connect("S1", "P1", "O", "P1");
    h.connect("O", "P2", "S2", "P1");
    h.run(0.01, 1e-4);
    EXPECT_EQ(h.last("O#P1#Flow"), -h.last("O#P2#Flow"));
    return h;
}

double turbulent(double dp) {
    return kCd * kAo * std::sqrt(2.0 * std::fabs(dp) / kRho);
}
double laminar(double dp, double visc) {
    const double X = kAo * kAo + 64.0 * std::pow(kDel, 4) * kLo * kLo * 9.0 * kSo * kSo;
    return 8.0 * std::pow(kAo, 3) * kDel * kDel * dp / (visc * kSo * std::sqrt(X));
}
} // namespace

TEST(HydraulicSlitOrifice, TurbulentAndLaminarLimits) {
    {
        TlmHarness h;
        slit(h, 51e5, 1e5, 1e-12);
        EXPECT_REL_NEAR(h.last("O#P2#Flow"), turbulent(50e5), 1e-9);
    }
    {
        TlmHarness h;
        slit(h, 1e5, 51e5, 1e-12);
        EXPECT_REL_NEAR(h.last("O#P2#Flow"), -turbulent(50e5), 1e-9);
    }
    {
        TlmHarness h;
        slit(h, 2e5, 1e5, 100.0);
        EXPECT_REL_NEAR(h.last("O#P2#Flow"), laminar(1e5, 100.0), 1e-6);
    }
}

// In between: q = (qt^-4 + ql^-4)^(-1/4); the Reynolds number output is 4 rho |q|/(So visc).
TEST(HydraulicSlitOrifice, FourthPowerBlend) {
    TlmHarness h;
    const double dp = 10e5, visc = 0.5;
    slit(h, 11e5, 1e5, visc);
    const double q = std::pow(std::pow(turbulent(dp), -4) + std::pow(laminar(dp, visc), -4), -0.25);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), q, 1e-9);
    EXPECT_REL_NEAR(h.last("O#Ro#Value"), 4.0 * kRho * q / (kSo * visc), 1e-9);
}
