#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

using koppla::testing::TlmHarness;

// Q source(50 bar) - volume - laminar orifice - tank(1 bar). The source port holds the set
// pressure every step; the volume is lossless, so in steady state it is at 50 bar throughout and
// the source delivers what the orifice passes: q = Kc (50 bar - 1 bar).
TEST(HydraulicPressureSourceQ, HoldsPressureAndFeedsOrifice) {
    TlmHarness h;
    const double Kc = 1e-10;
    h.add("HydraulicPressureSourceQ", "S", {{"p#Value", 50e5}});
    h.add("HydraulicVolume", "V", {{"V", 1e-3}, {"Beta_e", 1e9}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", Kc}});
    h.add("HydraulicTankC", "T");
    h.connect("S", "P1", "V", "P1");
    h.connect("V", "P2", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.2, 1e-5, 101);
    const auto p = h.series("S#P1#Pressure");
    for (std::size_t i = 1; i < p.size(); ++i) EXPECT_REL_NEAR(p[i], 50e5, 1e-15);
    EXPECT_REL_NEAR(h.last("O#P1#Pressure"), 50e5, 1e-6);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), Kc * 49e5, 1e-6);
    EXPECT_REL_NEAR(h.last("S#P1#Flow"), Kc * 49e5, 1e-6);
}

// Against a zero-impedance C port (a tank) the flow (p - c)/Zc is undefined: a clear error.
TEST(HydraulicPressureSourceQ, ZeroImpedanceIsAnError) {
    TlmHarness h;
    h.add("HydraulicPressureSourceQ", "S", {{"p#Value", 50e5}});
    h.add("HydraulicTankC", "T");
    h.connect("S", "P1", "T", "P1");
    try {
        h.run(0.01, 1e-3);
        FAIL() << "expected koppla::Error";
    } catch (const koppla::Error& e) {
        EXPECT_NE(std::string(e.what()).find("Zc = 0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'S'"), std::string::npos) << e.what();
    }
}
