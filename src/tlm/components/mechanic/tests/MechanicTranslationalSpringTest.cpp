#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {

// One end of the spring driven at constant velocity v into the spring, the other end fixed.
void addDrivenSpring(TlmHarness& h, double k, double v, double alpha) {
    h.add("MechanicVelocityTransformer", "Drive", {{"v#Value", v}});
    h.add("MechanicTranslationalSpring", "S", {{"k#Value", k}, {"alpha", alpha}});
    h.add("MechanicFixedPosition", "Wall");
    h.connect("Drive", "Pm1", "S", "P1");
    h.connect("S", "P2", "Wall", "Pm1");
}

} // namespace

// Hooke's law through the TLM delay: compressed at rate v, the spring force is k v t. Waves need
// one step to cross, so each end lags or leads the exact ramp by at most one step: |f - k v t| <=
// k v dt. Zc = k dt (alpha = 0).
TEST(MechanicTranslationalSpring, ForceFollowsCompression) {
    const double k = 5e4, v = 0.1, dt = 1e-4;
    TlmHarness h;
    addDrivenSpring(h, k, v, 0.0);
    h.run(0.1, dt);
    const auto& t = h.time();
    const auto fWall = h.series("Wall#Pm1#Force"), fDrive = h.series("Drive#Pm1#Force");
    for (std::size_t i = 1; i < t.size(); ++i) {
        EXPECT_NEAR(fWall[i], k * v * t[i], 1.0001 * k * v * dt) << "t = " << t[i];
        EXPECT_NEAR(fDrive[i], k * v * t[i], 1.0001 * k * v * dt) << "t = " << t[i];
    }
    EXPECT_REL_NEAR(h.last("S#P1#CharImpedance"), k * dt, 1e-15);
    EXPECT_REL_NEAR(h.last("S#P2#CharImpedance"), k * dt, 1e-15);
}

// The filter coefficient raises the impedance to Zc = k dt / (1 - alpha); the slowly growing
// force still approaches k v t (the filter only adds a lag of a few steps).
TEST(MechanicTranslationalSpring, AlphaRaisesImpedance) {
    const double k = 5e4, v = 0.1, dt = 1e-4, alpha = 0.5;
    TlmHarness h;
    addDrivenSpring(h, k, v, alpha);
    h.run(0.1, dt);
    EXPECT_REL_NEAR(h.last("S#P1#CharImpedance"), k * dt / (1.0 - alpha), 1e-15);
    EXPECT_REL_NEAR(h.last("Wall#Pm1#Force"), k * v * 0.1, 1e-2);
}

TEST(MechanicTranslationalSpring, AlphaOfOneIsAnError) {
    TlmHarness h;
    addDrivenSpring(h, 1e3, 0.1, 1.0);
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}
