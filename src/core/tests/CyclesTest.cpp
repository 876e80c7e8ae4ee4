#include "core/analysis/Cycles.hpp"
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

Sampled sample(double duration, double dt, const std::function<double(double)>& f) {
    Sampled s;
    for (std::size_t i = 0; double(i) * dt <= duration; ++i) {
        s.t.push_back(double(i) * dt);
        s.y.push_back(f(s.t.back()));
    }
    return s;
}

} // namespace

// A piston-like sine, x = c - A cos(2 pi f t): 23 Hz, 0.08 m stroke about 0.05 m (the paper's
// hammer), sampled at 10 kHz for 0.3 s. Rising crossings of the mid level c at t = (k + 1/4)/f.
TEST(Cycles, SineGivesItsPeriodAndStrokeWithinTheSamplingError) {
    const double c = 0.05, a = 0.04, f = 23.0, dt = 1e-4, w = 2 * kPi * f;
    const auto s = sample(0.3, dt, [&](double t) { return c - a * std::cos(w * t); });
    const CycleAnalysis r = analyzeCycles(s.t, s.y);

    // 0.3 s * 23 Hz = 6.9 periods; crossings at 0.25/f ... 6.25/f: 6 complete cycles, 2 skipped.
    ASSERT_EQ(r.cycles.size(), 6u);
    ASSERT_EQ(r.counted().size(), 4u);
    // The largest sample is at most dt/2 from the true extreme: within A (1 - cos(w dt / 2)).
    const double extremeError = a * (1.0 - std::cos(w * dt / 2));
    EXPECT_NEAR(r.level, c, extremeError);
    // A crossing time is off by the level's error over the slope, extremeError / (A w), the same
    // for every rising crossing, plus the error of the chord between the two samples around it:
    // with f'' = -A w^2 sin(w (t - t0)) the chord misses f by at most |f''| dt^2 / 8 <=
    // (A w^3 dt + w^2 extremeError) dt^2 / 8, i.e. by that over A w in time. The period, the
    // difference of two crossings, sees only the chord errors.
    const double chordTime = (w * w * dt + w * extremeError / a) * dt * dt / 8;
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
        const Cycle& cy = r.cycles[k];
        EXPECT_NEAR(cy.start, (double(k) + 0.25) / f, extremeError / (a * w) + chordTime);
        EXPECT_NEAR(cy.period, 1.0 / f, 2 * chordTime);
        EXPECT_LE(cy.max, c + a + 1e-15);
        EXPECT_GE(cy.max, c + a - extremeError);
        EXPECT_GE(cy.min, c - a - 1e-15);
        EXPECT_LE(cy.min, c - a + extremeError);
    }
    EXPECT_NEAR(r.meanPeriod, 1.0 / f, 2 * chordTime);
    EXPECT_REL_NEAR(r.frequency, f, 2 * chordTime * f / (1 - 2 * chordTime * f));
    EXPECT_LE(r.meanStroke, 2 * a + 1e-15);
    EXPECT_GE(r.meanStroke, 2 * a - 2 * extremeError);
    ASSERT_TRUE(r.periodVariation && r.strokeVariation);
    EXPECT_LE(*r.periodVariation, 4 * chordTime * f / (1 - 2 * chordTime * f));
    EXPECT_LE(*r.strokeVariation, 2 * extremeError / (2 * a - 2 * extremeError));
}

// A transient of three times the amplitude, switched off where the signal passes the level going
// down (t = 1.75/f, so the signal stays continuous): cycle 0 has a stroke of 6A, cycle 1 of 4A
// (the big crest at 1.5/f, the small trough at 2/f), the rest 2A. The summary must only see the
// steady cycles, and the mid level comes from them (pass 2).
TEST(Cycles, SkipsTheTransientCycles) {
    const double c = 1.0, a = 0.5, f = 10.0, dt = 1e-4, w = 2 * kPi * f;
    const auto s =
        sample(1.0, dt, [&](double t) { return c - (t < 1.75 / f ? 3 * a : a) * std::cos(w * t); });
    const double extremeError = 3 * a * (1.0 - std::cos(w * dt / 2));

    const CycleAnalysis r = analyzeCycles(s.t, s.y); // skip 2
    // Crossings at (k + 1/4)/f, k = 0..9: 9 cycles.
    ASSERT_EQ(r.cycles.size(), 9u);
    EXPECT_NEAR(r.cycles[0].stroke(), 6 * a, 2 * extremeError);
    EXPECT_NEAR(r.cycles[1].stroke(), 4 * a, 2 * extremeError);
    EXPECT_NEAR(r.meanStroke, 2 * a, 2 * extremeError);
    EXPECT_NEAR(r.level, c, extremeError);
    const double chordTime = (w * w * dt + w * extremeError / a) * dt * dt / 8; // as above
    EXPECT_REL_NEAR(r.frequency, f, 2 * chordTime * f / (1 - 2 * chordTime * f));
    EXPECT_NEAR(*r.strokeVariation, 0.0, 2 * extremeError / (2 * a - 2 * extremeError));

    CycleOptions all;
    all.skip = 0;
    const CycleAnalysis r0 = analyzeCycles(s.t, s.y, all);
    ASSERT_EQ(r0.counted().size(), 9u);
    EXPECT_NEAR(r0.meanStroke, (6 * a + 4 * a + 7 * 2 * a) / 9, 2 * extremeError);
    EXPECT_NEAR(*r0.strokeVariation, 0.5, 1e-4); // 4A -> 2A
}

// Sample-to-sample noise of +-n near the level would make many crossings without the dead band;
// with it each cycle counts once, and each crossing lies where the clean signal is within n of
// the level: |t - t_true| <= asin((n + |level - c|) / A) / w, plus one sample interval for the
// interpolation.
TEST(Cycles, HysteresisIgnoresNoiseAtTheLevel) {
    const double c = 0.0, a = 1.0, f = 23.0, dt = 1e-4, w = 2 * kPi * f, n = 0.05;
    std::size_t i = 0;
    const auto s =
        sample(0.3, dt, [&](double t) { return c - a * std::cos(w * t) + ((i++ % 2) ? n : -n); });
    const CycleAnalysis r = analyzeCycles(s.t, s.y);
    // The level itself may sit off c by the noise at the sampled extremes.
    const double bound = std::asin((n + std::fabs(r.level - c)) / a) / w + dt;
    ASSERT_EQ(r.cycles.size(), 6u);
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
        EXPECT_NEAR(r.cycles[k].start, (double(k) + 0.25) / f, bound);
        EXPECT_NEAR(r.cycles[k].period, 1.0 / f, 2 * bound);
    }

    // The same crossings with no dead band: the noise alone crosses the level many times.
    EXPECT_GT(risingCrossings(s.t, s.y, 0.0, 0.0).size(), 20u);
    EXPECT_EQ(risingCrossings(s.t, s.y, 0.0, 0.2).size(), 7u);
}

TEST(Cycles, RisingCrossingsNeedArmingBelowTheBand) {
    // Starts above the band (not armed), dips only into the band (noise), then a real cycle.
    const std::vector<double> t{0, 1, 2, 3, 4, 5, 6, 7, 8};
    const std::vector<double> y{2, -0.5, 2, -2, 0.5, -0.5, 1, 2, -2};
    // Level 0, band 1: the first pass through 0 (t = 0.8...) is not armed; the dip to -0.5 does
    // not arm; armed at t = 3, passes 0 at 3.8, falls back, passes 0 again at 5 + 1/3, reaches
    // 1 at t = 6: the crossing is the last pass, 5 + 0.5/1.5.
    const auto x = risingCrossings(t, y, 0.0, 1.0);
    ASSERT_EQ(x.size(), 1u);
    EXPECT_DOUBLE_EQ(x[0].time, 5.0 + 0.5 / 1.5);
    EXPECT_EQ(x[0].index, 6u);
}

TEST(Cycles, ConstantSignalOrTooFewCyclesAreErrors) {
    const std::vector<double> t{0, 1, 2, 3}, flat{1, 1, 1, 1};
    EXPECT_THROW(analyzeCycles(t, flat), koppla::Error);
    const auto s = sample(0.25, 1e-3, [](double tt) { return -std::cos(2 * kPi * 10 * tt); });
    // Crossings at 0.025, 0.125, 0.225: two complete cycles, both skipped by default.
    EXPECT_THROW(analyzeCycles(s.t, s.y), koppla::Error);
    CycleOptions one;
    one.skip = 1;
    EXPECT_EQ(analyzeCycles(s.t, s.y, one).counted().size(), 1u);
    EXPECT_FALSE(analyzeCycles(s.t, s.y, one).periodVariation.has_value());
}
