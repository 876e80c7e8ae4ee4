#include "core/analysis/Peaks.hpp"

#include "core/Error.hpp"
#include "core/analysis/Series.hpp"

#include <algorithm>

namespace koppla::analysis {

PeakAnalysis findPeaks(std::span<const double> t, std::span<const double> y,
                       const PeakOptions& options) {
    KOPPLA_ASSERT(t.size() == y.size() && !y.empty());
    PeakAnalysis a;
    a.baseline = options.baseline ? *options.baseline : median(y);
    const double max = *std::max_element(y.begin(), y.end());
    a.threshold = options.threshold ? *options.threshold : a.baseline + 0.5 * (max - a.baseline);

    // Each run of samples above the threshold is one peak, at its first largest sample.
    for (std::size_t i = 0; i < y.size();) {
        if (!(y[i] > a.threshold)) {
            ++i;
            continue;
        }
        std::size_t top = i;
        for (; i < y.size() && y[i] > a.threshold; ++i)
            if (y[i] > y[top]) top = i;
        a.peaks.push_back({t[top], y[top], y[top] - a.baseline, top, {}, {}});
    }

    for (std::size_t k = 0; k < a.peaks.size(); ++k) {
        Peak& p = a.peaks[k];
        if (!(p.height > 0.0)) continue; // below the baseline: no half height to measure
        const double half = a.baseline + 0.5 * p.height;
        const std::size_t lower = k > 0 ? a.peaks[k - 1].index : 0;
        const std::size_t upper = k + 1 < a.peaks.size() ? a.peaks[k + 1].index : y.size() - 1;
        std::size_t j = p.index;
        while (j > lower && y[j - 1] > half) --j;
        if (j > lower)
            p.rise = crossingTime(t[j - 1], y[j - 1], t[j], y[j], half); // y[j-1] <= half
        j = p.index;
        while (j < upper && y[j + 1] > half) ++j;
        if (j < upper)
            p.fall = crossingTime(t[j], y[j], t[j + 1], y[j + 1], half); // y[j+1] <= half
    }
    return a;
}

} // namespace koppla::analysis
