#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
// A force F on the crank's translational port(s), a torque T on its rotational port (Zc = 0).
void addLink(TlmHarness& h, const char* type, double F, double T,
             std::initializer_list<std::pair<const char*, double>> link) {
    h.add(type, "L", link);
    h.add("MechanicTorqueTransformer", "T", {{"T#Value", T}});
    h.connect("L", "Pmr2", "T", "P1");
    if (std::string_view(type) == "MechanicJLink2") {
        h.add("MechanicForceTransformer", "F0", {{"F#Value", F / 2.0}});
        h.add("MechanicForceTransformer", "F1", {{"F#Value", F / 2.0}});
        h.connect("F0", "P1", "L", "Pm0");
        h.connect("F1", "P1", "L", "Pm1");
    } else {
        h.add("MechanicForceTransformer", "F1", {{"F#Value", F}});
        h.connect("F1", "P1", "L", "Pm1");
    }
}
} // namespace

// At zero angle the crank's lever arm is `link`: F balances T = F link and nothing moves.
TEST(MechanicJLink, ForceTorqueBalanceAtZeroAngle) {
    for (const char* type : {"MechanicJLink", "MechanicJLink2"}) {
        const double F = 40.0, L = 0.25;
        TlmHarness h;
        addLink(h, type, F, F * L, {{"link#Value", L}, {"x0#Value", 0.3}});
        h.run(1.0, 1e-3);
        EXPECT_NEAR(h.last("L#Pmr2#AngularVelocity"), 0.0, 1e-12) << type;
        EXPECT_NEAR(h.last("L#Pmr2#Angle"), 0.0, 1e-12) << type;
        EXPECT_NEAR(h.last("L#Pm1#Position"), 0.3, 1e-12) << type;
        EXPECT_REL_NEAR(h.last("L#Pm1#Force"),
                        std::string_view(type) == "MechanicJLink" ? F : F / 2.0, 1e-12);
    }
}

// Driven by F alone (BL = 0, T = 0) the crank turns up: work-energy F link sin(a) = JL w^2 / 2
// (within one step's work),
// the crank kinematics x = x0 - link sin(a), v = -link cos(a) w, and the equivalent mass
// JL / (link cos a)^2 hold every step.
TEST(MechanicJLink, WorkEnergyAndKinematics) {
    for (const char* type : {"MechanicJLink", "MechanicJLink2"}) {
        const double F = 10.0, L = 0.1, J = 0.5, x0 = -0.1;
        TlmHarness h;
        addLink(h, type, F, 0.0,
                {{"JL#Value", J}, {"BL#Value", 0.0}, {"link#Value", L}, {"x0#Value", x0}});
        h.run(0.8, 1e-4);
        const auto& t = h.time();
        const auto w = h.series("L#Pmr2#AngularVelocity"), a = h.series("L#Pmr2#Angle");
        const auto x = h.series("L#Pm1#Position"), v = h.series("L#Pm1#Velocity");
        const auto me = h.series("L#Pm1#EquivalentMass");
        ASSERT_GT(a.back(), 0.5);
        ASSERT_LT(a.back(), 1.05);
        for (std::size_t k = 500; k < t.size(); k += 500) {
            // The angle and the speed come from different integrators that are offset by a
            // fraction of a step: the balance holds within the work of one step, F L w dt.
            EXPECT_NEAR(0.5 * J * w[k] * w[k], F * L * std::sin(a[k]),
                        F * L * std::fabs(w[k]) * 1e-4)
                << type;
            EXPECT_NEAR(x[k], x0 - L * std::sin(a[k]), 1e-12) << type;
            EXPECT_NEAR(v[k], -L * std::cos(a[k]) * w[k], 1e-12) << type;
            EXPECT_REL_NEAR(me[k], J / (L * L * std::cos(a[k]) * std::cos(a[k])), 1e-12) << type;
        }
        if (std::string_view(type) == "MechanicJLink2") {
            EXPECT_EQ(h.last("L#Pm0#Position"), h.last("L#Pm1#Position"));
            EXPECT_EQ(h.last("L#Pm0#Velocity"), h.last("L#Pm1#Velocity"));
        }
    }
}

// The angle stops at thetamax and stays there.
TEST(MechanicJLink, StopsAtMaxAngle) {
    TlmHarness h;
    addLink(h, "MechanicJLink", 10.0, 0.0,
            {{"JL#Value", 0.1}, {"BL#Value", 0.0}, {"link#Value", 0.1}, {"thetamax#Value", 0.5}});
    h.run(2.0, 1e-4);
    const auto a = h.series("L#Pmr2#Angle");
    for (const double ak : a) EXPECT_LE(ak, 0.5 + 1e-12);
    EXPECT_NEAR(a.back(), 0.5, 1e-9);
    EXPECT_NEAR(h.last("L#Pmr2#AngularVelocity"), 0.0, 1e-6);
}
