// The pressure-controlled pump's regulator against its static gain and its stroking-rate limit,
// with the outlet held by a pressure source. Hopsan's regulator acts on changes of the control
// error: qp = qp(0) + (1 + s/wp1)/((Lpe s + Rpe)(1 + tauv s)) (e - e(0)), e = pdif - (p2 - p3).
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {
constexpr double kPnom = 7e6, kRp = 1.68e10, kDp = 3e-4, kSpeed = 157.0, kKcp = 1e-12;
constexpr double kPt = 1e5, kPdif = 20e5;

// Tank -> pump -> pressure source p2 (C, Zc = 0); pilot on a tank; pdif steps by dP at t = 1 s.
TlmHarness& pump(TlmHarness& h, double p2, double dP, double qp0, double Tp, double stop) {
    h.add("HydraulicTankC", "T1", {{"p", kPt}});
    h.add("HydraulicTankC", "T3", {{"p", kPt}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}, {"P1#Pressure", p2}});
    h.add("SignalStep", "Step", {{"y_0#Value", kPdif}, {"y_A#Value", dP}, {"t_step#Value", 1.0}});
    h.add("HydraulicPressureControlledPumpG", "P", {{"qp#Value", qp0}, {"Tp#Value", Tp}});
    h.connect("T1", "P1", "P", "P1");
    h.connect("P", "P2", "S2", "P1");
    h.connect("P", "P3", "T3", "P1");
    h.connect("Step", "out", "P", "pdif");
    h.run(stop, 1e-4, 101);
    return h;
}
} // namespace

// A constant error leaves the pump at its start flow; a step dP of pdif moves it by the
// regulator's static gain, dP/Rpe with Rpe = Rp speednom sqrt(pnom/p2)/speed = Rp at p2 = pnom.
TEST(HydraulicPressureControlledPumpG, StaticGainOfTheRegulator) {
    TlmHarness h;
    const double qp0 = 2e-3, dP = 1e6;
    pump(h, kPnom, dP, qp0, 0.001, 15.0);
    const auto qp = h.series("P#qp#Value");
    const auto& t = h.time();
    for (std::size_t k = 1; t[k] < 1.0; ++k) EXPECT_REL_NEAR(qp[k], qp0, 1e-9) << t[k];
    EXPECT_REL_NEAR(h.last("P#qp#Value"), qp0 + dP / kRp, 1e-6);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), h.last("P#qp#Value") - kKcp * (kPnom - kPt), 1e-12);
    const double qmax = 0.159155 * kDp * kSpeed; // Hopsan's 1/(2 pi)
    EXPECT_REL_NEAR(h.last("P#eps#Value"), h.last("P#qp#Value") / qmax, 1e-12);
    EXPECT_EQ(h.last("P#P3#Flow"), 0.0);
    EXPECT_EQ(h.last("P#P3#Pressure"), kPt); // the pilot reads its wave
}

// A step whose static answer lies beyond the full flow Dp speed/(2 pi) leaves the pump at full
// displacement (eps = 1); the outlet flow is then the full flow less the leakage.
TEST(HydraulicPressureControlledPumpG, FullDisplacement) {
    TlmHarness h;
    const double qmax = kDp * kSpeed / (2.0 * std::numbers::pi);
    pump(h, kPnom, 1e7, 0.95 * qmax, 0.001, 15.0);
    EXPECT_LT(0.95 * qmax + 1e7 / kRp, 1.1 * qmax);    // the static answer, beyond qmax
    EXPECT_REL_NEAR(h.last("P#qp#Value"), qmax, 1e-5); // Hopsan's 0.159155 for 1/(2 pi)
    EXPECT_REL_NEAR(h.last("P#eps#Value"), 1.0, 1e-12);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), h.last("P#qp#Value") - kKcp * (kPnom - kPt), 1e-12);
}
