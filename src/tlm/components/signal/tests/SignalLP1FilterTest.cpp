#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {

// Tustin form of 1/(1 + s/w): with a = 2/(w dt), (1 + a) y_k + (1 - a) y_{k-1} = u_k + u_{k-1}.
// For u = 1 at all k (also k = -1) and y_{-1} = y0 the error e = 1 - y obeys
// e_k = r e_{k-1} with r = (a - 1)/(a + 1) = (2 - w dt)/(2 + w dt), so y_k = 1 - (1 - y0) r^k.
// r is the (1,1) Pade approximant of exp(-w dt): r^k = exp(-w t_k)(1 + O(k (w dt)^3 / 12)).
double tustinRatio(double w, double dt) { return (2.0 - w * dt) / (2.0 + w * dt); }

} // namespace

TEST(SignalLP1Filter, StepResponse) {
    const double w = 100.0, dt = 1e-4;
    TlmHarness h;
    h.add("SignalLP1Filter", "F", {{"omega", w}, {"in#Value", 1.0}});
    h.run(0.05, dt);
    const auto y = h.series("F#out#Value");
    ASSERT_EQ(y.size(), 501u);
    EXPECT_EQ(y[0], 0.0); // the start value of out until the first step
    const double r = tustinRatio(w, dt);
    for (std::size_t k = 1; k < y.size(); ++k) {
        const double t = dt * double(k);
        EXPECT_REL_NEAR(1.0 - y[k], std::pow(r, double(k)), 1e-11) << "k = " << k;
        // Against the continuous 1 - e^(-w t): Tustin error k (w dt)^3/12 <= 4.2e-5 here.
        EXPECT_REL_NEAR(1.0 - y[k], std::exp(-w * t), 5e-5) << "t = " << t;
    }
}

// The start value of out seeds the state: y_k = 1 - (1 - 0.5) r^k.
TEST(SignalLP1Filter, StartsFromTheOutputStartValue) {
    const double w = 50.0, dt = 1e-3;
    TlmHarness h;
    h.add("SignalLP1Filter", "F", {{"omega", w}, {"in#Value", 1.0}, {"out#Value", 0.5}});
    h.run(0.02, dt);
    const auto y = h.series("F#out#Value");
    const double r = tustinRatio(w, dt);
    EXPECT_EQ(y[0], 0.5);
    for (std::size_t k = 1; k < y.size(); ++k)
        EXPECT_REL_NEAR(1.0 - y[k], 0.5 * std::pow(r, double(k)), 1e-11) << "k = " << k;
}

// y_max = 0.6: the response follows the unlimited curve until it reaches 0.6, then stays there
// (the clamped value is the state, so it does not wind up).
TEST(SignalLP1Filter, OutputLimit) {
    const double w = 100.0, dt = 1e-4;
    TlmHarness h;
    h.add("SignalLP1Filter", "F", {{"omega", w}, {"in#Value", 1.0}, {"y_max", 0.6}});
    h.run(0.05, dt);
    const auto y = h.series("F#out#Value");
    const double r = tustinRatio(w, dt);
    for (std::size_t k = 1; k < y.size(); ++k)
        EXPECT_REL_NEAR(y[k], std::min(0.6, 1.0 - std::pow(r, double(k))), 1e-11) << "k = " << k;
    EXPECT_EQ(y.back(), 0.6);
}

TEST(SignalLP1Filter, BadParametersAreErrors) {
    for (auto [key, value] : {std::pair{"omega", 0.0}, std::pair{"omega", -5.0}}) {
        TlmHarness h;
        h.add("SignalLP1Filter", "F", {{key, value}});
        EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error) << key << " = " << value;
    }
    TlmHarness h;
    h.add("SignalLP1Filter", "F", {{"y_min", 1.0}, {"y_max", 0.0}});
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}

// initialize() resets the filter: a second run of the same components repeats y_k = 1 - r^k.
TEST(SignalLP1Filter, SecondRunStartsAfresh) {
    const double w = 100.0, dt = 1e-3;
    TlmHarness h;
    h.add("SignalLP1Filter", "F", {{"omega", w}, {"in#Value", 1.0}});
    const double r = tustinRatio(w, dt);
    for (int run = 0; run < 2; ++run) {
        h.run(0.02, dt);
        const auto y = h.series("F#out#Value");
        EXPECT_EQ(y[0], 0.0) << "run " << run;
        for (std::size_t k = 1; k < y.size(); ++k)
            EXPECT_REL_NEAR(1.0 - y[k], std::pow(r, double(k)), 1e-11) << "run " << run;
    }
}
