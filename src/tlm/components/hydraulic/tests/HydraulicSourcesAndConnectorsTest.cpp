// The signal-driven sources, the plug, the lossless connectors, the node sensors and the benchmark
// dummies against closed forms and conservation of oil volume.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// A C-type source (c, Zc) through a laminar orifice into a tank: q = Kc (c - p_tank)/(1 + Kc Zc),
// p1 = c - Zc q. The sensors read the orifice's inlet node: p - p_tank, p q, and c + Zc q = p.
TEST(HydraulicCSource, FeedsALaminarOrificeAndTheSensorsReadIt) {
    TlmHarness h;
    const double c = 50e5, Zc = 1e10, Kc = 1e-10, pt = 1e5;
    h.add("HydraulicCSource", "S", {{"in_c#Value", c}, {"in_z#Value", Zc}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", Kc}});
    h.add("HydraulicTankC", "T");
    h.add("HydraulicDifferentialPressureSensor", "D");
    h.add("HydraulicPowerSensor", "W");
    h.add("HydraulicNodeSensor", "N");
    h.connect("S", "P1", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.connect("D", "P1", "O", "P1");
    h.connect("D", "P2", "O", "P2");
    h.connect("W", "P1", "O", "P1");
    h.connect("N", "P1", "O", "P1");
    h.run(0.01, 1e-3);
    const double q = Kc * (c - pt) / (1.0 + Kc * Zc), p1 = c - Zc * q;
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), q, 1e-12);
    EXPECT_REL_NEAR(h.last("O#P1#Pressure"), p1, 1e-12);
    EXPECT_REL_NEAR(h.last("D#out#Value"), p1 - pt, 1e-12);
    EXPECT_REL_NEAR(h.last("W#out#Value"), p1 * -q, 1e-12); // q at P1 is out of the orifice
    EXPECT_REL_NEAR(h.last("N#p#Value"), p1, 1e-12);
    EXPECT_REL_NEAR(h.last("N#q#Value"), -q, 1e-12);
    EXPECT_EQ(h.last("N#c#Value"), c);
    EXPECT_EQ(h.last("N#Zc#Value"), Zc);
}

// A Q-type source pushing q into a closed volume (its other port plugged): the volume's pressure
// rises as dp/dt = Beta_e q/V, and the plug carries no flow.
TEST(HydraulicQSource, FillsAPluggedVolume) {
    TlmHarness h;
    const double q = 1e-4, V = 1e-3, B = 1e9, p0 = 1e5;
    h.add("HydraulicQSource", "S", {{"in_p#Value", 0.0}, {"in_q#Value", q}});
    h.add("HydraulicVolume", "V", {{"V", V}, {"Beta_e", B}});
    h.add("HydraulicPlugQ", "Plug");
    h.connect("S", "P1", "V", "P1");
    h.connect("V", "P2", "Plug", "P1");
    h.run(0.1, 1e-5, 11);
    const auto p = h.series("Plug#P1#Pressure");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k)
        EXPECT_REL_NEAR(p[k], p0 + B * q * t[k] / V, 2e-3) << t[k];
    EXPECT_EQ(h.last("Plug#P1#Flow"), 0.0);
    EXPECT_EQ(h.last("S#P1#Flow"), q);
}

// A plug against a negative wave holds the pressure at zero (Hopsan's clamp).
TEST(HydraulicPlugQ, ClampsAtZeroPressure) {
    TlmHarness h;
    h.add("HydraulicCSource", "S", {{"in_c#Value", -3e5}, {"in_z#Value", 1e9}});
    h.add("HydraulicPlugQ", "Plug");
    h.connect("S", "P1", "Plug", "P1");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("Plug#P1#Pressure"), 0.0);
    EXPECT_EQ(h.last("Plug#P1#Flow"), 0.0);
}

// Two plugged volumes at 100 and 10 bar joined by a lossless connector: no oil is lost, so they
// settle at the volume-weighted mean pressure (V1 p1 + V2 p2)/(V1 + V2).
TEST(HydraulicLosslessConnector, EqualisesTwoVolumes) {
    TlmHarness h;
    const double V1 = 1e-3, V2 = 3e-3, p1 = 100e5, p2 = 10e5;
    h.add("HydraulicVolume", "V1", {{"V", V1}, {"P1#Pressure", p1}, {"P2#Pressure", p1}});
    h.add("HydraulicVolume", "V2", {{"V", V2}, {"P1#Pressure", p2}, {"P2#Pressure", p2}});
    h.add("HydraulicLosslessConnector", "L");
    h.add("HydraulicPlugQ", "Plug1");
    h.add("HydraulicPlugQ", "Plug2");
    h.connect("Plug1", "P1", "V1", "P1");
    h.connect("V1", "P2", "L", "P1");
    h.connect("L", "P2", "V2", "P1");
    h.connect("V2", "P2", "Plug2", "P1");
    h.run(0.05, 1e-5, 11);
    const double p = (V1 * p1 + V2 * p2) / (V1 + V2);
    EXPECT_REL_NEAR(h.last("L#P1#Pressure"), p, 1e-6);
    EXPECT_EQ(h.last("L#P1#Pressure"), h.last("L#P2#Pressure"));
    EXPECT_REL_NEAR(h.last("Plug1#P1#Pressure"), p, 1e-6);
    EXPECT_REL_NEAR(h.last("Plug2#P1#Pressure"), p, 1e-6);
}

// Three plugged volumes joined by a lossless T: the three flows sum to zero in every step, one
// pressure at the junction, and the volumes settle at the volume-weighted mean pressure.
TEST(HydraulicLosslessTConnector, EqualisesThreeVolumes) {
    TlmHarness h;
    const double V[3] = {1e-3, 2e-3, 0.5e-3}, p0[3] = {100e5, 10e5, 40e5};
    h.add("HydraulicLosslessTConnector", "T");
    double num = 0.0, den = 0.0;
    for (int k = 0; k < 3; ++k) {
        const std::string v = "V" + std::to_string(k + 1), plug = "Plug" + std::to_string(k + 1);
        const std::string port = "P" + std::to_string(k + 1);
        h.add("HydraulicVolume", v, {{"V", V[k]}, {"P1#Pressure", p0[k]}, {"P2#Pressure", p0[k]}});
        h.add("HydraulicPlugQ", plug);
        h.connect(plug, "P1", v, "P1");
        h.connect(v, "P2", "T", port);
        num += V[k] * p0[k];
        den += V[k];
    }
    h.run(0.05, 1e-5, 51);
    const auto q1 = h.series("T#P1#Flow"), q2 = h.series("T#P2#Flow"), q3 = h.series("T#P3#Flow");
    for (std::size_t k = 1; k < q1.size(); ++k)
        EXPECT_NEAR(q1[k] + q2[k] + q3[k], 0.0, 1e-15 * (1.0 + std::fabs(q1[k]))) << k;
    for (int k = 1; k <= 3; ++k)
        EXPECT_REL_NEAR(h.last("Plug" + std::to_string(k) + "#P1#Pressure"), num / den, 1e-6);
    EXPECT_EQ(h.last("T#P1#Pressure"), h.last("T#P3#Pressure"));
}

// The benchmark dummies: the C dummy's loop product is 0 after one or more iterations, the Q
// dummy's is 1 with none; each writes only its own TLM variable.
TEST(HydraulicDummyC, LoopProductOnTheNode) {
    TlmHarness h;
    h.add("HydraulicDummyC", "C", {{"in#Value", 5.0}});
    h.add("HydraulicDummyQ", "Q", {{"in#Value", 0.0}});
    h.add("HydraulicDummyQ", "Alone", {{"in#Value", 2.0}}); // P1 may stay unconnected
    h.connect("C", "P1", "Q", "P1");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("C#P1#WaveVariable"), 0.0);
    EXPECT_EQ(h.last("Q#P1#Pressure"), 1.0);
    EXPECT_EQ(h.last("Alone#P1#Pressure"), 0.0);
}
