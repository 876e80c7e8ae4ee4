#include "core/analysis/Peaks.hpp"

#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace koppla::analysis;

namespace {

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

// A triangle of height h with its apex at tc, rising over `up` and falling over `down` seconds.
double triangle(double t, double tc, double h, double up, double down) {
    if (t <= tc) return t > tc - up ? h * (t - (tc - up)) / up : 0.0;
    return t < tc + down ? h * ((tc + down) - t) / down : 0.0;
}

} // namespace

// Pressure-like pulses on a 1e5 Pa base: Gaussians p = b + H exp(-(t - tc)^2 / (2 s^2)) with
// full width at half height 2 sqrt(2 ln 2) s, off the sampling grid, 40 ms apart.
TEST(Peaks, GaussianPulsesGiveTheirFullWidthAtHalfHeight) {
    const double b = 1e5, dt = 1e-5;
    const std::vector<double> centre{0.0123, 0.0523 + 3.3e-6, 0.0923 + 7.1e-6};
    const std::vector<double> height{10e6, 12e6, 14e6};
    const std::vector<double> sigma{0.4e-3, 0.5e-3, 0.6e-3};
    const auto s = sample(0.12, dt, [&](double t) {
        double p = b;
        for (std::size_t k = 0; k < centre.size(); ++k)
            p += height[k] * std::exp(-std::pow(t - centre[k], 2) / (2 * sigma[k] * sigma[k]));
        return p;
    });
    const PeakAnalysis r = findPeaks(s.t, s.y);
    // The median sample lies > 10 ms = 16 sigma from every pulse: the base exactly.
    EXPECT_DOUBLE_EQ(r.baseline, b);
    // Halfway to the largest sample, which is at most dt/2 off the tallest pulse's top.
    const double tallTopError =
        14e6 * (1 - std::exp(-std::pow(dt / 2, 2) / (2 * std::pow(0.6e-3, 2))));
    EXPECT_NEAR(r.threshold, b + 0.5 * 14e6, tallTopError / 2);
    ASSERT_EQ(r.peaks.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
        const Peak& p = r.peaks[k];
        const double fwhm = 2 * std::sqrt(2 * std::log(2.0)) * sigma[k];
        // The largest sample is within dt/2 of the top: H (1 - exp(-(dt/2)^2 / (2 s^2))) low.
        const double topError =
            height[k] * (1 - std::exp(-std::pow(dt / 2, 2) / (2 * std::pow(sigma[k], 2))));
        EXPECT_NEAR(p.time, centre[k], dt / 2);
        EXPECT_LE(p.value, b + height[k]);
        EXPECT_GE(p.value, b + height[k] - topError);
        EXPECT_DOUBLE_EQ(p.height, p.value - b);
        // Width error: the half level is low by topError / 2, which moves each crossing by
        // (topError / 2) / slope, slope = 0.5 H x / s^2 at x = fwhm / 2; the chord between two
        // samples is off by at most |p''| dt^2 / 8, and |p''| < 0.25 H / s^2 within a sample of
        // half height (0.193 H / s^2 at it).
        const double slope = 0.5 * height[k] * (fwhm / 2) / std::pow(sigma[k], 2);
        const double chord = 0.25 * height[k] / std::pow(sigma[k], 2) * dt * dt / 8;
        const double crossingError = (topError / 2 + chord) / slope;
        ASSERT_TRUE(p.width() && p.centre());
        EXPECT_NEAR(*p.width(), fwhm, 2 * crossingError);
        EXPECT_NEAR(*p.centre(), centre[k], crossingError);
        EXPECT_NEAR(*p.rise, centre[k] - fwhm / 2, crossingError);
    }
}

// Triangles: linear flanks make the interpolated crossings exact, and with the apexes on
// samples the heights are exact too. FWHM = (up + down) / 2, centre = tc + (down - up) / 4.
TEST(Peaks, TriangularPulsesExactly) {
    const double dt = 1e-4;
    const auto s = sample(0.1, dt, [&](double t) {
        return 2.0 + triangle(t, 0.02, 5.0, 0.003, 0.001) + triangle(t, 0.06, 4.0, 0.002, 0.006);
    });
    const PeakAnalysis r = findPeaks(s.t, s.y);
    EXPECT_DOUBLE_EQ(r.baseline, 2.0);
    ASSERT_EQ(r.peaks.size(), 2u); // threshold 2 + 2.5: the 4-high triangle reaches 6 > 4.5
    EXPECT_NEAR(r.peaks[0].value, 7.0, 1e-12);
    EXPECT_NEAR(r.peaks[0].time, 0.02, 1e-12);
    EXPECT_NEAR(*r.peaks[0].width(), 0.002, 1e-12);
    EXPECT_NEAR(*r.peaks[0].centre(), 0.02 + (0.001 - 0.003) / 4, 1e-12);
    EXPECT_NEAR(r.peaks[1].height, 4.0, 1e-12);
    EXPECT_NEAR(*r.peaks[1].width(), 0.004, 1e-12);
    EXPECT_NEAR(*r.peaks[1].rise, 0.06 - 0.001, 1e-12);
    EXPECT_NEAR(*r.peaks[1].fall, 0.06 + 0.003, 1e-12);
}

TEST(Peaks, ThresholdAndBaselineOptions) {
    const double dt = 1e-4;
    const auto s = sample(0.1, dt, [&](double t) {
        return triangle(t, 0.02, 5.0, 0.002, 0.002) + triangle(t, 0.05, 2.0, 0.002, 0.002) +
               triangle(t, 0.08, 1.0, 0.002, 0.002);
    });
    PeakOptions o;
    o.threshold = 1.5;
    const PeakAnalysis r = findPeaks(s.t, s.y, o);
    ASSERT_EQ(r.peaks.size(), 2u);
    EXPECT_NEAR(r.peaks[1].time, 0.05, 1e-12);
    EXPECT_NEAR(*r.peaks[1].width(), 0.002, 1e-12);
    // Half height measured from a baseline of 1 is 1 + (2 - 1) / 2 = 1.5, which the 2-high
    // triangle of half-base 2 ms passes 2 ms * (1 - 1.5 / 2) = 0.5 ms either side of its apex.
    o.baseline = 1.0;
    const PeakAnalysis rb = findPeaks(s.t, s.y, o);
    EXPECT_NEAR(rb.peaks[1].height, 1.0, 1e-12);
    EXPECT_NEAR(*rb.peaks[1].width(), 0.001, 1e-12);
}

// Two triangles (height 1, half-base 1) 1.4 apart: between them the sum never drops below 0.6,
// so with a threshold of 0.8 they are two peaks whose facing half-height passes (0.5) do not
// exist, while the outer ones do: at 0.5 and 2.9.
TEST(Peaks, WidthUndefinedWhereTheSignalStaysAboveHalfHeight) {
    const auto s = sample(3.0, 0.01, [&](double t) {
        return triangle(t, 1.0, 1.0, 1.0, 1.0) + triangle(t, 2.4, 1.0, 1.0, 1.0);
    });
    PeakOptions o;
    o.threshold = 0.8;
    o.baseline = 0.0;
    const PeakAnalysis r = findPeaks(s.t, s.y, o);
    ASSERT_EQ(r.peaks.size(), 2u);
    EXPECT_NEAR(*r.peaks[0].rise, 0.5, 1e-9);
    EXPECT_FALSE(r.peaks[0].fall.has_value());
    EXPECT_FALSE(r.peaks[1].rise.has_value());
    EXPECT_NEAR(*r.peaks[1].fall, 2.9, 1e-9);
    EXPECT_FALSE(r.peaks[0].width().has_value());
}

TEST(Peaks, PeakCutOffByTheEndOfTheDataHasNoFall) {
    const auto s = sample(0.05, 1e-3, [&](double t) { return triangle(t, 0.05, 1.0, 0.01, 0.01); });
    PeakOptions o;
    o.baseline = 0.0;
    const PeakAnalysis r = findPeaks(s.t, s.y, o);
    ASSERT_EQ(r.peaks.size(), 1u);
    EXPECT_NEAR(*r.peaks[0].rise, 0.045, 1e-12);
    EXPECT_FALSE(r.peaks[0].fall.has_value());
}

TEST(Peaks, ConstantSignalHasNoPeaks) {
    const std::vector<double> t{0, 1, 2}, y{3, 3, 3};
    const PeakAnalysis r = findPeaks(t, y);
    EXPECT_TRUE(r.peaks.empty());
    EXPECT_DOUBLE_EQ(r.threshold, 3.0);
}
