#include "SystemCommands.hpp"

#include "ComponentRegistry.hpp"
#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "core/analysis/Convergence.hpp"
#include "core/analysis/Series.hpp"
#include "hmf/ModelFile.hpp"
#include "hmf/Results.hpp"
#include "hmf/Validation.hpp"
#include "tlm/Registry.hpp"
#include "tlm/Simulation.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <memory>

namespace koppla::app {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct RunOptions {
    std::string model;
    std::string output;
    std::string format = "koppla";
    std::string summary;
    std::vector<std::string> sets;
    double stop = NAN, timestep = NAN, start = NAN;
    long long samples = -1;
    bool quiet = false;
    bool verbose = false;
};

hmf::ModelFile load(const std::string& path, const std::vector<std::string>& sets, const Logger& logger) {
    hmf::LoadOptions options;
    options.registry = &componentRegistry();
    options.logger = logger;
    for (const auto& s : sets) options.overrides.push_back(hmf::parseOverride(s));
    return hmf::loadModel(path, options);
}

// The summary beside the results: STEM.json for STEM.csv (or --summary).
std::filesystem::path summaryPath(const RunOptions& o, const std::string& output) {
    if (!o.summary.empty()) return o.summary;
    std::filesystem::path p = output;
    return p.replace_extension(".json");
}

// Runs to the stop time, or to a component's stop (then "stopped" with its reason, exit 0), or to
// a signal (then "interrupted", exit 130/143), or to an error after
// the start (then "failed": a non-finite state, a component's error). Whatever was logged is
// written in every case, and the summary says how the run ended.
int runCommand(const RunOptions& o) {
    const auto wall0 = Clock::now();
    catchStopSignals();
    const Logger logger = stderrLogger(o.verbose);
    hmf::ModelFile model = load(o.model, o.sets, logger);
    auto& s = model.settings;
    if (!std::isnan(o.start)) s.startTime = o.start;
    if (!std::isnan(o.stop)) s.stopTime = o.stop;
    if (!std::isnan(o.timestep)) s.timestep = o.timestep;
    if (o.samples >= 0) s.numSamples = std::size_t(o.samples);
    KOPPLA_CHECK(o.format == "koppla" || o.format == "hopsan", "--format: expected koppla or hopsan, got '{}'", o.format);

    // Modelling errors found while compiling or initialising name the model file too.
    auto inModel = [&](auto&& f) {
        try {
            f();
        } catch (const Error& e) {
            throw Error(fmt::format("{}: {}", o.model, e.what()));
        }
    };
    std::unique_ptr<tlm::Simulation> simPtr;
    inModel([&] { simPtr = std::make_unique<tlm::Simulation>(*model.system, s, logger); });
    tlm::Simulation& sim = *simPtr;
    inModel([&] { sim.initialize(); });
    sim.setStopFlag(&stopSignal());
    ProgressBar bar("simulating");
    const auto sim0 = Clock::now();
    std::string status = "completed", error;
    try {
        sim.run([&](double f) { bar.update(f); });
        if (sim.interrupted()) status = "interrupted";
        else if (sim.stopped()) { // a component ended the run (SignalStopSimulation), as Hopsan
            status = "stopped";
            error = sim.stopReason();
        }
        sim.finalize();
    } catch (const Error& e) {
        status = "failed";
        error = fmt::format("{}: {}", o.model, e.what());
    }
    const double simSeconds = secondsSince(sim0);
    bar.finish();

    const std::string output = o.output.empty() ? "results.csv" : o.output;
    if (o.format == "hopsan") hmf::writeHopsanCsv(output, sim, model);
    else writeCsv(output, hmf::resultsTable(sim));

    const double wall = secondsSince(wall0);
    const double nsPerComponentStep =
        sim.stepsTaken() && sim.componentCount()
            ? simSeconds * 1e9 / double(sim.stepsTaken()) / double(sim.componentCount())
            : 0.0;
    const std::filesystem::path summary = summaryPath(o, output);
    {
        nlohmann::json j;
        j["status"] = status;
        if (!error.empty()) j["error"] = error;
        j["model"] = o.model;
        j["results"] = output;
        j["steps"] = sim.stepsTaken();
        j["components"] = sim.componentCount();
        j["start_time"] = s.startTime;
        j["stop_time"] = s.stopTime;
        j["time"] = sim.time(); // reached
        j["timestep"] = s.timestep;
        j["samples"] = sim.loggedSamples();
        j["variables"] = sim.variables().size();
        j["simulation_seconds"] = simSeconds;
        j["wall_seconds"] = wall;
        j["ns_per_component_step"] = nsPerComponentStep;
        j["units"] = {{std::filesystem::path(output).filename().string(), hmf::resultsUnits(sim)}};
        writeTextFile(summary, j.dump(2) + "\n");
    }
    if (!o.quiet) {
        fmt::print("model       {}\n", o.model);
        fmt::print("simulated   {} s to {} s, step {} s: {} steps, {} components{}\n", s.startTime,
                   status == "completed" ? s.stopTime : sim.time(), s.timestep, sim.stepsTaken(),
                   sim.componentCount(), status == "completed" ? "" : fmt::format(" ({})", status));
        if (status == "stopped") fmt::print("stopped     {}\n", error);
        fmt::print("results     {} ({} samples, {} variables), summary {}\n", output,
                   sim.loggedSamples(), sim.variables().size(), summary.string());
        fmt::print("time        {:.4f} s simulation ({:.2f} ns per component-step), {:.3f} s in all\n",
                   simSeconds, nsPerComponentStep, wall);
    }
    if (status == "interrupted") return stopExitCode();
    if (status == "failed") throw Error(error);
    return 0;
}

int validateCommand(const std::string& hvc, bool verbose) {
    const auto validation = hmf::readValidation(hvc);
    const auto report = hmf::runValidation(validation, stderrLogger(verbose));
    fmt::print("{}\n", hvc);
    fmt::print("{:<60} {:>12} {:>10} {:>9}  {}\n", "variable", "worst error", "tolerance", "samples", "result");
    for (const auto& v : report.variables) {
        fmt::print("{:<60} {:>12.3e} {:>10.3g} {:>9}  {}{}\n", v.name, v.worstRelativeError, v.tolerance,
                   v.compared, v.passed ? "pass" : "FAIL",
                   v.consistent ? "" : " (two runs differ)");
    }
    fmt::print("{}\n", report.passed() ? "all variables pass" : "validation FAILED");
    return report.passed() ? 0 : 1;
}

void printParameters(const tlm::ComponentSpec& spec, const tlm::Component* instance) {
    for (const auto& p : spec.parameters) {
        std::string value;
        if (instance) {
            if (auto t = instance->textValue(p.name)) value = "'" + *t + "'";
            else if (auto n = instance->numberValue(p.name)) value = fmt::format("{}", *n);
        } else {
            value = p.type == tlm::ParameterType::Text ? "'" + p.defaultText + "'" : fmt::format("{}", p.defaultNumber);
        }
        fmt::print("      {:<14} {:>12} {:<12} {} ({})\n", p.name, value, p.unit.empty() ? "-" : p.unit,
                   p.description, toString(p.type));
    }
    for (const auto& port : spec.ports) {
        if (port.role == tlm::PortRole::Input)
            fmt::print("      {:<14} {:>12} {:<12} {} (input; {}#Value when unconnected)\n", port.name,
                       fmt::format("{}", port.startValues[0]), port.unit.empty() ? "-" : port.unit,
                       port.description, port.name);
    }
}

void printPorts(const tlm::ComponentSpec& spec) {
    for (const auto& port : spec.ports) {
        if (port.role == tlm::PortRole::Input) continue;
        fmt::print("      {:<14} {:<22} {}{}{}\n", port.name,
                   fmt::format("{} {}", tlm::nodeTypeInfo(port.nodeType).hopsanName, toString(port.role)),
                   port.description, port.unit.empty() ? "" : " [" + port.unit + "]",
                   port.required ? "" : " (optional)");
    }
}

// The library grouped by domain (Hydraulic, Mechanic, Signal, ..., in registry order), each with
// its count; --brief lists the names only.
void componentsCommand(const std::string& filter, bool brief) {
    const auto& reg = componentRegistry();
    std::vector<std::string_view> domains;
    for (const auto& e : reg.entries())
        if (std::find(domains.begin(), domains.end(), e.library) == domains.end())
            domains.push_back(e.library);
    std::size_t total = 0;
    std::vector<std::string> counts;
    for (std::string_view domain : domains) {
        std::vector<const tlm::ComponentEntry*> group;
        for (const auto& e : reg.entries())
            if (e.library == domain &&
                (filter.empty() || std::string_view(e.typeName).find(filter) != std::string_view::npos))
                group.push_back(&e);
        if (group.empty()) continue;
        std::sort(group.begin(), group.end(),
                  [](const auto* a, const auto* b) { return a->typeName < b->typeName; });
        fmt::print("{} ({} component type{})\n", domain, group.size(), group.size() == 1 ? "" : "s");
        for (const auto* e : group) {
            auto c = e->create();
            if (brief) {
                fmt::print("  {:<40} {}-type  {}{}\n", e->typeName, toString(c->kind()),
                           c->spec().description, e->warning.empty() ? "" : " (no-op)");
                continue;
            }
            fmt::print("{} ({}-type, {}): {}\n", e->typeName, toString(c->kind()), e->library,
                       c->spec().description);
            if (!e->warning.empty()) fmt::print("    note: {}\n", e->warning);
            fmt::print("    ports\n");
            printPorts(c->spec());
            fmt::print("    parameters\n");
            printParameters(c->spec(), nullptr);
        }
        total += group.size();
        counts.push_back(fmt::format("{} {}", domain, group.size()));
    }
    fmt::print("{} component types ({})\n", total, fmt::join(counts, ", "));
}

void infoSystem(const tlm::System& sys, int depth) {
    const std::string indent(std::size_t(depth) * 2, ' ');
    for (const auto& cp : sys.components()) {
        if (auto* sub = dynamic_cast<const tlm::System*>(cp.get())) {
            fmt::print("{}{} (subsystem{}, system ports: {})\n", indent, sub->name(),
                       sub->inheritsTimestep() ? "" : fmt::format(", own time step {} s", sub->desiredTimestep()),
                       fmt::join(sub->systemPorts(), ", "));
            infoSystem(*sub, depth + 1);
            continue;
        }
        fmt::print("{}{} : {} ({}-type){}\n", indent, cp->name(), cp->typeName(), toString(cp->kind()),
                   cp->disabled() ? " [disabled]" : "");
        fmt::print("{}    ports\n", indent);
        printPorts(cp->spec());
        fmt::print("{}    parameters\n", indent);
        printParameters(cp->spec(), cp.get());
    }
}

void infoCommand(const std::string& path, const std::vector<std::string>& sets) {
    const auto model = load(path, sets, stderrLogger(false));
    const auto& s = model.settings;
    fmt::print("model       {} (system '{}')\n", path, model.system->name());
    fmt::print("simulation  {} s to {} s, step {} s, {} log samples\n", s.startTime, s.stopTime, s.timestep, s.numSamples);
    if (!model.parameters.empty()) {
        fmt::print("system parameters\n");
        for (const auto& p : model.parameters)
            fmt::print("    {:<16} = {:<14} {:<10} {}{}\n", p.name, p.type == "string" ? p.expression : fmt::format("{}", p.value),
                       p.unit, p.description, p.expression != fmt::format("{}", p.value) && p.type != "string" ? " (" + p.expression + ")" : "");
    }
    fmt::print("components\n");
    infoSystem(*model.system, 1);
    // Compiling checks the connections; report, but do not fail, so a broken model can be read.
    try {
        tlm::Simulation sim(*model.system, s);
        fmt::print("{} components, {} logged variables, {} steps\n", sim.componentCount(), sim.variables().size(), sim.stepCount());
    } catch (const Error& e) {
        fmt::print("the model does not compile: {}\n", e.what());
    }
}

// The paper's time-step convergence study (Andersson et al., Section 4.1, Eq. 8): one run per
// decade T_i = 10^-i, the RMS over time of one logged signal, eps_i = u_rms(T_i) / u_rms(T_{i+1}).
struct ConvergeOptions {
    std::string model, signal, json;
    std::vector<std::string> sets;
    double from = 1e-3, to = 1e-7, tolerance = 1e-3, stop = NAN;
    long long samples = -1;
    bool verbose = false;
};

int convergeCommand(const ConvergeOptions& o) {
    KOPPLA_CHECK(o.tolerance > 0.0 && o.tolerance < 1.0,
                 "--tolerance: expected a fraction in (0, 1), got {}", o.tolerance);
    const std::vector<int> exponents = analysis::decadeExponents(o.from, o.to, "--from", "--to");
    const Logger logger = stderrLogger(o.verbose);
    std::vector<double> rms;
    std::vector<double> seconds;
    std::vector<std::size_t> steps;
    auto printRow = [&](std::size_t k, const std::optional<double>& ratio) {
        fmt::print("{:>3} {:>10.0e} {:>20.12g} {:>16} {:>12} {:>10.3f}\n", exponents[k],
                   std::pow(10.0, -exponents[k]), rms[k],
                   ratio ? fmt::format("{:.8f}", *ratio) : "-",
                   ratio ? fmt::format("{:.4f} %", std::fabs(*ratio - 1) * 100) : "-", seconds[k]);
        std::fflush(stdout);
    };
    for (std::size_t k = 0; k < exponents.size(); ++k) {
        hmf::ModelFile model = load(o.model, o.sets, logger);
        auto& s = model.settings;
        s.timestep = std::pow(10.0, -exponents[k]);
        if (!std::isnan(o.stop)) s.stopTime = o.stop;
        if (o.samples >= 0) s.numSamples = std::size_t(o.samples);
        std::unique_ptr<tlm::Simulation> sim;
        const tlm::LoggedVariable* variable = nullptr;
        try {
            sim = std::make_unique<tlm::Simulation>(*model.system, s, logger);
            // A full name, the same with the root system's name in front, or an alias.
            std::string name = o.signal;
            const std::string root = model.system->name() + "$";
            if (name.rfind(root, 0) == 0) name = name.substr(root.size());
            if (auto it = model.aliases.find(name); it != model.aliases.end()) name = it->second;
            variable = sim->findVariable(name);
            KOPPLA_CHECK(variable,
                         "--signal: the model has no variable '{}' (see koppla system info)",
                         o.signal);
            sim->initialize();
        } catch (const Error& e) {
            throw Error(fmt::format("{}: {}", o.model, e.what()));
        }
        if (k == 0) {
            fmt::print("convergence of u_rms({}) in {}: {:g} s to {:g} s, T_i = 10^-i s\n",
                       o.signal, o.model, s.startTime, s.stopTime);
            fmt::print("{:>3} {:>10} {:>20} {:>16} {:>12} {:>10}\n", "i", "T_i [s]", "u_rms(T_i)",
                       "eps_i", "|eps_i - 1|", "run [s]");
        }
        const auto t0 = Clock::now();
        ProgressBar bar(fmt::format("T = {:.0e} s", s.timestep));
        sim->run([&](double f) { bar.update(f); });
        bar.finish();
        sim->finalize();
        seconds.push_back(secondsSince(t0));
        steps.push_back(sim->stepsTaken());
        const std::vector<double> u = sim->series(*variable);
        std::vector<double> t(sim->logTime().begin(), sim->logTime().begin() + long(u.size()));
        analysis::checkSeries(t, u,
                              fmt::format("{}: {} at T = {:g} s", o.model, o.signal, s.timestep));
        rms.push_back(analysis::rms(t, u));
        if (k > 0)
            printRow(k - 1, rms[k] != 0.0 ? std::optional(rms[k - 1] / rms[k]) : std::nullopt);
    }
    const analysis::ConvergenceStudy study =
        analysis::assessConvergence(exponents, rms, o.tolerance);
    printRow(exponents.size() - 1, std::nullopt);
    if (study.converged) {
        const auto& row = study.rows[*study.converged];
        fmt::print(
            "converged at i = {}: |eps_{} - 1| = {:.4f} % < {:g} %, time step T = {:.0e} s\n",
            row.exponent, row.exponent, std::fabs(*row.ratio - 1) * 100, o.tolerance * 100,
            row.timestep);
    } else {
        fmt::print("not converged: no |eps_i - 1| < {:g} % from T = {:.0e} s to {:.0e} s\n",
                   o.tolerance * 100, o.from, o.to);
    }
    if (!o.json.empty()) {
        nlohmann::json runs = nlohmann::json::array();
        for (std::size_t k = 0; k < study.rows.size(); ++k) {
            const auto& row = study.rows[k];
            runs.push_back(
                {{"i", row.exponent},
                 {"timestep_s", row.timestep},
                 {"u_rms", row.rms},
                 {"epsilon", row.ratio ? nlohmann::json(*row.ratio) : nlohmann::json(nullptr)},
                 {"steps", steps[k]},
                 {"seconds", seconds[k]}});
        }
        nlohmann::json j;
        j["model"] = o.model;
        j["signal"] = o.signal;
        j["tolerance"] = o.tolerance;
        j["runs"] = runs;
        j["converged"] = study.converged.has_value();
        j["converged_i"] = study.converged ? nlohmann::json(study.rows[*study.converged].exponent)
                                           : nlohmann::json(nullptr);
        j["timestep_s"] = study.converged ? nlohmann::json(study.rows[*study.converged].timestep)
                                          : nlohmann::json(nullptr);
        writeTextFile(o.json, j.dump(2) + "\n");
    }
    return study.converged ? 0 : 1;
}

} // namespace

void addSystemCommands(CLI::App& app, int& exitCode) {
    auto* system = app.add_subcommand("system", "1D TLM system models (Hopsan .hmf)");
    system->require_subcommand(1);

    auto run = std::make_shared<RunOptions>();
    auto* runCmd = system->add_subcommand("run", "Simulate a model and write its results");
    runCmd->add_option("model", run->model, "Model file (.hmf)")->required();
    runCmd->add_option("-o,--output", run->output, "Results CSV (default results.csv)");
    runCmd->add_option("--format", run->format, "CSV layout: koppla (one header line) or hopsan");
    runCmd->add_option("--start", run->start, "Start time [s]");
    runCmd->add_option("--stop", run->stop, "Stop time [s]");
    runCmd->add_option("--timestep", run->timestep, "Time step [s]");
    runCmd->add_option("--samples", run->samples, "Number of log samples");
    runCmd->add_option("--set", run->sets, "NAME=VALUE: a system parameter, or Component#parameter")->take_all();
    runCmd->add_option("--summary", run->summary, "The JSON summary (default: the results' name with .json)");
    runCmd->add_flag("-q,--quiet", run->quiet, "No summary on stdout");
    runCmd->add_flag("-v,--verbose", run->verbose, "Also print info messages");
    runCmd->callback([run, &exitCode] { exitCode = runCommand(*run); });

    auto hvc = std::make_shared<std::string>();
    auto verbose = std::make_shared<bool>(false);
    auto* validateCmd = system->add_subcommand("validate", "Run a Hopsan validation (.hvc) against its reference data");
    validateCmd->add_option("hvc", *hvc, "Validation file (.hvc)")->required();
    validateCmd->add_flag("-v,--verbose", *verbose, "Also print info messages");
    validateCmd->callback([hvc, verbose, &exitCode] { exitCode = validateCommand(*hvc, *verbose); });

    auto infoPath = std::make_shared<std::string>();
    auto infoSets = std::make_shared<std::vector<std::string>>();
    auto* infoCmd = system->add_subcommand("info", "Components, ports and parameters of a model");
    infoCmd->add_option("model", *infoPath, "Model file (.hmf)")->required();
    infoCmd->add_option("--set", *infoSets, "NAME=VALUE overrides")->take_all();
    infoCmd->callback([infoPath, infoSets] { infoCommand(*infoPath, *infoSets); });

    auto filter = std::make_shared<std::string>();
    auto brief = std::make_shared<bool>(false);
    auto* compCmd = system->add_subcommand(
        "components", "The component library by domain, with ports and parameters");
    compCmd->add_option("filter", *filter, "Only types whose name contains this");
    compCmd->add_flag("--brief", *brief, "Names, kinds and descriptions only");
    compCmd->callback([filter, brief] { componentsCommand(*filter, *brief); });

    auto conv = std::make_shared<ConvergeOptions>();
    auto* convCmd = system->add_subcommand(
        "converge", "Time-step convergence study: u_rms of a signal for T = 10^-i s");
    convCmd->add_option("model", conv->model, "Model file (.hmf)")->required();
    convCmd
        ->add_option("--signal", conv->signal, "Logged variable (Component#Port#Variable or alias)")
        ->required();
    convCmd->add_option("--from", conv->from,
                        "Largest time step, a power of ten [s] (default 1e-3)");
    convCmd->add_option("--to", conv->to, "Smallest time step, a power of ten [s] (default 1e-7)");
    convCmd->add_option("--tolerance", conv->tolerance,
                        "Converged when |eps_i - 1| < this (default 1e-3)");
    convCmd->add_option("--stop", conv->stop, "Stop time [s]");
    convCmd->add_option("--samples", conv->samples, "Number of log samples");
    convCmd
        ->add_option("--set", conv->sets, "NAME=VALUE: a system parameter, or Component#parameter")
        ->take_all();
    convCmd->add_option("--json", conv->json, "Write the study as JSON here");
    convCmd->add_flag("-v,--verbose", conv->verbose, "Also print info messages");
    convCmd->callback([conv, &exitCode] { exitCode = convergeCommand(*conv); });
}

} // namespace koppla::app
