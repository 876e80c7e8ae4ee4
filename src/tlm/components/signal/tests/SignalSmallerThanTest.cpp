#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = 1 if in < x_limit (strict), else 0.
TEST(SignalSmallerThan, TruthTable) {
    struct Case { double in, limit, out; };
    const Case cases[] = {{1.0, 0.0, 0.0}, {0.0, 1.0, 1.0}, {0.5, 0.5, 0.0}, {-3.0, -2.0, 1.0}};
    TlmHarness h;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        h.add("SignalSmallerThan", "S" + std::to_string(i),
              {{"in#Value", cases[i].in}, {"x_limit#Value", cases[i].limit}});
    h.run(0.02, 0.01);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const auto y = h.series("S" + std::to_string(i) + "#out#Value");
        EXPECT_EQ(y[0], cases[i].out) << "case " << i;
        EXPECT_EQ(y.back(), cases[i].out) << "case " << i;
    }
}
