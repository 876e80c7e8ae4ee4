#pragma once
// A whole explicit run of a fe::Model with its output (docs/theory/fe-output.md §1): the solver
// stepped to *CONTROL_TERMINATION, the databases written at their intervals into one folder,
// summary.json at the end. `koppla fe run` is this plus reading the deck; tests call it directly.

#include "core/Log.hpp"
#include "fe/Model.hpp"
#include "fe/output/RunSummary.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace koppla::fe {

struct RunOptions {
    std::filesystem::path outputDir; // created if missing
    int threads = 1;
    bool balance = true; // SolverOptions::balance
    Logger logger;
    ProgressCallback progress; // fraction of ENDTIM (or ENDCYC) reached
    // Asked after every cycle: true ends the run there as "interrupted" (a signal), its output
    // complete: the final fields, glstat and summary.json at the time reached.
    std::function<bool()> stopRequested;
    // Passed through to summary.json.
    std::vector<std::string> inputFiles, unknownKeywords, warnings;
};

// Runs the model and writes, into outputDir:
//   glstat.csv   always, every *DATABASE_GLSTAT DT (default: the d3plot interval, else ENDTIM/100)
//   nodout.csv   with *DATABASE_NODOUT DT > 0 and *DATABASE_HISTORY_NODE nodes
//   elout.csv    with *DATABASE_ELOUT DT > 0 and *DATABASE_HISTORY_SOLID elements
//   results_NNNN.vtu + results.pvd   every *DATABASE_BINARY_D3PLOT DT
//   summary.json always, also after a failure (status, error)
// Outputs are written at t = 0 and at the first state at or past each multiple of DT; glstat and
// the VTU series also at the final state. A koppla::Error (fe::Instability included) leaves every
// file written so far complete, writes the state it stopped at as the final fields (glstat and
// VTU; an instability's non-finite values show where it began), writes summary.json with status
// "failed" and is rethrown.
RunSummary runModel(const Model& model, const RunOptions& options);

} // namespace koppla::fe
