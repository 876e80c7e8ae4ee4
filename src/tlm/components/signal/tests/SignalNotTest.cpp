#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// not x = 1 if x <= 0.5, else 0.
TEST(SignalNot, TruthTable) {
    const std::pair<double, double> cases[] = {{0.0, 1.0}, {1.0, 0.0}, {0.5, 1.0}, {0.51, 0.0},
                                               {-2.0, 1.0}, {3.0, 0.0}};
    TlmHarness h;
    for (std::size_t i = 0; i < std::size(cases); ++i)
        h.add("SignalNot", "N" + std::to_string(i), {{"in#Value", cases[i].first}});
    h.run(0.02, 0.01);
    for (std::size_t i = 0; i < std::size(cases); ++i) {
        const auto y = h.series("N" + std::to_string(i) + "#out#Value");
        EXPECT_EQ(y[0], cases[i].second) << "case " << i;
        EXPECT_EQ(y.back(), cases[i].second) << "case " << i;
    }
}
