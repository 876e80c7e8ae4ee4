#pragma once
// A sampled signal y(t) and the numerical tools the analyses share (docs/cli.md, "koppla
// analyze"): checks, linear interpolation, crossing times, the time-weighted RMS, the median.

#include "core/Table.hpp"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::analysis {

// One signal of a results table: its samples and their times, which strictly increase.
struct Series {
    std::string name;
    std::vector<double> time;  // [s]
    std::vector<double> value; // in the signal's (SI) unit
};

// The time column (`time` as koppla writes it, or `Time` as Hopsan does) and the column `signal`
// of `table`. A koppla::Error naming `origin` if a column is missing or checkSeries() fails.
Series seriesFromTable(const Table& table, std::string_view signal, std::string_view origin);

// At least two samples, as many times as values, times strictly increasing. Errors name
// `context` and the offending row (1-based, counting data rows only).
void checkSeries(std::span<const double> t, std::span<const double> y, std::string_view context);

// y at tq by linear interpolation; tq is clamped to [t.front(), t.back()].
double interpolate(std::span<const double> t, std::span<const double> y, double tq);

// The time at which the straight line from (t0, y0) to (t1, y1) passes `level`; y0 != y1.
double crossingTime(double t0, double y0, double t1, double y1, double level);

// Root mean square over time, sqrt(1/(t_N - t_0) * integral of y^2 dt), the integral by the
// trapezoidal rule; weighting by time keeps it fair when the sampling is not uniform (Hopsan logs
// on the step grid, so log intervals differ by a step).
double rms(std::span<const double> t, std::span<const double> y);

// The median of the values (the mean of the two middle ones for an even count); y not empty.
double median(std::span<const double> y);

} // namespace koppla::analysis
