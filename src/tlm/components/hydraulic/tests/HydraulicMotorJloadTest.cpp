// HydraulicMotorJload against its steady speed and flow between two pressure sources.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

// p1, p2 held (C sources), a load torque T_L on the shaft: at steady speed
// B w = Dm/(2 pi) (p1 - p2) - T_L, the outlet flow is Dm/(2 pi) w + Cim (p1 - p2), and the speed
// rises as a first-order response of time constant J/B.
TEST(HydraulicMotorJload, SteadySpeedAndFlow) {
    TlmHarness h;
    const double Dm = 5e-5, Cim = 1e-12, B = 1.0, J = 0.1, p1 = 100e5, p2 = 10e5, TL = 20.0;
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicMotorJload", "M",
          {{"Dm#Value", Dm}, {"Cim#Value", Cim}, {"Bm#Value", B}, {"Jm#Value", J}});
    h.add("MechanicTorqueTransformer", "L", {{"T#Value", TL}});
    h.connect("S1", "P1", "M", "P1");
    h.connect("M", "P2", "S2", "P1");
    h.connect("M", "Pm1", "L", "P1");
    h.run(2.0, 1e-4, 21);
    const double D = Dm / (2.0 * std::numbers::pi);
    const double w = (D * (p1 - p2) - TL) / B;
    EXPECT_REL_NEAR(h.last("M#Pm1#AngularVelocity"), w, 1e-5); // Hopsan's 1/(2 pi) = 0.159155
    EXPECT_REL_NEAR(h.last("M#P2#Flow"), D * w + Cim * (p1 - p2), 1e-5);
    EXPECT_EQ(h.last("M#P1#Flow"), -h.last("M#P2#Flow"));
    const auto ws = h.series("M#Pm1#AngularVelocity");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k)
        EXPECT_NEAR(ws[k], w * (1.0 - std::exp(-t[k] * B / J)), 1e-3 * w) << t[k];
}
