#pragma once
// summary.json of `koppla fe run` (docs/theory/fe-output.md §1.3): what was run, how fast, how it
// ended and which files it wrote.

#include "fe/Solver.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace koppla::fe {

// A part's most loaded element: the largest von Mises stress of its elements over the run, as
// sampled at the output times (RunOutputs).
struct PeakStress {
    int part = 0;
    int element = 0;     // deck id
    double value = 0.0;  // Pa
    double time = 0.0;   // s, when it was reached
};

struct RunSummary {
    // "completed", "interrupted" (RunOptions::stopRequested) or "failed"
    std::string status = "completed";
    std::string error;   // the message when status is not "completed"
    std::string failure; // when "failed": "instability" (fe::Instability) or "error" (any other)
    std::size_t elements = 0, nodes = 0;
    std::int64_t cycles = 0;
    int threads = 1;
    bool balance = true; // the threads' partitions balanced from measured times (RunOptions)
    int rebalances = 0;  // how often their cuts moved
    bool nodesRenumbered = false; // numbered at random in the deck: renumbered for the solver
    double endTime = 0.0;       // s, ENDTIM (or --end-time)
    double time = 0.0;          // s, the time reached
    double dtFirst = 0.0;       // s, the first step
    double dtMin = 0.0;         // s, the smallest step taken
    double wallSeconds = 0.0;   // whole run: set-up, cycles, output
    double solverSeconds = 0.0; // in Solver::step() alone
    // elements * cycles / solverSeconds: the solver's throughput, output excluded
    double elementCyclesPerSecond = 0.0;
    Energies energies;                        // at the end
    std::vector<std::string> files;           // written, relative to the output folder
    // The SI unit of each column of each CSV written, by file name ("units" in summary.json).
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> units;
    std::vector<std::string> inputFiles;      // the deck and its includes
    std::vector<std::string> unknownKeywords; // skipped by the reader
    std::vector<std::string> warnings;
    std::vector<PeakStress> peakStresses; // one per part, by part id
};

// [{"part", "element", "von_mises_Pa", "time_s"}, ...]
nlohmann::json peakStressJson(const std::vector<PeakStress>& peaks);

// {"file.csv": {"column": "unit", ...}, ...}
nlohmann::json unitsJson(
    const std::map<std::string, std::vector<std::pair<std::string, std::string>>>& units);

// Writes the summary as JSON (keys in docs/theory/fe-output.md §1.3).
void writeSummaryJson(const std::filesystem::path& path, const RunSummary& summary);

} // namespace koppla::fe
