#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// Tustin form of (s/w)/(1 + s/w): with a = 2/(w dt),
// (1 + a) y_k + (1 - a) y_{k-1} = a (u_k - u_{k-1}).
// A unit step that first shows at step k0 (input 0 before, filter at rest) gives
// y_{k0} = a/(1 + a), then y_k = r y_{k-1} with r = (a - 1)/(a + 1):
// y_k = a/(1 + a) r^(k - k0). Since a/(1 + a) = 1/(1 + w dt/2) ~ exp(-w dt/2), this is the
// continuous response e^(-w (t - ts)) to a step at ts = t_k0 - dt/2, within the Tustin error
// (w dt)^2/8 + (k - k0)(w dt)^3/12.
TEST(SignalHP1Filter, StepResponseDecays) {
    const double w = 100.0, dt = 1e-4, ts = 0.01005; // ts midway between steps 100 and 101
    TlmHarness h;
    h.add("SignalStep", "U", {{"t_step#Value", ts}});
    h.add("SignalHP1Filter", "F", {{"omega", w}});
    h.connect("U", "out", "F", "in");
    h.run(0.06, dt);
    const auto y = h.series("F#out#Value");
    const std::size_t k0 = 101;
    const double a = 2.0 / (w * dt), r = (a - 1.0) / (a + 1.0);
    for (std::size_t k = 0; k < k0; ++k) EXPECT_EQ(y[k], 0.0) << "k = " << k;
    for (std::size_t k = k0; k < y.size(); ++k) {
        const double t = dt * double(k);
        EXPECT_REL_NEAR(y[k], a / (1.0 + a) * std::pow(r, double(k - k0)), 1e-11) << "k = " << k;
        EXPECT_REL_NEAR(y[k], std::exp(-w * (t - ts)), 6e-5) << "t = " << t;
    }
}

// A constant input with matching start values stays at rest: the high-pass passes no DC.
TEST(SignalHP1Filter, NoOutputForConstantInput) {
    TlmHarness h;
    h.add("SignalHP1Filter", "F", {{"in#Value", 3.0}});
    h.run(0.01, 1e-4);
    for (double y : h.series("F#out#Value")) EXPECT_EQ(y, 0.0);
}

TEST(SignalHP1Filter, BadParametersAreErrors) {
    TlmHarness h;
    h.add("SignalHP1Filter", "F", {{"omega", 0.0}});
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
    TlmHarness h2;
    h2.add("SignalHP1Filter", "F", {{"y_min", 2.0}, {"y_max", 1.0}});
    EXPECT_THROW(h2.run(0.01, 1e-3), koppla::Error);
}
