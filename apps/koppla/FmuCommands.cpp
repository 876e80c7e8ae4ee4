#include "FmuCommands.hpp"

#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "fmi/Fmu.hpp"
#include "fmi/FmuCheck.hpp"
#include "fmi/FmuSimulation.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>

namespace koppla::app {

namespace {

using Clock = std::chrono::steady_clock;

struct FmuRunOptions {
    std::string fmu;
    std::string output = "results.csv";
    std::vector<std::string> sets;
    double start = NAN, stop = NAN, step = NAN;
    bool quiet = false;
    bool verbose = false;
};

void runCommand(const FmuRunOptions& o) {
    const auto wall0 = Clock::now();
    const Logger logger = stderrLogger(o.verbose);
    std::vector<fmi::Assignment> sets;
    for (const auto& s : o.sets) sets.push_back(fmi::parseAssignment(s));
    fmi::FmuOptions options;
    options.logger = logger;
    const fmi::Fmu fmu(o.fmu, options);
    const auto& md = fmu.modelDescription();
    auto given = [](double x) { return std::isnan(x) ? std::nullopt : std::optional(x); };
    const fmi::Experiment e = fmi::experimentFor(md, given(o.start), given(o.stop), given(o.step));
    const auto points = fmi::communicationPoints(e);
    const double last = points[points.size() - 1] - points[points.size() - 2];
    if (std::fabs(last - e.stepSize) > 1e-9 * e.stepSize &&
        !md.coSimulation->canHandleVariableCommunicationStepSize)
        logger.warning(fmt::format("{}: the last step is {} s, not {} s, and the FMU does not "
                                   "declare canHandleVariableCommunicationStepSize",
                                   o.fmu, last, e.stepSize));

    ProgressBar bar("simulating");
    const auto sim0 = Clock::now();
    const fmi::SimulationResult result =
        fmi::simulateFmu(fmu, e, sets, o.verbose, [&](double f) { bar.update(f); });
    const double simSeconds = std::chrono::duration<double>(Clock::now() - sim0).count();
    bar.finish();
    if (result.endedByFmuAt)
        logger.info(fmt::format("{}: the FMU ended the simulation at t = {} s", o.fmu,
                                *result.endedByFmuAt));
    for (const auto& name : result.skipped)
        logger.warning(fmt::format("{}: String output '{}' is not in the CSV", o.fmu, name));
    fmi::writeSimulationCsv(o.output, result);
    // The run's summary beside the CSV (STEM.json): what ran, and the columns' units.
    std::filesystem::path summary = o.output;
    summary.replace_extension(".json");
    {
        nlohmann::json j;
        j["status"] = "completed";
        j["fmu"] = o.fmu;
        j["model_name"] = md.modelName;
        j["results"] = o.output;
        j["start_time"] = e.startTime;
        j["stop_time"] = e.stopTime;
        j["step_size"] = e.stepSize;
        j["steps"] = result.steps;
        if (result.endedByFmuAt) j["ended_by_fmu_at"] = *result.endedByFmuAt;
        j["simulation_seconds"] = simSeconds;
        nlohmann::json units = nlohmann::json::object();
        for (std::size_t k = 0; k < result.units.size() && k < result.table.names.size(); ++k)
            units[result.table.names[k]] = result.units[k];
        j["units"] = {{std::filesystem::path(o.output).filename().string(), units}};
        writeTextFile(summary, j.dump(2) + "\n");
    }
    if (!o.quiet) {
        const double wall = std::chrono::duration<double>(Clock::now() - wall0).count();
        fmt::print("fmu         {} ('{}', FMI {})\n", o.fmu, md.modelName, md.fmiVersion);
        fmt::print("simulated   {} s to {} s, step {} s: {} steps{}\n", e.startTime, e.stopTime,
                   e.stepSize, result.steps,
                   result.endedByFmuAt
                       ? fmt::format(" (the FMU ended the run at {} s)", *result.endedByFmuAt)
                       : "");
        fmt::print("results     {} ({} rows, {} outputs), summary {}\n", o.output,
                   result.table.rowCount(), result.table.columnCount() - 1, summary.string());
        fmt::print("time        {:.4f} s simulation, {:.3f} s in all\n", simSeconds, wall);
    }
}

std::string optionalNumber(const std::optional<double>& v) {
    return v ? fmt::format("{}", *v) : std::string("-");
}

std::vector<std::pair<std::string, bool>> capabilities(const fmi::CoSimulation& cs) {
    return {{"needsExecutionTool", cs.needsExecutionTool},
            {"canHandleVariableCommunicationStepSize", cs.canHandleVariableCommunicationStepSize},
            {"canInterpolateInputs", cs.canInterpolateInputs},
            {"canRunAsynchronuously", cs.canRunAsynchronuously},
            {"canBeInstantiatedOnlyOncePerProcess", cs.canBeInstantiatedOnlyOncePerProcess},
            {"canNotUseMemoryManagementFunctions", cs.canNotUseMemoryManagementFunctions},
            {"canGetAndSetFMUstate", cs.canGetAndSetFMUstate},
            {"canSerializeFMUstate", cs.canSerializeFMUstate},
            {"providesDirectionalDerivative", cs.providesDirectionalDerivative}};
}

nlohmann::json infoJson(const std::string& path, const fmi::ModelDescription& md) {
    nlohmann::json j;
    j["file"] = path;
    j["fmiVersion"] = md.fmiVersion;
    j["modelName"] = md.modelName;
    j["description"] = md.description;
    j["guid"] = md.guid;
    j["generationTool"] = md.generationTool;
    j["generationDateAndTime"] = md.generationDateAndTime;
    if (md.coSimulation) {
        nlohmann::json cs;
        cs["modelIdentifier"] = md.coSimulation->modelIdentifier;
        for (const auto& [name, value] : capabilities(*md.coSimulation)) cs[name] = value;
        cs["maxOutputDerivativeOrder"] = md.coSimulation->maxOutputDerivativeOrder;
        j["coSimulation"] = cs;
    }
    if (md.modelExchange) j["modelExchange"] = {{"modelIdentifier", md.modelExchange->modelIdentifier}};
    if (md.defaultExperiment) {
        const auto& d = *md.defaultExperiment;
        nlohmann::json de = nlohmann::json::object();
        if (d.startTime) de["startTime"] = *d.startTime;
        if (d.stopTime) de["stopTime"] = *d.stopTime;
        if (d.tolerance) de["tolerance"] = *d.tolerance;
        if (d.stepSize) de["stepSize"] = *d.stepSize;
        j["defaultExperiment"] = de;
    }
    nlohmann::json vars = nlohmann::json::array();
    for (const auto& v : md.modelVariables) {
        nlohmann::json x;
        x["name"] = v.name;
        x["valueReference"] = v.valueReference;
        x["causality"] = toString(v.effectiveCausality());
        x["variability"] = toString(v.effectiveVariability());
        if (const auto i = v.effectiveInitial()) x["initial"] = toString(*i);
        x["type"] = toString(v.type);
        x["unit"] = md.unitOf(v);
        x["start"] = v.start ? nlohmann::json(*v.start) : nlohmann::json(nullptr);
        x["description"] = v.description;
        vars.push_back(x);
    }
    j["variables"] = vars;
    return j;
}

void infoCommand(const std::string& path, bool json) {
    const fmi::ModelDescription md = fmi::readFmuModelDescription(path);
    if (json) {
        fmt::print("{}\n", infoJson(path, md).dump(2));
        return;
    }
    fmt::print("fmu          {}\n", path);
    fmt::print("FMI version  {}\n", md.fmiVersion);
    fmt::print("model        {}{}\n", md.modelName, md.description.empty() ? "" : ": " + md.description);
    fmt::print("GUID         {}\n", md.guid);
    if (!md.generationTool.empty() || !md.generationDateAndTime.empty())
        fmt::print("generated    {}{}\n", md.generationTool,
                   md.generationDateAndTime.empty() ? "" : " (" + md.generationDateAndTime + ")");
    if (md.coSimulation) {
        fmt::print("co-simulation  modelIdentifier {}\n", md.coSimulation->modelIdentifier);
        std::vector<std::string> yes;
        for (const auto& [name, value] : capabilities(*md.coSimulation))
            if (value) yes.push_back(name);
        fmt::print("capabilities {}\n", yes.empty() ? std::string("(none)") : fmt::format("{}", fmt::join(yes, ", ")));
    } else {
        fmt::print("co-simulation  no (koppla imports co-simulation FMUs only)\n");
    }
    if (md.modelExchange)
        fmt::print("model exchange  modelIdentifier {}\n", md.modelExchange->modelIdentifier);
    if (md.defaultExperiment) {
        const auto& d = *md.defaultExperiment;
        fmt::print("experiment   start {} s, stop {} s, step {} s, tolerance {}\n",
                   optionalNumber(d.startTime), optionalNumber(d.stopTime),
                   optionalNumber(d.stepSize), optionalNumber(d.tolerance));
    } else {
        fmt::print("experiment   (no DefaultExperiment)\n");
    }
    fmt::print("variables    {}\n", md.modelVariables.size());
    fmt::print("  {:<24} {:>6}  {:<19} {:<11} {:<11} {:<8} {}\n", "name", "vr", "causality",
               "variability", "type", "unit", "start");
    for (const auto& v : md.modelVariables)
        fmt::print("  {:<24} {:>6}  {:<19} {:<11} {:<11} {:<8} {}\n", v.name, v.valueReference,
                   toString(v.effectiveCausality()), toString(v.effectiveVariability()),
                   toString(v.type), md.unitOf(v).empty() ? "-" : md.unitOf(v), v.start.value_or("-"));
}

struct CheckOptions {
    std::string path;
    bool verbose = false, inProcess = false;
    double timeout = 600.0;
    std::vector<std::string> sets;
};

int checkCommand(const CheckOptions& o) {
    const std::string& path = o.path;
    const auto& sets = o.sets;
    fmi::FmuCheckOptions options;
    options.logger = stderrLogger(o.verbose);
    options.isolate = !o.inProcess;
    options.timeout = o.timeout;
    for (const auto& s : sets) {
        const auto eq = s.find('=');
        KOPPLA_CHECK(eq != std::string::npos && eq > 0, "--set '{}': expected NAME=VALUE", s);
        options.sets.emplace_back(s.substr(0, eq), s.substr(eq + 1));
    }
    const fmi::FmuCheckReport report = fmi::checkFmu(path, options);
    fmt::print("koppla fmu check {}\n", path);
    for (const auto& s : report.stages) {
        fmt::print("  {:<12} {:<6} {}\n", s.name, s.passed ? "ok" : "FAILED", s.detail);
        if (s.name == "rules")
            for (const auto& v : report.violations)
                fmt::print("    {}\n", v.describe("modelDescription.xml"));
    }
    fmt::print("{}: {} error(s), {} warning(s)\n", report.passed() ? "passed" : "FAILED",
               report.errors, report.warnings);
    return report.passed() ? 0 : 1;
}

} // namespace

void addFmuCommands(CLI::App& app, int& exitCode) {
    auto* fmu = app.add_subcommand("fmu", "FMI 2.0 co-simulation FMUs: run, inspect, check");
    fmu->require_subcommand(1);

    auto run = std::make_shared<FmuRunOptions>();
    auto* runCmd = fmu->add_subcommand("run", "Simulate an FMU on its own and write its outputs");
    runCmd->add_option("fmu", run->fmu, "The FMU (.fmu)")->required();
    runCmd->add_option("-o,--output", run->output, "Results CSV (default results.csv)");
    runCmd->add_option("--start", run->start, "Start time [s] (default: DefaultExperiment, else 0)");
    runCmd->add_option("--stop", run->stop,
                       "Stop time [s] (default: DefaultExperiment, else start + 1 s)");
    runCmd->add_option("--step", run->step,
                       "Communication step [s] (default: DefaultExperiment, else (stop - start) / 500)");
    runCmd->add_option("--set", run->sets, "NAME=VALUE: a parameter or input, set before initialisation")
        ->take_all();
    runCmd->add_flag("-q,--quiet", run->quiet, "No summary on stdout");
    runCmd->add_flag("-v,--verbose", run->verbose, "Also the FMU's info messages (loggingOn)");
    runCmd->callback([run] { runCommand(*run); });

    auto infoPath = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    auto* infoCmd = fmu->add_subcommand("info", "What modelDescription.xml says (the binary is not loaded)");
    infoCmd->add_option("fmu", *infoPath, "The FMU (.fmu)")->required();
    infoCmd->add_flag("--json", *json, "As JSON on stdout");
    infoCmd->callback([infoPath, json] { infoCommand(*infoPath, *json); });

    auto check = std::make_shared<CheckOptions>();
    auto* checkCmd = fmu->add_subcommand(
        "check", "The modelDescription.xml rules, then instantiate, initialise, step, terminate");
    checkCmd->add_option("fmu", check->path, "The FMU (.fmu)")->required();
    checkCmd->add_flag("-v,--verbose", check->verbose, "Also the FMU's info messages");
    checkCmd->add_option("--set", check->sets, "NAME=VALUE: a parameter or input, set before initialisation");
    checkCmd->add_option("--timeout", check->timeout,
                         "Seconds for the FMU's code to run its stages (default 600; 0: no limit)");
    checkCmd->add_flag("--in-process", check->inProcess,
                       "Run the FMU's code in this process, not a child (a crash ends the check)");
    checkCmd->callback([check, &exitCode] { exitCode = checkCommand(*check); });
}

} // namespace koppla::app
