#pragma once
// `koppla cosim serve`: the FE side of a coupled run (docs/theory/cosim.md §5). Listens on one
// address and port, accepts the one client (the generated FMU), checks its HELLO against the
// configuration, then answers every STEP with a RESULT until BYE. Writes, into the output folder,
// the FE outputs as `koppla fe run` does (glstat, nodout, elout, VTU/PVD), the coupling history
// coupling.csv and summary.json; on every failure (the FE structure going unstable, a client that
// dies, hangs or sends garbage, a timeout) the files written so far stay complete, summary.json
// says what happened, and the error is rethrown.

#include "core/Log.hpp"
#include "cosim/config/CosimConfig.hpp"
#include "fe/Model.hpp"
#include "fe/output/RunSummary.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace koppla::cosim {

struct ServeOptions {
    std::filesystem::path outputDir;
    std::string address = "127.0.0.1"; // another address serves other hosts: a token is needed
    int port = -1;                     // -1: the configuration's, 0: any free one
    double timeout = -1.0;             // s, -1: the configuration's
    int threads = 0; // 0: autoThreads(model)
    bool balance = true;
    double spinSeconds = 50e-6; // waiting for a STEP: polling before sleeping (link::WaitPolicy)
    Logger logger;
    // Called once listening, with the bound address and port (the CLI prints it, `cosim run`
    // reads it).
    std::function<void(const std::string& address, int port)> listening;
    // Called after each system step with the system time reached (the CLI's progress line).
    std::function<void(double time)> progress;
    // Checked after each system step: true stops the run as "interrupted" (a signal).
    std::function<bool()> stopRequested;
    // Passed through to summary.json.
    std::vector<std::string> inputFiles, unknownKeywords, warnings;
};

struct ServeSummary {
    std::string status = "completed"; // completed, failed, interrupted
    std::string error;
    std::string client;      // the peer, "127.0.0.1:40312"
    std::int64_t steps = 0;  // system steps answered (after the first exchange)
    double time = 0.0;       // s, the system time reached
    std::int64_t cycles = 0; // FE cycles
    int substepsMax = 0;
    int threads = 1;                  // the FE solver's
    double feStep = 0.0; // s, the FE step of the first cycle
    double wallSeconds = 0.0, solverSeconds = 0.0, waitSeconds = 0.0, outputSeconds = 0.0;
    // From the client's BYE: the exchange as the system side saw it.
    double clientExchangeSeconds = 0.0, latencyMedian = 0.0, latencyP99 = 0.0;
    std::vector<fe::PeakStress> peakStresses; // each deformable part's most loaded element
    std::vector<std::string> files;
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> units; // of the FE CSVs
};

ServeSummary serve(const fe::Model& model, const CosimConfig& config, const ServeOptions& options);

// The FE side's default thread count: every core for a model with deformable elements (the system
// side sleeps while the FE side computes; measured in docs/performance.md, "Co-simulation:
// threads"), 1 for a rigid model (no element loop to share).
int autoThreads(const fe::Model& model);

// The coupling history's columns: "time", then per port NAME.c, NAME.Zc and, for a cavity,
// NAME.q, NAME.p, NAME.area, for a moving part NAME.x, NAME.v, NAME.f; last fe_substeps.
// With their units (SI), for the summary (the CSV itself is plain: header in line 1).
std::vector<std::pair<std::string, std::string>> historyColumns(const CosimConfig& config);

} // namespace koppla::cosim
