#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "tlm/components/connectivity/InterfaceComponent.hpp"

#include <cmath>

using koppla::testing::TlmHarness;
namespace tlm = koppla::tlm;

namespace {
tlm::InterfaceComponent& boundary(TlmHarness& h, const char* name) {
    auto* b = dynamic_cast<tlm::InterfaceComponent*>(h.system().find(name));
    EXPECT_NE(b, nullptr) << name;
    return *b;
}
} // namespace

// C type: with (c, Zc) = (T, 0) the interface is a torque source; it spins an inertia with
// damping B up on the first-order curve, J w' + B w = T.
TEST(MechanicRotationalInterfaceC, ActsAsTorqueSource) {
    const double T = 3.0, J = 0.2, B = 2.0, tau = J / B;
    TlmHarness h;
    h.add("MechanicRotationalInterfaceC", "B");
    h.add("MechanicRotationalInertia", "J", {{"J", J}, {"B#Value", B}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("B", "P1", "J", "P1");
    h.connect("J", "P2", "Free", "P1");
    auto& b = boundary(h, "B");
    EXPECT_TRUE(b.isInput(tlm::rot::c));
    EXPECT_TRUE(b.isInput(tlm::rot::Zc));
    EXPECT_TRUE(b.isOutput(tlm::rot::w));
    EXPECT_TRUE(b.isOutput(tlm::rot::T));
    EXPECT_FALSE(b.isOutput(tlm::rot::c));
    b.setExternal(tlm::rot::c, T);
    b.setExternal(tlm::rot::Zc, 0.0);
    h.run(10.0 * tau, tau / 1000.0, 11);
    EXPECT_REL_NEAR(h.last("J#P2#AngularVelocity"), T / B * (1.0 - std::exp(-10.0)), 1e-6);
    EXPECT_REL_NEAR(b.nodeValue(tlm::rot::w), -h.last("J#P2#AngularVelocity"), 1e-15);
    EXPECT_EQ(b.nodeValue(tlm::rot::T), T);
}

// Q type: the outside turns a torsional spring (k) at w against a fixed end; the spring's torque
// grows as k w t (within its one-step delay) and the interface computes T = c + Zc w.
TEST(MechanicRotationalInterfaceQ, TurnsASpring) {
    const double w = 0.5, k = 200.0, dt = 1e-4;
    TlmHarness h;
    h.add("MechanicRotationalInterfaceQ", "B");
    h.add("MechanicTorsionalSpring", "S", {{"k", k}});
    h.add("MechanicAngularVelocityTransformer", "Fixed", {{"omega#Value", 0.0}});
    h.connect("B", "P1", "S", "P1");
    h.connect("S", "P2", "Fixed", "out");
    auto& b = boundary(h, "B");
    EXPECT_TRUE(b.isInput(tlm::rot::w));
    EXPECT_TRUE(b.isOutput(tlm::rot::c));
    EXPECT_TRUE(b.isOutput(tlm::rot::Zc));
    EXPECT_TRUE(b.isOutput(tlm::rot::T));
    b.setExternal(tlm::rot::w, w);
    b.setExternal(tlm::rot::Je, 2.0);
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto T = h.series("B#P1#Torque");
    for (std::size_t i = 100; i < t.size(); i += 100)
        EXPECT_NEAR(std::fabs(T[i]), k * w * t[i], 2.0 * k * w * dt);
    EXPECT_EQ(b.nodeValue(tlm::rot::T), b.nodeValue(tlm::rot::c) + b.nodeValue(tlm::rot::Zc) * w);
    EXPECT_EQ(b.nodeValue(tlm::rot::Je), 2.0);
}

// C type: (c, Zc) = (U0, Zs) is a voltage source with internal resistance Zs; into a resistor
// R = 1/G to ground the voltage divides: U = U0 R / (R + Zs), |I| = U0 / (R + Zs).
TEST(ElectricInterfaceC, SourceWithInternalResistance) {
    const double U0 = 10.0, Zs = 2.0, G = 0.25, R = 1.0 / G;
    TlmHarness h;
    h.add("ElectricInterfaceC", "B");
    h.add("ElectricResistor", "R", {{"Conduct#Value", G}});
    h.add("ElectricGround", "G");
    h.connect("B", "P1", "R", "Pel1");
    h.connect("R", "Pel2", "G", "Pel1");
    auto& b = boundary(h, "B");
    EXPECT_TRUE(b.isInput(tlm::elec::c));
    EXPECT_TRUE(b.isOutput(tlm::elec::U));
    EXPECT_TRUE(b.isOutput(tlm::elec::I));
    b.setExternal(tlm::elec::c, U0);
    b.setExternal(tlm::elec::Zc, Zs);
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(b.nodeValue(tlm::elec::U), U0 * R / (R + Zs), 1e-14);
    EXPECT_REL_NEAR(std::fabs(b.nodeValue(tlm::elec::I)), U0 / (R + Zs), 1e-14);
}

// Q type: the outside supplies U and I and reads the wave of the C component behind the node
// (a voltage source: c = its voltage).
TEST(ElectricInterfaceQ, SuppliesVoltageAndCurrentReadsWave) {
    TlmHarness h;
    h.add("ElectricInterfaceQ", "B");
    h.add("ElectricUsource", "U", {{"uin#Value", 24.0}});
    h.connect("B", "P1", "U", "Pel1");
    auto& b = boundary(h, "B");
    EXPECT_TRUE(b.isInput(tlm::elec::U));
    EXPECT_TRUE(b.isInput(tlm::elec::I));
    EXPECT_TRUE(b.isOutput(tlm::elec::c));
    EXPECT_TRUE(b.isOutput(tlm::elec::Zc));
    b.setExternal(tlm::elec::U, 24.0);
    b.setExternal(tlm::elec::I, 0.5);
    h.run(0.01, 1e-3);
    EXPECT_EQ(b.nodeValue(tlm::elec::c), 24.0);
    EXPECT_EQ(b.nodeValue(tlm::elec::U), 24.0);
    EXPECT_EQ(b.nodeValue(tlm::elec::I), 0.5);
}
