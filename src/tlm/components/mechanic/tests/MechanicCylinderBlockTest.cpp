#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <string>

using koppla::testing::TlmHarness;

// Five free pistons (zero force sources) on a block driven by a torque source T on P2: the block
// spins up to w2 = -T/B; each piston strokes x_i = s sin(a1 - 2 pi i/5) with s = r tan(angle),
// so its amplitude is s, and the five velocities add up to zero.
TEST(MechanicCylinderBlockWithSwashPlate, KinematicsAndSpeed) {
    TlmHarness h;
    const double T = 2.0, B = 0.1, r = 0.05, angle = 0.3;
    h.add("MechanicCylinderBlockWithSwashPlate", "CB",
          {{"B#Value", B}, {"r#Value", r}, {"angle#Value", angle}, {"J", 0.01}});
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", T}});
    h.connect("CB", "P2", "Drive", "P1");
    for (int i = 0; i < 5; ++i) {
        const std::string name = "F" + std::to_string(i);
        h.add("MechanicForceTransformer", name, {{"F#Value", 0.0}});
        h.connect(name, "P1", "CB", "P1");
    }
    h.run(3.0, 1e-4);
    EXPECT_REL_NEAR(h.last("CB#P2#AngularVelocity"), -T / B, 1e-6);
    EXPECT_REL_NEAR(h.last("CB#movement#Value"), T / B, 1e-6);
    const double s = r * std::tan(angle);
    const auto x0 = h.series("F0#P1#Position");
    const auto [lo, hi] = std::minmax_element(x0.begin() + long(x0.size() / 2), x0.end());
    EXPECT_REL_NEAR(*hi, s, 1e-4);
    EXPECT_REL_NEAR(*lo, -s, 1e-4);
    double vSum = 0.0;
    for (int i = 0; i < 5; ++i) vSum += h.last("F" + std::to_string(i) + "#P1#Velocity");
    EXPECT_NEAR(vSum, 0.0, 1e-12);
}

// Hopsan's block clears its pistons' nodes at the start (getSafeMultiPortNodeDataPtr with a
// default of 0): a start position on the first piston's port does not move the strokes' centre,
// which stays at x = 0 (Hopsan's In-Line Axial Piston Machine starts its first piston at 0.05 m).
TEST(MechanicCylinderBlockWithSwashPlate, StrokesAreCentredOnZeroWhateverTheStartPosition) {
    TlmHarness h;
    const double r = 0.05, angle = 0.3;
    h.add("MechanicCylinderBlockWithSwashPlate", "CB",
          {{"B#Value", 0.1}, {"r#Value", r}, {"angle#Value", angle}, {"J", 0.01}});
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", 2.0}});
    h.connect("CB", "P2", "Drive", "P1");
    for (int i = 0; i < 3; ++i) {
        const std::string name = "F" + std::to_string(i);
        h.add("MechanicForceTransformer", name,
              {{"F#Value", 0.0}, {"P1#Position", i == 0 ? 0.05 : 0.0}});
        h.connect(name, "P1", "CB", "P1");
    }
    h.run(3.0, 1e-4);
    const double s = r * std::tan(angle);
    for (int i = 0; i < 3; ++i) {
        const auto x = h.series("F" + std::to_string(i) + "#P1#Position");
        const auto [lo, hi] = std::minmax_element(x.begin() + long(x.size() / 2), x.end());
        EXPECT_REL_NEAR(*hi, s, 1e-4) << i;
        EXPECT_REL_NEAR(*lo, -s, 1e-4) << i;
    }
}
