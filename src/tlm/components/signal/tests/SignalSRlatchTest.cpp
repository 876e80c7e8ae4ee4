#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {

// A 0/1 signal that is 1 during two pulses, built from two SignalPulse and a SignalAdd.
void addTwoPulses(TlmHarness& h, const std::string& name, double a0, double a1, double b0,
                  double b1) {
    h.add("SignalPulse", name + "a", {{"t_start#Value", a0}, {"t_end#Value", a1}});
    h.add("SignalPulse", name + "b", {{"t_start#Value", b0}, {"t_end#Value", b1}});
    h.add("SignalAdd", name);
    h.connect(name + "a", "out", name, "in1");
    h.connect(name + "b", "out", name, "in2");
}

} // namespace

// set: [0.1, 0.2) and [0.5, 0.8); reset: [0.3, 0.4) and [0.6, 0.7). Expected Qstate:
//   [0, 0.1) 0 (start value)   [0.1, 0.3) 1 (set, hold)   [0.3, 0.5) 0 (reset, hold)
//   [0.5, 0.6) 1 (set)         [0.6, 0.7) 0 (both: reset wins)   [0.7, 1] 1 (set again, hold)
// With dt = 0.01 a pulse [a, b) is high for samples 100a .. 100b - 1, in the same step.
TEST(SignalSRlatch, SetResetHoldSequence) {
    TlmHarness h;
    addTwoPulses(h, "Set", 0.1, 0.2, 0.5, 0.8);
    addTwoPulses(h, "Reset", 0.3, 0.4, 0.6, 0.7);
    h.add("SignalSRlatch", "L");
    h.connect("Set", "out", "L", "setCond");
    h.connect("Reset", "out", "L", "resetCond");
    h.run(1.0, 0.01);
    const auto q = h.series("L#Qstate#Value");
    const auto nq = h.series("L#notQstate#Value");
    ASSERT_EQ(q.size(), 101u);
    for (std::size_t i = 0; i < q.size(); ++i) {
        double expected = 0.0;
        if ((i >= 10 && i < 30) || (i >= 50 && i < 60) || i >= 70) expected = 1.0;
        EXPECT_EQ(q[i], expected) << "sample " << i;
        EXPECT_EQ(nq[i], 1.0 - expected) << "sample " << i;
    }
}

// The state starts from the start value of Qstate and holds it without inputs; notQstate keeps
// its own start value (1) until the first step.
TEST(SignalSRlatch, InitialStateFromStartValue) {
    TlmHarness h;
    h.add("SignalSRlatch", "L", {{"Qstate#Value", 1.0}});
    h.run(0.05, 0.01);
    const auto q = h.series("L#Qstate#Value");
    const auto nq = h.series("L#notQstate#Value");
    EXPECT_EQ(nq[0], 1.0);
    for (std::size_t i = 0; i < q.size(); ++i) EXPECT_EQ(q[i], 1.0);
    for (std::size_t i = 1; i < q.size(); ++i) EXPECT_EQ(nq[i], 0.0);
}

// Hopsan's latch is arithmetic on [0, 1]: S = 0.3, R = 0 gives Q_k = 0.3 + 0.7 Q_{k-1}, so from
// Q_0 = 0: Q_k = 1 - 0.7^k.
TEST(SignalSRlatch, FractionalSetInput) {
    TlmHarness h;
    h.add("SignalSRlatch", "L", {{"setCond#Value", 0.3}});
    h.run(0.2, 0.01);
    const auto q = h.series("L#Qstate#Value");
    for (std::size_t k = 0; k < q.size(); ++k)
        EXPECT_REL_NEAR_FLOOR(q[k], 1.0 - std::pow(0.7, double(k)), 1e-12, 1.0) << "k = " << k;
}

// initialize() resets the state to the start value: a second run repeats Q_k = 1 - 0.7^k.
TEST(SignalSRlatch, SecondRunStartsAfresh) {
    TlmHarness h;
    h.add("SignalSRlatch", "L", {{"setCond#Value", 0.3}});
    for (int run = 0; run < 2; ++run) {
        h.run(0.1, 0.01);
        const auto q = h.series("L#Qstate#Value");
        for (std::size_t k = 0; k < q.size(); ++k)
            EXPECT_REL_NEAR_FLOOR(q[k], 1.0 - std::pow(0.7, double(k)), 1e-12, 1.0) << "run " << run;
    }
}
