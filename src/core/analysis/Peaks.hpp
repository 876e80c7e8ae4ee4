#pragma once
// The peaks of a pressure-like signal and their full width at half height (docs/cli.md,
// "koppla analyze peaks").
//
// The baseline is the signal's median (the level a pressure sits at between short peaks), unless
// given. A peak is each maximal run of consecutive samples above the threshold (default: halfway
// from the baseline to the signal's maximum); its time and value are those of its largest sample.
// Its half height is baseline + (value - baseline) / 2, and its full width at half height runs
// from the last upward pass through the half height before the maximum to the first downward
// pass after it, both linearly interpolated between samples; the search stops at the neighbouring
// peaks' maxima (a width is undefined where the signal does not drop to half height between two
// peaks, or before the data begin or end).

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace koppla::analysis {

struct PeakOptions {
    std::optional<double> threshold; // default: baseline + (max - baseline) / 2
    std::optional<double> baseline;  // default: the median of the signal
};

struct Peak {
    double time;   // [s] of the largest sample
    double value;  // the largest sample
    double height; // value - baseline
    std::size_t index;
    std::optional<double> rise; // [s] upward pass through the half height
    std::optional<double> fall; // [s] downward pass through the half height
    std::optional<double> width() const {
        if (rise && fall) return *fall - *rise;
        return std::nullopt;
    }
    // The middle of the half-height window: a timing less sensitive to sampling than the
    // largest sample's time.
    std::optional<double> centre() const {
        if (rise && fall) return 0.5 * (*rise + *fall);
        return std::nullopt;
    }
};

struct PeakAnalysis {
    double baseline = 0.0;
    double threshold = 0.0;
    std::vector<Peak> peaks; // in time order
};

// The peaks of y(t) (checkSeries() holds). No peaks is not an error.
PeakAnalysis findPeaks(std::span<const double> t, std::span<const double> y,
                       const PeakOptions& options = {});

} // namespace koppla::analysis
