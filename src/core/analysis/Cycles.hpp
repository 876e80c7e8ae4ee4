#pragma once
// Splitting a periodic signal (a piston position, a valve spool) into cycles (docs/cli.md,
// "koppla analyze cycles").
//
// A cycle starts where the signal rises through its mid level and ends where it next does. The
// mid level is (min + max) / 2 of the signal after the transient, found in two passes: pass 1
// takes the range of the whole signal, pass 2 the range from the start of the first counted
// cycle of pass 1 on, and the cycles are those of pass 2. A dead band of +/- hysteresis around
// the level keeps noise from counting as crossings (see risingCrossings()).

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace koppla::analysis {

struct CycleOptions {
    std::size_t skip =
        2; // cycles left out of the summary as transient (the paper: steady from the third)
    double hysteresis = 0.1; // half-width of the dead band, as a fraction of the signal's range
};

// An upward pass through a level: its interpolated time and the first sample at or above it.
struct Crossing {
    double time;       // [s]
    std::size_t index; // y[index - 1] < level <= y[index]
};

struct Cycle {
    double start;  // [s] rising crossing of the level
    double period; // [s] to the next rising crossing
    double min;    // smallest and largest sample in [start, start + period)
    double max;
    double frequency() const { return 1.0 / period; }
    double stroke() const { return max - min; }
};

struct CycleAnalysis {
    double level = 0.0;      // the mid level
    double hysteresis = 0.0; // the dead band's half-width, in the signal's unit
    std::size_t skip = 0;
    std::vector<Cycle> cycles; // every complete cycle, the `skip` transient ones first
    // Over the counted cycles cycles[skip..]:
    double meanPeriod = 0.0; // [s]
    double frequency = 0.0;  // 1 / meanPeriod [Hz]: counted cycles per second
    double meanStroke = 0.0; // mean of max - min
    // Largest relative change between consecutive counted cycles, |P[k+1] - P[k]| / P[k]; empty
    // with fewer than two counted cycles.
    std::optional<double> periodVariation;
    std::optional<double> strokeVariation;

    std::span<const Cycle> counted() const { return std::span(cycles).subspan(skip); }
};

// Upward passes through `level` with a dead band: the signal must first fall below
// level - hysteresis (which arms the detector), then rise to level + hysteresis; the crossing is
// the last upward pass through `level` before that, its time linearly interpolated between the
// two samples around it. A pass that does not reach level + hysteresis (noise) does not count.
std::vector<Crossing> risingCrossings(std::span<const double> t, std::span<const double> y,
                                      double level, double hysteresis);

// The cycles of y(t) (checkSeries() holds). A koppla::Error if the signal is constant or has no
// more than `skip` complete cycles.
CycleAnalysis analyzeCycles(std::span<const double> t, std::span<const double> y,
                            const CycleOptions& options = {});

} // namespace koppla::analysis
