// The C-type pistons (symmetric cylinder, spring-loaded piston) against the steady force and flow
// balance of a piston driving a mass, and the symmetric cylinder against HydraulicCylinderC.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <string>

using koppla::testing::TlmHarness;

namespace {
constexpr double kPs = 100e5, kPt = 1e5, kKc = 1e-10, kB = 1000.0, kBp = 1000.0, kF = 2000.0;

// Supply kPs -> orifice Kc -> P1; P2 -> orifice Kc -> tank kPt; P3 -> mass (friction kB) ->
// force kF against it. No leakage.
void pistonCircuit(TlmHarness& h, std::string_view type,
                   std::initializer_list<std::pair<const char*, double>> piston) {
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", kPs}});
    h.add("HydraulicTankC", "T", {{"p", kPt}});
    h.add("HydraulicLaminarOrifice", "O1", {{"Kc#Value", kKc}});
    h.add("HydraulicLaminarOrifice", "O2", {{"Kc#Value", kKc}});
    auto& c = h.add(type, "C", {{"B_p#Value", kBp}, {"c_leak#Value", 0.0}});
    for (const auto& [key, value] : piston) c.setValue(key, value);
    h.add("MechanicTranslationalMass", "M", {{"m", 10.0}, {"B#Value", kB}});
    h.add("MechanicForceTransformer", "F", {{"F#Value", kF}});
    h.connect("S", "P1", "O1", "P1");
    h.connect("O1", "P2", "C", "P1");
    h.connect("C", "P2", "O2", "P1");
    h.connect("O2", "P2", "T", "P1");
    h.connect("C", "P3", "M", "P1");
    h.connect("M", "P2", "F", "P1");
}

// Steady motion: the flows are the swept volumes, q1 = A1 v = Kc (ps - p1), q2 = A2 v =
// Kc (p2 - pt), and the forces balance, A1 p1 - A2 p2 - Fs - F = (B + Bp) v, so
// v = (A1 ps - A2 pt - Fs - F)/((A1^2 + A2^2)/Kc + B + Bp).
double steadySpeed(double A1, double A2, double Fs) {
    return (A1 * kPs - A2 * kPt - Fs - kF) / ((A1 * A1 + A2 * A2) / kKc + kB + kBp);
}
} // namespace

TEST(HydraulicSymmetricCylinderC, SteadySpeedAndChamberPressures) {
    TlmHarness h;
    const double A = 1e-3;
    pistonCircuit(h, "HydraulicSymmetricCylinderC", {{"A#Value", A}});
    h.run(0.5, 1e-5, 11);
    const double v = steadySpeed(A, A, 0.0);
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), v, 1e-6);
    EXPECT_REL_NEAR(h.last("O1#P2#Pressure"), kPs - A * v / kKc, 1e-6);
    EXPECT_REL_NEAR(h.last("O2#P1#Pressure"), kPt + A * v / kKc, 1e-6);
}

// With one area for both chambers the symmetric cylinder is HydraulicCylinderC with
// A_1 = A_2 = A, here through a start, the stroke and an end-stop impact.
TEST(HydraulicSymmetricCylinderC, IsTheCylinderWithEqualAreas) {
    TlmHarness a, b;
    const double A = 2e-3;
    pistonCircuit(a, "HydraulicSymmetricCylinderC",
                  {{"A#Value", A}, {"s_l#Value", 0.2}, {"c_leak#Value", 1e-11}});
    pistonCircuit(
        b, "HydraulicCylinderC",
        {{"A_1#Value", A}, {"A_2#Value", A}, {"s_l#Value", 0.2}, {"c_leak#Value", 1e-11}});
    a.run(1.5, 1e-5, 601);
    b.run(1.5, 1e-5, 601);
    for (const std::string var :
         {"C#P3#Position", "C#P3#Velocity", "O1#P2#Pressure", "O2#P1#Pressure",
          "O1#P2#WaveVariable", "C#P3#WaveVariable", "C#P3#CharImpedance", "C#q_leak#Value"}) {
        const auto sa = a.series(var), sb = b.series(var);
        ASSERT_EQ(sa.size(), sb.size());
        for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_EQ(sa[k], sb[k]) << var << " " << k;
    }
    EXPECT_NEAR(a.last("C#P3#Position"), -0.2, 1e-3); // it reached the end stop
}

// Unequal areas and the spring force F_s opposing chamber 1.
TEST(HydraulicSpringLoadedPistonC, SteadySpeedWithTheSpringForce) {
    TlmHarness h;
    const double A1 = 1e-3, A2 = 0.5e-3, Fs = 3000.0;
    pistonCircuit(h, "HydraulicSpringLoadedPistonC",
                  {{"A_1#Value", A1}, {"A_2#Value", A2}, {"F_s#Value", Fs}});
    h.run(0.5, 1e-5, 11);
    const double v = steadySpeed(A1, A2, Fs);
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), v, 1e-6);
    EXPECT_REL_NEAR(h.last("O1#P2#Pressure"), kPs - A1 * v / kKc, 1e-6);
    EXPECT_REL_NEAR(h.last("O2#P1#Pressure"), kPt + A2 * v / kKc, 1e-6);
}

// Held at rest by the load, the spring-loaded piston balances A1 p1 = A2 p2 + Fs + F with no
// flow: with the supply pressure chosen for that (and the rod's start force F on both sides of the
// mass, so that it starts in balance), the mass stays at rest.
TEST(HydraulicSpringLoadedPistonC, StaticForceBalance) {
    TlmHarness h;
    const double A1 = 1e-3, A2 = 0.5e-3, Fs = 3000.0, p1 = (A2 * kPt + Fs + kF) / A1;
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", p1}});
    h.add("HydraulicTankC", "T", {{"p", kPt}});
    h.add("HydraulicLaminarOrifice", "O1", {{"Kc#Value", kKc}});
    h.add("HydraulicLaminarOrifice", "O2", {{"Kc#Value", kKc}});
    h.add("HydraulicSpringLoadedPistonC", "C",
          {{"A_1#Value", A1},
           {"A_2#Value", A2},
           {"F_s#Value", Fs},
           {"c_leak#Value", 0.0},
           {"P1#Pressure", p1},
           {"P2#Pressure", kPt},
           {"P3#Position", -0.5},
           {"P3#Force", kF}});
    h.add("MechanicTranslationalMass", "M", {{"m", 10.0}, {"B#Value", kB}});
    h.add("MechanicForceTransformer", "F", {{"F#Value", kF}, {"P1#Force", kF}});
    h.connect("S", "P1", "O1", "P1");
    h.connect("O1", "P2", "C", "P1");
    h.connect("C", "P2", "O2", "P1");
    h.connect("O2", "P2", "T", "P1");
    h.connect("C", "P3", "M", "P1");
    h.connect("M", "P2", "F", "P1");
    h.run(0.2, 1e-5, 21);
    const auto v = h.series("M#P2#Velocity");
    for (std::size_t k = 0; k < v.size(); ++k) EXPECT_NEAR(v[k], 0.0, 1e-9) << k;
    EXPECT_REL_NEAR(h.last("C#P3#Position"), -0.5, 1e-9);
}
