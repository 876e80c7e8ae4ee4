#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// The source sets c = F with Zc = 0, so a fixed point sees f = F in the same step, also when F
// comes from a signal (a step from 1 N to 3 N at 0.5 s).
TEST(MechanicForceTransformer, ImposesForceOnFixedPoint) {
    TlmHarness h;
    h.add("SignalStep", "Step", {{"y_0#Value", 1.0}, {"y_A#Value", 2.0}, {"t_step#Value", 0.5}});
    auto& source = h.add("MechanicForceTransformer", "F");
    h.add("MechanicFixedPosition", "Wall");
    h.connect("Step", "out", "F", "F");
    h.connect("F", "P1", "Wall", "Pm1");
    // Force and impedance are the component's own: a model file cannot set them.
    EXPECT_FALSE(source.setValue("P1#Force", 7.0));
    EXPECT_FALSE(source.setValue("P1#CharImpedance", 7.0));
    h.run(1.0, 1e-3);
    const auto& t = h.time();
    const auto f = h.series("Wall#Pm1#Force"), Zc = h.series("F#P1#CharImpedance");
    EXPECT_EQ(f[0], 1.0); // set by initialize()
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] < 0.5 - 1e-9) EXPECT_EQ(f[i], 1.0) << t[i];
        if (t[i] > 0.5 + 1e-9) EXPECT_EQ(f[i], 3.0) << t[i];
        EXPECT_EQ(Zc[i], 0.0);
    }
}
