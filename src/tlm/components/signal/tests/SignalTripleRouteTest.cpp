#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// route < limit12 -> in1, limit12 <= route < limit23 -> in2, else in3 (defaults 0.5 and 1.5).
TEST(SignalTripleRoute, SelectsByRoute) {
    const std::pair<double, double> cases[] = {{-1.0, 10.0}, {0.49, 10.0}, {0.5, 20.0},
                                               {1.0, 20.0},  {1.5, 30.0},  {7.0, 30.0}};
    TlmHarness h;
    int n = 0;
    for (auto [route, expected] : cases) {
        (void)expected;
        h.add("SignalTripleRoute", "T" + std::to_string(n++),
              {{"in1#Value", 10.0}, {"in2#Value", 20.0}, {"in3#Value", 30.0}, {"route#Value", route}});
    }
    h.run(0.02, 0.01);
    n = 0;
    for (auto [route, expected] : cases) {
        const std::string name = "T" + std::to_string(n++);
        EXPECT_EQ(h.series(name + "#out#Value")[0], expected) << "route " << route;
        EXPECT_EQ(h.last(name + "#out#Value"), expected) << "route " << route;
    }
}

// Custom limits and a connected input.
TEST(SignalTripleRoute, CustomLimitsAndSignals) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 1.0}, {"y_A#Value", 4.0}});
    h.add("SignalTripleRoute", "T",
          {{"in1#Value", -1.0}, {"in3#Value", 5.0}, {"route#Value", 2.5}, {"limit12", 2.0},
           {"limit23", 3.0}});
    h.connect("R", "out", "T", "in2");
    h.run(0.5, 0.1);
    EXPECT_REL_NEAR(h.last("T#out#Value"), 2.0, 1e-12); // in2 = 4 t at t = 0.5
}
