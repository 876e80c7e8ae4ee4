#pragma once
// Two runs of one signal side by side (docs/cli.md, "koppla analyze compare"): the time shift
// between their matching events, the paper's delta (Andersson et al., Figure 8), and the RMS
// difference on a common time base.

#include "core/analysis/Cycles.hpp"
#include "core/analysis/Peaks.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace koppla::analysis {

enum class EventKind {
    Peaks,  // the centres of the peaks' half-height windows (their largest samples if undefined)
    Cycles, // the rising mid-level crossings that start the cycles
};

struct CompareOptions {
    EventKind events = EventKind::Peaks;
    PeakOptions peaks;   // baseline and threshold from run A, applied to both runs
    CycleOptions cycles; // level and dead band from run A, applied to both runs
};

// One event found in both runs; shift > 0 when B lags A.
struct EventShift {
    std::size_t indexA, indexB; // into each run's own event list
    double timeA, timeB;        // [s]
    double shift() const { return timeB - timeA; }
};

struct SignalDifference {
    double start = 0.0, end = 0.0; // [s] the overlap of the two runs
    std::size_t samples = 0;       // of A within the overlap
    double rms = 0.0;              // sqrt(mean of (yA - yB)^2) over those samples, B interpolated
    double maxAbs = 0.0;
    double rmsA = 0.0; // sqrt(mean of yA^2) over the same samples, for scale
};

struct Comparison {
    EventKind events = EventKind::Peaks;
    double baseline = 0.0, threshold = 0.0; // peaks
    double level = 0.0, hysteresis = 0.0;   // cycles
    std::size_t eventsA = 0, eventsB = 0;
    std::vector<EventShift> matches;    // in time order
    std::optional<std::size_t> largest; // the match with the largest |shift|
    SignalDifference difference;
};

// Pairs events that are each other's nearest (sorted times), and closer than half the spacing
// of the neighbouring events, so that a peak missing in one run leaves its partner unmatched.
std::vector<EventShift> matchEvents(std::span<const double> a, std::span<const double> b);

// B interpolated onto A's sample times over the overlap; Error if the runs do not overlap.
SignalDifference signalDifference(std::span<const double> tA, std::span<const double> yA,
                                  std::span<const double> tB, std::span<const double> yB);

// Both series satisfy checkSeries().
Comparison compareRuns(std::span<const double> tA, std::span<const double> yA,
                       std::span<const double> tB, std::span<const double> yB,
                       const CompareOptions& options = {});

} // namespace koppla::analysis
