// The current controller and the averaged PWM converter against their steady power balance and
// the controller's first-order response.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// Between two ideal sources u1 = 48 V and u2 = 12 V the controller draws iref from port 1 with
// the response of a first-order filter, i1 = -iref (1 - exp(-wf t)) (the port current is
// positive out of the component), and delivers the power less the loss resist i1^2 at port 2:
// -u2 i2 = u1 i1 + resist i1^2.
TEST(ElectricIcontroller, FirstOrderCurrentAndPowerBalance) {
    TlmHarness h;
    const double u1 = 48.0, u2 = 12.0, iref = 5.0, R = 0.2, wf = 10.0;
    // The sources' start voltages are the Newton start of the controller's first step.
    h.add("ElectricUsource", "U1", {{"uin#Value", u1}, {"Pel1#Voltage", u1}});
    h.add("ElectricUsource", "U2", {{"uin#Value", u2}, {"Pel1#Voltage", u2}});
    h.add("ElectricIcontroller", "I",
          {{"iref#Value", iref}, {"resist#Value", R}, {"wf#Value", wf}});
    h.connect("U1", "Pel1", "I", "Pel1");
    h.connect("I", "Pel2", "U2", "Pel1");
    h.run(1.0, 1e-4, 101);
    const auto i1 = h.series("I#Pel1#Current"), i2 = h.series("I#Pel2#Current");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k) {
        EXPECT_NEAR(i1[k], -iref * (1.0 - std::exp(-wf * t[k])), 1e-3 * iref) << t[k];
        // The power balance holds to the Newton residual of two iterations.
        EXPECT_NEAR(-u2 * i2[k], u1 * i1[k] + R * i1[k] * i1[k], 1e-3 * u1 * iref) << t[k];
    }
    EXPECT_REL_NEAR(h.last("I#Pel1#Current"), -iref, 1e-4);
    EXPECT_REL_NEAR(h.last("I#Pel2#Current"), iref * (u1 - R * iref) / u2, 1e-4);
    EXPECT_EQ(h.last("I#Pel1#Voltage"), u1);
}

// Fed by 24 V, the converter's port 2 drives a capacitor with a resistor G to ground. At steady
// state u2 = t u10, the current ratio is i1 = -t i2, i2 = G u2, and the loop through the loss
// resistance Req = t resist0 + (1 - t) resist1 gives u10 = 24/(1 + G t^2 Req).
TEST(ElectricPWMdceq, SteadyTransformerWithLoss) {
    TlmHarness h;
    const double U = 24.0, t = 0.4, R0 = 0.5, R1 = 2.0, G = 0.5;
    h.add("ElectricUsource", "U", {{"uin#Value", U}});
    h.add("ElectricPWMdceq", "P",
          {{"tfac#Value", t}, {"resist0#Value", R0}, {"resist1#Value", R1}});
    h.add("ElectricCapacitanceMultiPort", "C", {{"Capacitance", 1e-3}});
    h.add("ElectricResistor", "R", {{"Conduct#Value", G}});
    h.add("ElectricGround", "Gnd");
    h.connect("U", "Pel1", "P", "Pel1");
    h.connect("P", "Pel2", "C", "Pel1");
    h.connect("C", "Pel1", "R", "Pel1");
    h.connect("R", "Pel2", "Gnd", "Pel1");
    h.run(0.2, 1e-5, 11);
    const double Req = t * R0 + (1.0 - t) * R1;
    const double u10 = U / (1.0 + G * t * t * Req);
    EXPECT_REL_NEAR(h.last("P#uel10#Value"), u10, 1e-6);
    EXPECT_REL_NEAR(h.last("P#Pel2#Voltage"), t * u10, 1e-6);
    EXPECT_REL_NEAR(h.last("P#Pel2#Current"), G * t * u10, 1e-6);
    EXPECT_REL_NEAR(h.last("P#Pel1#Current"), -G * t * t * u10, 1e-6);
    EXPECT_REL_NEAR(h.last("R#Pel2#Current"), G * t * u10, 1e-6);
}
