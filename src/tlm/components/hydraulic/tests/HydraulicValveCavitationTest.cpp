// Cavitation as Hopsan's valves treat it: a port whose pressure would come out negative (here a
// tank at -1 bar) is held at p = 0, and the flow is that of the orifice against zero pressure.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using koppla::testing::TlmHarness;

namespace {

struct Bench {
    TlmHarness h;
    Bench(const std::string& type, const std::vector<std::pair<const char*, double>>& tanks,
          std::initializer_list<std::pair<const char*, double>> values = {}) {
        auto& v = h.add(type, "V");
        for (const auto& [key, value] : values) v.setValue(key, value);
        for (const auto& [port, p] : tanks) {
            const std::string name = std::string("T_") + port;
            h.add("HydraulicTankC", name, {{"p", p}});
            h.connect(name, "P1", "V", port);
        }
    }
    void expectHeldAtZero(const std::string& port) const {
        const auto p = h.series("V#" + port + "#Pressure"); // [0] is the tank's start value
        for (std::size_t k = 1; k < p.size(); ++k) EXPECT_EQ(p[k], 0.0) << port << " " << k;
    }
};

} // namespace

// The opening balances p_ref against the outlet wave c2 = -1 bar (Hopsan uses the wave, not the
// held pressure, in the force balance): x0 = (p_ref + 1 bar)/b1(p1 - 0), q = x0 sqrt(p1).
TEST(HydraulicPressureReducingValve, CavitatingOutletIsHeldAtZeroPressure) {
    const double p1 = 100e5, pRef = 20e5, pnom = 7e6;
    Bench b("HydraulicPressureReducingValve", {{"P1", p1}, {"P2", -1e5}},
            {{"q_nom", 0.01}, {"p_h#Value", 0.0}});
    b.h.run(0.5, 1e-4);
    b.expectHeldAtZero("P2");
    const double b1 = std::sqrt(pnom) / 1e-8 + p1 / (1e-8 * std::sqrt(pnom));
    const double x0 = std::min((pRef + 1e5) / b1, 0.01 / std::sqrt(pnom));
    EXPECT_REL_NEAR(b.h.last("V#P2#Flow"), x0 * std::sqrt(p1), 1e-9);
}

// The pilot valve's port A at -1 bar: A held at 0, P-A passes Cq f pi d xv sqrt(2/rho) sqrt(pP).
TEST(HydraulicPressureControlled42Valve, CavitatingPortIsHeldAtZeroPressure) {
    const double pP = 100e5, xv = 0.005;
    Bench b("HydraulicPressureControlled42Valve",
            {{"PP", pP}, {"PT", 1e5}, {"PA", -1e5}, {"PB", 40e5}, {"PC", 5.5e5}});
    b.h.run(1.0, 1e-4);
    b.expectHeldAtZero("PA");
    const double q = 0.67 * std::numbers::pi * 0.01 * xv * std::sqrt(2.0 / 870.0) * std::sqrt(pP);
    EXPECT_REL_NEAR(b.h.last("V#PA#Flow"), q, 1e-9);
}

// The generated valves hold p = max(c + Zc q, 0): port Pa at -1 bar is held at 0 and P-A passes
// K sSL(pP - 0).
TEST(HydraulicValve43, CavitatingPortIsHeldAtZeroPressure) {
    const double pP = 100e5, xv = 0.003, plam = 1e4;
    Bench b("HydraulicValve43", {{"Pp", pP}, {"Pt", 1e5}, {"Pa", -1e5}, {"Pb", 40e5}},
            {{"xv#Value", xv}});
    b.h.run(0.01, 1e-4);
    b.expectHeldAtZero("Pa");
    const double K = 0.67 * std::sqrt(2.0 / 870.0) * std::numbers::pi * 0.01 * xv;
    EXPECT_REL_NEAR(b.h.last("V#Pa#Flow"), K * pP / std::pow(plam * plam + pP * pP, 0.25), 1e-5);
}
