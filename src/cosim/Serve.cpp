#include "cosim/Serve.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "cosim/StructureCoupling.hpp"
#include "fe/mesh/NodeOrder.hpp"
#include "fe/output/RunOutputs.hpp"
#include "link/Connection.hpp"
#include "link/Listener.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>
#include <algorithm>

namespace koppla::cosim {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool isLoopback(const std::string& address) {
    return address == "127.0.0.1" || address == "localhost" || address.rfind("127.", 0) == 0;
}

// coupling.csv: one row per system step at the configuration's interval, flushed regularly so
// that a run that dies leaves every row but the last few written.
class CouplingHistory {
  public:
    CouplingHistory(const std::filesystem::path& path, const CosimConfig& config)
        : _interval(config.control.historyInterval), _file(std::fopen(path.string().c_str(), "w")) {
        KOPPLA_CHECK(_file, "{}: cannot write the file", path.string());
        std::string header;
        for (const auto& [name, unit] : historyColumns(config))
            header += (header.empty() ? "" : ",") + name;
        std::fprintf(_file, "%s\n", header.c_str());
    }
    ~CouplingHistory() {
        if (_file) std::fclose(_file);
    }
    CouplingHistory(const CouplingHistory&) = delete;
    CouplingHistory& operator=(const CouplingHistory&) = delete;

    void write(double t, const std::vector<PortResult>& ports, const CosimConfig& config,
               int substeps) {
        if (_interval > 0.0 && t < _next - 1e-9 * _interval) return;
        if (_interval > 0.0) _next = (std::floor(t / _interval + 1e-9) + 1.0) * _interval;
        _row.clear();
        fmt::format_to(std::back_inserter(_row), "{}", t);
        for (std::size_t i = 0; i < ports.size(); ++i) {
            const PortResult& r = ports[i];
            if (config.ports[i].kind == PortKind::Hydraulic)
                fmt::format_to(std::back_inserter(_row), ",{},{},{},{},{}", r.c, r.Zc, r.flow,
                               r.effort, r.state);
            else
                fmt::format_to(std::back_inserter(_row), ",{},{},{},{},{}", r.c, r.Zc, r.state,
                               r.flow, r.effort);
        }
        fmt::format_to(std::back_inserter(_row), ",{}\n", substeps);
        std::fwrite(_row.data(), 1, _row.size(), _file);
        if (++_rows % 1000 == 0) std::fflush(_file);
    }
    void flush() { std::fflush(_file); }

  private:
    double _interval, _next = -1e300;
    std::FILE* _file;
    std::string _row;
    std::size_t _rows = 0;
};

// Why a HELLO does not fit this configuration, or "" if it does.
std::string helloMismatch(const link::Hello& h, const CosimConfig& config) {
    if (h.configHash != configHash(config))
        return fmt::format("the client's configuration (hash {:016x}) is not this one ({:016x}, "
                           "{}): generate the FMU "
                           "from the same configuration",
                           h.configHash, configHash(config), config.file.string());
    if (!config.connection.token.empty() && h.token != config.connection.token)
        return "wrong token";
    if (h.ports.size() != config.ports.size())
        return fmt::format("{} ports in the client's HELLO, {} configured", h.ports.size(),
                           config.ports.size());
    for (std::size_t i = 0; i < h.ports.size(); ++i) {
        const auto kind = config.ports[i].kind == PortKind::Hydraulic ? link::PortKind::Hydraulic
                                                                      : link::PortKind::Mechanical;
        if (h.ports[i].name != config.ports[i].name || h.ports[i].kind != kind)
            return fmt::format("port {} is '{}' ({}) in the HELLO, '{}' ({}) here", i + 1,
                               h.ports[i].name, link::toString(h.ports[i].kind),
                               config.ports[i].name, toString(config.ports[i].kind));
    }
    if (!(std::fabs(h.dt - config.control.dt) <= 1e-12 * config.control.dt))
        return fmt::format("system step {} s in the HELLO, {} s configured", h.dt,
                           config.control.dt);
    if (!(h.stop >= h.start))
        return fmt::format("stop time {} before start time {}", h.stop, h.start);
    return "";
}

void writeSummary(const std::filesystem::path& path, const ServeSummary& s,
                  const CosimConfig& config, const StructureCoupling* structure,
                  const ServeOptions& o) {
    nlohmann::json j;
    j["status"] = s.status;
    if (!s.error.empty()) j["error"] = s.error;
    j["configuration"] = config.file.string();
    j["scheme"] = std::string(toString(config.control.scheme));
    j["client"] = s.client;
    j["system_step_s"] = config.control.dt;
    j["steps"] = s.steps;
    j["time_s"] = s.time;
    j["fe_cycles"] = s.cycles;
    j["fe_step_first_s"] = s.feStep;
    j["fe_substeps_max"] = s.substepsMax;
    j["threads"] = s.threads;
    j["wall_seconds"] = s.wallSeconds;
    j["solver_seconds"] = s.solverSeconds;
    j["wait_seconds"] = s.waitSeconds; // blocked waiting for the system side's next STEP
    j["output_seconds"] = s.outputSeconds;
    j["client_exchange_seconds"] = s.clientExchangeSeconds;
    j["exchange_latency_median_s"] = s.latencyMedian;
    j["exchange_latency_p99_s"] = s.latencyP99;
    nlohmann::json ports = nlohmann::json::array();
    const auto masses =
        structure ? structure->portMasses() : std::vector<double>(config.ports.size(), 0.0);
    for (std::size_t i = 0; i < config.ports.size(); ++i) {
        nlohmann::json p = {{"name", config.ports[i].name},
                            {"kind", std::string(toString(config.ports[i].kind))},
                            {"symmetry", config.ports[i].symmetry}};
        if (config.ports[i].kind == PortKind::Mechanical) p["mass_kg"] = masses[i];
        ports.push_back(p);
    }
    j["ports"] = ports;
    auto units = s.units; // the FE histories'
    units["coupling.csv"] = historyColumns(config);
    j["units"] = fe::unitsJson(units);
    if (structure) {
        const fe::Energies e = structure->solver().energies();
        j["energies"] = {{"kinetic", e.kinetic},     {"internal", e.internal},
                         {"hourglass", e.hourglass}, {"contact", e.contact},
                         {"damping", e.damping},     {"external_work", e.externalWork},
                         {"total", e.total()}};
    }
    if (!s.peakStresses.empty()) j["von_mises_max"] = fe::peakStressJson(s.peakStresses);
    j["files"] = s.files;
    j["input_files"] = o.inputFiles;
    j["unknown_keywords"] = o.unknownKeywords;
    j["warnings"] = o.warnings;
    writeTextFile(path, j.dump(2) + "\n");
}

} // namespace

int autoThreads(const fe::Model& model) {
    const auto deformable = [&](const fe::SolidElement& e) {
        for (const auto& p : model.parts) {
            if (p.id != e.part) continue;
            for (const auto& m : model.materials)
                if (m.id == p.material) return m.kind != fe::Material::Kind::Rigid;
        }
        return false;
    };
    const bool any = std::any_of(model.solids.begin(), model.solids.end(), deformable);
    return any ? int(std::max(1u, std::thread::hardware_concurrency())) : 1;
}

std::vector<std::pair<std::string, std::string>> historyColumns(const CosimConfig& config) {
    std::vector<std::pair<std::string, std::string>> cols = {{"time", "s"}};
    for (const PortConfig& p : config.ports) {
        if (p.kind == PortKind::Hydraulic) {
            for (const auto& [v, u] : {std::pair<const char*, const char*>{"c", "Pa"},
                                       {"Zc", "Pa s/m^3"},
                                       {"q", "m^3/s"},
                                       {"p", "Pa"},
                                       {"area", "m^2"}})
                cols.emplace_back(p.name + "." + v, u);
        } else {
            for (const auto& [v, u] : {std::pair<const char*, const char*>{"c", "N"},
                                       {"Zc", "N s/m"},
                                       {"x", "m"},
                                       {"v", "m/s"},
                                       {"f", "N"}})
                cols.emplace_back(p.name + "." + v, u);
        }
    }
    cols.emplace_back("fe_substeps", "1");
    return cols;
}

ServeSummary serve(const fe::Model& deckModel, const CosimConfig& config, const ServeOptions& o) {
    const auto wall0 = Clock::now();
    std::error_code ec;
    std::filesystem::create_directories(o.outputDir, ec);
    KOPPLA_CHECK(!ec, "{}: cannot create the output folder: {}", o.outputDir.string(),
                 ec.message());
    const double timeout = o.timeout > 0.0 ? o.timeout : config.connection.timeout;
    const int port = o.port >= 0 ? o.port : config.connection.port;
    KOPPLA_CHECK(isLoopback(o.address) || !config.connection.token.empty(),
                 "{}: serving other hosts (address {}) needs a token on the second card of "
                 "*COSIM_CONNECTION",
                 config.file.string(), o.address);

    ServeSummary s;
    fe::RunSummary files; // the FE outputs' file list
    std::unique_ptr<StructureCoupling> structure;
    std::optional<fe::RunOutputs> outputs;
    std::optional<CouplingHistory> history;
    std::optional<link::Connection> connection;
    auto finish = [&] {
        s.wallSeconds = secondsSince(wall0);
        if (structure) {
            s.cycles = structure->cycles();
            if (outputs) {
                try {
                    outputs->write(structure->solver(), structure->solver().timeStep(), true);
                    s.peakStresses = outputs->peakStresses();
                } catch (const Error&) {
                }
            }
        }
        if (history) history->flush();
        s.files = files.files;
        s.units = files.units;
        s.files.push_back("summary.json");
        writeSummary(o.outputDir / "summary.json", s, config, structure.get(), o);
    };
    try {
        // Randomly numbered nodes are renumbered for the solver, as `fe run` does; ids unchanged.
        fe::Model renumbered;
        const fe::Model* model = &deckModel;
        if (!fe::nodeNumbering(deckModel).coherent) {
            renumbered = deckModel;
            fe::renumberNodes(renumbered);
            model = &renumbered;
        }
        StructureOptions so;
        so.threads = o.threads > 0 ? o.threads : autoThreads(*model);
        s.threads = so.threads;
        so.balance = o.balance;
        so.logger = o.logger;
        structure = std::make_unique<StructureCoupling>(*model, config, so);
        s.feStep = structure->solver().timeStep();
        outputs.emplace(*model, structure->solver(), o.outputDir, files);
        history.emplace(o.outputDir / "coupling.csv", config);
        files.files.push_back("coupling.csv");

        link::Listener listener(o.address, std::uint16_t(port));
        if (o.listening) o.listening(listener.address(), listener.port());
        connection.emplace(listener.accept(timeout));
        s.client = connection->peer();
        listener.rejectOthers(fmt::format("the FE side on port {} serves another client ({})",
                                          listener.port(), s.client));
        connection->setWaitPolicy({o.spinSeconds});
        connection->setSendTimeout(timeout);

        const link::Message first = connection->receive(timeout, "HELLO");
        const auto* hello = std::get_if<link::Hello>(&first);
        KOPPLA_CHECK(hello, "cosim: the client's first message is {}, not HELLO",
                     link::toString(link::typeOf(first)));
        if (const std::string why = helloMismatch(*hello, config); !why.empty()) {
            try {
                connection->send(link::Reject{why});
            } catch (const Error&) {
            }
            throw Error(fmt::format("cosim: rejected the client {}: {}", s.client, why));
        }
        link::Accept accept;
        accept.server = "koppla cosim serve 0.1";
        accept.feStep = s.feStep;
        accept.portMass = structure->portMasses();
        connection->send(accept);

        link::Step step;
        link::Result result;
        link::Message other;
        result.ports.resize(config.ports.size());
        bool done = false;
        while (!done) {
            const auto w0 = Clock::now();
            const link::MessageType type =
                connection->receiveInto(timeout, "STEP", step, result, other);
            s.waitSeconds += secondsSince(w0);
            if (type == link::MessageType::Bye) {
                const auto& bye = std::get<link::Bye>(other);
                s.clientExchangeSeconds = bye.statistics.exchangeSeconds;
                s.latencyMedian = bye.statistics.latencyMedian;
                s.latencyP99 = bye.statistics.latencyP99;
                done = true;
                break;
            }
            if (type == link::MessageType::Error)
                throw Error(fmt::format("cosim: the system side reported an error: {}",
                                        std::get<link::ErrorMessage>(other).text));
            KOPPLA_CHECK(type == link::MessageType::Step,
                         "cosim: {} from the client where a STEP was expected",
                         link::toString(type));
            const double expected = systemTime(config.control, step.n);
            KOPPLA_CHECK(std::fabs(step.t - expected) <= 1e-6 * config.control.dt,
                         "cosim: step {} at t = {} s, but t_0 + n dt = {} s", step.n, step.t,
                         expected);
            KOPPLA_CHECK(step.t <= hello->stop + 1e-6 * config.control.dt,
                         "cosim: step {} at t = {} s is past the stop time {} s of the HELLO",
                         step.n, step.t, hello->stop);
            const auto c0 = Clock::now();
            try {
                if (step.n == 0 && structure->step() < 0)
                    structure->begin(step.c, step.Zc);
                else
                    structure->advance(step.n, step.c, step.Zc);
            } catch (const Error& e) {
                try {
                    connection->send(link::ErrorMessage{fmt::format("FE side: {}", e.what())});
                } catch (const Error&) {
                }
                throw;
            }
            const double fe = secondsSince(c0);
            s.solverSeconds += fe;
            s.steps = step.n;
            s.time = step.t;
            s.substepsMax = std::max(s.substepsMax, structure->lastSubsteps());
            result.n = step.n;
            result.t = step.t;
            result.substeps = structure->lastSubsteps();
            result.feSeconds = fe;
            for (std::size_t i = 0; i < config.ports.size(); ++i) {
                const PortResult& r = structure->results()[i];
                result.ports[i] = {r.flow, r.effort, r.state};
            }
            connection->send(result);
            const auto o0 = Clock::now();
            history->write(step.t, structure->results(), config, structure->lastSubsteps());
            outputs->write(structure->solver(), structure->solver().timeStep(), false);
            s.outputSeconds += secondsSince(o0);
            if (o.progress) o.progress(step.t);
            if (o.stopRequested && o.stopRequested()) {
                s.status = "interrupted";
                try {
                    connection->send(link::ErrorMessage{"FE side: interrupted (signal)"});
                } catch (const Error&) {
                }
                break;
            }
        }
    } catch (const link::InterruptedError& e) {
        s.status = "interrupted";
        s.error = e.what();
    } catch (const Error& e) {
        s.status = "failed";
        s.error = e.what();
        finish();
        throw;
    }
    finish();
    return s;
}

} // namespace koppla::cosim
