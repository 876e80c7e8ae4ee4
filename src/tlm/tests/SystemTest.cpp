// Engine tests: connection rules, step order, start values, logging, a closed-form response.
#include "Tolerance.hpp"

#include "core/Error.hpp"
#include "tlm/Registry.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace koppla;
using namespace koppla::tlm;

namespace {

Component& add(System& s, std::string_view type, std::string_view name) {
    return s.add(defaultRegistry().create(type, name));
}

// Tank(p1) - orifice - volume - orifice - tank(p2)
std::unique_ptr<System> makeDivider(double p1, double p2, double Kc, double V, double betaE) {
    auto sp = std::make_unique<System>();
    System& s = *sp;
    s.setName("divider");
    add(s, "HydraulicTankC", "T1").setValue("p", p1);
    add(s, "HydraulicTankC", "T2").setValue("p", p2);
    add(s, "HydraulicLaminarOrifice", "O1").setValue("Kc#Value", Kc);
    add(s, "HydraulicLaminarOrifice", "O2").setValue("Kc#Value", Kc);
    auto& vol = add(s, "HydraulicVolumeMultiPort", "V");
    vol.setValue("V#Value", V);
    vol.setValue("Beta_e#Value", betaE);
    vol.setValue("alpha#Value", 0.0);
    add(s, "HydraulicPressureSensor", "pV");
    s.connect("T1", "P1", "O1", "P1");
    s.connect("O1", "P2", "V", "P1");
    s.connect("V", "P1", "O2", "P1");
    s.connect("O2", "P2", "T2", "P1");
    s.connect("pV", "P1", "O1", "P2");
    return sp;
}

} // namespace

TEST(System, VolumeBetweenTwoOrificesChargesExponentially) {
    // V/Beta_e dp/dt = Kc (p1 - p) - Kc (p - p2): p -> (p1 + p2)/2 with tau = V / (2 Beta_e Kc).
    const double p1 = 10e5, p2 = 1e5, Kc = 1e-10, V = 1e-3, betaE = 1e9;
    auto sp = makeDivider(p1, p2, Kc, V, betaE);
    const double tau = V / (2.0 * betaE * Kc); // 5 ms
    SimulationSettings set;
    set.stopTime = 5.0 * tau;
    set.timestep = tau / 1000.0;
    set.numSamples = 101;
    Simulation sim(*sp, set);
    sim.simulate();
    const auto* p = sim.findVariable("pV#out#Value");
    ASSERT_NE(p, nullptr);
    const auto series = sim.series(*p);
    const double pInf = 0.5 * (p1 + p2), p0 = 1e5;
    for (std::size_t i = 10; i < series.size(); i += 10) {
        const double t = sim.logTime()[i];
        const double exact = pInf + (p0 - pInf) * std::exp(-t / tau);
        EXPECT_REL_NEAR(series[i], exact, 5e-3) << "t = " << t;
    }
    // Outflow through the second orifice: Kc (p(t) - p2) at the end.
    const auto* q = sim.findVariable("O2#P2#Flow");
    ASSERT_NE(q, nullptr);
    const double pEnd = pInf + (p0 - pInf) * std::exp(-sim.time() / tau);
    EXPECT_REL_NEAR(sim.value(*q), Kc * (pEnd - p2), 2e-3);
}

TEST(System, LogsHopsanSampleTimes) {
    auto sp = makeDivider(10e5, 1e5, 1e-10, 1e-3, 1e9);
    SimulationSettings set;
    set.stopTime = 3.0;
    set.timestep = 1e-4;
    set.numSamples = 2048;
    Simulation sim(*sp, set);
    sim.simulate();
    ASSERT_EQ(sim.loggedSamples(), 2048u);
    EXPECT_DOUBLE_EQ(sim.logTime()[0], 0.0);
    EXPECT_NEAR(sim.logTime()[1], 1.5e-3, 1e-12); // snapped to whole steps like Hopsan
    EXPECT_NEAR(sim.logTime().back(), 3.0, 1e-9);
    EXPECT_EQ(sim.stepsTaken(), 30000u);
}

TEST(System, FewerStepsThanSamplesLogsEveryStep) {
    auto sp = makeDivider(10e5, 1e5, 1e-10, 1e-3, 1e9);
    SimulationSettings set;
    set.stopTime = 1e-3;
    set.timestep = 1e-4;
    set.numSamples = 2048;
    Simulation sim(*sp, set);
    sim.simulate();
    EXPECT_EQ(sim.loggedSamples(), 11u);
}

TEST(System, RerunGivesIdenticalResults) {
    auto sp = makeDivider(10e5, 1e5, 1e-10, 1e-3, 1e9);
    SimulationSettings set;
    set.stopTime = 0.01;
    set.timestep = 1e-5;
    std::vector<double> a, b;
    {
        Simulation sim(*sp, set);
        sim.simulate();
        a = sim.series(*sim.findVariable("pV#out#Value"));
    }
    {
        Simulation sim(*sp, set);
        sim.simulate();
        b = sim.series(*sim.findVariable("pV#out#Value"));
    }
    EXPECT_EQ(a, b);
}

TEST(System, TwoCPortsOnOneNodeIsAnError) {
    System s;
    add(s, "HydraulicTankC", "T1");
    add(s, "HydraulicTankC", "T2");
    s.connect("T1", "P1", "T2", "P1");
    try {
        Simulation sim(s, {});
        FAIL();
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("two C-type ports"), std::string::npos) << m;
        EXPECT_NE(m.find("T1#P1"), std::string::npos) << m;
        EXPECT_NE(m.find("T2#P1"), std::string::npos) << m;
    }
}

TEST(System, TwoQPortsOnOneNodeIsAnError) {
    System s;
    add(s, "HydraulicLaminarOrifice", "A");
    add(s, "HydraulicLaminarOrifice", "B");
    add(s, "HydraulicTankC", "T1");
    add(s, "HydraulicTankC", "T2");
    s.connect("T1", "P1", "A", "P1");
    s.connect("A", "P2", "B", "P1");
    s.connect("B", "P2", "T2", "P1");
    EXPECT_THROW(Simulation(s, {}), Error);
}

TEST(System, UnconnectedPowerPortIsAnError) {
    System s;
    add(s, "HydraulicTankC", "T1");
    try {
        Simulation sim(s, {});
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("T1#P1"), std::string::npos) << e.what();
    }
}

TEST(System, NodeTypeMismatchIsAnError) {
    System s;
    add(s, "HydraulicTankC", "T1");
    add(s, "SignalStep", "S");
    s.connect("T1", "P1", "S", "out");
    EXPECT_THROW(Simulation(s, {}), Error);
}

TEST(System, UnknownPortNamesThePorts) {
    System s;
    add(s, "HydraulicTankC", "T1");
    add(s, "HydraulicTankC", "T2");
    try {
        s.connect("T1", "P9", "T2", "P1");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no port 'P9'"), std::string::npos) << e.what();
    }
}

TEST(System, UnknownParameterIsAnError) {
    System s;
    auto& t = add(s, "HydraulicTankC", "T1");
    EXPECT_THROW(t.setValue("nonsense", 1.0), Error);
    EXPECT_THROW(t.setValue("p", std::nan("")), Error);
    EXPECT_THROW(t.setValue("p", INFINITY), Error);
    EXPECT_FALSE(t.setValue("P1#Pressure", 3.0)); // disabled start value: ignored
    EXPECT_TRUE(t.setValue("P1#Flow", 0.0));
}

TEST(System, UnknownTypeIsAnError) {
    EXPECT_THROW(defaultRegistry().create("NoSuchComponent", "x"), Error);
}

TEST(System, ReadPortOnAMultiportIsAnError) {
    System s;
    add(s, "HydraulicVolumeMultiPort", "V");
    add(s, "HydraulicPressureSensor", "S");
    try {
        s.connect("S", "P1", "V", "P1");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("multiport V#P1"), std::string::npos) << e.what();
    }
}
