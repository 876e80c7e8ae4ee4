#include "AnalyzeCommands.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "core/analysis/Compare.hpp"
#include "core/analysis/Cycles.hpp"
#include "core/analysis/Peaks.hpp"
#include "core/analysis/Series.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

namespace koppla::app {

namespace {

using namespace koppla::analysis;

struct AnalyzeOptions {
    std::string file;  // RESULTS.csv, or run A
    std::string fileB; // compare: run B
    std::string signal;
    std::string signalB; // compare: the column in B, if named differently
    std::string json;
    std::string events = "peaks";
    std::size_t skip = 2;
    double hysteresis = 0.1;
    std::optional<double> above;
    std::optional<double> baseline;
};

Series loadSeries(const std::string& file, const std::string& signal) {
    return seriesFromTable(readCsv(file), signal, file);
}

// Analysis errors (too few cycles, no overlap) name the file and the signal.
template <class F>
auto inSignal(const std::string& file, const std::string& signal, F&& f) {
    try {
        return f();
    } catch (const Error& e) {
        throw Error(fmt::format("{}: signal '{}': {}", file, signal, e.what()));
    }
}

nlohmann::json orNull(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string cell(const std::optional<double>& v, std::string_view format = "{:.6g}") {
    if (!v) return "-";
    const double x = *v;
    return fmt::vformat(format, fmt::make_format_args(x));
}

std::string percent(const std::optional<double>& v) {
    return v ? fmt::format("{:.3f} %", *v * 100.0) : std::string("- (fewer than two cycles)");
}

void checkOptions(const AnalyzeOptions& o) {
    KOPPLA_CHECK(o.hysteresis >= 0.0 && o.hysteresis < 0.5,
                 "--hysteresis: expected a fraction of the signal's range in [0, 0.5), got {}",
                 o.hysteresis);
    KOPPLA_CHECK(!o.above || std::isfinite(*o.above), "--above: not a finite number");
    KOPPLA_CHECK(!o.baseline || std::isfinite(*o.baseline), "--baseline: not a finite number");
}

void describeSeries(std::string_view what, const Series& s, const std::string& file) {
    fmt::print("{} of {} in {} ({} samples, {:g} s to {:g} s)\n", what, s.name, file, s.time.size(),
               s.time.front(), s.time.back());
}

void cyclesCommand(const AnalyzeOptions& o) {
    checkOptions(o);
    const Series s = loadSeries(o.file, o.signal);
    CycleOptions co;
    co.skip = o.skip;
    co.hysteresis = o.hysteresis;
    const CycleAnalysis r =
        inSignal(o.file, o.signal, [&] { return analyzeCycles(s.time, s.value, co); });

    describeSeries("cycles", s, o.file);
    fmt::print("a cycle starts where the signal rises through the mid level {:.6g} "
               "(dead band +-{:.3g})\n",
               r.level, r.hysteresis);
    fmt::print("{:>5} {:>12} {:>12} {:>10} {:>12} {:>12} {:>12}\n", "cycle", "start [s]",
               "period [s]", "freq [Hz]", "min", "max", "stroke");
    nlohmann::json cycles = nlohmann::json::array();
    for (std::size_t k = 0; k < r.cycles.size(); ++k) {
        const Cycle& c = r.cycles[k];
        fmt::print("{:>5} {:>12.6f} {:>12.6g} {:>10.4f} {:>12.6g} {:>12.6g} {:>12.6g}{}\n", k + 1,
                   c.start, c.period, c.frequency(), c.min, c.max, c.stroke(),
                   k < r.skip ? "  (transient, skipped)" : "");
        cycles.push_back({{"index", k + 1},
                          {"start_s", c.start},
                          {"period_s", c.period},
                          {"frequency_hz", c.frequency()},
                          {"min", c.min},
                          {"max", c.max},
                          {"stroke", c.stroke()},
                          {"skipped", k < r.skip}});
    }
    fmt::print("over cycles {} to {} ({} cycles):\n", r.skip + 1, r.cycles.size(),
               r.counted().size());
    fmt::print("  frequency         {:.4f} Hz (mean period {:.6g} s)\n", r.frequency, r.meanPeriod);
    fmt::print("  stroke            {:.6g} (mean of max - min)\n", r.meanStroke);
    fmt::print("  period variation  {}\n", percent(r.periodVariation));
    fmt::print("  stroke variation  {}\n", percent(r.strokeVariation));

    if (!o.json.empty()) {
        nlohmann::json j;
        j["file"] = o.file;
        j["signal"] = o.signal;
        j["level"] = r.level;
        j["hysteresis"] = r.hysteresis;
        j["skip"] = r.skip;
        j["cycles_counted"] = r.counted().size();
        j["frequency_hz"] = r.frequency;
        j["period_s"] = r.meanPeriod;
        j["stroke"] = r.meanStroke;
        j["period_variation"] = orNull(r.periodVariation);
        j["stroke_variation"] = orNull(r.strokeVariation);
        j["cycles"] = cycles;
        writeTextFile(o.json, j.dump(2) + "\n");
    }
}

PeakOptions peakOptions(const AnalyzeOptions& o) {
    PeakOptions po;
    po.threshold = o.above;
    po.baseline = o.baseline;
    return po;
}

void peaksCommand(const AnalyzeOptions& o) {
    checkOptions(o);
    const Series s = loadSeries(o.file, o.signal);
    const PeakAnalysis r = findPeaks(s.time, s.value, peakOptions(o));

    describeSeries("peaks", s, o.file);
    fmt::print("baseline {:.6g} ({}), threshold {:.6g} ({}); width at half height above the "
               "baseline\n",
               r.baseline, o.baseline ? "--baseline" : "the median", r.threshold,
               o.above ? "--above" : "halfway from the baseline to the maximum");
    nlohmann::json peaks = nlohmann::json::array();
    if (r.peaks.empty())
        fmt::print("no peaks above {:.6g}\n", r.threshold);
    else
        fmt::print("{:>5} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "peak", "time [s]", "value",
                   "height", "FWHM [s]", "rise [s]", "fall [s]");
    for (std::size_t k = 0; k < r.peaks.size(); ++k) {
        const Peak& p = r.peaks[k];
        fmt::print("{:>5} {:>12.6f} {:>12.6g} {:>12.6g} {:>12} {:>12} {:>12}\n", k + 1, p.time,
                   p.value, p.height, cell(p.width()), cell(p.rise, "{:.6f}"),
                   cell(p.fall, "{:.6f}"));
        peaks.push_back({{"index", k + 1},
                         {"time_s", p.time},
                         {"amplitude", p.value},
                         {"height", p.height},
                         {"fwhm_s", orNull(p.width())},
                         {"rise_s", orNull(p.rise)},
                         {"fall_s", orNull(p.fall)},
                         {"centre_s", orNull(p.centre())}});
    }
    if (!o.json.empty()) {
        nlohmann::json j;
        j["file"] = o.file;
        j["signal"] = o.signal;
        j["baseline"] = r.baseline;
        j["threshold"] = r.threshold;
        j["count"] = r.peaks.size();
        j["peaks"] = peaks;
        writeTextFile(o.json, j.dump(2) + "\n");
    }
}

void compareCommand(const AnalyzeOptions& o) {
    checkOptions(o);
    const std::string signalB = o.signalB.empty() ? o.signal : o.signalB;
    const Series a = loadSeries(o.file, o.signal);
    const Series b = loadSeries(o.fileB, signalB);
    CompareOptions co;
    co.events = o.events == "cycles" ? EventKind::Cycles : EventKind::Peaks;
    co.peaks = peakOptions(o);
    co.cycles.skip = o.skip;
    co.cycles.hysteresis = o.hysteresis;
    const Comparison c = inSignal(
        o.file, o.signal, [&] { return compareRuns(a.time, a.value, b.time, b.value, co); });

    fmt::print("compare {} (A: {}) with {} (B: {})\n", o.signal, o.file, signalB, o.fileB);
    if (co.events == EventKind::Peaks)
        fmt::print("events: peaks above {:.6g} (baseline {:.6g}, both from A), timed by the centre "
                   "of their half-height window\n",
                   c.threshold, c.baseline);
    else
        fmt::print("events: rising crossings of A's mid level {:.6g} (dead band +-{:.3g})\n",
                   c.level, c.hysteresis);
    fmt::print("{:>5} {:>12} {:>12} {:>12}\n", "event", "A [s]", "B [s]", "shift [us]");
    nlohmann::json shifts = nlohmann::json::array();
    for (const auto& m : c.matches) {
        fmt::print("{:>5} {:>12.6f} {:>12.6f} {:>12.3f}\n", m.indexA + 1, m.timeA, m.timeB,
                   m.shift() * 1e6);
        shifts.push_back({{"index_a", m.indexA + 1},
                          {"index_b", m.indexB + 1},
                          {"time_a_s", m.timeA},
                          {"time_b_s", m.timeB},
                          {"shift_s", m.shift()}});
    }
    fmt::print("matched {} events (A has {}, B has {}); shift = B - A, positive when B lags\n",
               c.matches.size(), c.eventsA, c.eventsB);
    std::optional<double> largest, first, secondLast;
    if (c.largest) {
        const EventShift& m = c.matches[*c.largest];
        largest = m.shift();
        fmt::print("largest shift     {:.3f} us at event {} (t = {:.6f} s)\n", m.shift() * 1e6,
                   m.indexA + 1, m.timeA);
        first = c.matches.front().shift();
        if (c.matches.size() >= 2) secondLast = c.matches[c.matches.size() - 2].shift();
        fmt::print("first, second-last {} us, {} us\n", cell(*first * 1e6, "{:.3f}"),
                   secondLast ? fmt::format("{:.3f}", *secondLast * 1e6) : std::string("-"));
    }
    const SignalDifference& d = c.difference;
    fmt::print("RMS difference    {:.6g} over {:g} s to {:g} s ({} samples of A, B interpolated; "
               "RMS of A {:.6g})\n",
               d.rms, d.start, d.end, d.samples, d.rmsA);
    fmt::print("max |A - B|       {:.6g}\n", d.maxAbs);

    if (!o.json.empty()) {
        nlohmann::json j;
        j["file_a"] = o.file;
        j["file_b"] = o.fileB;
        j["signal_a"] = o.signal;
        j["signal_b"] = signalB;
        j["events"] = o.events;
        if (co.events == EventKind::Peaks) {
            j["baseline"] = c.baseline;
            j["threshold"] = c.threshold;
        } else {
            j["level"] = c.level;
            j["hysteresis"] = c.hysteresis;
        }
        j["events_a"] = c.eventsA;
        j["events_b"] = c.eventsB;
        j["matched"] = c.matches.size();
        j["shifts"] = shifts;
        j["max_shift_s"] = orNull(largest);
        j["first_shift_s"] = orNull(first);
        j["second_last_shift_s"] = orNull(secondLast);
        j["rms_difference"] = d.rms;
        j["max_abs_difference"] = d.maxAbs;
        j["rms_a"] = d.rmsA;
        j["overlap_start_s"] = d.start;
        j["overlap_end_s"] = d.end;
        j["samples"] = d.samples;
        writeTextFile(o.json, j.dump(2) + "\n");
    }
}

void addSignalOptions(CLI::App* cmd, AnalyzeOptions& o) {
    cmd->add_option("--signal", o.signal, "Column to analyse (Component#Port#Variable)")
        ->required();
    cmd->add_option("--json", o.json, "Write the results as JSON here");
}

void addCycleOptions(CLI::App* cmd, AnalyzeOptions& o) {
    cmd->add_option("--skip", o.skip, "Transient cycles left out of the summary (default 2)");
    cmd->add_option("--hysteresis", o.hysteresis,
                    "Dead band half-width as a fraction of the range (default 0.1)");
}

void addPeakOptions(CLI::App* cmd, AnalyzeOptions& o) {
    cmd->add_option("--above", o.above,
                    "Peak threshold (default: halfway from the baseline to the maximum)");
    cmd->add_option("--baseline", o.baseline,
                    "Level the half height is measured from (default: the median)");
}

} // namespace

void addAnalyzeCommands(CLI::App& app) {
    auto* analyze = app.add_subcommand("analyze", "Measurements on results CSV files");
    analyze->require_subcommand(1);

    auto cycles = std::make_shared<AnalyzeOptions>();
    auto* cyclesCmd = analyze->add_subcommand(
        "cycles", "Split a periodic signal into cycles: period, frequency, stroke");
    cyclesCmd->add_option("results", cycles->file, "Results CSV")->required();
    addSignalOptions(cyclesCmd, *cycles);
    addCycleOptions(cyclesCmd, *cycles);
    cyclesCmd->callback([cycles] { cyclesCommand(*cycles); });

    auto peaks = std::make_shared<AnalyzeOptions>();
    auto* peaksCmd = analyze->add_subcommand(
        "peaks", "Peaks of a pressure-like signal: time, amplitude, full width at half height");
    peaksCmd->add_option("results", peaks->file, "Results CSV")->required();
    addSignalOptions(peaksCmd, *peaks);
    addPeakOptions(peaksCmd, *peaks);
    peaksCmd->callback([peaks] { peaksCommand(*peaks); });

    auto compare = std::make_shared<AnalyzeOptions>();
    auto* compareCmd = analyze->add_subcommand(
        "compare", "Two runs of a signal: time shift of matching events, RMS difference");
    compareCmd->add_option("a", compare->file, "Results CSV of run A (the reference)")->required();
    compareCmd->add_option("b", compare->fileB, "Results CSV of run B")->required();
    addSignalOptions(compareCmd, *compare);
    compareCmd->add_option("--signal-b", compare->signalB, "The column in B, if named differently");
    compareCmd->add_option("--events", compare->events, "peaks (default) or cycles")
        ->check(CLI::IsMember({"peaks", "cycles"}));
    addPeakOptions(compareCmd, *compare);
    addCycleOptions(compareCmd, *compare);
    compareCmd->callback([compare] { compareCommand(*compare); });
}

} // namespace koppla::app
