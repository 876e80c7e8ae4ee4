#pragma once
// A co-simulation run of one FMU on its own (koppla fmu run): the experiment from the model
// description or the user, parameters and inputs set before initialisation, fixed communication
// steps, every output recorded at every communication point.

#include "fmi/Fmu.hpp"

#include "core/Log.hpp"
#include "core/Table.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::fmi {

struct Experiment {
    double startTime = 0.0;
    double stopTime = 1.0;
    double stepSize = 0.01;
};

// The experiment of a run: each of start, stop and step from the argument if given, else from
// <DefaultExperiment>, else the fallback: startTime 0, stopTime startTime + 1 s, stepSize
// (stopTime - startTime) / 500.
Experiment experimentFor(const ModelDescription& md, std::optional<double> startTime = {},
                         std::optional<double> stopTime = {},
                         std::optional<double> stepSize = {});
inline Experiment defaultExperiment(const ModelDescription& md) { return experimentFor(md); }

// The communication points t_k = t0 + k h (computed from k, never accumulated; FMI.md §7), the
// last one exactly stopTime. When (stop - t0) / h is not a whole number (to 1e-9 relative) the
// last step is the shorter remainder. A stop not after the start or a step that is not positive
// is a koppla::Error.
std::vector<double> communicationPoints(const Experiment& e);

// NAME=VALUE from the command line; anything else is a koppla::Error naming `option`.
struct Assignment {
    std::string name;
    std::string value;
};
Assignment parseAssignment(std::string_view text, std::string_view option = "--set");

// Sets a parameter (causality parameter, not constant) or an input from text, checked for its type
// and against min/max. Any other variable, an unknown name or a bad value is a koppla::Error
// naming the FMU and the variable. Call before enterInitializationMode.
void applyAssignment(const Fmu& fmu, FmuInstance& instance, const Assignment& a);

struct SimulationResult {
    Table table;                    // `time`, then every output by its variable name
    std::vector<std::string> units; // one per column ("s" for time; "" when the FMU gives none)
    std::size_t steps = 0;
    // When the FMU ended the run itself (fmi2Discard with fmi2Terminated, e.g. the Reference
    // FMUs' Stair): the time of its last row.
    std::optional<double> endedByFmuAt;
    std::vector<std::string> skipped; // String outputs, which a numeric table cannot hold
};

// Instantiates, sets `sets`, initialises with the experiment's start and stop time, and steps to
// the stop time. `progress` gets the fraction done a few hundred times per run.
SimulationResult simulateFmu(const Fmu& fmu, const Experiment& experiment,
                             const std::vector<Assignment>& sets, bool loggingOn = false,
                             const ProgressCallback& progress = {});

// Writes a result as koppla's plain CSV: the header line of names, then full-precision rows. The
// units go into the run's summary (`koppla fmu run` writes them beside the CSV).
void writeSimulationCsv(const std::filesystem::path& path, const SimulationResult& result);

} // namespace koppla::fmi
