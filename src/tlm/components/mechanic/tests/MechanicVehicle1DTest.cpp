#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
void addVehicle(TlmHarness& h, double T1, double T2,
                std::initializer_list<std::pair<const char*, double>> vehicle) {
    h.add("MechanicTorqueTransformer", "A1", {{"T#Value", T1}});
    h.add("MechanicTorqueTransformer", "A2", {{"T#Value", T2}});
    h.add("MechanicVehicle1D", "V", vehicle);
    h.connect("A1", "P1", "V", "Pmr1");
    h.connect("V", "Pmr2", "A2", "P1");
}
} // namespace

// Without drag and rolling resistance: Mc vc' = (T1 + T2)/r, a = (T1 + T2)/(r Mc), which the
// trapezoid integrates exactly per step (vc within one step's increment of a t, depending on the
// start torques); the wheels turn at w = -vc/r and a1 = xc/r.
TEST(MechanicVehicle1D, AcceleratesWithoutResistance) {
    const double T1 = 300.0, T2 = 100.0, r = 0.4, M = 800.0, dt = 1e-3, a = (T1 + T2) / (r * M);
    TlmHarness h;
    addVehicle(h, T1, T2,
               {{"Mc#Value", M}, {"rwheel#Value", r}, {"cfr#Value", 0.0}, {"CdA#Value", 0.0}});
    h.run(2.0, dt);
    const auto& t = h.time();
    const auto vc = h.series("V#vc#Value"), xc = h.series("V#xc#Value");
    const auto w1 = h.series("V#Pmr1#AngularVelocity"), a1 = h.series("V#Pmr1#Angle");
    for (std::size_t k = 2; k < t.size(); k += 101) {
        EXPECT_REL_NEAR(vc[k] - vc[k - 1], a * dt, 1e-9);
        EXPECT_NEAR(vc[k], a * t[k], a * dt);
        EXPECT_REL_NEAR(xc[k], 0.5 * a * t[k] * t[k], 2.0 * dt / t[k]);
        EXPECT_REL_NEAR(w1[k], -vc[k] / r, 1e-12);
        EXPECT_REL_NEAR(a1[k], xc[k] / r, 1e-9);
    }
    EXPECT_REL_NEAR(h.last("V#Pmr2#EquivalentInertia"), M * r * r, 1e-15);
}

// With drag and rolling resistance the vehicle reaches the speed where the wheel force T/r
// balances 9.82 cfr Mc + CdA rho v^2 / 2.
TEST(MechanicVehicle1D, TerminalSpeed) {
    const double T = 500.0, r = 0.5, M = 1000.0, cfr = 0.02, CdA = 0.6, rho = 1.2;
    const double fc = 9.82 * cfr * M, v = std::sqrt(2.0 * (T / r - fc) / (CdA * rho));
    TlmHarness h;
    addVehicle(h, T, 0.0,
               {{"Mc#Value", M},
                {"rwheel#Value", r},
                {"cfr#Value", cfr},
                {"CdA#Value", CdA},
                {"rho#Value", rho}});
    h.run(600.0, 1e-2, 11);
    EXPECT_REL_NEAR(h.last("V#vc#Value"), v, 1e-6);
    EXPECT_REL_NEAR(h.last("V#fd#Value"), T / r - fc, 1e-5);
    EXPECT_REL_NEAR(h.last("V#fr#Value"), fc, 1e-12);
}

// Below the rolling resistance the explicit damper Mc/dt leaves Hopsan's creep: the discrete
// scheme v[k] = v[k-1] + a dt - (v[k-1] + v[k-2])/2 (a = T/(r Mc)) settles at v = a dt.
TEST(MechanicVehicle1D, CreepsBelowRollingResistance) {
    const double T = 50.0, r = 0.5, M = 1000.0, dt = 1e-3;
    TlmHarness h;
    addVehicle(h, T, 0.0, {{"Mc#Value", M}, {"rwheel#Value", r}, {"CdA#Value", 0.0}});
    h.run(1.0, dt, 11);
    EXPECT_REL_NEAR(h.last("V#vc#Value"), T / (r * M) * dt, 1e-9);
    EXPECT_REL_NEAR(h.last("V#fr#Value"), T / r, 1e-9);
}
