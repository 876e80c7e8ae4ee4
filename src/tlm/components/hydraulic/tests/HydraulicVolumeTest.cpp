#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
// Source(p_s) - laminar orifice Kc - volume, its other port closed by a zero flow source.
void buildCharging(TlmHarness& h, double pS, double Kc, double V, double betaE, double p0) {
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", pS}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", Kc}});
    h.add("HydraulicVolume", "V",
          {{"V", V}, {"Beta_e", betaE}, {"P1#Pressure", p0}, {"P2#Pressure", p0}});
    h.add("HydraulicFlowSourceQ", "Closed", {{"q#Value", 0.0}});
    h.connect("S", "P1", "O", "P1");
    h.connect("O", "P2", "V", "P1");
    h.connect("V", "P2", "Closed", "P1");
}
} // namespace

// RC charging: V/Beta_e dp/dt = Kc (p_s - p)  =>  p(t) = p_s + (p0 - p_s) exp(-t/tau),
// tau = V/(Beta_e Kc) = 10 ms. With dt = tau/1000 the TLM volume lags the exact curve by about
// half a step (below 0.07 % of p from t = tau/2 on).
TEST(HydraulicVolume, ChargesLikeRcCircuit) {
    TlmHarness h;
    const double pS = 100e5, Kc = 1e-10, V = 1e-3, betaE = 1e9, p0 = 5e5;
    buildCharging(h, pS, Kc, V, betaE, p0);
    const double tau = V / (betaE * Kc);
    h.run(5.0 * tau, tau / 1000.0, 101);
    const auto p1 = h.series("V#P1#Pressure");
    const auto p2 = h.series("V#P2#Pressure");
    const auto& t = h.time();
    EXPECT_REL_NEAR(p1.front(), p0, 1e-15);
    EXPECT_REL_NEAR(p2.front(), p0, 1e-15);
    for (std::size_t i = 10; i < t.size(); i += 10) {
        const double exact = pS + (p0 - pS) * std::exp(-t[i] / tau);
        EXPECT_REL_NEAR(p1[i], exact, 1e-3) << "t = " << t[i];
        EXPECT_REL_NEAR(p2[i], exact, 1e-3) << "t = " << t[i];
    }
    // Impedance Zc = Beta_e/V dt/(1 - alpha) with the default alpha = 0.1.
    EXPECT_REL_NEAR(h.last("V#P1#CharImpedance"), betaE / V * (tau / 1000.0) / 0.9, 1e-12);
}

TEST(HydraulicVolume, RejectsBadParameters) {
    for (auto [key, value] : {std::pair{"V", 0.0}, {"Beta_e", -1e9}, {"alpha#Value", 1.0}}) {
        TlmHarness h;
        buildCharging(h, 10e5, 1e-10, 1e-3, 1e9, 1e5);
        h.system().find("V")->setValue(key, value);
        EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error) << key;
    }
}
