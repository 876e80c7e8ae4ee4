#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Truth table with true = x > 0.5: 0.5 is false, 0.51 and 2 are true, -1 is false.
TEST(SignalAnd, TruthTable) {
    struct Case { double in1, in2, out; };
    const Case cases[] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0},  {1.0, 1.0, 1.0},
                          {0.5, 1.0, 0.0}, {0.51, 2.0, 1.0}, {-1.0, 1.0, 0.0}};
    TlmHarness h;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        h.add("SignalAnd", "A" + std::to_string(i),
              {{"in1#Value", cases[i].in1}, {"in2#Value", cases[i].in2}});
    h.run(0.02, 0.01);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const auto y = h.series("A" + std::to_string(i) + "#out#Value");
        EXPECT_EQ(y[0], cases[i].out) << "case " << i;
        EXPECT_EQ(y.back(), cases[i].out) << "case " << i;
    }
}
