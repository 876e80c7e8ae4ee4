// The electric signal-driven sources and the node sensor.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// A C-type source (c, Zc) through a resistor into ground: I = G c/(1 + G Zc), U1 = c - Zc I;
// the node sensor reads U, I, c, Zc of the resistor's first port.
TEST(ElectricCSource, FeedsAResistorAndTheNodeSensorReadsIt) {
    TlmHarness h;
    const double c = 12.0, Zc = 2.0, G = 0.5;
    h.add("ElectricCSource", "S", {{"in_c#Value", c}, {"in_z#Value", Zc}});
    h.add("ElectricResistor", "R", {{"Conduct#Value", G}});
    h.add("ElectricGround", "Gnd");
    h.add("ElectricNodeSensor", "N");
    h.connect("S", "P1", "R", "Pel1");
    h.connect("R", "Pel2", "Gnd", "Pel1");
    h.connect("N", "P1", "R", "Pel1");
    h.run(0.01, 1e-3);
    const double i = G * c / (1.0 + G * Zc);
    EXPECT_REL_NEAR(h.last("R#Pel2#Current"), i, 1e-15);
    EXPECT_REL_NEAR(h.last("N#u#Value"), c - Zc * i, 1e-15);
    EXPECT_REL_NEAR(h.last("N#i#Value"), -i, 1e-15);
    EXPECT_EQ(h.last("N#c#Value"), c);
    EXPECT_EQ(h.last("N#Zc#Value"), Zc);
}

// A Q-type source writes its voltage and current; a capacitor fed by it charges as C dU/dt = I
// (its own port voltage is the source's signal, which the capacitor does not read).
TEST(ElectricQSource, ChargesACapacitor) {
    TlmHarness h;
    const double I = 0.5, C = 1e-3;
    h.add("ElectricQSource", "S", {{"in_u#Value", 3.0}, {"in_i#Value", I}});
    h.add("ElectricCapacitanceMultiPort", "C", {{"Capacitance", C}, {"Pel1#Voltage", 0.0}});
    h.add("ElectricNodeSensor", "N");
    h.connect("S", "P1", "C", "Pel1");
    h.connect("N", "P1", "S", "P1");
    h.run(0.1, 1e-5, 11);
    EXPECT_EQ(h.last("S#P1#Voltage"), 3.0);
    EXPECT_EQ(h.last("S#P1#Current"), I);
    // The capacitor's wave carries the charge: c + Zc I = I t/C + Zc I at the port.
    EXPECT_REL_NEAR(h.last("N#c#Value") + h.last("N#Zc#Value") * I, I * 0.1 / C, 1e-3);
}
