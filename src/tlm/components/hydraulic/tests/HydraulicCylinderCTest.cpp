#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/HydraulicCylinderC.hpp"

#include <cmath>

using koppla::testing::TlmHarness;
using namespace koppla::tlm;

namespace {

// Test fixture: a mechanical Q port with prescribed motion x = x0 + v0 t and equivalent mass me.
class PrescribedPiston final : public ComponentOf<PrescribedPiston, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "TestPrescribedPiston";
    void initialize() override {
        _p1.x() = _x0;
        _p1.v() = _v0;
        _p1.me() = _me;
    }
    void step(double time) override {
        _p1.x() = _x0 + _v0 * (time - _startTime);
        _p1.v() = _v0;
        _p1.f() = _p1.c() + _p1.Zc() * _v0;
        _p1.me() = _me;
    }

protected:
    void configure(Configurator& c) override {
        c.powerPort("P1", _p1);
        c.constant("x0", "Start position", "m", 0.0, _x0);
        c.constant("v0", "Velocity", "m/s", 0.0, _v0);
        c.constant("me", "Equivalent mass", "kg", 1.0, _me);
    }

private:
    MechanicNode _p1;
    double _x0 = 0.0, _v0 = 0.0, _me = 1.0;
};

// Test fixture: a free mass on one mechanical Q port, m dv/dt = -f with f = c + Zc v (implicit
// Euler), writing me = m.
class FreeMass final : public ComponentOf<FreeMass, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "TestFreeMass";
    void initialize() override { _p1.me() = _m; }
    void step(double) override {
        const double dt = _timestep;
        const double v = (_m * _p1.v() / dt - _p1.c()) / (_m / dt + _p1.Zc());
        _p1.x() += dt * v;
        _p1.v() = v;
        _p1.f() = _p1.c() + _p1.Zc() * v;
        _p1.me() = _m;
    }

protected:
    void configure(Configurator& c) override {
        c.powerPort("P1", _p1);
        c.constant("m", "Mass", "kg", 1.0, _m);
    }

private:
    MechanicNode _p1;
    double _m = 1.0;
};

constexpr double kBetaE = 1e9, kAlpha = 0.1;

// Cylinder whose chambers are fed from tanks T1, T2 through laminar orifices O1, O2 (Kc = 0
// closes a chamber); P3 is driven by `mech`.
struct CylinderC {
    TlmHarness h;
    CylinderC(double pT1, double pT2, double Kc1, double Kc2,
              std::initializer_list<std::pair<const char*, double>> cylinder) {
        h.add("HydraulicTankC", "T1", {{"p", pT1}});
        h.add("HydraulicTankC", "T2", {{"p", pT2}});
        h.add("HydraulicLaminarOrifice", "O1", {{"Kc#Value", Kc1}});
        h.add("HydraulicLaminarOrifice", "O2", {{"Kc#Value", Kc2}});
        auto& cyl = h.add("HydraulicCylinderC", "Cyl");
        for (const auto& [key, value] : cylinder) cyl.setValue(key, value);
        h.connect("T1", "P1", "O1", "P1");
        h.connect("T2", "P1", "O2", "P1");
        h.connect("O1", "P2", "Cyl", "P1");
        h.connect("O2", "P2", "Cyl", "P2");
    }
    Component& piston(double x0, double v0, double me) {
        auto& p = h.system().add(makeComponent<PrescribedPiston>("Piston"));
        p.setValue("x0", x0);
        p.setValue("v0", v0);
        p.setValue("me", me);
        h.connect("Piston", "P1", "Cyl", "P3");
        return p;
    }
};

// Chamber impedance: (N + 2)/2 * betaE/V * dt/(1 - alpha) with one external connection.
double chamberZc(double V, double dt) { return 1.5 * kBetaE / V * dt / (1.0 - kAlpha); }

} // namespace

// At rest the chambers take the tank pressures and the force on the piston is p1 A1 - p2 A2.
TEST(HydraulicCylinderC, ForceBalanceAtRest) {
    const double p1 = 100e5, p2 = 20e5, A1 = 1e-3, A2 = 5e-4;
    CylinderC c(p1, p2, 1e-9, 1e-9, {{"A_1#Value", A1}, {"A_2#Value", A2}, {"c_leak#Value", 0.0}});
    c.piston(-0.5, 0.0, 100.0);
    c.h.run(0.1, 1e-4);
    EXPECT_REL_NEAR(c.h.last("O1#P2#Pressure"), p1, 1e-9);
    EXPECT_REL_NEAR(c.h.last("O2#P2#Pressure"), p2, 1e-9);
    EXPECT_REL_NEAR(c.h.last("Piston#P1#Force"), p1 * A1 - p2 * A2, 1e-9);
    EXPECT_EQ(c.h.last("Cyl#q_leak#Value"), 0.0);
}

// Both chambers closed, the piston driven at v: dp/dt = betaE dV/V, so
// p = p0 + betaE ln(V(0)/V(t)) with V1 = V_1 - A1 x and V2 = V_2 + A2 (s_l + x).
TEST(HydraulicCylinderC, ClosedChambersFollowTheVolumeChange) {
    const double p0 = 200e5, A1 = 1e-3, A2 = 5e-4, V01 = 3e-4, V02 = 3e-4, sl = 1.0;
    const double x0 = -0.5, v0 = 0.1, T = 0.1, dt = 1e-5;
    CylinderC c(1e5, 1e5, 0.0, 0.0,
                {{"A_1#Value", A1}, {"A_2#Value", A2}, {"V_1#Value", V01}, {"V_2#Value", V02},
                 {"c_leak#Value", 0.0}, {"P1#Pressure", p0}, {"P2#Pressure", p0},
                 {"P3#Position", x0}, {"P3#Velocity", v0}});
    c.piston(x0, v0, 10.0);
    c.h.run(T, dt);
    const double x = x0 + v0 * T;
    const double dp1 = kBetaE * std::log((V01 - A1 * x0) / (V01 - A1 * x));
    const double dp2 = kBetaE * std::log((V02 + A2 * (sl + x0)) / (V02 + A2 * (sl + x)));
    // (The TLM chamber lags the piston by about a step: 1e-4 of dp here.)
    EXPECT_REL_NEAR(c.h.last("O1#P2#Pressure") - p0, dp1, 5e-4);
    EXPECT_REL_NEAR(c.h.last("O2#P2#Pressure") - p0, dp2, 5e-4);
    // The impedances follow the volumes at the position the piston wrote a step earlier.
    const double xPrev = x - v0 * dt;
    EXPECT_REL_NEAR(c.h.last("O1#P2#CharImpedance"), chamberZc(V01 - A1 * xPrev, dt), 1e-9);
    EXPECT_REL_NEAR(c.h.last("O2#P2#CharImpedance"), chamberZc(V02 + A2 * (sl + xPrev), dt), 1e-9);
}

// A chamber with no dead volume at the end of the stroke keeps the stability minimum
// V_min = betaE dt^2 A^2 / (0.1 me); the other chamber has V_2 + A2 s_l.
TEST(HydraulicCylinderC, ChamberVolumeIsBoundedBelow) {
    const double A1 = 1e-3, A2 = 5e-4, V02 = 2e-4, sl = 0.5, me = 100.0, dt = 1e-4;
    CylinderC c(50e5, 50e5, 1e-10, 1e-10,
                {{"A_1#Value", A1}, {"A_2#Value", A2}, {"V_1#Value", 0.0}, {"V_2#Value", V02},
                 {"s_l#Value", sl}});
    c.piston(0.0, 0.0, me);
    c.h.run(0.01, dt);
    const double V1min = kBetaE * dt * dt * A1 * A1 / (0.1 * me);
    EXPECT_REL_NEAR(c.h.last("O1#P2#CharImpedance"), chamberZc(V1min, dt), 1e-12);
    EXPECT_REL_NEAR(c.h.last("O2#P2#CharImpedance"), chamberZc(V02 + A2 * sl, dt), 1e-12);
}

// Beyond an end (x > 0 or x < -s_l) a stiff spring-damper acts: Z0 = 0.1 me/dt, its force
// F = Z0 (overshoot)/dt enters the force wave through a filter c <- c/2 + F/2 that keeps its
// state between steps, so after k steps outside the wave is F (1 - 2^-k) (F/2 every step in
// Hopsan's memoryless variant); the damper adds Z0/(1 - 1/2) to the impedance. Equal areas and
// pressures cancel the hydraulic part.
TEST(HydraulicCylinderC, EndStopSpringWithPersistentFilter) {
    const double A = 1e-3, sl = 1.0, me = 50.0, dt = 1e-4, Bp = 700.0;
    for (const double x0 : {0.002, -sl - 0.003}) {
        CylinderC c(1e5, 1e5, 0.0, 0.0,
                    {{"A_1#Value", A}, {"A_2#Value", A}, {"s_l#Value", sl}, {"B_p#Value", Bp},
                     {"P3#Position", x0}});
        c.piston(x0, 0.0, me);
        c.h.run(0.002, dt);
        const double Z0 = 0.1 * me / dt;
        const double F = Z0 * (x0 > 0.0 ? x0 : x0 + sl) / dt;
        const auto cx = c.h.series("Piston#P1#WaveVariable");
        for (std::size_t k = 1; k < cx.size(); ++k)
            EXPECT_REL_NEAR(cx[k],
                            HydraulicCylinderC::kEndStopFilterMemory
                                ? F * (1.0 - std::pow(0.5, double(k)))
                                : 0.5 * F,
                            1e-9)
                << "x0 = " << x0 << ", step " << k;
        const double V1 = 3e-4 - A * x0, V2 = 3e-4 + A * (sl + x0);
        EXPECT_REL_NEAR(c.h.last("Piston#P1#CharImpedance"),
                        A * A * (chamberZc(V1, dt) + chamberZc(V2, dt)) + Bp + Z0 / 0.5, 1e-9);
    }
}

// With use_sl off there is no end stop.
TEST(HydraulicCylinderC, EndStopCanBeSwitchedOff) {
    CylinderC c(1e5, 1e5, 0.0, 0.0, {{"use_sl", 0.0}, {"P3#Position", 0.01}});
    c.piston(0.01, 0.0, 50.0);
    c.h.run(0.002, 1e-4);
    for (double cx : c.h.series("Piston#P1#WaveVariable")) EXPECT_EQ(cx, 0.0);
}

// A free mass pushed by chamber 1 against the far end comes to rest where the end-stop spring
// (stiffness k = 0.1 me/dt^2, half that without filter memory) balances the hydraulic force:
// x + s_l = -(p1 A1 - p2 A2)/k.
TEST(HydraulicCylinderC, EndStopHoldsTheMassAgainstPressure) {
    const double p1 = 100e5, p2 = 1e5, A1 = 1e-3, A2 = 5e-4, sl = 1.0, m = 100.0, dt = 1e-4;
    CylinderC c(p1, p2, 1e-8, 1e-8,
                {{"A_1#Value", A1}, {"A_2#Value", A2}, {"s_l#Value", sl}, {"c_leak#Value", 0.0},
                 {"P1#Pressure", p1}, {"P2#Pressure", p2}, {"P3#Position", -0.9}});
    auto& mass = c.h.system().add(makeComponent<FreeMass>("Mass"));
    mass.setValue("m", m);
    c.h.connect("Mass", "P1", "Cyl", "P3");
    c.h.run(0.5, dt);
    const double k = (HydraulicCylinderC::kEndStopFilterMemory ? 0.1 : 0.05) * m / (dt * dt);
    const double penetration = -(p1 * A1 - p2 * A2) / k;
    EXPECT_REL_NEAR(c.h.last("Mass#P1#Position") + sl, penetration, 1e-6);
    EXPECT_NEAR(c.h.last("Mass#P1#Velocity"), 0.0, 1e-6);
}

// Laminar leakage between the chambers in series with the two feed orifices:
// q = (pT1 - pT2) / (1/Kc + 1/c_leak + 1/Kc).
TEST(HydraulicCylinderC, InternalLeakage) {
    const double pT1 = 100e5, pT2 = 10e5, Kc = 1e-10, cLeak = 1e-11;
    CylinderC c(pT1, pT2, Kc, Kc, {{"c_leak#Value", cLeak}});
    c.piston(-0.5, 0.0, 10.0);
    c.h.run(0.3, 1e-4);
    const double q = (pT1 - pT2) / (2.0 / Kc + 1.0 / cLeak);
    EXPECT_REL_NEAR(c.h.last("Cyl#q_leak#Value"), q, 1e-6);
    EXPECT_REL_NEAR(c.h.last("O1#P2#Flow"), q, 1e-6);
    EXPECT_REL_NEAR(c.h.last("O1#P2#Pressure"), pT1 - q / Kc, 1e-6);
}

TEST(HydraulicCylinderC, RejectsBadParameters) {
    CylinderC c(1e5, 1e5, 0.0, 0.0, {{"Beta_e#Value", 0.0}});
    c.piston(-0.5, 0.0, 10.0);
    EXPECT_THROW(c.h.run(0.01, 1e-4), koppla::Error);
}

// initialize() resets every state (chamber waves, end-stop filter): a second run is identical.
TEST(HydraulicCylinderC, SecondRunRepeatsTheFirst) {
    CylinderC c(100e5, 1e5, 1e-8, 1e-8, {{"s_l#Value", 0.2}, {"P3#Position", -0.15}});
    auto& mass = c.h.system().add(makeComponent<FreeMass>("Mass"));
    mass.setValue("m", 20.0);
    c.h.connect("Mass", "P1", "Cyl", "P3");
    c.h.run(0.1, 1e-4);
    const auto first = c.h.series("Cyl#P3#WaveVariable");
    EXPECT_LT(c.h.last("Mass#P1#Position"), -0.2); // it reached the end stop
    c.h.run(0.1, 1e-4);
    EXPECT_EQ(c.h.series("Cyl#P3#WaveVariable"), first);
}
