#include "core/analysis/Series.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::analysis {

Series seriesFromTable(const Table& table, std::string_view signal, std::string_view origin) {
    auto timeColumn = table.find("time");
    if (!timeColumn) timeColumn = table.find("Time");
    KOPPLA_CHECK(timeColumn.has_value(), "{}: no column named 'time' (or Hopsan's 'Time')", origin);
    const std::size_t valueColumn = table.require(signal, origin);
    Series s{std::string(signal), table.columns[*timeColumn], table.columns[valueColumn]};
    checkSeries(s.time, s.value, fmt::format("{}: signal '{}'", origin, signal));
    return s;
}

void checkSeries(std::span<const double> t, std::span<const double> y, std::string_view context) {
    KOPPLA_CHECK(t.size() == y.size(), "{}: {} times but {} values", context, t.size(), y.size());
    KOPPLA_CHECK(t.size() >= 2, "{}: {} samples, need at least 2", context, t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        KOPPLA_CHECK(std::isfinite(t[i]) && std::isfinite(y[i]), "{}: data row {}: not finite",
                     context, i + 1);
        KOPPLA_CHECK(i == 0 || t[i] > t[i - 1],
                     "{}: data row {}: time {} s does not increase (previous row {} s)", context,
                     i + 1, t[i], t[i - 1]);
    }
}

double interpolate(std::span<const double> t, std::span<const double> y, double tq) {
    KOPPLA_ASSERT(!t.empty() && t.size() == y.size());
    if (tq <= t.front()) return y.front();
    if (tq >= t.back()) return y.back();
    const auto it = std::upper_bound(t.begin(), t.end(), tq); // t[i - 1] <= tq < t[i]
    const std::size_t i = std::size_t(it - t.begin());
    const double w = (tq - t[i - 1]) / (t[i] - t[i - 1]);
    return y[i - 1] + w * (y[i] - y[i - 1]);
}

double crossingTime(double t0, double y0, double t1, double y1, double level) {
    KOPPLA_ASSERT(y0 != y1);
    return t0 + (t1 - t0) * (level - y0) / (y1 - y0);
}

double rms(std::span<const double> t, std::span<const double> y) {
    KOPPLA_ASSERT(t.size() == y.size() && t.size() >= 2 && t.back() > t.front());
    double integral = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i)
        integral += 0.5 * (t[i] - t[i - 1]) * (y[i - 1] * y[i - 1] + y[i] * y[i]);
    return std::sqrt(integral / (t.back() - t.front()));
}

double median(std::span<const double> y) {
    KOPPLA_ASSERT(!y.empty());
    std::vector<double> v(y.begin(), y.end());
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + long(mid), v.end());
    if (v.size() % 2 == 1) return v[mid];
    const double upper = v[mid];
    const double lower = *std::max_element(v.begin(), v.begin() + long(mid));
    return 0.5 * (lower + upper);
}

} // namespace koppla::analysis
