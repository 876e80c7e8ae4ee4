// Hopsan's generated directional valves (HydraulicValve33, HydraulicValve43, HydraulicValve416)
// between tanks (Zc = 0, so the port pressures are the tank pressures): each metering edge passes
// q = Cq pi Sd Fr x sqrt(2/rho) signedSquareL(dp, plam), signedSquareL(x, x0) = x (x0^2 +
// x^2)^(-1/4), the port flows are the sums of their edges' and balance to zero. The closed form
// takes the exact pi; Hopsan's code rounds it to 3.14159, hence the 1e-5 tolerances.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

constexpr double kCq = 0.67, kRho = 870.0, kPlam = 1e4;
constexpr double kPP = 100e5, kPT = 1e5, kPA = 60e5, kPB = 40e5;

double edge(double Sd, double x, double from, double to, double Fr = 1.0) {
    const double dp = from - to;
    return kCq * std::numbers::pi * Sd * Fr * x * std::sqrt(2.0 / kRho) * dp /
           std::pow(kPlam * kPlam + dp * dp, 0.25);
}

struct Bench {
    TlmHarness h;
    Bench(const std::string& type, const std::vector<std::pair<const char*, double>>& tanks,
          std::initializer_list<std::pair<const char*, double>> values) {
        auto& v = h.add(type, "V");
        for (const auto& [key, value] : values) v.setValue(key, value);
        for (const auto& [port, p] : tanks) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        }
        h.run(0.01, 1e-4);
    }
    double q(const char* port) const { return h.last(std::string("V#") + port + "#Flow"); }
};

} // namespace

// P-A opens with xv > 0, T-A with xv < 0.
TEST(HydraulicValve33, EdgeFlowsAtFixedSpoolPositions) {
    const std::vector<std::pair<const char*, double>> tanks{{"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}};
    const double Sd = 0.01;
    for (const double xv : {0.004, -0.003, 0.0, 0.02}) {
        Bench b("HydraulicValve33", tanks, {{"xv#Value", xv}});
        const double qpa = edge(Sd, std::clamp(xv, 0.0, 0.01), kPP, kPA);
        const double qta = edge(Sd, std::clamp(-xv, 0.0, 0.01), kPT, kPA);
        EXPECT_REL_NEAR_FLOOR(b.q("Pp"), -qpa, 1e-5, 1e-15) << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pt"), -qta, 1e-5, 1e-15) << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pa"), qpa + qta, 1e-5, 1e-15) << xv;
        EXPECT_NEAR(b.q("Pp") + b.q("Pt") + b.q("Pa"), 0.0, 1e-15);
        EXPECT_REL_NEAR(b.h.last("V#Pa#Pressure"), kPA, 1e-15);
    }
}

// Hopsan's generated code measures the T-A opening from Xap0: Xat0 only moves its upper limit.
TEST(HydraulicValve33, TankEdgeOpeningIsMeasuredFromXap0) {
    const std::vector<std::pair<const char*, double>> tanks{{"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}};
    Bench b("HydraulicValve33", tanks, {{"xv#Value", -0.003}, {"Xat0#Value", 0.001}});
    EXPECT_REL_NEAR(b.q("Pt"), -edge(0.01, 0.003, kPT, kPA), 1e-5);
}

// Below plam the edges are laminar: q -> K x dp / sqrt(plam).
TEST(HydraulicValve33, LaminarBelowPlam) {
    const double pa = kPP - 50.0;
    const std::vector<std::pair<const char*, double>> tanks{{"Pp", kPP}, {"Pt", kPT}, {"Pa", pa}};
    Bench b("HydraulicValve33", tanks, {{"xv#Value", 0.005}});
    const double laminar =
        kCq * std::numbers::pi * 0.01 * 0.005 * std::sqrt(2.0 / kRho) * 50.0 / std::sqrt(kPlam);
    EXPECT_REL_NEAR(b.q("Pa"), laminar, 1e-4);
}

TEST(HydraulicValve43, EdgeFlowsAndFlowForces) {
    const std::vector<std::pair<const char*, double>> tanks{
        {"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}, {"Pb", kPB}};
    const double Sd = 0.01, theta = 1.17;
    for (const double xv : {0.002, -0.005, 0.0}) {
        Bench b("HydraulicValve43", tanks, {{"xv#Value", xv}, {"Frbt#Value", 0.5}});
        const double xp = std::clamp(xv, 0.0, 0.01), xn = std::clamp(-xv, 0.0, 0.01);
        const double qpa = edge(Sd, xp, kPP, kPA), qta = edge(Sd, xn, kPT, kPA);
        const double qpb = edge(Sd, xn, kPP, kPB), qtb = edge(Sd, xp, kPT, kPB, 0.5);
        EXPECT_REL_NEAR_FLOOR(b.q("Pp"), -qpa - qpb, 1e-5, 1e-15) << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pt"), -qta - qtb, 1e-5, 1e-15) << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pa"), qpa + qta, 1e-5, 1e-15) << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pb"), qpb + qtb, 1e-5, 1e-15) << xv;
        EXPECT_NEAR(b.q("Pp") + b.q("Pt") + b.q("Pa") + b.q("Pb"), 0.0, 1e-15);
        // Flow force of P-A: -2 pi Cq Fr dp Sd cos(theta) x once the opening is >> X0f.
        const double ffpa = -2.0 * std::numbers::pi * kCq * (kPP - kPA) * Sd * std::cos(theta) * xp;
        EXPECT_REL_NEAR_FLOOR(b.h.last("V#ffpa#Value"), ffpa, 1e-5, 1e-12) << xv;
    }
}

TEST(HydraulicValve416, FourIndependentEdges) {
    const std::vector<std::pair<const char*, double>> tanks{
        {"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}, {"Pb", kPB}};
    const double Sd = 0.001;
    Bench b("HydraulicValve416", tanks,
            {{"xvpa#Value", 0.002},
             {"xvta#Value", 0.0},
             {"xvpb#Value", 0.001},
             {"xvtb#Value", 0.004},
             {"Xta0#Value", 0.0005},
             {"Frpb#Value", 0.5}});
    const double qpa = edge(Sd, 0.002, kPP, kPA), qta = edge(Sd, 0.0005, kPT, kPA);
    const double qpb = edge(Sd, 0.001, kPP, kPB, 0.5), qtb = edge(Sd, 0.004, kPT, kPB);
    EXPECT_REL_NEAR(b.q("Pp"), -qpa - qpb, 1e-5);
    EXPECT_REL_NEAR(b.q("Pt"), -qta - qtb, 1e-5);
    EXPECT_REL_NEAR(b.q("Pa"), qpa + qta, 1e-5);
    EXPECT_REL_NEAR(b.q("Pb"), qpb + qtb, 1e-5);
    EXPECT_NEAR(b.q("Pp") + b.q("Pt") + b.q("Pa") + b.q("Pb"), 0.0, 1e-15);
}

// The main edges open past the overlaps (3e-4 by default); the LS port sees A for xv > Xlsa0 (up
// to Xvlsmax - Xlsa0) and T in the centre band |xv| < Xls0, through width wls (no pi). The LS flow
// enters only the LS port's balance (Hopsan), so the four main ports balance among themselves.
TEST(HydraulicValve43LS, MainAndLoadSensingEdges) {
    const double pls = 20e5, Sd = 0.01, wls = 0.01, X0 = 3e-4;
    const std::vector<std::pair<const char*, double>> tanks{
        {"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}, {"Pb", kPB}, {"Pls", pls}};
    const double Ks = kCq * std::sqrt(2.0 / kRho);
    auto sSL = [](double x) { return x / std::pow(kPlam * kPlam + x * x, 0.25); };
    {
        const double xv = 0.002;
        Bench b("HydraulicValve43LS", tanks, {{"xv#Value", xv}});
        const double qpa = edge(Sd, xv - X0, kPP, kPA), qtb = edge(Sd, xv - X0, kPT, kPB);
        EXPECT_REL_NEAR(b.q("Pa"), qpa, 1e-5);
        EXPECT_REL_NEAR(b.q("Pb"), qtb, 1e-5);
        EXPECT_NEAR(b.q("Pp") + b.q("Pt") + b.q("Pa") + b.q("Pb"), 0.0, 1e-15);
        EXPECT_REL_NEAR(b.q("Pls"), -Ks * wls * (1e-3 - X0) * sSL(pls - kPA), 1e-9);
    }
    {
        Bench b("HydraulicValve43LS", tanks, {{"xv#Value", 0.0}});
        EXPECT_EQ(b.q("Pa"), 0.0);
        EXPECT_REL_NEAR(b.q("Pls"), -Ks * wls * X0 * sSL(pls - kPT), 1e-9);
    }
}

// The open centre Pocp -> Poct is open by Xoc0 - |xv| and closes as the spool moves.
TEST(HydraulicValve63OC, OpenCentreClosesWithTheSpool) {
    const double pocp = 30e5, poct = 2e5, Sd = 0.015, Xoc0 = 0.002;
    const std::vector<std::pair<const char*, double>> tanks{
        {"Pp", kPP}, {"Pt", kPT}, {"Pa", kPA}, {"Pb", kPB}, {"Pocp", pocp}, {"Poct", poct}};
    for (const double xv : {0.0, 0.001, -0.003}) {
        Bench b("HydraulicValve63OC", tanks, {{"xv#Value", xv}, {"Xoc0#Value", Xoc0}});
        const double qoc = edge(Sd, std::max(Xoc0 - std::fabs(xv), 0.0), pocp, poct);
        EXPECT_REL_NEAR_FLOOR(b.q("Poct"), qoc, 1e-5, 1e-15) << xv;
        EXPECT_EQ(b.q("Pocp"), -b.q("Poct"));
        const double xp = std::max(xv, 0.0), xn = std::max(-xv, 0.0);
        EXPECT_REL_NEAR_FLOOR(b.q("Pa"), edge(Sd, xp, kPP, kPA) + edge(Sd, xn, kPT, kPA), 1e-5,
                              1e-15)
            << xv;
        EXPECT_REL_NEAR_FLOOR(b.q("Pb"), edge(Sd, xn, kPP, kPB) + edge(Sd, xp, kPT, kPB), 1e-5,
                              1e-15)
            << xv;
    }
}
