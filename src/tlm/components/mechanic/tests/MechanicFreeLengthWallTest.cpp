#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

using koppla::testing::TlmHarness;

namespace {

// A force source F (Zc = 0) pushing the wall's port from x0 with start velocity v0.
void addPushedWall(TlmHarness& h, double F, double x0, double v0, double B, double stop) {
    h.add("MechanicForceTransformer", "F",
          {{"F#Value", F}, {"P1#Position", x0}, {"P1#Velocity", v0}});
    h.add("MechanicFreeLengthWall", "Wall", {{"B#Value", B}, {"stop_pos", stop}});
    h.connect("F", "P1", "Wall", "Pm1");
}

} // namespace

// Free travel: B v = -c, so with a consistent start velocity v0 = -F/B the port moves at
// v = -F/B, x = x0 - F t / B, with no force (f = 0). It reaches stop_pos at
// t = (x0 - stop_pos) B / F = 1.5 s and then rests there, carrying f = c = F.
TEST(MechanicFreeLengthWall, FreeTravelThenContact) {
    const double F = 2.0, B = 4.0, x0 = 1.0, stop = 0.25;
    TlmHarness h;
    addPushedWall(h, F, x0, -F / B, B, stop);
    h.run(3.0, 1e-3);
    const double tContact = (x0 - stop) * B / F;
    const auto& t = h.time();
    const auto x = h.series("Wall#Pm1#Position"), v = h.series("Wall#Pm1#Velocity"),
               f = h.series("Wall#Pm1#Force");
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i] < tContact - 1e-6) {
            EXPECT_REL_NEAR(x[i], x0 - F * t[i] / B, 1e-12) << t[i];
            EXPECT_REL_NEAR(v[i], -F / B, 1e-12) << t[i];
            EXPECT_EQ(f[i], 0.0) << t[i];
        } else if (t[i] > tContact + 1e-6) {
            EXPECT_EQ(x[i], stop) << t[i];
            EXPECT_EQ(v[i], 0.0) << t[i];
            EXPECT_EQ(f[i], F) << t[i];
        }
    }
}

// Started at rest, the velocity is a static gain v = -c/B under the bilinear transform; it then
// alternates between -2F/B and 0 (v_k + v_{k-1} = -2F/B), as in Hopsan. The position is the
// trapezoidal integral and is exact.
TEST(MechanicFreeLengthWall, VelocityFromRestAlternatesAroundFreeSpeed) {
    const double F = 2.0, B = 4.0;
    TlmHarness h;
    addPushedWall(h, F, 1.0, 0.0, B, 0.0);
    h.run(0.1, 1e-3);
    const auto v = h.series("Wall#Pm1#Velocity"), x = h.series("Wall#Pm1#Position");
    const auto& t = h.time();
    for (std::size_t i = 1; i < v.size(); ++i) {
        EXPECT_REL_NEAR(0.5 * (v[i] + v[i - 1]), -F / B, 1e-12);
        EXPECT_REL_NEAR(x[i], 1.0 - F * t[i] / B, 1e-12);
    }
    EXPECT_REL_NEAR(v[1], -2.0 * F / B, 1e-12);
}

TEST(MechanicFreeLengthWall, NegativeDampingIsAnError) {
    TlmHarness h;
    addPushedWall(h, 1.0, 1.0, 0.0, -1.0, 0.0);
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}

// B = 0 against a force source (Zc = 0) leaves the free speed -c/(B + Zc) undefined.
TEST(MechanicFreeLengthWall, NoDampingAndNoImpedanceIsAnError) {
    TlmHarness h;
    addPushedWall(h, 1.0, 1.0, 0.0, 0.0, 0.0);
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}
