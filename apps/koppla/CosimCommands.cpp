// `koppla cosim fmu|serve|run` (docs/cli.md, docs/theory/cosim.md): the FMU generator, the FE side
// of a coupled run, and both sides in one command.

#include "CosimCommands.hpp"

#include "ComponentRegistry.hpp"
#include "Terminal.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "cosim/FmuGenerator.hpp"
#include "cosim/Serve.hpp"
#include "cosim/config/CosimConfig.hpp"
#include "dyna/DeckReader.hpp"
#include "hmf/ModelFile.hpp"
#include "hmf/Results.hpp"
#include "link/Connection.hpp"
#include "tlm/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <random>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace koppla::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// SIGINT/SIGTERM (Terminal.hpp): the run stops after the current step with its output complete;
// the link's blocking waits see the flag too.
void catchSignals() {
    catchStopSignals();
    link::setInterruptFlag(&stopSignal());
}

// "ADDR:PORT" (or ":PORT", or "PORT") -> address, port.
std::pair<std::string, int> parseListen(const std::string& text) {
    const auto colon = text.rfind(':');
    std::string address = colon == std::string::npos ? "127.0.0.1" : text.substr(0, colon);
    const std::string port = colon == std::string::npos ? text : text.substr(colon + 1);
    if (address.empty()) address = "0.0.0.0";
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    KOPPLA_CHECK(!port.empty() && *end == '\0' && p >= 0 && p <= 65535,
                 "--listen '{}': expected ADDR:PORT, PORT 0 to 65535", text);
    return {address, int(p)};
}

dyna::DeckResult readDeck(const std::string& path, bool verbose) {
    dyna::ReadOptions ro;
    ro.logger = stderrLogger(verbose);
    return dyna::readDeck(path, ro);
}

// ---------------------------------------------------------------------------------------------
// cosim fmu

struct FmuOptions {
    std::string config, output, identifier;
};

void fmuCommand(const FmuOptions& o) {
    const cosim::CosimConfig config = cosim::readCosimConfig(o.config);
    cosim::FmuGeneratorOptions go;
    go.modelIdentifier = o.identifier;
    const fmi::ModelDescription md = cosim::generateCosimFmu(config, o.output, go);
    fmt::print("fmu         {} ({} variables: {} hydraulic, {} mechanical port(s))\n", o.output,
               md.modelVariables.size(), config.count(cosim::PortKind::Hydraulic),
               config.count(cosim::PortKind::Mechanical));
    fmt::print("guid        {}\n", md.guid);
}

// A progress line on stderr for long runs: simulated time, steps per second, time left.
class ProgressLine {
  public:
    ProgressLine(double start, double stop, double dt)
        : _start(start), _stop(stop), _dt(dt), _t0(Clock::now()), _on(stderrIsTerminal()) {}
    ~ProgressLine() { finish(); }
    void update(double fraction) {
        if (!_on) return;
        const double elapsed = secondsSince(_t0);
        if (elapsed < 1.0 || elapsed - _last < 0.25) return;
        _last = elapsed;
        const double t = _start + fraction * (_stop - _start);
        const double steps = fraction * (_stop - _start) / _dt;
        const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        fmt::print(stderr,
                   "\rcosim  t = {:.6f} s ({:3.0f} %)  {:.0f} steps/s  {:.0f} s left \033[K", t,
                   100.0 * fraction, steps / elapsed, eta);
        std::fflush(stderr);
        _drawn = true;
    }
    void finish() {
        if (_drawn) fmt::print(stderr, "\r\033[K");
        _drawn = false;
    }

  private:
    double _start, _stop, _dt;
    Clock::time_point _t0;
    bool _on, _drawn = false;
    double _last = 0.0;
};

// ---------------------------------------------------------------------------------------------
// cosim serve

struct ServeCliOptions {
    std::string deck, config, output = "cosim_fe", listen, portFile;
    int threads = 0; // 0: automatic (cosim::autoThreads)
    double timeout = -1.0;
    bool quiet = false, verbose = false;
};

int serveCommand(const ServeCliOptions& o) {
    catchSignals();
    const cosim::CosimConfig config = cosim::readCosimConfig(o.config);
    const dyna::DeckResult deck = readDeck(o.deck, o.verbose);
    cosim::ServeOptions so;
    so.outputDir = o.output;
    if (!o.listen.empty()) std::tie(so.address, so.port) = parseListen(o.listen);
    so.timeout = o.timeout;
    so.threads = o.threads; // 0: automatic
    so.logger = stderrLogger(o.verbose);
    for (const auto& f : deck.files) so.inputFiles.push_back(f.string());
    for (const auto& f : config.files) so.inputFiles.push_back(f.string());
    for (const auto& [name, count] : deck.unknownKeywords) so.unknownKeywords.push_back(name);
    so.warnings = deck.warnings;
    so.listening = [&](const std::string& address, int port) {
        if (!o.portFile.empty()) {
            const std::string tmp = o.portFile + ".tmp";
            writeTextFile(tmp, fmt::format("{}\n", port));
            fs::rename(tmp, o.portFile); // whole or not at all
        }
        if (!o.quiet) fmt::print("listening   {}:{}\n", address, port);
        std::fflush(stdout);
    };
    so.stopRequested = [] { return stopRequested(); };
    const auto& c = config.control;
    ProgressLine line(c.start, c.stop, c.dt);
    so.progress = [&](double t) { line.update((t - c.start) / (c.stop - c.start)); };
    const cosim::ServeSummary s = cosim::serve(deck.model, config, so);
    line.finish();
    if (!o.quiet) {
        fmt::print("client      {}: {} steps to t = {} s, {} FE cycles (at most {} per step)\n",
                   s.client, s.steps, s.time, s.cycles, s.substepsMax);
        fmt::print("time        {:.3f} s in all: FE {:.3f} s, waiting for the system side {:.3f} "
                   "s, output {:.3f} s\n",
                   s.wallSeconds, s.solverSeconds, s.waitSeconds, s.outputSeconds);
        fmt::print("output      {}: {} files\n", o.output, s.files.size());
    }
    if (s.status == "interrupted") return stopExitCode();
    return 0;
}

// ---------------------------------------------------------------------------------------------
// cosim run

struct RunCliOptions {
    std::vector<std::string> inputs; // SYSTEM.hmf DECK.k, or a folder
    std::string config, output = "cosim_results";
    std::vector<std::string> sets;
    double stop = NAN;
    int threads = 0; // 0: decided from the cores
    bool quiet = false, verbose = false;
};

// The FMIWrapperQ components of a model file and the FMU each names (relative to the file).
std::vector<std::pair<std::string, fs::path>> fmuComponents(const fs::path& model) {
    pugi::xml_document doc;
    const std::string text = readTextFile(model);
    const auto parsed = doc.load_buffer(text.data(), text.size());
    KOPPLA_CHECK(parsed, "{}: not an XML model file: {}", model.string(), parsed.description());
    std::vector<std::pair<std::string, fs::path>> out;
    for (const auto& x :
         doc.select_nodes("/hopsanmodelfile/system/objects/component[@typename='FMIWrapperQ']")) {
        const pugi::xml_node c = x.node();
        const auto path = c.select_node("parameters/parameter[@name='path']");
        if (!path) continue;
        fs::path p = path.node().attribute("value").value();
        if (p.is_relative()) p = (model.parent_path() / p).lexically_normal();
        out.emplace_back(c.attribute("name").value(), p);
    }
    return out;
}

// The folder form: the system model (the one .hmf), the configuration (the .k with *COSIM_CONTROL)
// and the deck (the other .k).
void resolveFolder(RunCliOptions& o, fs::path& system, fs::path& deck) {
    const fs::path dir = o.inputs[0];
    std::vector<fs::path> hmf, configs, decks;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (!e.is_regular_file()) continue;
        const auto ext = e.path().extension();
        if (ext == ".hmf")
            hmf.push_back(e.path());
        else if (ext == ".k" || ext == ".key" || ext == ".dyn")
            (readTextFile(e.path()).find("*COSIM_CONTROL") != std::string::npos ? configs : decks)
                .push_back(e.path());
    }
    KOPPLA_CHECK(hmf.size() == 1,
                 "{}: {} system models (.hmf) in the folder; one is needed (or give SYSTEM.hmf "
                 "DECK.k --config)",
                 dir.string(), hmf.size());
    KOPPLA_CHECK(o.config.empty() ? configs.size() == 1 : true,
                 "{}: {} configurations (.k with *COSIM_CONTROL) in the folder; one is needed",
                 dir.string(), configs.size());
    KOPPLA_CHECK(decks.size() == 1,
                 "{}: {} FE decks (.k without *COSIM_CONTROL) in the folder; one is needed",
                 dir.string(), decks.size());
    system = hmf[0];
    deck = decks[0];
    if (o.config.empty()) o.config = configs[0].string();
}

// The FE side as a child process of this program, its output in `dir`.
class FeChild {
  public:
    FeChild(const fs::path& deck, const fs::path& config, const fs::path& dir, int threads,
            const std::string& token)
        : _dir(dir) {
        fs::create_directories(dir);
        _portFile = dir / "port";
        fs::remove(_portFile);
        const std::string exe = fs::read_symlink("/proc/self/exe").string();
        std::vector<std::string> args = {exe,           "cosim",
                                         "serve",       deck.string(),
                                         "--config",    config.string(),
                                         "-o",          dir.string(),
                                         "--listen",    "127.0.0.1:0",
                                         "--port-file", _portFile.string(),
                                         "--threads",   std::to_string(threads)};
        (void)token;
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        const std::string log = (dir / "serve.log").string();
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
        // The OpenMP runtime keeps its default wait policy: the system side sleeps while the FE
        // side computes, and a passive policy's wake-ups cost more than they save
        // (docs/performance.md, "Co-simulation: threads").
        const int rc = posix_spawn(&_pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        KOPPLA_CHECK(rc == 0, "cannot start the FE side ({}): {}", exe, std::strerror(rc));
    }
    ~FeChild() {
        if (_pid > 0) {
            ::kill(_pid, SIGTERM);
            wait(5.0);
            if (_pid > 0) {
                ::kill(_pid, SIGKILL);
                wait(5.0);
            }
        }
    }
    // The port the child listens on, once it has written it; an Error if it dies first or takes
    // longer than `timeout`.
    int port(double timeout) {
        const auto t0 = Clock::now();
        for (;;) {
            std::ifstream in(_portFile);
            int p = 0;
            if (in >> p && p > 0) return p;
            if (exited())
                throw Error(fmt::format("the FE side stopped before listening (exit code {}): {}",
                                        _status, lastLog()));
            KOPPLA_CHECK(secondsSince(t0) < timeout,
                         "the FE side did not start listening within {} s: {}", timeout, lastLog());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    }
    // Waits for the child's exit (true) up to `timeout`.
    bool wait(double timeout) {
        const auto t0 = Clock::now();
        while (!exited()) {
            if (secondsSince(t0) > timeout) return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        return true;
    }
    int status() const { return _status; }
    std::string lastLog() const {
        std::ifstream in(_dir / "serve.log");
        std::string line, last;
        while (std::getline(in, line))
            if (!line.empty()) last = line;
        return last.empty() ? "(no output)" : last;
    }

  private:
    bool exited() {
        if (_pid <= 0) return true;
        int st = 0;
        const pid_t r = ::waitpid(_pid, &st, WNOHANG);
        if (r == 0) return false;
        _pid = -1;
        _status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        return true;
    }
    fs::path _dir, _portFile;
    pid_t _pid = -1;
    int _status = -1;
};

int runCommand(RunCliOptions o) {
    catchSignals();
    const auto wall0 = Clock::now();
    fs::path system, deck;
    if (o.inputs.size() == 1 && fs::is_directory(o.inputs[0])) {
        resolveFolder(o, system, deck);
    } else {
        KOPPLA_CHECK(
            o.inputs.size() == 2,
            "cosim run: give SYSTEM.hmf DECK.k --config CONFIG.k, or a folder with all three");
        system = o.inputs[0];
        deck = o.inputs[1];
        KOPPLA_CHECK(!o.config.empty(),
                     "cosim run: --config CONFIG.k is needed with SYSTEM.hmf DECK.k");
    }
    const cosim::CosimConfig config = cosim::readCosimConfig(o.config);
    const fs::path out = o.output;
    fs::create_directories(out);

    // 1. The FMU the system model names (generated when missing or out of date).
    const auto components = fmuComponents(system);
    KOPPLA_CHECK(components.size() == 1,
                 "{}: {} FMIWrapperQ components with an FMU path; a coupled run needs exactly one "
                 "(the generated FMU)",
                 system.string(), components.size());
    const auto& [component, fmuPath] = components[0];
    const fs::path fmu = fmuPath;
    bool generated = false;
    if (!cosim::cosimFmuUpToDate(config, fmu)) {
        cosim::generateCosimFmu(config, fmu);
        generated = true;
    }

    // 2. The FE side, on a free loopback port.
    const int threads = o.threads; // 0: the FE side decides (cosim::autoThreads)
    FeChild child(deck, o.config, out / "fe", threads, config.connection.token);
    const int port = child.port(config.connection.timeout);

    // 3. The system model, with the FMU pointed at that port.
    const Logger logger = stderrLogger(o.verbose);
    hmf::LoadOptions lo;
    lo.registry = &componentRegistry();
    lo.logger = logger;
    for (const auto& s : o.sets) lo.overrides.push_back(hmf::parseOverride(s));
    lo.overrides.emplace_back(component + "#port", std::to_string(port));
    lo.overrides.emplace_back(component + "#host", "127.0.0.1");
    hmf::ModelFile model = hmf::loadModel(system, lo);
    tlm::SimulationSettings s = model.settings;
    if (!std::isnan(o.stop)) s.stopTime = o.stop;
    if (std::fabs(s.timestep - config.control.dt) > 1e-12 * config.control.dt)
        logger.info(fmt::format("the system step is the configuration's {} s (the model says {} s)",
                                config.control.dt, s.timestep));
    s.timestep = config.control.dt;
    std::string systemError;
    double simSeconds = 0.0;
    std::size_t steps = 0;
    double reached = s.startTime; // the system side's time at the end
    std::map<std::string, std::string> systemUnits; // of system.csv
    {
        std::unique_ptr<tlm::Simulation> sim;
        try {
            sim = std::make_unique<tlm::Simulation>(*model.system, s, logger);
            sim->initialize();
            sim->setStopFlag(&stopSignal()); // a signal: stop after this step, then BYE
            ProgressLine line(s.startTime, s.stopTime, s.timestep);
            const auto sim0 = Clock::now();
            sim->run([&](double f) { line.update(f); });
            simSeconds = secondsSince(sim0);
            line.finish();
            sim->finalize(); // the FMU says BYE
        } catch (const Error& e) {
            systemError = fmt::format("{}: {}", system.string(), e.what());
        }
        // What the system side logged, also up to a failure.
        if (sim) {
            steps = sim->stepsTaken();
            reached = sim->time();
            if (sim->loggedSamples() > 0) {
                writeCsv(out / "system.csv", hmf::resultsTable(*sim));
                systemUnits = hmf::resultsUnits(*sim);
            }
        }
    } // the FMU's instance is freed: after a failure the FE side sees the connection close

    // 4. The FE side's end and its summary.
    const bool ended = child.wait(config.connection.timeout);
    nlohmann::json fe;
    try {
        fe = nlohmann::json::parse(readTextFile(out / "fe" / "summary.json"));
    } catch (...) {
    }
    nlohmann::json j;
    const std::string feStatus = fe.value("status", std::string("unknown"));
    const bool ok = systemError.empty() && ended && child.status() == 0 && feStatus == "completed";
    j["status"] = stopRequested() ? "interrupted" : ok ? "completed" : "failed";
    if (stopRequested() && systemError.empty() && ok)
        j["error"] = fmt::format("interrupted by signal {} at t = {} s", stopSignal().load(), reached);
    else if (!systemError.empty())
        j["error"] = systemError;
    else if (!ok)
        j["error"] = fe.value("error", child.lastLog());
    j["system_model"] = system.string();
    j["deck"] = deck.string();
    j["configuration"] = o.config;
    j["fmu"] = fmu.string();
    j["fmu_generated"] = generated;
    j["scheme"] = std::string(cosim::toString(config.control.scheme));
    j["system_step_s"] = config.control.dt;
    j["start_time_s"] = s.startTime;
    j["stop_time_s"] = s.stopTime;
    j["time_s"] = reached;
    j["steps"] = steps;
    j["fe_threads"] = fe.value("threads", threads);
    j["wall_seconds"] = secondsSince(wall0);
    j["system_seconds"] = simSeconds; // the system simulation, the exchange included
    j["fe_seconds"] = fe.value("solver_seconds", 0.0);
    j["fe_wall_seconds"] = fe.value("wall_seconds", 0.0);
    j["fe_cycles"] = fe.value("fe_cycles", 0);
    j["exchange_seconds"] = fe.value("client_exchange_seconds", 0.0);
    j["exchange_latency_median_s"] = fe.value("exchange_latency_median_s", 0.0);
    j["exchange_latency_p99_s"] = fe.value("exchange_latency_p99_s", 0.0);
    j["files"] = {{"system", "system.csv"},
                  {"coupling", "fe/coupling.csv"},
                  {"fe", "fe/"},
                  {"fe_summary", "fe/summary.json"},
                  {"fe_log", "fe/serve.log"}};
    j["units"] = fe.contains("units") ? fe["units"] : nlohmann::json::object();
    if (!systemUnits.empty()) j["units"]["system.csv"] = systemUnits;
    writeTextFile(out / "summary.json", j.dump(2) + "\n");
    if (!o.quiet) {
        fmt::print("system      {}: {} steps of {} s, {:.3f} s\n", system.string(), steps,
                   s.timestep, simSeconds);
        fmt::print("FE side     {}: {} cycles, FE {:.3f} s; exchange latency median {:.1f} us, p99 "
                   "{:.1f} us\n",
                   deck.string(), j["fe_cycles"].get<long long>(), j["fe_seconds"].get<double>(),
                   1e6 * j["exchange_latency_median_s"].get<double>(),
                   1e6 * j["exchange_latency_p99_s"].get<double>());
        fmt::print("output      {} (system.csv, fe/, summary.json)\n", out.string());
    }
    if (stopRequested()) return stopExitCode();
    if (!systemError.empty()) throw Error(systemError);
    if (!ok) throw Error(fmt::format("the FE side failed: {}", j.value("error", std::string("?"))));
    return 0;
}

} // namespace

void addCosimCommands(CLI::App& app, int& exitCode) {
    auto* cosim = app.add_subcommand(
        "cosim", "The co-simulation: the FMU generator, the FE side, a coupled run");
    cosim->require_subcommand(1);

    auto fmu = std::make_shared<FmuOptions>();
    auto* fmuCmd =
        cosim->add_subcommand("fmu", "Generate the co-simulation FMU from a configuration");
    fmuCmd->add_option("config", fmu->config, "Configuration (*COSIM_ cards)")->required();
    fmuCmd->add_option("-o,--output", fmu->output, "The FMU to write")->required();
    fmuCmd->add_option("--model-identifier", fmu->identifier,
                       "modelIdentifier (default: the file's stem)");
    fmuCmd->callback([fmu] { fmuCommand(*fmu); });

    auto serve = std::make_shared<ServeCliOptions>();
    auto* serveCmd =
        cosim->add_subcommand("serve", "The FE side: listen, then run the structure step by step");
    serveCmd->add_option("deck", serve->deck, "LS-DYNA keyword deck of the structure")->required();
    serveCmd->add_option("--config", serve->config, "Configuration (*COSIM_ cards)")->required();
    serveCmd->add_option("-o,--output", serve->output,
                         "Output folder (FE outputs, coupling.csv, summary.json)");
    serveCmd->add_option("--listen", serve->listen,
                         "ADDR:PORT to listen on (default 127.0.0.1 and the configuration's port)");
    serveCmd->add_option("--port-file", serve->portFile, "Write the port listened on to this file");
    serveCmd->add_option("--threads", serve->threads,
                         "OpenMP threads of the FE solver (default: the cores for a model with deformable "
                         "elements, 1 for a rigid one)");
    serveCmd->add_option("--timeout", serve->timeout,
                         "Seconds to wait for the client and for each message");
    serveCmd->add_flag("-q,--quiet", serve->quiet, "No summary on stdout");
    serveCmd->add_flag("-v,--verbose", serve->verbose, "Info messages on stderr");
    serveCmd->callback([serve, &exitCode] { exitCode = serveCommand(*serve); });

    auto run = std::make_shared<RunCliOptions>();
    auto* runCmd = cosim->add_subcommand(
        "run", "A coupled run: the FMU, the FE side and the system model in one command");
    runCmd
        ->add_option("inputs", run->inputs,
                     "SYSTEM.hmf DECK.k, or a folder holding both and the configuration")
        ->required()
        ->expected(1, 2);
    runCmd->add_option("--config", run->config, "Configuration (*COSIM_ cards)");
    runCmd->add_option("-o,--output", run->output, "Output folder");
    runCmd->add_option("--set", run->sets, "NAME=VALUE: a system parameter or component value");
    runCmd->add_option("--stop", run->stop, "Stop time, s");
    runCmd->add_option("--threads", run->threads,
                       "FE threads (default: the cores for a model with deformable elements, 1 for a rigid one)");
    runCmd->add_flag("-q,--quiet", run->quiet, "No summary on stdout");
    runCmd->add_flag("-v,--verbose", run->verbose, "Info messages on stderr");
    runCmd->callback([run, &exitCode] { exitCode = runCommand(*run); });
}

} // namespace koppla::app
