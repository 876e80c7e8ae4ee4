// Hydraulic42Valve2 and the 4/3 valves with an open neutral position between tanks (Zc = 0, so
// every metering edge is exactly the orifice equation q = Cq f pi d x sqrt(2/rho) sqrt(dp)), at
// a settled spool position: the port flows are the sums of the edges' closed-form flows and
// balance to zero.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kD = 0.01, kXvMax = 0.01;
constexpr double kPP = 100e5, kPT = 1e5, kPA = 60e5, kPB = 40e5;

double orifice(double x, double from, double to, double f = 1.0) {
    return kCq * f * std::numbers::pi * kD * x * std::sqrt(2.0 / kRho) * std::sqrt(from - to);
}

struct Flows {
    double p, t, a, b;
};

// Runs `type` with spool demand `in` and checks that the spool settles at `xv`.
Flows run(const std::string& type, double in, double xv,
          std::initializer_list<std::pair<const char*, double>> values = {}) {
    TlmHarness h;
    auto& v = h.add(type, "V", {{"in#Value", in}});
    for (const auto& [key, value] : values) v.setValue(key, value);
    for (const auto& [port, p] : {std::pair{"PP", kPP}, {"PT", kPT}, {"PA", kPA}, {"PB", kPB}}) {
        const std::string name = std::string("T_") + port;
        h.add("HydraulicTankC", name, {{"p", p}});
        h.connect(name, "P1", "V", port);
    }
    h.run(1.0, 1e-4); // 100 / omega_h: settled to round-off
    EXPECT_REL_NEAR_FLOOR(h.last("V#xv#Value"), xv, 1e-9, 1e-15);
    const Flows q{h.last("V#PP#Flow"), h.last("V#PT#Flow"), h.last("V#PA#Flow"),
                  h.last("V#PB#Flow")};
    EXPECT_NEAR(q.p + q.t + q.a + q.b, 0.0, 1e-15);
    return q;
}

void expectFlows(const Flows& q, double qpa, double qpb, double qat, double qbt, double qpt) {
    EXPECT_REL_NEAR(q.p, -qpa - qpb - qpt, 1e-9);
    EXPECT_REL_NEAR(q.a, qpa - qat, 1e-9);
    EXPECT_REL_NEAR(q.b, qpb - qbt, 1e-9);
    EXPECT_REL_NEAR(q.t, qat + qbt + qpt, 1e-9);
}

} // namespace

// P-A and B-T open by xv, P-B and A-T by x_vmax - xv.
TEST(Hydraulic42Valve2, EdgesCrossOverWithTheSpool) {
    for (const double in : {0.0, 0.003, 0.02}) {
        const double xv = std::min(in, kXvMax), rest = kXvMax - xv;
        const Flows q =
            run("Hydraulic42Valve2", in, xv, {{"f_pb#Value", 0.5}, {"f_bt#Value", 0.8}});
        expectFlows(q, orifice(xv, kPP, kPA), orifice(rest, kPP, kPB, 0.5), orifice(rest, kPA, kPT),
                    orifice(xv, kPB, kPT, 0.8), 0.0);
    }
    // A negative demand is held at 0 (fully crossed over).
    expectFlows(run("Hydraulic42Valve2", -0.004, 0.0), 0.0, orifice(kXvMax, kPP, kPB),
                orifice(kXvMax, kPA, kPT), 0.0, 0.0);
}

// At the centre the neutral opening P-T is f_c pi d x_vmax wide (plus the 1 um underlaps of the
// four edges); past p_c x_vmax it is closed and the valve is a plain 4/3 valve.
TEST(Hydraulic43ValveNeutralSupplyToTank, NeutralConnectsSupplyToTank) {
    const double u = 1e-6; // default underlap (overlap -1e-6)
    const Flows centre = run("Hydraulic43ValveNeutralSupplyToTank", 0.0, 0.0);
    expectFlows(centre, orifice(u, kPP, kPA), orifice(u, kPP, kPB), orifice(u, kPA, kPT),
                orifice(u, kPB, kPT), orifice(kXvMax, kPP, kPT, 0.1));
    // Half way into the neutral band: x_vmax - |xv|/p_c.
    const double near = 0.0001;
    const Flows band = run("Hydraulic43ValveNeutralSupplyToTank", near, near);
    expectFlows(band, orifice(near + u, kPP, kPA), 0.0, 0.0, orifice(near + u, kPB, kPT),
                orifice(kXvMax - near / 0.02, kPP, kPT, 0.1));
    const double xv = -0.004;
    const Flows shifted = run("Hydraulic43ValveNeutralSupplyToTank", xv, xv);
    expectFlows(shifted, 0.0, orifice(-xv + u, kPP, kPB), orifice(-xv + u, kPA, kPT), 0.0, 0.0);
}

// At the centre A and B both drain to T through the neutral opening; P is blocked (up to the
// underlaps). delta_h = 10 by default: the centre needs no settling, the shifted case sets 1.
TEST(Hydraulic43ValveNeutralToTank, NeutralConnectsLoadPortsToTank) {
    const double u = 1e-6, kc = orifice(kXvMax, 1.0, 0.0, 0.1); // per sqrt(Pa)
    const Flows centre = run("Hydraulic43ValveNeutralToTank", 0.0, 0.0);
    const double at = orifice(u, kPA, kPT) + kc * std::sqrt(kPA - kPT);
    const double bt = orifice(u, kPB, kPT) + kc * std::sqrt(kPB - kPT);
    expectFlows(centre, orifice(u, kPP, kPA), orifice(u, kPP, kPB), at, bt, 0.0);
    const double xv = 0.006;
    const Flows shifted = run("Hydraulic43ValveNeutralToTank", xv, xv, {{"delta_h", 1.0}});
    expectFlows(shifted, orifice(xv + u, kPP, kPA), 0.0, 0.0, orifice(xv + u, kPB, kPT), 0.0);
}
