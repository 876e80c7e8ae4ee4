#include "core/analysis/Cycles.hpp"

#include "core/Error.hpp"
#include "core/analysis/Series.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::analysis {

std::vector<Crossing> risingCrossings(std::span<const double> t, std::span<const double> y,
                                      double level, double hysteresis) {
    KOPPLA_ASSERT(t.size() == y.size() && hysteresis >= 0.0);
    std::vector<Crossing> crossings;
    bool armed = false;
    std::optional<Crossing> lastPass; // the latest upward pass through `level` since arming
    for (std::size_t i = 0; i < y.size(); ++i) {
        if (y[i] < level - hysteresis) {
            armed = true;
            lastPass.reset();
            continue;
        }
        if (!armed) continue;
        if (i > 0 && y[i - 1] < level && y[i] >= level)
            lastPass = Crossing{crossingTime(t[i - 1], y[i - 1], t[i], y[i], level), i};
        // With zero hysteresis the pass and the confirmation are the same sample.
        if (y[i] >= level + hysteresis && lastPass) {
            crossings.push_back(*lastPass);
            armed = false;
            lastPass.reset();
        }
    }
    return crossings;
}

namespace {

struct Range {
    double min, max;
};

Range rangeFrom(std::span<const double> y, std::size_t first) {
    const auto [lo, hi] = std::minmax_element(y.begin() + long(first), y.end());
    return {*lo, *hi};
}

std::vector<Cycle> cyclesBetween(std::span<const Crossing> crossings, std::span<const double> y) {
    std::vector<Cycle> cycles;
    for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
        const auto first = y.begin() + long(crossings[k].index);
        const auto last = y.begin() + long(crossings[k + 1].index);
        const auto [lo, hi] = std::minmax_element(first, last);
        cycles.push_back({crossings[k].time, crossings[k + 1].time - crossings[k].time, *lo, *hi});
    }
    return cycles;
}

} // namespace

CycleAnalysis analyzeCycles(std::span<const double> t, std::span<const double> y,
                            const CycleOptions& options) {
    KOPPLA_ASSERT(t.size() == y.size() && !y.empty());
    KOPPLA_CHECK(options.hysteresis >= 0.0 && options.hysteresis < 0.5,
                 "hysteresis {} is not a fraction of the range in [0, 0.5)", options.hysteresis);
    Range range = rangeFrom(y, 0);
    KOPPLA_CHECK(range.max > range.min, "the signal is constant ({}): no cycles", range.min);

    // Pass 1 on the whole range; pass 2 on the range after the transient it found.
    auto crossings = risingCrossings(t, y, 0.5 * (range.min + range.max),
                                     options.hysteresis * (range.max - range.min));
    if (crossings.size() > options.skip + 1) {
        const Range steady = rangeFrom(y, crossings[options.skip].index);
        if (steady.max > steady.min) range = steady;
    }
    CycleAnalysis a;
    a.level = 0.5 * (range.min + range.max);
    a.hysteresis = options.hysteresis * (range.max - range.min);
    a.skip = options.skip;
    crossings = risingCrossings(t, y, a.level, a.hysteresis);
    a.cycles = cyclesBetween(crossings, y);
    KOPPLA_CHECK(a.cycles.size() > options.skip,
                 "{} complete cycle(s) about the mid level {:.6g}, and the first {} are skipped as "
                 "transient: nothing left to measure",
                 a.cycles.size(), a.level, options.skip);

    const auto counted = a.counted();
    double periodSum = 0.0, strokeSum = 0.0;
    for (const auto& c : counted) {
        periodSum += c.period;
        strokeSum += c.stroke();
    }
    a.meanPeriod = periodSum / double(counted.size());
    a.frequency = 1.0 / a.meanPeriod;
    a.meanStroke = strokeSum / double(counted.size());
    for (std::size_t k = 1; k < counted.size(); ++k) {
        const double dp =
            std::fabs(counted[k].period - counted[k - 1].period) / counted[k - 1].period;
        a.periodVariation = std::max(a.periodVariation.value_or(0.0), dp);
        const double s0 = counted[k - 1].stroke();
        const double ds = s0 > 0.0 ? std::fabs(counted[k].stroke() - s0) / s0 : 0.0;
        a.strokeVariation = std::max(a.strokeVariation.value_or(0.0), ds);
    }
    return a;
}

} // namespace koppla::analysis
