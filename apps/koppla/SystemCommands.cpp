#include "SystemCommands.hpp"

#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "hmf/ModelFile.hpp"
#include "hmf/Results.hpp"
#include "hmf/Validation.hpp"
#include "tlm/Registry.hpp"
#include "tlm/Simulation.hpp"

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
    options.logger = logger;
    for (const auto& s : sets) options.overrides.push_back(hmf::parseOverride(s));
    return hmf::loadModel(path, options);
}

void runCommand(const RunOptions& o) {
    const auto wall0 = Clock::now();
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
    ProgressBar bar("simulating");
    const auto sim0 = Clock::now();
    sim.run([&](double f) { bar.update(f); });
    const double simSeconds = secondsSince(sim0);
    bar.finish();
    sim.finalize();

    const std::string output = o.output.empty() ? "results.csv" : o.output;
    if (o.format == "hopsan") hmf::writeHopsanCsv(output, sim, model);
    else writeCsv(output, hmf::resultsTable(sim));

    const double wall = secondsSince(wall0);
    const double nsPerComponentStep =
        sim.stepsTaken() && sim.componentCount()
            ? simSeconds * 1e9 / double(sim.stepsTaken()) / double(sim.componentCount())
            : 0.0;
    if (!o.summary.empty()) {
        nlohmann::json j;
        j["model"] = o.model;
        j["results"] = output;
        j["steps"] = sim.stepsTaken();
        j["components"] = sim.componentCount();
        j["start_time"] = s.startTime;
        j["stop_time"] = s.stopTime;
        j["timestep"] = s.timestep;
        j["samples"] = sim.loggedSamples();
        j["variables"] = sim.variables().size();
        j["simulation_seconds"] = simSeconds;
        j["wall_seconds"] = wall;
        j["ns_per_component_step"] = nsPerComponentStep;
        writeTextFile(o.summary, j.dump(2) + "\n");
    }
    if (!o.quiet) {
        fmt::print("model       {}\n", o.model);
        fmt::print("simulated   {} s to {} s, step {} s: {} steps, {} components\n", s.startTime,
                   s.stopTime, s.timestep, sim.stepsTaken(), sim.componentCount());
        fmt::print("results     {} ({} samples, {} variables)\n", output, sim.loggedSamples(),
                   sim.variables().size());
        fmt::print("time        {:.4f} s simulation ({:.2f} ns per component-step), {:.3f} s in all\n",
                   simSeconds, nsPerComponentStep, wall);
    }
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

void componentsCommand(const std::string& filter) {
    const auto& reg = tlm::defaultRegistry();
    std::size_t n = 0;
    for (const auto& e : reg.entries()) {
        if (!filter.empty() && std::string_view(e.typeName).find(filter) == std::string_view::npos) continue;
        auto c = e.create();
        fmt::print("{} ({}-type, {}): {}\n", e.typeName, toString(c->kind()), e.library, c->spec().description);
        fmt::print("    ports\n");
        printPorts(c->spec());
        fmt::print("    parameters\n");
        printParameters(c->spec(), nullptr);
        ++n;
    }
    fmt::print("{} component types\n", n);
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
    runCmd->add_option("--summary", run->summary, "Write a JSON summary here");
    runCmd->add_flag("-q,--quiet", run->quiet, "No summary on stdout");
    runCmd->add_flag("-v,--verbose", run->verbose, "Also print info messages");
    runCmd->callback([run] { runCommand(*run); });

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
    auto* compCmd = system->add_subcommand("components", "The component library with ports and parameters");
    compCmd->add_option("filter", *filter, "Only types whose name contains this");
    compCmd->callback([filter] { componentsCommand(*filter); });
}

} // namespace koppla::app
