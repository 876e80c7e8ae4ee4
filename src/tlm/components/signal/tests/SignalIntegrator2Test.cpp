#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// in = 2, y(0) = 0.5: y = 0.5 + 2t. The trapezoidal rule is exact for this.
TEST(SignalIntegrator2, ConstantInputGivesALine) {
    TlmHarness h;
    h.add("SignalIntegrator2", "I", {{"in#Value", 2.0}, {"out#Value", 0.5}});
    h.run(1.0, 0.01);
    const auto y = h.series("I#out#Value");
    ASSERT_EQ(y.size(), 101u);
    for (std::size_t i = 0; i < y.size(); ++i)
        EXPECT_REL_NEAR(y[i], 0.5 + 2.0 * 0.01 * double(i), 1e-12) << "sample " << i;
}

// in = t (a ramp): y = t^2/2, which the trapezoidal rule also integrates exactly on a uniform
// grid (the trapezoid of a linear function is its integral).
TEST(SignalIntegrator2, RampInputGivesAParabola) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.add("SignalIntegrator2", "I");
    h.connect("R", "out", "I", "in");
    h.run(1.0, 0.01);
    const auto y = h.series("I#out#Value");
    for (std::size_t i = 1; i < y.size(); ++i) {
        const double t = 0.01 * double(i);
        EXPECT_REL_NEAR(y[i], 0.5 * t * t, 1e-10) << "t = " << t;
    }
}

// initialize() resets the integrator to the start value of out: a second run repeats the line.
TEST(SignalIntegrator2, SecondRunStartsAfresh) {
    TlmHarness h;
    h.add("SignalIntegrator2", "I", {{"in#Value", 2.0}, {"out#Value", 0.5}});
    for (int run = 0; run < 2; ++run) {
        h.run(0.1, 0.01);
        const auto y = h.series("I#out#Value");
        for (std::size_t i = 0; i < y.size(); ++i)
            EXPECT_REL_NEAR(y[i], 0.5 + 0.02 * double(i), 1e-12) << "run " << run;
    }
}
