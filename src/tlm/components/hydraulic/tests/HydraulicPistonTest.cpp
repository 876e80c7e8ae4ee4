// The C-type HydraulicPiston against the steady force and flow balance of a piston driving a
// damped mass between two Q-type pressure sources.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Pressure p1, p2 held on the chambers (Q sources), the rod on a mass with friction B against a
// force F: at steady speed A1 p1 - A2 p2 - F = B v, and the sources deliver the swept volumes,
// A1 v into chamber 1 and A2 v out of chamber 2 (to 1e-6: the wave filter damps the lines).
TEST(HydraulicPiston, SteadySpeedAndSweptVolumes) {
    TlmHarness h;
    const double A1 = 1e-3, A2 = 0.5e-3, p1 = 100e5, p2 = 10e5, F = 2000.0, B = 50000.0;
    h.add("HydraulicPressureSourceQ", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceQ", "S2", {{"p#Value", p2}});
    h.add("HydraulicPiston", "C",
          {{"A1#Value", A1},
           {"A2#Value", A2},
           {"P1#Pressure", p1},
           {"P2#Pressure", p2},
           {"alpha#Value", 0.1}}); // Hopsan's default 0 leaves the chambers' lines ringing
    h.add("MechanicTranslationalMass", "M", {{"m", 10.0}, {"B#Value", B}});
    h.add("MechanicForceTransformer", "F", {{"F#Value", F}});
    h.connect("S1", "P1", "C", "P1");
    h.connect("C", "P2", "S2", "P1");
    h.connect("C", "Pm1", "M", "P1");
    h.connect("M", "P2", "F", "P1");
    h.run(1.0, 1e-5, 11);
    const double v = (A1 * p1 - A2 * p2 - F) / B;
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), v, 1e-6);
    EXPECT_REL_NEAR(h.last("S1#P1#Flow"), A1 * v, 1e-6);
    EXPECT_REL_NEAR(h.last("S2#P1#Flow"), -A2 * v, 1e-6);
    EXPECT_LT(h.last("C#Pm1#Position"), -0.1); // it moved, inside the stroke
    EXPECT_GT(h.last("C#Pm1#Position"), -0.5);
}
