#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Constant v with x unconnected: x = x0 + v t (the trapezoid integrates a constant exactly),
// f = c + Zc v = F against a force source (Zc = 0).
TEST(MechanicVelocityTransformer, IntegratesPositionFromVelocity) {
    TlmHarness h;
    h.add("MechanicVelocityTransformer", "V", {{"v#Value", 0.5}, {"x#Value", 0.2}, {"m_e", 3.0}});
    h.add("MechanicForceTransformer", "F", {{"F#Value", 3.0}});
    h.connect("V", "Pm1", "F", "P1");
    h.run(1.0, 1e-3);
    const auto& t = h.time();
    const auto x = h.series("V#Pm1#Position"), v = h.series("V#Pm1#Velocity");
    for (std::size_t i = 0; i < t.size(); i += 50) {
        EXPECT_REL_NEAR(x[i], 0.2 + 0.5 * t[i], 1e-12);
        EXPECT_EQ(v[i], 0.5);
    }
    EXPECT_EQ(h.last("V#Pm1#Force"), 3.0);
    EXPECT_EQ(h.last("V#Pm1#EquivalentMass"), 3.0);
}

// With x connected the position is the input itself (here a step from 0.1 to 0.4 m at 0.5 s).
TEST(MechanicVelocityTransformer, ConnectedPositionIsUsedDirectly) {
    TlmHarness h;
    h.add("SignalStep", "Step", {{"y_0#Value", 0.1}, {"y_A#Value", 0.3}, {"t_step#Value", 0.5}});
    h.add("MechanicVelocityTransformer", "V", {{"v#Value", 2.0}});
    h.add("MechanicForceTransformer", "F");
    h.connect("Step", "out", "V", "x");
    h.connect("V", "Pm1", "F", "P1");
    h.run(1.0, 1e-3);
    const auto& t = h.time();
    const auto x = h.series("V#Pm1#Position");
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < 0.5 - 1e-9) EXPECT_REL_NEAR(x[i], 0.1, 1e-15) << t[i];
        if (t[i] > 0.5 + 1e-9) EXPECT_REL_NEAR(x[i], 0.4, 1e-15) << t[i];
    }
    EXPECT_EQ(h.last("V#Pm1#Velocity"), 2.0);
}
