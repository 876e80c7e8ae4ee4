#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "tlm/Component.hpp"

#include <cmath>

using koppla::testing::TlmHarness;
using namespace koppla::tlm;

namespace {

// Test fixture: a mechanical C port with a constant force wave F and impedance Z.
class ForceWaveC final : public ComponentOf<ForceWaveC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "TestForceWaveC";
    void initialize() override { step(0.0); }
    void step(double) override {
        _p1.c() = _F;
        _p1.Zc() = _Z;
    }

protected:
    void configure(Configurator& c) override {
        c.powerPort("P1", _p1);
        c.constant("F", "Force wave", "N", 0.0, _F);
        c.constant("Z", "Impedance", "N s/m", 0.0, _Z);
    }

private:
    MechanicNode _p1;
    double _F = 0.0, _Z = 0.0;
};

constexpr double kA1 = 1e-3, kA2 = 5e-4, kMass = 10.0;

// Cylinder between two tanks (Zc = 0) with the force wave at P3.
struct CylinderQ {
    TlmHarness h;
    CylinderQ(double p1, double p2, double F, double Z,
              std::initializer_list<std::pair<const char*, double>> extra = {}) {
        h.add("HydraulicTankC", "T1", {{"p", p1}});
        h.add("HydraulicTankC", "T2", {{"p", p2}});
        auto& cyl = h.add("HydraulicCylinderQ", "Cyl",
                          {{"A_1#Value", kA1}, {"A_2#Value", kA2}, {"m_l", kMass},
                           {"k_l#Value", 0.0}});
        for (const auto& [key, value] : extra) cyl.setValue(key, value);
        auto& load = h.system().add(makeComponent<ForceWaveC>("Load"));
        load.setValue("F", F);
        load.setValue("Z", Z);
        h.connect("T1", "P1", "Cyl", "P1");
        h.connect("T2", "P1", "Cyl", "P2");
        h.connect("Load", "P1", "Cyl", "P3");
    }
};

} // namespace

// m a = p1 A1 - p2 A2 - F. Both transfer functions integrate with the trapezoidal rule and the
// force arrives at the first step: v_k = a dt (k - 1/2), x_k = a dt^2 (k^2 - k + 1/2) / 2.
TEST(HydraulicCylinderQ, PistonAcceleratesUnderPressureDifference) {
    const double p1 = 100e5, p2 = 1e5, F = 1500.0, dt = 1e-4;
    CylinderQ c(p1, p2, F, 0.0, {{"s_l", 1.0}});
    c.h.run(0.02, dt);
    const double a = (p1 * kA1 - p2 * kA2 - F) / kMass;
    const auto x = c.h.series("Cyl#P3#Position"), v = c.h.series("Cyl#P3#Velocity");
    const auto q1 = c.h.series("Cyl#P1#Flow"), q2 = c.h.series("Cyl#P2#Flow");
    for (std::size_t k = 1; k < x.size(); ++k) {
        const double kk = double(k);
        EXPECT_REL_NEAR(v[k], a * dt * (kk - 0.5), 1e-9);
        EXPECT_REL_NEAR(x[k], a * dt * dt * (kk * kk - kk + 0.5) / 2.0, 1e-9);
        EXPECT_REL_NEAR(q1[k], -kA1 * v[k], 1e-12);
        EXPECT_REL_NEAR(q2[k], kA2 * v[k], 1e-12);
    }
    EXPECT_REL_NEAR(c.h.last("Cyl#P1#Pressure"), p1, 1e-12);
    EXPECT_REL_NEAR(c.h.last("Cyl#P3#Force"), F, 1e-12);
}

// Damping B = B_p + B_l + Zx3 (the load impedance enters the per-step denominator):
// v = v_inf (1 - e^(-t B/m)), v_inf = dF/B; the force at P3 is F + Z v.
TEST(HydraulicCylinderQ, ViscousPistonReachesTerminalVelocity) {
    const double p1 = 100e5, p2 = 1e5, F = 2000.0, Z = 500.0, dt = 1e-5;
    CylinderQ c(p1, p2, F, Z, {{"s_l", 2.0}, {"B_p#Value", 300.0}, {"B_l#Value", 200.0}});
    c.h.run(0.08, dt);
    const double B = 1000.0, vInf = (p1 * kA1 - p2 * kA2 - F) / B, tau = kMass / B;
    const auto v = c.h.series("Cyl#P3#Velocity"), f = c.h.series("Cyl#P3#Force");
    const auto& t = c.h.time();
    for (std::size_t k = 10; k < v.size(); k += 400) {
        const double s = t[k] - 0.5 * dt; // the force arrives half a step late (Tustin)
        EXPECT_REL_NEAR_FLOOR(v[k], vInf * (1.0 - std::exp(-s / tau)), 1e-6, vInf);
        EXPECT_REL_NEAR(f[k], F + Z * v[k], 1e-12);
    }
    // x = v_inf (t - tau (1 - e^(-t/tau)))
    const double s = t.back() - 0.5 * dt;
    const double x = vInf * (s - tau * (1.0 - std::exp(-s / tau)));
    EXPECT_REL_NEAR(c.h.last("Cyl#P3#Position"), x, 1e-4);
}

// End stops at 0 and s_l: the piston stops there with v = 0 and no flow.
TEST(HydraulicCylinderQ, EndStopsHoldThePiston) {
    {
        CylinderQ c(100e5, 1e5, 0.0, 0.0, {{"s_l", 0.01}});
        c.h.run(0.05, 1e-4);
        EXPECT_EQ(c.h.last("Cyl#P3#Position"), 0.01);
        EXPECT_EQ(c.h.last("Cyl#P3#Velocity"), 0.0);
        EXPECT_EQ(c.h.last("Cyl#P1#Flow"), 0.0);
        for (double x : c.h.series("Cyl#P3#Position")) EXPECT_LE(x, 0.01);
    }
    {
        CylinderQ c(1e5, 100e5, 0.0, 0.0, {{"s_l", 0.01}});
        c.h.run(0.05, 1e-4);
        for (double x : c.h.series("Cyl#P3#Position")) EXPECT_EQ(x, 0.0);
        for (double v : c.h.series("Cyl#P3#Velocity")) EXPECT_EQ(v, 0.0);
    }
}

// Chamber 1 at -1 bar would have negative pressure: it is held at p = 0 (c = Zc = 0) and the step
// is taken again, so the piston is driven by 0*A1 - p2 A2 - F.
TEST(HydraulicCylinderQ, CavitatingChamberIsHeldAtZeroPressure) {
    const double p2 = 1e5, F = -5000.0, dt = 1e-4;
    CylinderQ c(-1e5, p2, F, 0.0, {{"s_l", 1.0}});
    c.h.run(0.01, dt);
    const double a = (0.0 * kA1 - p2 * kA2 - F) / kMass;
    const auto v = c.h.series("Cyl#P3#Velocity"), p1 = c.h.series("Cyl#P1#Pressure");
    for (std::size_t k = 1; k < v.size(); ++k) {
        EXPECT_REL_NEAR(v[k], a * dt * (double(k) - 0.5), 1e-9);
        EXPECT_EQ(p1[k], 0.0);
    }
}

TEST(HydraulicCylinderQ, RejectsNonPositiveMass) {
    CylinderQ c(1e5, 1e5, 0.0, 0.0, {{"m_l", 0.0}});
    EXPECT_THROW(c.h.run(0.01, 1e-4), koppla::Error);
}

// initialize() resets both filters: a second run is identical.
TEST(HydraulicCylinderQ, SecondRunRepeatsTheFirst) {
    CylinderQ c(100e5, 1e5, 0.0, 0.0, {{"s_l", 0.01}});
    c.h.run(0.02, 1e-4);
    const auto first = c.h.series("Cyl#P3#Position");
    c.h.run(0.02, 1e-4);
    EXPECT_EQ(c.h.series("Cyl#P3#Position"), first);
}
