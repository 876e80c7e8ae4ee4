#include "TlmHarness.hpp"

using koppla::testing::TlmHarness;

// y = y_0 for t < t_step, y_0 + y_A from t_step on; step() sees the time at the end of the step.
TEST(SignalStep, SwitchesAtTheStepTime) {
    TlmHarness h;
    h.add("SignalStep", "S", {{"y_0#Value", 2.0}, {"y_A#Value", -5.0}, {"t_step#Value", 0.35}});
    h.run(1.0, 0.1);
    const auto y = h.series("S#out#Value");
    const auto& t = h.time();
    ASSERT_EQ(y.size(), 11u);
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], t[i] < 0.35 ? 2.0 : -3.0) << t[i];
}

TEST(SignalStep, StepAtStartTimeIsHighFromTheFirstSample) {
    TlmHarness h;
    h.add("SignalStep", "S", {{"t_step#Value", 0.0}});
    h.run(0.1, 0.01);
    EXPECT_EQ(h.series("S#out#Value").front(), 1.0); // defaults y_0 = 0, y_A = 1
}
