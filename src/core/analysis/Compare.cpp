#include "core/analysis/Compare.hpp"

#include "core/Error.hpp"
#include "core/analysis/Series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace koppla::analysis {

namespace {

// Index of the element of sorted `v` nearest to x; v not empty.
std::size_t nearest(std::span<const double> v, double x) {
    const auto it = std::lower_bound(v.begin(), v.end(), x);
    if (it == v.begin()) return 0;
    if (it == v.end()) return v.size() - 1;
    const std::size_t i = std::size_t(it - v.begin());
    return (x - v[i - 1] <= v[i] - x) ? i - 1 : i;
}

// Half the distance to the nearer neighbour of v[i]; infinite for a lone event.
double halfSpacing(std::span<const double> v, std::size_t i) {
    double d = std::numeric_limits<double>::infinity();
    if (i > 0) d = std::min(d, v[i] - v[i - 1]);
    if (i + 1 < v.size()) d = std::min(d, v[i + 1] - v[i]);
    return 0.5 * d;
}

} // namespace

std::vector<EventShift> matchEvents(std::span<const double> a, std::span<const double> b) {
    std::vector<EventShift> matches;
    if (a.empty() || b.empty()) return matches;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const std::size_t j = nearest(b, a[i]);
        if (nearest(a, b[j]) != i) continue;
        const double gap = std::fabs(b[j] - a[i]);
        if (gap < halfSpacing(a, i) && gap < halfSpacing(b, j))
            matches.push_back({i, j, a[i], b[j]});
    }
    return matches;
}

SignalDifference signalDifference(std::span<const double> tA, std::span<const double> yA,
                                  std::span<const double> tB, std::span<const double> yB) {
    SignalDifference d;
    d.start = std::max(tA.front(), tB.front());
    d.end = std::min(tA.back(), tB.back());
    KOPPLA_CHECK(d.end > d.start,
                 "the runs do not overlap in time (A: {} s to {} s, B: {} s to {} s)", tA.front(),
                 tA.back(), tB.front(), tB.back());
    double sum = 0.0, sumA = 0.0;
    for (std::size_t i = 0; i < tA.size(); ++i) {
        if (tA[i] < d.start || tA[i] > d.end) continue;
        const double diff = yA[i] - interpolate(tB, yB, tA[i]);
        sum += diff * diff;
        sumA += yA[i] * yA[i];
        d.maxAbs = std::max(d.maxAbs, std::fabs(diff));
        ++d.samples;
    }
    KOPPLA_CHECK(d.samples > 0, "no sample of run A lies in the overlap {} s to {} s", d.start,
                 d.end);
    d.rms = std::sqrt(sum / double(d.samples));
    d.rmsA = std::sqrt(sumA / double(d.samples));
    return d;
}

Comparison compareRuns(std::span<const double> tA, std::span<const double> yA,
                       std::span<const double> tB, std::span<const double> yB,
                       const CompareOptions& options) {
    Comparison c;
    c.events = options.events;
    if (options.events == EventKind::Peaks) {
        const PeakAnalysis a = findPeaks(tA, yA, options.peaks);
        PeakOptions same;
        same.baseline = a.baseline;
        same.threshold = a.threshold;
        const PeakAnalysis b = findPeaks(tB, yB, same);
        c.baseline = a.baseline;
        c.threshold = a.threshold;
        c.eventsA = a.peaks.size();
        c.eventsB = b.peaks.size();
        // Match on the largest samples (always defined), time by the window centres when both
        // peaks have one.
        std::vector<double> topA, topB;
        for (const auto& p : a.peaks) topA.push_back(p.time);
        for (const auto& p : b.peaks) topB.push_back(p.time);
        c.matches = matchEvents(topA, topB);
        for (auto& m : c.matches) {
            const auto ca = a.peaks[m.indexA].centre(), cb = b.peaks[m.indexB].centre();
            if (ca && cb) {
                m.timeA = *ca;
                m.timeB = *cb;
            }
        }
    } else {
        const CycleAnalysis a = analyzeCycles(tA, yA, options.cycles);
        c.level = a.level;
        c.hysteresis = a.hysteresis;
        std::vector<double> eventsA, eventsB;
        for (const auto& x : risingCrossings(tA, yA, a.level, a.hysteresis))
            eventsA.push_back(x.time);
        for (const auto& x : risingCrossings(tB, yB, a.level, a.hysteresis))
            eventsB.push_back(x.time);
        c.eventsA = eventsA.size();
        c.eventsB = eventsB.size();
        c.matches = matchEvents(eventsA, eventsB);
    }
    for (std::size_t k = 0; k < c.matches.size(); ++k)
        if (!c.largest ||
            std::fabs(c.matches[k].shift()) > std::fabs(c.matches[*c.largest].shift()))
            c.largest = k;
    c.difference = signalDifference(tA, yA, tB, yB);
    return c;
}

} // namespace koppla::analysis
