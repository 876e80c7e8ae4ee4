#include "core/analysis/Compare.hpp"
#include "core/Error.hpp"

#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

using namespace koppla::analysis;

namespace {

constexpr double kPi = std::numbers::pi;

struct Sampled {
    std::vector<double> t, y;
};

Sampled sample(double t0, double duration, double dt, const std::function<double(double)>& f) {
    Sampled s;
    for (std::size_t i = 0; double(i) * dt <= duration; ++i) {
        s.t.push_back(t0 + double(i) * dt);
        s.y.push_back(f(s.t.back()));
    }
    return s;
}

// Gaussian pressure pulses (height h, width s) at `centres` on a base b.
double pulses(double t, const std::vector<double>& centres, double b = 1e5, double h = 20e6,
              double s = 0.5e-3) {
    double p = b;
    for (double c : centres) p += h * std::exp(-(t - c) * (t - c) / (2 * s * s));
    return p;
}

// Bound on the error of a half-height window centre of such a pulse sampled every dt (see
// PeaksTest: the sampled top is low by topError, the chord off by |p''| dt^2 / 8).
double centreError(double dt, double h = 20e6, double s = 0.5e-3) {
    const double fwhm = 2 * std::sqrt(2 * std::log(2.0)) * s;
    const double topError = h * (1 - std::exp(-std::pow(dt / 2, 2) / (2 * s * s)));
    const double slope = 0.5 * h * (fwhm / 2) / (s * s);
    const double chord = 0.25 * h / (s * s) * dt * dt / 8;
    return (topError / 2 + chord) / slope;
}

} // namespace

// The paper's Figure 8: B's pressure peaks lag A's by a delta that grows over the run. Here
// delta_k = 12 us * k for six pulses 1/23 s apart; B sampled on a coarser, offset grid.
TEST(Compare, ShiftedPeakTrainGivesEachShift) {
    const double f = 23.0, dtA = 1e-5, dtB = 1.3e-5;
    std::vector<double> cA, cB;
    for (int k = 0; k < 6; ++k) {
        cA.push_back(0.01 + k / f);
        cB.push_back(cA.back() + 12e-6 * k);
    }
    const auto a = sample(0.0, 0.27, dtA, [&](double t) { return pulses(t, cA); });
    const auto b = sample(2e-6, 0.27, dtB, [&](double t) { return pulses(t, cB); });
    const Comparison c = compareRuns(a.t, a.y, b.t, b.y);
    ASSERT_EQ(c.eventsA, 6u);
    ASSERT_EQ(c.eventsB, 6u);
    ASSERT_EQ(c.matches.size(), 6u);
    const double bound = centreError(dtA) + centreError(dtB);
    for (std::size_t k = 0; k < 6; ++k) {
        EXPECT_EQ(c.matches[k].indexA, k);
        EXPECT_NEAR(c.matches[k].timeA, cA[k], centreError(dtA));
        EXPECT_NEAR(c.matches[k].shift(), 12e-6 * double(k), bound);
    }
    ASSERT_TRUE(c.largest.has_value());
    EXPECT_EQ(*c.largest, 5u);
}

TEST(Compare, PeakMissingInOneRunStaysUnmatched) {
    const double f = 23.0, dt = 1e-5;
    std::vector<double> cA, cB;
    for (int k = 0; k < 6; ++k) {
        cA.push_back(0.01 + k / f);
        if (k != 3) cB.push_back(cA.back() + 30e-6);
    }
    const auto a = sample(0.0, 0.27, dt, [&](double t) { return pulses(t, cA); });
    const auto b = sample(0.0, 0.27, dt, [&](double t) { return pulses(t, cB); });
    const Comparison c = compareRuns(a.t, a.y, b.t, b.y);
    ASSERT_EQ(c.matches.size(), 5u);
    const std::vector<std::size_t> expectA{0, 1, 2, 4, 5}, expectB{0, 1, 2, 3, 4};
    for (std::size_t k = 0; k < 5; ++k) {
        EXPECT_EQ(c.matches[k].indexA, expectA[k]);
        EXPECT_EQ(c.matches[k].indexB, expectB[k]);
        EXPECT_NEAR(c.matches[k].shift(), 30e-6, 2 * centreError(dt));
    }
}

TEST(Compare, MatchEventsPairsMutualNearestOnly) {
    // 1.0 <-> 1.05 and 10.0 <-> 10.2 are mutual nearest neighbours. 3.0's nearest in B is 1.05
    // (1.95 away, 5.0 is 2.0 away), whose nearest in A is 1.0: 3.0 and 5.0 stay unmatched.
    const std::vector<double> a{1.0, 3.0, 10.0}, b{1.05, 5.0, 10.2};
    const auto m = matchEvents(a, b);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].indexA, 0u);
    EXPECT_NEAR(m[0].shift(), 0.05, 1e-15);
    EXPECT_EQ(m[1].indexA, 2u);
    EXPECT_NEAR(m[1].shift(), 0.2, 1e-15);
}

TEST(Compare, CycleEventsOfAShiftedSine) {
    const double f = 23.0, w = 2 * kPi * f, delta = 1.7e-3;
    const auto a = sample(0.0, 0.3, 1e-4, [&](double t) { return -std::cos(w * t); });
    const auto b = sample(0.0, 0.3, 0.7e-4, [&](double t) { return -std::cos(w * (t - delta)); });
    CompareOptions o;
    o.events = EventKind::Cycles;
    const Comparison c = compareRuns(a.t, a.y, b.t, b.y, o);
    // Rising crossings at (k + 1/4)/f (+ delta) up to 0.3 s: 7 in each run.
    ASSERT_EQ(c.eventsA, 7u);
    ASSERT_EQ(c.eventsB, 7u);
    ASSERT_EQ(c.matches.size(), 7u);
    // Both runs are cut at A's level; at the crossing the sine is straight, and the chord error
    // there is of order w (level) dt^2, far below a nanosecond.
    for (const auto& m : c.matches) EXPECT_NEAR(m.shift(), delta, 1e-9);
}

TEST(Compare, RmsDifferenceOverTheOverlap) {
    // A = 2t + 1 on [0, 1], B = 2t on [0.5, 2]: over the overlap [0.5, 1], 51 samples of A, the
    // difference is 1 everywhere (linear interpolation of a straight line is exact).
    std::vector<double> tA, yA, tB, yB;
    for (int i = 0; i <= 100; ++i) {
        tA.push_back(i / 100.0);
        yA.push_back(2 * tA.back() + 1);
    }
    for (int j = 0; j <= 50; ++j) {
        tB.push_back((50 + 3 * j) / 100.0);
        yB.push_back(2 * tB.back());
    }
    const SignalDifference d = signalDifference(tA, yA, tB, yB);
    EXPECT_DOUBLE_EQ(d.start, 0.5);
    EXPECT_DOUBLE_EQ(d.end, 1.0);
    EXPECT_EQ(d.samples, 51u);
    EXPECT_NEAR(d.rms, 1.0, 1e-14);
    EXPECT_NEAR(d.maxAbs, 1.0, 1e-14);
}

TEST(Compare, RmsDifferenceOfAnOffsetSineWithinTheInterpolationError) {
    // A = sin(wt) + 0.3, B = sin(wt) on another grid: the difference is 0.3 up to the error of
    // interpolating B linearly, at most w^2 dtB^2 / 8.
    const double w = 2 * kPi * 23.0, dtB = 1.7e-4;
    const auto a = sample(0.0, 0.3, 1e-4, [&](double t) { return std::sin(w * t) + 0.3; });
    const auto b = sample(0.0, 0.3, dtB, [&](double t) { return std::sin(w * t); });
    const SignalDifference d = signalDifference(a.t, a.y, b.t, b.y);
    EXPECT_NEAR(d.rms, 0.3, w * w * dtB * dtB / 8);
    EXPECT_NEAR(d.maxAbs, 0.3, w * w * dtB * dtB / 8);
}

TEST(Compare, RunsThatDoNotOverlapAreAnError) {
    const std::vector<double> tA{0, 1}, yA{0, 1}, tB{2, 3}, yB{0, 1};
    EXPECT_THROW(signalDifference(tA, yA, tB, yB), koppla::Error);
}
