// Engine-level: signal components run in dependency order within one step, an algebraic loop is
// an error that points to SignalUnitDelay, and a unit delay in the loop makes it run.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <string>

using koppla::testing::TlmHarness;

// ramp u = t -> gain 3 -> gain 5, added to the system in reverse order: sorted by dependency the
// chain gives 15 t in the same step (in model order it would lag by one and two steps).
TEST(SignalOrder, ChainIsEvaluatedInDependencyOrder) {
    TlmHarness h;
    h.add("SignalGain", "G2", {{"k#Value", 5.0}});
    h.add("SignalGain", "G1", {{"k#Value", 3.0}});
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.connect("G1", "out", "G2", "in");
    h.connect("R", "out", "G1", "in");
    h.run(0.1, 0.01);
    const auto y = h.series("G2#out#Value");
    ASSERT_EQ(y.size(), 11u);
    EXPECT_EQ(y[0], 0.0);
    for (std::size_t n = 1; n < y.size(); ++n)
        EXPECT_REL_NEAR(y[n], 15.0 * 0.01 * double(n), 1e-12) << "n = " << n;
}

// The same with a constant source: the first step already carries 2 * 3 * 5 = 30 (also the first
// sample, since the components compute their outputs in initialize() in the same order).
TEST(SignalOrder, ConstantChainAtTheFirstStep) {
    TlmHarness h;
    h.add("SignalGain", "G2", {{"k#Value", 5.0}});
    h.add("SignalGain", "G1", {{"k#Value", 3.0}});
    h.add("SignalConstant", "C", {{"y#Value", 2.0}});
    h.connect("C", "y", "G1", "in");
    h.connect("G1", "out", "G2", "in");
    h.run(0.02, 0.01);
    const auto y = h.series("G2#out#Value");
    EXPECT_EQ(y[0], 30.0);
    EXPECT_EQ(y[1], 30.0);
}

namespace {

// constant 1 -> add.in1; add.out -> [delay ->] gain 0.5 -> add.in2
void buildLoop(TlmHarness& h, bool withDelay) {
    h.add("SignalConstant", "C", {{"y#Value", 1.0}});
    h.add("SignalAdd", "A");
    h.add("SignalGain", "G", {{"k#Value", 0.5}});
    h.connect("C", "y", "A", "in1");
    h.connect("G", "out", "A", "in2");
    if (withDelay) {
        h.add("SignalUnitDelay", "D");
        h.connect("A", "out", "D", "in");
        h.connect("D", "out", "G", "in");
    } else {
        h.connect("A", "out", "G", "in");
    }
}

} // namespace

TEST(SignalOrder, AlgebraicLoopIsAnErrorThatSuggestsAUnitDelay) {
    TlmHarness h;
    buildLoop(h, false);
    try {
        h.run(0.1, 0.01);
        FAIL() << "no error for an algebraic loop";
    } catch (const koppla::Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("SignalUnitDelay"), std::string::npos) << what;
        EXPECT_NE(what.find("loop"), std::string::npos) << what;
    }
}

// With the delay: a(n) = 1 + 0.5 a(n-1), a(0) = 1 (the delay starts at 0), so a(n) = 2 - 2^-n.
// A two-step delay would give a different sequence (1, 1, 1.5, 1.5, 1.75, ...).
TEST(SignalOrder, LoopWithUnitDelayRuns) {
    TlmHarness h;
    buildLoop(h, true);
    h.run(0.2, 0.01);
    const auto a = h.series("A#out#Value");
    ASSERT_EQ(a.size(), 21u);
    for (std::size_t n = 0; n < a.size(); ++n)
        EXPECT_REL_NEAR(a[n], 2.0 - std::pow(2.0, -double(n)), 1e-12) << "n = " << n;
}
