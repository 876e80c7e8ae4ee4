#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

using koppla::testing::TlmHarness;

namespace {
constexpr double kZ = 1e9, kQ0 = 1e-4, kP0 = 1e5, kDt = 1e-3;
constexpr double kW = kZ * kQ0; // the pressure wave a flow step Q0 launches: Z Q0 = 1 bar

// A flow step Q0 at t = 6 ms into end A of a line (Z, deltat); end B is added by the caller.
void buildLine(TlmHarness& h, double deltat) {
    h.add("SignalStep", "Step", {{"y_0#Value", 0.0}, {"y_A#Value", kQ0}, {"t_step#Value", 0.0055}});
    h.add("HydraulicFlowSourceQ", "A");
    h.add("HydraulicTLMlossless", "L", {{"Z_c#Value", kZ}, {"deltat", deltat}});
    h.connect("Step", "out", "A", "q");
    h.connect("A", "P1", "L", "P1");
}

double at(bool reached) {
    return reached ? 1.0 : 0.0;
}
} // namespace

// Closed end B: the wave Z Q0 launched at A (6 ms) reaches B after T = 10 ms and doubles there
// (reflection +1); the reflection is back at A after 2T, where the flow source (also a closed
// end) reflects it again: p_A steps by Z Q0 at 6 ms, then by 2 Z Q0 every 2T; p_B by 2 Z Q0 at
// 16 ms and every 2T after.
TEST(HydraulicTLMlossless, WaveTravelsAndReflectsAtClosedEnd) {
    TlmHarness h;
    buildLine(h, 0.01);
    h.add("HydraulicFlowSourceQ", "B", {{"q#Value", 0.0}});
    h.connect("L", "P2", "B", "P1");
    h.run(0.06, kDt);
    const auto pA = h.series("A#P1#Pressure");
    const auto pB = h.series("B#P1#Pressure");
    ASSERT_EQ(pA.size(), 61u);
    for (std::size_t i = 0; i < pA.size(); ++i) {
        const double a = kP0 + kW * (at(i >= 6) + 2.0 * at(i >= 26) + 2.0 * at(i >= 46));
        const double b = kP0 + 2.0 * kW * (at(i >= 16) + at(i >= 36) + at(i >= 56));
        EXPECT_REL_NEAR(pA[i], a, 1e-12) << "t = " << h.time()[i];
        EXPECT_REL_NEAR(pB[i], b, 1e-12) << "t = " << h.time()[i];
    }
}

// End B through a laminar orifice of resistance 1/Kc = Z into a tank at p0 (matched
// impedance): the wave arrives after T and is absorbed, p_B = p0 + Z Q0, nothing reflects and
// p_A stays at p0 + Z Q0.
TEST(HydraulicTLMlossless, MatchedEndDoesNotReflect) {
    TlmHarness h;
    buildLine(h, 0.01);
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1.0 / kZ}});
    h.add("HydraulicTankC", "T", {{"p", kP0}});
    h.connect("L", "P2", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.06, kDt);
    const auto pA = h.series("A#P1#Pressure");
    const auto pB = h.series("O#P1#Pressure");
    for (std::size_t i = 0; i < pA.size(); ++i) {
        EXPECT_REL_NEAR(pA[i], kP0 + kW * at(i >= 6), 1e-12) << "t = " << h.time()[i];
        EXPECT_REL_NEAR(pB[i], kP0 + kW * at(i >= 16), 1e-12) << "t = " << h.time()[i];
    }
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), kQ0, 1e-12);
}

// deltat = dt: the delay buffer cannot be shorter than one step, and the C->Q exchange adds
// one, so the shortest line takes 2 dt (as Hopsan).
TEST(HydraulicTLMlossless, ShortestLineTakesTwoSteps) {
    TlmHarness h;
    buildLine(h, kDt);
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1.0 / kZ}});
    h.add("HydraulicTankC", "T", {{"p", kP0}});
    h.connect("L", "P2", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.02, kDt);
    const auto pB = h.series("O#P1#Pressure");
    for (std::size_t i = 0; i < pB.size(); ++i)
        EXPECT_REL_NEAR(pB[i], kP0 + kW * at(i >= 8), 1e-12) << "t = " << h.time()[i];
}

TEST(HydraulicTLMlossless, RejectsBadParameters) {
    for (auto [key, value] : {std::pair{"deltat", 0.0}, {"Z_c#Value", 0.0}, {"alpha#Value", 1.0}}) {
        TlmHarness h;
        buildLine(h, 0.01);
        h.add("HydraulicFlowSourceQ", "B", {{"q#Value", 0.0}});
        h.connect("L", "P2", "B", "P1");
        h.system().find("L")->setValue(key, value);
        EXPECT_THROW(h.run(0.01, kDt), koppla::Error) << key;
    }
}

// initialize() resets the delay buffers: a second run on the same components repeats the first.
TEST(HydraulicTLMlossless, SecondRunRepeatsTheFirst) {
    TlmHarness h;
    buildLine(h, 0.01);
    h.add("HydraulicFlowSourceQ", "B", {{"q#Value", 0.0}});
    h.connect("L", "P2", "B", "P1");
    h.run(0.03, kDt);
    const auto first = h.series("B#P1#Pressure");
    h.run(0.03, kDt);
    EXPECT_EQ(h.series("B#P1#Pressure"), first);
}
