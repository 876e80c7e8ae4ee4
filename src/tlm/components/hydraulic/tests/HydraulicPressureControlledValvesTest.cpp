// Hopsan's pressure controlled 2/2 and 4/2 valves between tanks (Zc = 0, so every metering edge
// is exactly the orifice equation q = Cq f pi d x sqrt(2/rho) sqrt(dp)): the settled spool
// position is the pilot pressure's fraction of [Fs_min, Fs_max] times x_vmax, its step response
// the critically damped 2nd-order one (delta_h = 1), and the port flows balance.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kD = 0.01, kXvMax = 0.01, kFsMin = 1e5, kFsMax = 1e6;
constexpr double kPP = 100e5, kPT = 1e5, kPA = 60e5, kPB = 40e5;

double settledSpool(double pc) {
    return std::clamp((pc - kFsMin) / (kFsMax - kFsMin), 0.0, 1.0) * kXvMax;
}
// Orifice flow from pressure `from` to `to` through the opening x with fraction f.
double orifice(double x, double from, double to, double f = 1.0) {
    return kCq * f * std::numbers::pi * kD * x * std::sqrt(2.0 / kRho) * std::sqrt(from - to);
}

struct Bench {
    TlmHarness h;
    Bench(const std::string& type, double pc, bool fourWay,
          std::initializer_list<std::pair<const char*, double>> values = {}) {
        auto& v = h.add(type, "V");
        for (const auto& [key, value] : values) v.setValue(key, value);
        auto tank = [&](const char* port, double p) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        };
        tank("PP", kPP);
        tank("PA", kPA);
        tank("PC", pc);
        if (fourWay) {
            tank("PT", kPT);
            tank("PB", kPB);
        }
    }
    double q(const char* port) const { return h.last(std::string("V#") + port + "#Flow"); }
};

// 1 s is 100 / omega_h: the spool has settled to round-off.
constexpr double kSettle = 1.0, kDt = 1e-4;

} // namespace

TEST(HydraulicPressureControlled22Valve, OpensWithThePilotPressure) {
    for (const double pc : {0.5e5, 4e5, 7e5, 20e5}) {
        Bench b("HydraulicPressureControlled22Valve", pc, false);
        b.h.run(kSettle, kDt);
        const double xv = settledSpool(pc);
        EXPECT_REL_NEAR_FLOOR(b.h.last("V#x_v#Value"), xv, 1e-9, 1e-15) << pc;
        EXPECT_REL_NEAR_FLOOR(b.q("PA"), orifice(xv, kPP, kPA), 1e-9, 1e-15) << pc;
        EXPECT_EQ(b.q("PP"), -b.q("PA"));
        EXPECT_EQ(b.q("PC"), 0.0);
        EXPECT_EQ(b.h.last("V#PC#Pressure"), pc);
    }
}

TEST(HydraulicPressureControlled22Valve2, ClosesWithThePilotPressure) {
    for (const double pc : {0.5e5, 4e5, 20e5}) {
        Bench b("HydraulicPressureControlled22Valve2", pc, false);
        b.h.run(kSettle, kDt);
        const double open = kXvMax - settledSpool(pc);
        // (shut, the spool's round-off at x_vmax leaves a flow of order 1e-14)
        EXPECT_REL_NEAR_FLOOR(b.q("PA"), orifice(open, kPP, kPA), 1e-9, 1e-3) << pc;
        EXPECT_EQ(b.q("PP"), -b.q("PA"));
    }
}

// delta_h = 1: xv(t) = xs (1 - (1 + w t) e^(-w t)), the Tustin filter seeing the step half a
// step late.
TEST(HydraulicPressureControlled22Valve, SpoolStepResponseIsCriticallyDamped) {
    const double pc = 5.5e5, w = 300.0, dt = 1e-5;
    Bench b("HydraulicPressureControlled22Valve", pc, false, {{"omega_h", w}});
    b.h.run(0.05, dt);
    const double xs = settledSpool(pc);
    const auto x = b.h.series("V#x_v#Value");
    const auto& t = b.h.time();
    for (std::size_t k = 10; k < x.size(); k += 97) {
        const double s = t[k] - 0.5 * dt;
        const double expected = xs * (1.0 - (1.0 + w * s) * std::exp(-w * s));
        EXPECT_REL_NEAR_FLOOR(x[k], expected, 1e-4, xs) << t[k];
    }
}

TEST(HydraulicPressureControlled42Valve, OpensPAandBT) {
    const double pc = 6e5, fpa = 0.7, fbt = 0.4;
    Bench b("HydraulicPressureControlled42Valve", pc, true,
            {{"f_pa#Value", fpa}, {"f_bt#Value", fbt}});
    b.h.run(kSettle, kDt);
    const double xv = settledSpool(pc);
    EXPECT_REL_NEAR(b.q("PA"), orifice(xv, kPP, kPA, fpa), 1e-9);
    EXPECT_REL_NEAR(b.q("PT"), orifice(xv, kPB, kPT, fbt), 1e-9);
    EXPECT_EQ(b.q("PP"), -b.q("PA"));
    EXPECT_EQ(b.q("PB"), -b.q("PT"));
}

TEST(HydraulicPressureControlled42Valve2, OpenInNeutral) {
    Bench b("HydraulicPressureControlled42Valve2", 0.0, true);
    b.h.run(kSettle, kDt);
    EXPECT_REL_NEAR(b.q("PA"), orifice(kXvMax, kPP, kPA), 1e-9);
    EXPECT_REL_NEAR(b.q("PT"), orifice(kXvMax, kPB, kPT), 1e-9);
    Bench shut("HydraulicPressureControlled42Valve2", 50e5, true);
    shut.h.run(kSettle, kDt);
    EXPECT_NEAR(shut.q("PA"), 0.0, 1e-12);
    EXPECT_NEAR(shut.q("PT"), 0.0, 1e-12);
}

// Half way all four edges are open: P-A and B-T by x_vmax - xv, P-B and A-T by xv; the port
// flows sum to zero.
TEST(HydraulicPressureControlled42Valve3, CrossesOverWithThePilotPressure) {
    const double pc = 3.7e5;
    Bench b("HydraulicPressureControlled42Valve3", pc, true,
            {{"f_pb#Value", 0.5}, {"f_at#Value", 0.8}});
    b.h.run(kSettle, kDt);
    const double xv = settledSpool(pc), rest = kXvMax - xv;
    const double qpa = orifice(rest, kPP, kPA), qpb = orifice(xv, kPP, kPB, 0.5);
    const double qat = orifice(xv, kPA, kPT, 0.8), qbt = orifice(rest, kPB, kPT);
    EXPECT_REL_NEAR(b.q("PP"), -qpa - qpb, 1e-9);
    EXPECT_REL_NEAR(b.q("PA"), qpa - qat, 1e-9);
    EXPECT_REL_NEAR(b.q("PB"), qpb - qbt, 1e-9);
    EXPECT_REL_NEAR(b.q("PT"), qat + qbt, 1e-9);
    EXPECT_NEAR(b.q("PP") + b.q("PA") + b.q("PB") + b.q("PT"), 0.0, 1e-15);
}
