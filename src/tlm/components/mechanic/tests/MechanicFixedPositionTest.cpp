#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// A fixed point pushed by a force source: v = 0, f = c = F, the position stays at its start value
// and me = m_e.
TEST(MechanicFixedPosition, HoldsAgainstForce) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F", {{"F#Value", 5.0}, {"P1#Position", 0.3}});
    h.add("MechanicFixedPosition", "Wall", {{"m_e", 2.5}});
    h.connect("F", "P1", "Wall", "Pm1");
    h.run(0.1, 1e-3);
    for (double v : h.series("Wall#Pm1#Velocity")) EXPECT_EQ(v, 0.0);
    for (double x : h.series("Wall#Pm1#Position")) EXPECT_EQ(x, 0.3);
    EXPECT_EQ(h.last("Wall#Pm1#Force"), 5.0);
    EXPECT_EQ(h.last("Wall#Pm1#EquivalentMass"), 2.5);
}
