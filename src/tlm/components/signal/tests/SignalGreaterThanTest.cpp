#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = 1 if in > x_limit (strict), else 0.
TEST(SignalGreaterThan, TruthTable) {
    struct Case { double in, limit, out; };
    const Case cases[] = {{1.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, {0.5, 0.5, 0.0}, {-1.0, -2.0, 1.0}};
    TlmHarness h;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        h.add("SignalGreaterThan", "G" + std::to_string(i),
              {{"in#Value", cases[i].in}, {"x_limit#Value", cases[i].limit}});
    h.run(0.02, 0.01);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const auto y = h.series("G" + std::to_string(i) + "#out#Value");
        EXPECT_EQ(y[0], cases[i].out) << "case " << i;
        EXPECT_EQ(y.back(), cases[i].out) << "case " << i;
    }
}

// A ramp through the limit switches the output in the first step past it.
TEST(SignalGreaterThan, SwitchesOnARamp) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.add("SignalGreaterThan", "G", {{"x_limit#Value", 0.305}});
    h.connect("R", "out", "G", "in");
    h.run(1.0, 0.01);
    const auto y = h.series("G#out#Value");
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], i >= 31 ? 1.0 : 0.0) << i;
}
