// The electric elements and sources against circuit theory: Ohm's law, charge balance, the LC
// oscillator, an ideal switch.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

// A source (Zc = 0), the variable resistor and ground: I = G U exactly, G a signal input.
TEST(ElectricVarResistor, OhmsLawWithASignalConductance) {
    TlmHarness h;
    h.add("ElectricUsource", "U", {{"uin#Value", 12.0}});
    h.add("SignalConstant", "G", {{"y#Value", 0.25}});
    h.add("ElectricVarResistor", "R");
    h.add("ElectricGround", "Gnd");
    h.connect("U", "Pel1", "R", "Pel1");
    h.connect("R", "Pel2", "Gnd", "Pel1");
    h.connect("G", "y", "R", "Conduct");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("R#Pel2#Current"), 3.0);
    EXPECT_EQ(h.last("R#Pel1#Current"), -3.0);
    EXPECT_EQ(h.last("R#Pel1#Voltage"), 12.0);
}

// Two current sources on one capacitor (multiport): charge conservation, C dU/dt = i1 + i2, so
// U = U0 + (i1 + i2) t/C from the port's start voltage (12 V by default).
TEST(ElectricIsource, ChargesACapacitorMultiPort) {
    TlmHarness h;
    const double C = 1e-3, i1 = 2.0, i2 = -0.5;
    h.add("ElectricIsource", "I1", {{"iin#Value", i1}});
    h.add("ElectricIsource", "I2", {{"iin#Value", i2}});
    h.add("ElectricCapacitanceMultiPort", "C", {{"Capacitance", C}});
    h.connect("I1", "Pel1", "C", "Pel1");
    h.connect("I2", "Pel1", "C", "Pel1");
    h.run(0.1, 1e-5, 11);
    const auto u1 = h.series("I1#Pel1#Voltage"), u2 = h.series("I2#Pel1#Voltage");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k) {
        const double u = 12.0 + (i1 + i2) * t[k] / C;
        EXPECT_REL_NEAR(u1[k], u, 1e-3) << t[k];
        EXPECT_REL_NEAR(u2[k], u, 1e-3) << t[k];
    }
    EXPECT_EQ(h.last("I1#Pel1#Current"), i1);
}

// A series LC circuit switched onto a source U at t = 0 (capacitor at 0 V): the capacitor
// voltage is U (1 - cos(w t)) and the current U sqrt(C/L) sin(w t), w = 1/sqrt(L C).
TEST(ElectricInductance, LcOscillator) {
    TlmHarness h;
    const double U = 10.0, L = 0.1, C = 1e-3, w = 1.0 / std::sqrt(L * C);
    h.add("ElectricUsource", "U", {{"uin#Value", U}});
    h.add("ElectricInductance", "L", {{"Induct#Value", L}});
    h.add("ElectricCapacitanceMultiPort", "C",
          {{"Capacitance", C}, {"alpha#Value", 0.0}, {"Pel1#Voltage", 0.0}});
    h.connect("U", "Pel1", "L", "Pel1");
    h.connect("L", "Pel2", "C", "Pel1");
    const double period = 2.0 * std::numbers::pi / w;
    h.run(2.0 * period, period / 20000.0, 81);
    const auto u = h.series("L#Pel2#Voltage"), i = h.series("L#Pel2#Current");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k) {
        EXPECT_NEAR(u[k], U * (1.0 - std::cos(w * t[k])), 2e-3 * U) << t[k];
        EXPECT_NEAR(i[k], U * std::sqrt(C / L) * std::sin(w * t[k]), 2e-3 * U * std::sqrt(C / L))
            << t[k];
    }
}

namespace {
// Source U -> switch -> capacitor (start 12 V) -> resistor G -> ground.
void switchCircuit(TlmHarness& h, double state, double U, double C, double G) {
    h.add("ElectricUsource", "U", {{"uin#Value", U}});
    h.add("ElectricSwitch", "S", {{"state#Value", state}});
    h.add("ElectricCapacitanceMultiPort", "C", {{"Capacitance", C}});
    h.add("ElectricResistor", "R", {{"Conduct#Value", G}});
    h.add("ElectricGround", "Gnd");
    h.connect("U", "Pel1", "S", "Pel1");
    h.connect("S", "Pel2", "C", "Pel1");
    h.connect("C", "Pel1", "R", "Pel1");
    h.connect("R", "Pel2", "Gnd", "Pel1");
}
} // namespace

// Closed, the switch ties the capacitor to the source: the resistor carries G U. Open, it
// carries nothing and the capacitor discharges through the resistor: 12 exp(-G t/C).
TEST(ElectricSwitch, ClosedConductsOpenIsolates) {
    const double U = 5.0, C = 1e-3, G = 0.1;
    {
        TlmHarness h;
        switchCircuit(h, 1.0, U, C, G);
        h.run(0.1, 1e-5, 11);
        EXPECT_REL_NEAR(h.last("R#Pel2#Current"), G * U, 1e-6);
        EXPECT_REL_NEAR(h.last("S#Pel2#Voltage"), U, 1e-6);
    }
    {
        TlmHarness h;
        switchCircuit(h, 0.1, U, C, G); // Hopsan's default state: open
        h.run(0.02, 2e-6, 11);
        const auto i = h.series("S#Pel2#Current"), u = h.series("R#Pel1#Voltage");
        const auto& t = h.time();
        for (std::size_t k = 1; k < t.size(); ++k) {
            EXPECT_EQ(i[k], 0.0);
            EXPECT_REL_NEAR(u[k], 12.0 * std::exp(-G * t[k] / C), 2e-3) << t[k];
        }
    }
}
