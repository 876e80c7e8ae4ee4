#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>

using koppla::testing::TlmHarness;

// Two damped mass-spring branches end on one multiport fixed point: each connection keeps v = 0
// and in steady state carries its own branch's force (static balance per connection).
TEST(MechanicFixedPositionMultiPort, EachConnectionCarriesItsForce) {
    TlmHarness h;
    for (const auto& [name, F] : {std::pair{"a", 30.0}, std::pair{"b", -12.0}}) {
        const std::string n(name);
        h.add("MechanicForceTransformer", "F" + n, {{"F#Value", F}});
        h.add("MechanicTranslationalMass", "M" + n, {{"m", 1.0}, {"B#Value", 50.0}});
        h.add("MechanicTranslationalSpring", "S" + n, {{"k#Value", 1e4}});
        h.connect("F" + n, "P1", "M" + n, "P1");
        h.connect("M" + n, "P2", "S" + n, "P1");
    }
    h.add("MechanicFixedPositionMultiPort", "Wall", {{"m_e", 3.0}});
    h.connect("Sa", "P2", "Wall", "Pm1");
    h.connect("Sb", "P2", "Wall", "Pm1");
    h.run(2.0, 1e-4, 11);
    // Within the lossless springs' undamped odd-even wave mode (2.5e-5 here).
    EXPECT_REL_NEAR(h.last("Sa#P2#Force"), 30.0, 1e-4);
    EXPECT_REL_NEAR(h.last("Sb#P2#Force"), -12.0, 1e-4);
    EXPECT_EQ(h.last("Sa#P2#Velocity"), 0.0);
    EXPECT_EQ(h.last("Sb#P2#EquivalentMass"), 3.0);
}

// A C-source (c, Zc) pushing a free mass without friction: the impedance acts as a damper,
// m v' + Zc v = c, so v -> c / Zc and the force it transmits f1 = c - Zc v -> 0.
TEST(MechanicTranslationalCSource, ImpedanceDampsTheMass) {
    const double c = 20.0, Zc = 40.0, m = 2.0;
    TlmHarness h;
    h.add("MechanicTranslationalCSource", "Src", {{"in_c#Value", c}, {"in_z#Value", Zc}});
    h.add("MechanicTranslationalMass", "M", {{"m", m}, {"B#Value", 0.0}});
    h.add("MechanicForceTransformer", "Free", {{"F#Value", 0.0}});
    h.connect("Src", "P1", "M", "P1");
    h.connect("M", "P2", "Free", "P1");
    h.run(2.0, 1e-4, 11); // 40 time constants m / Zc
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), c / Zc, 1e-9);
    EXPECT_NEAR(h.last("M#P1#Force"), 0.0, 1e-8);
    EXPECT_EQ(h.last("M#P1#CharImpedance"), Zc);
}

// A Q-source moving at v0 compresses a TLM spring against a wall: the wall force grows as
// k v0 t (within the spring's one-step delay); the source's node holds the given values.
TEST(MechanicTranslationalQSource, DrivesASpring) {
    const double v0 = 0.2, k = 5e3, dt = 1e-4;
    TlmHarness h;
    h.add("MechanicTranslationalQSource", "Src",
          {{"in_v#Value", v0}, {"in_f#Value", 7.0}, {"in_x#Value", 0.5}, {"in_em#Value", 2.0}});
    h.add("MechanicTranslationalSpring", "S", {{"k#Value", k}});
    h.add("MechanicFixedPosition", "Wall");
    h.connect("Src", "P1", "S", "P1");
    h.connect("S", "P2", "Wall", "Pm1");
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto f = h.series("Wall#Pm1#Force");
    for (std::size_t i = 100; i < t.size(); i += 100)
        EXPECT_NEAR(std::fabs(f[i]), k * v0 * t[i], 2.0 * k * v0 * dt);
    EXPECT_EQ(h.last("S#P1#Force"), 7.0);
    EXPECT_EQ(h.last("S#P1#Position"), 0.5);
    EXPECT_EQ(h.last("S#P1#EquivalentMass"), 2.0);
}

// The node sensor reports every variable of the node it reads; sensors run before the power
// components, so sample k shows the node of sample k - 1.
TEST(MechanicNodeSensor, ReadsAllNodeVariables) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", 3.0}});
    h.add("MechanicTranslationalMass", "M", {{"m", 2.0}});
    h.add("MechanicTranslationalSpring", "S", {{"k#Value", 1e3}});
    h.add("MechanicFixedPosition", "Wall");
    h.add("MechanicNodeSensor", "N");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "S", "P1");
    h.connect("S", "P2", "Wall", "Pm1");
    h.connect("N", "P1", "M", "P2");
    h.run(0.5, 1e-3);
    const char* vars[][2] = {{"out_f", "Force"},         {"out_v", "Velocity"},
                             {"out_x", "Position"},      {"out_c", "WaveVariable"},
                             {"out_z", "CharImpedance"}, {"out_em", "EquivalentMass"}};
    for (const auto& [out, var] : vars) {
        const auto s = h.series(std::string("N#") + out + "#Value");
        const auto n = h.series(std::string("M#P2#") + var);
        for (std::size_t k = 1; k < s.size(); k += 7) EXPECT_EQ(s[k], n[k - 1]) << out;
    }
}

// A mass on a rope (spring with slack) to a wall. Pushed towards the wall the rope goes slack
// and the mass moves freely, v2 = -F t / m; pulled away the rope is taut and the mass
// oscillates between 0 and 2F/k (the lossless spring), with the period 2 pi sqrt(m/k).
TEST(MechanicTranslationalSpringWithSlack, SlackAndTaut) {
    for (const double F : {5.0, -50.0}) {
        const double m = 1.0, k = 1e4, dt = 1e-5;
        TlmHarness h;
        h.add("MechanicFixedPosition", "Wall");
        h.add("MechanicTranslationalSpringWithSlack", "Rope", {{"k#Value", k}});
        h.add("MechanicTranslationalMass", "M", {{"m", m}, {"B#Value", 0.0}});
        h.add("MechanicForceTransformer", "F", {{"F#Value", F}});
        h.connect("Wall", "Pm1", "Rope", "P1");
        h.connect("Rope", "P2", "M", "P1");
        h.connect("M", "P2", "F", "P1");
        const double period = 2.0 * 3.141592653589793 * std::sqrt(m / k);
        h.run(period, dt);
        const auto& t = h.time();
        const auto v = h.series("M#P2#Velocity"), x = h.series("M#P2#Position");
        if (F > 0.0) {
            for (std::size_t i = 10; i < t.size(); i += 10)
                EXPECT_NEAR(v[i], -F * t[i] / m, 3.0 * F * dt / m);
            EXPECT_EQ(h.last("Rope#P2#Force"), 0.0);
        } else {
            double peak = 0.0;
            for (const double xi : x) peak = std::max(peak, xi);
            EXPECT_REL_NEAR(peak, 2.0 * -F / k, 2e-2);
            EXPECT_NEAR(x.back(), 0.0, 2e-2 * -F / k);
        }
    }
}

// MechanicSpring with a free length x0 between a wall and a damped mass pulled by F: at rest the
// spring carries F and obeys Hooke's law with its free length, f = Ks (x1 + x2 - x0).
TEST(MechanicSpring, StaticDeflectionWithFreeLength) {
    const double F = 40.0, Ks = 2e3, x0 = 0.05;
    TlmHarness h;
    h.add("MechanicFixedPosition", "Wall");
    h.add("MechanicSpring", "S", {{"Ks#Value", Ks}, {"x0#Value", x0}});
    h.add("MechanicTranslationalMass", "M", {{"m", 1.0}, {"B#Value", 100.0}});
    h.add("MechanicForceTransformer", "F", {{"F#Value", F}});
    h.connect("Wall", "Pm1", "S", "Pm1");
    h.connect("S", "Pm2", "M", "P1");
    h.connect("M", "P2", "F", "P1");
    h.run(5.0, 1e-4, 11);
    const double f1 = h.last("S#Pm1#Force"), f2 = h.last("S#Pm2#Force");
    const double x1 = h.last("S#Pm1#Position"), x2 = h.last("S#Pm2#Position");
    EXPECT_REL_NEAR(std::fabs(f2), F, 1e-6);
    EXPECT_REL_NEAR(f1, f2, 1e-6);
    EXPECT_REL_NEAR(f2, Ks * (x1 + x2 - x0), 1e-6);
}

// The swash plate turning at w strokes three pistons (force sources): x_i = s sin(a - 2 pi i/3)
// about the start position, s = r tan(angle), with a = w (t - dt/2) (the trapezoid starts from
// the input 0, as Hopsan's), and the torque balances the pistons' power, torque w = sum f_i v_i.
TEST(MechanicSwashPlate, StrokesPistonsAndBalancesPower) {
    const double r = 0.05, angle = 0.3, w = 20.0, dt = 1e-4, s = r * std::tan(angle);
    const double F[3] = {100.0, 250.0, -40.0};
    TlmHarness h;
    h.add("MechanicSwashPlate", "SP",
          {{"r#Value", r}, {"angle#Value", angle}, {"movement#Value", w}});
    for (int i = 0; i < 3; ++i) {
        const std::string n = "F" + std::to_string(i);
        h.add("MechanicForceTransformer", n, {{"F#Value", F[i]}});
        h.connect("SP", "P1", n, "P1");
    }
    h.run(0.5, dt);
    const auto& t = h.time();
    const auto torque = h.series("SP#torque#Value");
    std::vector<std::vector<double>> x, v;
    for (int i = 0; i < 3; ++i) {
        x.push_back(h.series("F" + std::to_string(i) + "#P1#Position"));
        v.push_back(h.series("F" + std::to_string(i) + "#P1#Velocity"));
    }
    for (std::size_t k = 1; k < t.size(); k += 97) {
        double power = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double phi = w * (t[k] - dt / 2.0) - 2.0 * 3.141592653589793 * i / 3.0;
            EXPECT_NEAR(x[i][k], s * std::sin(phi), 1e-9);
            EXPECT_NEAR(v[i][k], s * w * std::cos(phi), 1e-8);
            power += F[i] * v[i][k];
        }
        EXPECT_NEAR(torque[k] * w, power, 1e-9 * std::fabs(F[1]) * s * w);
    }
}
