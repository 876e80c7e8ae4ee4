#pragma once
// koppla fmu check: the static rules of modelDescription.xml, then a short run of the binary
// (instantiate, setup, initialise, a few steps, terminate, free), as fmuCheck and fmusim do
// (FMI.md §1.5), in a child process unless told otherwise. Every problem is a finding in the report, never an exception, except a file
// that does not exist.

#include "fmi/ModelDescriptionRules.hpp"

#include "core/Log.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace koppla::fmi {

struct CheckStage {
    std::string name;   // "archive", "rules", "binary", "instantiate", ...
    bool passed = true;
    std::string detail; // what was done, or the error
};

struct FmuCheckReport {
    std::filesystem::path file;
    std::vector<CheckStage> stages;      // in order; a failed stage ends the check
    std::vector<RuleViolation> violations; // of modelDescription.xml
    std::size_t errors = 0;   // failed stages + rule errors
    std::size_t warnings = 0; // rule warnings
    bool passed() const { return errors == 0; }
};

struct FmuCheckOptions {
    std::size_t steps = 10;               // communication steps of the default experiment
    std::filesystem::path temporaryRoot;  // empty: TMPDIR
    Logger logger;                        // the FMU's log messages
    // NAME=VALUE: parameters and inputs set before initialization (e.g. the port of a
    // co-simulation FMU's server); an unknown name or a value that does not parse fails the
    // "initialize" stage.
    std::vector<std::pair<std::string, std::string>> sets;
    // The stages that run the FMU's code (binary to terminate) in a child process, so that a
    // crash, an exit() or a call that never returns is a finding ("crashed with SIGSEGV in
    // fmi2DoStep") rather than the end of the checker. Off: in this process (a debugger's view).
    bool isolate = true;
    double timeout = 600.0; // s, for those stages together (isolate only); 0: no limit
};

// A file that does not exist is a koppla::Error (nothing to check); all else is in the report.
FmuCheckReport checkFmu(const std::filesystem::path& file, const FmuCheckOptions& options = {});

} // namespace koppla::fmi
