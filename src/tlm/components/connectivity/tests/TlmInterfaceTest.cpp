#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// Td = dt: the received values are used as they are, c = p2 + Zc q2 (the one-step TLM delay is
// the delay itself); a fixed point on the other side passes f = c.
TEST(HydraulicInterfaceTLM, OneStepDelayUsesTheSamples) {
    const double p2 = 3e6, q2 = 2e-4, Zc = 1e9, dt = 1e-3;
    TlmHarness h;
    h.add("HydraulicInterfaceTLM", "B",
          {{"p2#Value", p2}, {"q2#Value", q2}, {"Zc", Zc}, {"Td", dt}});
    h.add("HydraulicPressureSensor", "S");
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", 0.0}});
    h.connect("B", "P1", "Q", "P1");
    h.connect("S", "P1", "B", "P1");
    h.run(0.01, dt);
    EXPECT_REL_NEAR(h.last("B#P1#WaveVariable"), p2 + Zc * q2, 1e-15);
    EXPECT_EQ(h.last("B#P1#CharImpedance"), Zc);
}

// Td = 3 dt with ramps f2 = a t, v2 = b t: linear and quadratic interpolation are both exact for
// a ramp, so c = a (t - Td) + Zc b (t - Td) every step.
TEST(MechanicInterfaceTLM, InterpolatesDelayedRamps) {
    for (const int method : {0, 1}) {
        const double a = 50.0, b = 0.2, Zc = 30.0, dt = 1e-3, Td = 3e-3;
        TlmHarness h;
        h.add("SignalRamp", "Fr", {{"y_A#Value", a}, {"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
        h.add("SignalRamp", "Vr", {{"y_A#Value", b}, {"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
        h.add("MechanicInterfaceTLM", "B",
              {{"Zc", Zc}, {"Td", Td}, {"interpolation", double(method)}});
        h.add("MechanicFixedPosition", "W");
        h.connect("Fr", "out", "B", "f2");
        h.connect("Vr", "out", "B", "v2");
        h.connect("B", "P1", "W", "Pm1");
        h.run(0.5, dt);
        const auto& t = h.time();
        const auto c = h.series("B#P1#WaveVariable");
        for (std::size_t k = 2; k < t.size(); k += 7) // once the history lies on the ramps
            EXPECT_NEAR(c[k], (a + Zc * b) * (t[k] - Td), 1e-9) << method;
        EXPECT_NEAR(h.last("W#Pm1#Force"), (a + Zc * b) * (t.back() - Td), 1e-9);
    }
}

// The rotational and electric variants: c = effort + Zc flow with Td = dt (the electric one has
// a hydraulic port and takes the voltage on i2, the current on u2, as Hopsan).
TEST(MechanicRotationalInterfaceTLM, WaveFromTorqueAndSpeed) {
    TlmHarness h;
    h.add("MechanicRotationalInterfaceTLM", "B",
          {{"t2#Value", 4.0}, {"w2#Value", 2.0}, {"Zc", 3.0}, {"Td", 1e-3}});
    h.add("MechanicAngularVelocityTransformer", "W");
    h.connect("B", "P1", "W", "out");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("B#P1#WaveVariable"), 4.0 + 3.0 * 2.0);
}

TEST(ElectricInterfaceTLM, WaveFromVoltageAndCurrent) {
    TlmHarness h;
    h.add("ElectricInterfaceTLM", "B",
          {{"i2#Value", 12.0}, {"u2#Value", 0.5}, {"Zc", 4.0}, {"Td", 1e-3}});
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", 0.0}});
    h.connect("B", "P1", "Q", "P1");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("B#P1#WaveVariable"), 12.0 + 4.0 * 0.5);
}
