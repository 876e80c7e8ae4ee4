#include "core/analysis/Series.hpp"
#include "core/Error.hpp"
#include "core/Table.hpp"

#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace koppla;
using namespace koppla::analysis;

namespace {

std::string errorOf(auto&& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Series, RmsOfASineOverWholePeriodsIsAmplitudeOverRootTwo) {
    // The trapezoidal rule is exact for sin^2 over whole periods (a trigonometric polynomial of
    // degree 2 sampled more than twice per period).
    const double a = 3.0, f = 23.0;
    std::vector<double> t, y;
    for (int i = 0; i <= 1000; ++i) {
        t.push_back(5.0 / f * i / 1000.0);
        y.push_back(a * std::sin(2 * std::numbers::pi * f * t.back()));
    }
    EXPECT_REL_NEAR(rms(t, y), a / std::sqrt(2.0), 1e-12);
}

TEST(Series, RmsOfARampHasTheTrapezoidalRulesKnownError) {
    // y = t on [0, 1], N intervals of h: the trapezoidal rule overestimates the integral of t^2
    // by exactly (b - a) h^2 f'' / 12 = h^2 / 6.
    const int n = 100;
    const double h = 1.0 / n;
    std::vector<double> t, y;
    for (int i = 0; i <= n; ++i) {
        t.push_back(i * h);
        y.push_back(i * h);
    }
    EXPECT_REL_NEAR(rms(t, y), std::sqrt(1.0 / 3.0 + h * h / 6.0), 1e-13);
}

TEST(Series, RmsWeighsSamplesByTime) {
    // A step sampled unevenly: 1 on [0, 1) then 3 on (1, 4], samples at 0, 0.999999, 1, 4.
    // Integral of y^2 by trapezoids: 1*~1 + 0.5*1e-6*(1 + 9) + 9*3.
    const std::vector<double> t{0.0, 1.0 - 1e-6, 1.0, 4.0}, y{1.0, 1.0, 3.0, 3.0};
    const double integral = (1.0 - 1e-6) + 0.5e-6 * 10.0 + 27.0;
    EXPECT_REL_NEAR(rms(t, y), std::sqrt(integral / 4.0), 1e-14);
}

TEST(Series, InterpolatesLinearlyAndClampsOutside) {
    const std::vector<double> t{0.0, 1.0, 3.0}, y{1.0, 3.0, -1.0};
    EXPECT_DOUBLE_EQ(interpolate(t, y, 0.25), 1.5);
    EXPECT_DOUBLE_EQ(interpolate(t, y, 2.0), 1.0);
    EXPECT_DOUBLE_EQ(interpolate(t, y, 1.0), 3.0);
    EXPECT_DOUBLE_EQ(interpolate(t, y, -5.0), 1.0);
    EXPECT_DOUBLE_EQ(interpolate(t, y, 7.0), -1.0);
}

TEST(Series, CrossingTimeOnAStraightLine) {
    EXPECT_DOUBLE_EQ(crossingTime(1.0, 0.0, 2.0, 4.0, 1.0), 1.25);
    EXPECT_DOUBLE_EQ(crossingTime(1.0, 4.0, 3.0, 0.0, 1.0), 2.5);
}

TEST(Series, Median) {
    const std::vector<double> odd{5.0, 1.0, 4.0, 2.0, 3.0}, even{8.0, 1.0, 3.0, 2.0};
    EXPECT_DOUBLE_EQ(median(odd), 3.0);
    EXPECT_DOUBLE_EQ(median(even), 2.5);
}

TEST(Series, FromKopplaAndHopsanTables) {
    const Table k = parseCsv("time,P#x\n0,1\n0.5,2\n", "k.csv");
    const Series s = seriesFromTable(k, "P#x", "k.csv");
    EXPECT_EQ(s.value, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(s.time, (std::vector<double>{0.0, 0.5}));
    const Table h = parseCsv("P#x,Time\nalias,\nm,s\n7,0\n8,0.1\n", "h.csv");
    EXPECT_EQ(seriesFromTable(h, "P#x", "h.csv").time, (std::vector<double>{0.0, 0.1}));
}

TEST(Series, ErrorsNameTheFileTheColumnAndTheRow) {
    const Table k = parseCsv("time,P#x\n0,1\n0.5,2\n0.5,3\n", "k.csv");
    EXPECT_EQ(errorOf([&] { seriesFromTable(k, "Q#x", "k.csv"); }), "k.csv: no column named 'Q#x'");
    EXPECT_EQ(errorOf([&] { seriesFromTable(k, "P#x", "k.csv"); }),
              "k.csv: signal 'P#x': data row 3: time 0.5 s does not increase (previous row 0.5 s)");
    const Table notime = parseCsv("t,P#x\n0,1\n1,2\n", "n.csv");
    EXPECT_EQ(errorOf([&] { seriesFromTable(notime, "P#x", "n.csv"); }),
              "n.csv: no column named 'time' (or Hopsan's 'Time')");
    const Table one = parseCsv("time,P#x\n0,1\n", "o.csv");
    EXPECT_EQ(errorOf([&] { seriesFromTable(one, "P#x", "o.csv"); }),
              "o.csv: signal 'P#x': 1 samples, need at least 2");
}
