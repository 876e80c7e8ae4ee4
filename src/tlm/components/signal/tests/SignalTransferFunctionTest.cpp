// SignalFirstOrderTransferFunction, SignalSecondOrderTransferFunction, SignalFirstOrderFilter,
// SignalSecondOrderFilter and SignalHP2Filter against closed-form step and frequency responses,
// and SignalPID2 against the closed forms of its forward-Euler PID law.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>
#include <string>

using koppla::testing::TlmHarness;

namespace {

constexpr double kDt = 1e-5;
constexpr double kStepTime = 0.010005; // between two samples: the step is seen at t = 0.01001

// The bilinear filter sees the input's jump between the samples t_k - dt and t_k as a ramp, which
// to second order in dt is a step at t_k - dt/2: the continuous response is taken from there.
constexpr double kEquivalentStep = 0.01001 - kDt / 2;

// Runs `type` (name F) with a unit step (at kStepTime) into `in`.
TlmHarness stepResponse(const char* type,
                        std::initializer_list<std::pair<const char*, double>> values, double stop) {
    TlmHarness h;
    h.add("SignalStep", "S", {{"t_step#Value", kStepTime}});
    h.add(type, "F", values);
    h.connect("S", "out", "F", "in");
    h.run(stop, kDt); // every step logged: sample i is at t = i dt
    return h;
}

} // namespace

// G = (a_1 s + a_0)/(b_1 s + b_0), a lead-lag: y = a0/b0 + (a1/b1 - a0/b0) e^(-t b0/b1).
TEST(SignalFirstOrderTransferFunction, LeadLagStepResponse) {
    const double a1 = 0.002, a0 = 1.5, b1 = 0.01, b0 = 1.0;
    auto h = stepResponse("SignalFirstOrderTransferFunction",
                          {{"a_1", a1}, {"a_0", a0}, {"b_1", b1}, {"b_0", b0}}, 0.06);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (t[i] < 0.01) {
            EXPECT_EQ(y[i], 0.0) << t[i];
        }
        if (t[i] < 0.0102) continue; // the first steps after the jump
        const double tau = t[i] - kEquivalentStep;
        EXPECT_NEAR(y[i], a0 / b0 + (a1 / b1 - a0 / b0) * std::exp(-tau * b0 / b1), 1e-5) << t[i];
    }
}

// Started in its steady state (out's start value = G(0) in) a filter stays there.
TEST(SignalFirstOrderTransferFunction, StartsFromTheStartValue) {
    TlmHarness h;
    h.add("SignalFirstOrderTransferFunction", "F",
          {{"in#Value", 2.0}, {"out#Value", 3.0}, {"a_0", 1.5}, {"a_1", 0.0}, {"b_1", 0.1}});
    h.run(0.1, 1e-3);
    for (double y : h.series("F#out#Value")) EXPECT_NEAR(y, 3.0, 1e-12);
}

// G = w^2/(s^2 + 2 zeta w s + w^2): y = 1 - e^(-zeta w t) (cos wd t + zeta/sqrt(1 - zeta^2) sin wd
// t).
TEST(SignalSecondOrderTransferFunction, UnderdampedStepResponse) {
    const double w = 200.0, zeta = 0.3, wd = w * std::sqrt(1 - zeta * zeta);
    auto h = stepResponse("SignalSecondOrderTransferFunction",
                          {{"a_2", 0.0},
                           {"a_1", 0.0},
                           {"a_0", 1.0},
                           {"b_2", 1.0 / (w * w)},
                           {"b_1", 2 * zeta / w},
                           {"b_0", 1.0}},
                          0.1);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    double peak = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i) {
        peak = std::max(peak, y[i]);
        if (t[i] < 0.01) {
            EXPECT_EQ(y[i], 0.0);
            continue;
        }
        const double tau = t[i] - kEquivalentStep;
        const double expected =
            1 - std::exp(-zeta * w * tau) *
                    (std::cos(wd * tau) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * tau));
        EXPECT_NEAR(y[i], expected, 2e-5) << t[i];
    }
    // The overshoot e^(-pi zeta / sqrt(1 - zeta^2)).
    EXPECT_NEAR(peak - 1.0, std::exp(-std::numbers::pi * zeta / std::sqrt(1 - zeta * zeta)), 1e-4);
}

// G = (s^2/w^2 + 1)/(s^2/w^2 + 2 zeta s/w + 1) is a notch: a sine at w dies out.
TEST(SignalSecondOrderTransferFunction, NotchRemovesItsFrequency) {
    const double w = 2 * std::numbers::pi * 50.0, zeta = 0.5;
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", 50.0}});
    h.add("SignalSecondOrderTransferFunction", "F",
          {{"a_2", 1.0 / (w * w)},
           {"a_1", 0.0},
           {"a_0", 1.0},
           {"b_2", 1.0 / (w * w)},
           {"b_1", 2 * zeta / w},
           {"b_0", 1.0}});
    h.connect("W", "out", "F", "in");
    h.run(0.3, kDt, 3001);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    double late = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i)
        if (t[i] > 0.2) late = std::max(late, std::fabs(y[i]));
    EXPECT_LT(late, 1e-4); // e^(-zeta w 0.2) ~ 2e-14, plus the discretisation's detuning
}

// G = k (1 + s/wn)/(1 + s/wd): y = k (1 + (wd/wn - 1) e^(-wd t)); the output limits hold.
TEST(SignalFirstOrderFilter, StepResponseAndLimits) {
    const double k = 2.0, wn = 50.0, wd = 500.0;
    auto h = stepResponse("SignalFirstOrderFilter",
                          {{"k", k}, {"omega_num", wn}, {"omega_den", wd}}, 0.03);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (t[i] < 0.0102) continue;
        const double tau = t[i] - kEquivalentStep;
        EXPECT_REL_NEAR(y[i], k * (1 + (wd / wn - 1) * std::exp(-wd * tau)), 1e-5) << t[i];
    }
    // The defaults (omega_num = 1e10) are a plain low-pass k/(1 + s/wd).
    auto lp = stepResponse("SignalFirstOrderFilter", {{"k", k}, {"omega_den", wd}}, 0.03);
    EXPECT_NEAR(lp.last("F#out#Value"), k * (1 - std::exp(-wd * (0.03 - kEquivalentStep))), 1e-5);
    auto limited =
        stepResponse("SignalFirstOrderFilter",
                     {{"k", k}, {"omega_num", wn}, {"omega_den", wd}, {"y_max", 5.0}}, 0.03);
    for (double v : limited.series("F#out#Value")) EXPECT_LE(v, 5.0);
    EXPECT_EQ(limited.series("F#out#Value")[1001], 5.0);
    EXPECT_NEAR(limited.last("F#out#Value"), k, 1e-3); // it left the limit late
}

// Equal numerator and denominator: G = k exactly, so out = k in at every step.
TEST(SignalSecondOrderFilter, EqualPolynomialsAreAGain) {
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", 7.0}});
    h.add("SignalSecondOrderFilter", "F",
          {{"k", 3.0}, {"omega_1", 100.0}, {"delta_1", 0.5}, {"omega_2", 100.0}, {"delta_2", 0.5}});
    h.connect("W", "out", "F", "in");
    h.run(0.2, 1e-4);
    const auto in = h.series("W#out#Value"), out = h.series("F#out#Value");
    for (std::size_t i = 0; i < out.size(); ++i)
        EXPECT_NEAR(out[i], 3.0 * in[i], 1e-10); // rounding
}

// The DC gain k, and G(j w2) = k (1 - w2^2/w1^2 + 2 j d1 w2/w1)/(2 j d2) at the denominator's
// break frequency w2 (steady-state amplitude of a sine).
TEST(SignalSecondOrderFilter, DcGainAndAmplitudeAtTheBreakFrequency) {
    auto dc = stepResponse(
        "SignalSecondOrderFilter",
        {{"k", 2.0}, {"omega_1", 1000.0}, {"delta_1", 0.2}, {"omega_2", 100.0}, {"delta_2", 0.7}},
        0.2);
    EXPECT_NEAR(dc.last("F#out#Value"), 2.0, 1e-4); // the transient: 2 e^(-70 * 0.19) ~ 3e-6

    const double k = 1.5, w1 = 1000.0, d1 = 0.3, w2 = 2 * std::numbers::pi * 40.0, d2 = 0.4;
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", 40.0}});
    h.add("SignalSecondOrderFilter", "F",
          {{"k", k}, {"omega_1", w1}, {"delta_1", d1}, {"omega_2", w2}, {"delta_2", d2}});
    h.connect("W", "out", "F", "in");
    h.run(0.5, kDt, 50001);
    const double re = 1 - w2 * w2 / (w1 * w1), im = 2 * d1 * w2 / w1;
    const double amplitude = k * std::hypot(re, im) / (2 * d2);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    double peak = 0.0;
    for (std::size_t i = 0; i < y.size(); ++i)
        if (t[i] > 0.4) peak = std::max(peak, std::fabs(y[i]));
    EXPECT_REL_NEAR(peak, amplitude, 1e-3);
}

// High-pass G = (s/w)^2/((s/w)^2 + 2 delta s/w + 1): at w, G = j/(2 delta), so a sine becomes
// cos/(2 delta); a step's response dies out.
TEST(SignalHP2Filter, AmplitudeAndPhaseAtTheBreakFrequency) {
    const double f = 50.0, w = 2 * std::numbers::pi * f, delta = 0.25;
    TlmHarness h;
    h.add("SignalSineWave", "W", {{"f#Value", f}});
    h.add("SignalHP2Filter", "F", {{"omega", w}, {"delta", delta}});
    h.connect("W", "out", "F", "in");
    h.run(0.3, kDt, 30001);
    const auto y = h.series("F#out#Value");
    const auto& t = h.time();
    for (std::size_t i = 0; i < y.size(); ++i)
        if (t[i] > 0.25) {
            EXPECT_NEAR(y[i], std::cos(w * t[i]) / (2 * delta), 2e-3) << t[i];
        }
    auto step = stepResponse("SignalHP2Filter", {{"omega", 1000.0}, {"delta", 0.7}}, 0.05);
    const auto s = step.series("F#out#Value");
    EXPECT_NEAR(s[1001], 1.0, 0.02); // the jump passes
    EXPECT_NEAR(step.last("F#out#Value"), 0.0, 1e-6);
    auto limited = stepResponse("SignalHP2Filter", {{"omega", 1000.0}, {"y_max", 0.5}}, 0.05);
    for (double v : limited.series("F#out#Value")) EXPECT_LE(v, 0.5);
}

// Constant error e: u = K e + K e t/Ti (the forward-Euler integral of a constant is exact).
TEST(SignalPID2, ProportionalPlusIntegral) {
    const double K = 2.0, Ti = 0.5, e = 1.25, dt = 1e-3;
    TlmHarness h;
    h.add("SignalPID2", "C", {{"e#Value", e}, {"K", K}, {"Ti", Ti}});
    h.run(1.0, dt);
    const auto u = h.series("C#u#Value");
    const auto& t = h.time();
    EXPECT_EQ(u[0], 0.0); // Hopsan computes nothing before the first step
    TlmHarness started;   // and u has no start value: a model's u#Value is refused (and warned)
    EXPECT_FALSE(started.add("SignalPID2", "C").setValue("u#Value", 0.9));
    started.run(0.01, dt);
    EXPECT_EQ(started.series("C#u#Value").front(), 0.0);
    for (std::size_t i = 1; i < u.size(); ++i)
        EXPECT_REL_NEAR(u[i], K * e + K * e * t[i] / Ti, 1e-10) << t[i];
}

// Anti-windup by back-calculation: above Umax the integral settles where K e/Ti = (v - Umax)/Tt,
// v = Umax + Tt K e/Ti; the output limit clips u without changing the internal v.
TEST(SignalPID2, AntiWindupSettlesAtTheTrackingEquilibrium) {
    const double K = 1.0, Ti = 0.1, Tt = 0.2, e = 1.0, Umax = 1.0;
    TlmHarness h;
    h.add("SignalPID2", "C", {{"e#Value", e}, {"K", K}, {"Ti", Ti}, {"Tt", Tt}, {"Umax", Umax}});
    h.run(5.0, 1e-3, 11);
    EXPECT_REL_NEAR(h.last("C#u#Value"), Umax + Tt * K * e / Ti, 1e-9);
    TlmHarness clipped;
    clipped.add(
        "SignalPID2", "C",
        {{"e#Value", e}, {"K", K}, {"Ti", Ti}, {"Tt", Tt}, {"Umax", Umax}, {"Uoutmax", Umax}});
    clipped.run(5.0, 1e-3, 11);
    EXPECT_EQ(clipped.last("C#u#Value"), Umax);
    TlmHarness below; // the same below Umin, mirrored
    below.add("SignalPID2", "C",
              {{"e#Value", -e}, {"K", K}, {"Ti", Ti}, {"Tt", Tt}, {"Umin", -Umax}});
    below.run(5.0, 1e-3, 11);
    EXPECT_REL_NEAR(below.last("C#u#Value"), -(Umax + Tt * K * e / Ti), 1e-9);
}

// The derivative: from the connected de input, else the difference quotient of e. With e = t the
// quotient is 1 (from the first step on: the previous error starts at 0 = e(0)), and the
// integral is the Euler sum K/Ti dt^2 n(n+1)/2 = K/(2 Ti) (t^2 + t dt).
TEST(SignalPID2, DerivativeFromInputOrDifference) {
    const double K = 0.5, Ti = 2.0, Td = 0.1, dt = 1e-3;
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.add("SignalPID2", "C", {{"K", K}, {"Ti", Ti}, {"Td", Td}});
    h.connect("R", "out", "C", "e");
    h.run(0.5, dt);
    const auto u = h.series("C#u#Value");
    const auto& t = h.time();
    for (std::size_t i = 1; i < u.size(); ++i)
        EXPECT_NEAR(u[i], K * t[i] + K / (2 * Ti) * (t[i] * t[i] + t[i] * dt) + K * Td * 1.0, 1e-9)
            << t[i];

    TlmHarness connected;
    connected.add("SignalConstant", "D", {{"y#Value", 0.5}});
    connected.add("SignalPID2", "C", {{"e#Value", 0.0}, {"K", K}, {"Td", Td}});
    connected.connect("D", "y", "C", "de");
    connected.run(0.1, dt);
    EXPECT_EQ(connected.last("C#u#Value"), K * Td * 0.5);
}
