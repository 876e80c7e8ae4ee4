#pragma once
// `koppla report`: one self-contained HTML page (uPlot and the data inlined, nothing loaded from
// anywhere) with one interactive time-series plot per signal, several result files overlaid.

#include "core/Log.hpp"
#include "core/Table.hpp"

#include <cstddef>
#include <map>
#include <span>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::report {

// One result table (a `time` or `Time` column, then `Component#Port#Variable` columns, SI units).
struct ResultFile {
    std::string label;  // legend and header text, usually the file name
    std::string source; // the path as given, for error messages (label when empty)
    Table table;
    // SI unit per column where the writer declared one (a `# units:` line, a run's summary
    // JSON); the report shows such a column in its display unit (Pa as MPa, m as mm, ...).
    std::map<std::string, std::string> units;
};

struct Options {
    std::string title;                // empty: "koppla report: a.csv vs b.csv"
    std::vector<std::string> signals; // empty: defaultSignals(), skipping those that are missing
    // A series longer than this is reduced to the minimum and maximum of equal sample blocks
    // before it goes into the page (the page stays openable; peaks survive).
    std::size_t maxPointsPerSeries = 1'000'000;
    // The page opens on the window [windowAt - window / 2, windowAt + window / 2] (s) instead of
    // the whole run (the paper's Figure 8: 1 ms around a p_A peak). NaN: the whole run.
    double windowAt = std::numeric_limits<double>::quiet_NaN();
    double window = 1e-3;
};

// The percussion unit's piston and valve displacements and cavity A and C pressures (the source
// paper's Figure 7).
const std::vector<std::string>& defaultSignals();

// How a signal is shown: from the variable after the last '#', koppla's SI unit, a display unit
// and the factor from SI to it; for any other column (a sensor's `Value`, an FE history's
// `von_mises`) from its declared SI unit `unit` when given, else the signal name alone.
struct DisplayUnit {
    std::string quantity;    // "Pressure"; empty when unknown
    std::string unit;        // SI: "Pa"; empty when unknown
    std::string displayUnit; // "MPa"; empty when unknown
    double scale = 1.0;      // display value = SI value * scale
    std::string axisLabel;   // "Pressure [MPa]", or the signal name
};
DisplayUnit displayUnit(std::string_view signal, std::string_view unit = {});

// What went into the page, for the CLI's summary.
struct SeriesInfo {
    std::size_t file = 0;   // index into the files
    std::size_t rows = 0;   // samples in the file
    std::size_t points = 0; // samples in the page (rows unless reduced)
};
struct PlotInfo {
    std::string signal;
    std::string axisLabel;
    std::vector<SeriesInfo> series;
};

struct Report {
    std::string title;
    std::string html;
    std::vector<PlotInfo> plots;
};

// The page. Missing default signals are skipped with a warning on `logger` (an error if none is
// left); a named signal missing from any file is a koppla::Error naming the file, as is a table
// without a time column or with decreasing time.
Report buildReport(const std::vector<ResultFile>& files, const Options& options,
                   const Logger& logger = {});

// The JSON the page script reads (buildReport's payload), with `plots` describing it.
std::string reportPayload(const std::vector<ResultFile>& files, const Options& options,
                          const Logger& logger, std::vector<PlotInfo>* plots = nullptr);

// The page around a payload: web/report.html.in with uPlot, the page's script and style and the
// payload inlined, the title HTML-escaped; '<', '>' and '&' in the payload become \u escapes so
// that no string in it can end the <script> element that holds it.
std::string renderPage(std::string_view payloadJson, std::string_view title);

// Pieces, public for their tests.
struct Reduced {
    std::vector<double> time;
    std::vector<double> values;
};
// At most maxPoints samples (maxPoints >= 4): the first and the last sample, and the minimum and
// the maximum of each of (maxPoints - 2) / 2 consecutive blocks, in time order.
Reduced reduceMinMax(std::span<const double> time, std::span<const double> values,
                     std::size_t maxPoints);
std::string base64(std::span<const unsigned char> bytes);
std::string escapeHtml(std::string_view text);

} // namespace koppla::report
