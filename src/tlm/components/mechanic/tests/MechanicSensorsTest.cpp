#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Sensors are S components: they run before the C and Q components of a step, so at t_k they
// show the node as the velocity source left it at t_{k-1} (x = 0.2 + 0.5 t, v = 0.5, f = 3), and
// at t = 0 the node's start values.
TEST(MechanicSensors, ReadTheNodeOneStepLate) {
    const double dt = 1e-3;
    TlmHarness h;
    h.add("MechanicVelocityTransformer", "V", {{"v#Value", 0.5}, {"x#Value", 0.2}});
    h.add("MechanicForceTransformer", "F",
          {{"F#Value", 3.0}, {"P1#Position", 0.7}, {"P1#Velocity", -0.25}});
    h.add("MechanicPositionSensor", "X");
    h.add("MechanicSpeedSensor", "Vs");
    h.add("MechanicForceSensor", "Fs");
    h.connect("V", "Pm1", "F", "P1");
    h.connect("X", "P1", "V", "Pm1");
    h.connect("Vs", "P1", "V", "Pm1");
    h.connect("Fs", "P1", "V", "Pm1");
    h.run(0.5, dt);
    const auto& t = h.time();
    const auto x = h.series("X#out#Value"), v = h.series("Vs#out#Value"),
               f = h.series("Fs#out#Value");
    EXPECT_EQ(x[0], 0.7);
    EXPECT_EQ(v[0], -0.25);
    EXPECT_EQ(f[0], 0.0); // the source's force start value is disabled: the node default 0
    for (std::size_t i = 1; i < t.size(); ++i) {
        EXPECT_REL_NEAR(x[i], 0.2 + 0.5 * (t[i] - dt), 1e-12) << t[i];
        EXPECT_EQ(v[i], 0.5);
        EXPECT_EQ(f[i], 3.0);
    }
}

// An unconnected sensor reads its own port's start values.
TEST(MechanicSensors, UnconnectedSensorReadsStartValue) {
    TlmHarness h;
    h.add("MechanicPositionSensor", "X", {{"P1#Position", 1.5}});
    h.add("MechanicSpeedSensor", "Vs", {{"P1#Velocity", -2.0}});
    h.add("MechanicForceSensor", "Fs", {{"P1#Force", 40.0}});
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("X#out#Value"), 1.5);
    EXPECT_EQ(h.last("Vs#out#Value"), -2.0);
    EXPECT_EQ(h.last("Fs#out#Value"), 40.0);
}
