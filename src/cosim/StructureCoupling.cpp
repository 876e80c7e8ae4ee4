#include "cosim/StructureCoupling.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace koppla::cosim {

StructureCoupling::StructureCoupling(const fe::Model& model, const CosimConfig& config,
                                     const StructureOptions& options)
    : _config(config) {
    fe::SolverOptions so;
    so.threads = options.threads;
    so.balance = options.balance;
    so.logger = options.logger;
    _solver = std::make_unique<fe::Solver>(model, so);
    _solver->setCouplingScheme(config.control.scheme == Scheme::Exact ? fe::CouplingScheme::Exact
                                                                      : fe::CouplingScheme::Lagged);
    // Mechanical ports first: a cavity region may follow their displacement (the FE solver's
    // port indices, _ports[i] for the configuration's port i).
    _ports.assign(config.ports.size(), -1);
    for (int pass = 0; pass < 2; ++pass)
        for (std::size_t i = 0; i < config.ports.size(); ++i) {
            const PortConfig& p = config.ports[i];
            if ((p.kind == PortKind::Hydraulic) != (pass == 1)) continue;
            try {
                if (p.kind == PortKind::Hydraulic) {
                    fe::PressurePortSpec spec;
                    spec.segmentSet = p.segmentSet;
                    spec.symmetry = p.symmetry;
                    spec.cavitation = p.cavitation;
                    if (p.region) {
                        spec.regionAxis = p.regionAxis;
                        spec.regionMin = p.regionMin;
                        spec.regionMax = p.regionMax;
                        const auto follower = [&](const std::string& name) {
                            if (name.empty()) return -1;
                            for (std::size_t j = 0; j < config.ports.size(); ++j)
                                if (config.ports[j].name == name) return _ports[j];
                            return -1;
                        };
                        spec.regionMinPort = follower(p.regionMinPort);
                        spec.regionMaxPort = follower(p.regionMaxPort);
                    }
                    _ports[i] = _solver->addPressurePort(spec);
                } else {
                    fe::MotionPortSpec spec;
                    spec.part = p.part;
                    spec.nodeSet = p.nodeSet;
                    spec.axis = p.axis;
                    spec.symmetry = p.symmetry;
                    spec.damping = p.friction;
                    _ports[i] = _solver->addMotionPort(spec);
                }
            } catch (const Error& e) {
                throw Error(fmt::format("{}: port '{}': {}", p.where, p.name, e.what()));
            }
        }
    _results.resize(config.ports.size());
}

double StructureCoupling::time() const {
    return systemTime(_config.control, std::max<std::int64_t>(_n, 0));
}

std::int64_t StructureCoupling::cycles() const {
    return _solver->cycle();
}

std::vector<double> StructureCoupling::portMasses() const {
    std::vector<double> m(_ports.size(), 0.0);
    for (std::size_t i = 0; i < _ports.size(); ++i)
        if (_config.ports[i].kind == PortKind::Mechanical)
            m[i] = _solver->portState(_ports[i]).mass;
    return m;
}

void StructureCoupling::setInputs(std::span<const double> c, std::span<const double> Zc, double t0,
                                  double t1) {
    KOPPLA_CHECK(c.size() == _ports.size() && Zc.size() == _ports.size(),
                 "cosim: step {} carries {} wave variables and {} impedances for {} ports", _n + 1,
                 c.size(), Zc.size(), _ports.size());
    if (_cPrev.empty()) {
        _cPrev.assign(c.begin(), c.end());
        _ZcPrev.assign(Zc.begin(), Zc.end());
    }
    for (std::size_t i = 0; i < _ports.size(); ++i) {
        KOPPLA_CHECK(
            std::isfinite(c[i]) && std::isfinite(Zc[i]) && Zc[i] >= 0.0,
            "cosim: port '{}' at step {}: c = {}, Zc = {} (finite values and Zc >= 0 needed)",
            _config.ports[i].name, _n + 1, c[i], Zc[i]);
        fe::PortInput in;
        in.t0 = t0;
        in.c0 = _cPrev[i];
        in.Zc0 = _ZcPrev[i];
        in.t1 = t1;
        in.c1 = c[i];
        in.Zc1 = Zc[i];
        in.laggedFlow = _results[i].flow;
        _solver->setPortInput(_ports[i], in);
        _cPrev[i] = c[i];
        _ZcPrev[i] = Zc[i];
    }
}

void StructureCoupling::begin(std::span<const double> c, std::span<const double> Zc) {
    KOPPLA_CHECK(_n < 0, "cosim: the first exchange happened already");
    KOPPLA_CHECK(_solver->time() == 0.0,
                 "cosim: the structure has been stepped before the first exchange");
    _n = -1;
    setInputs(c, Zc, 0.0, 0.0);
    // The cycle at t_0 itself, its step chosen towards t_1.
    _solver->setTimeTarget(_config.control.dt);
    _solver->step();
    _n = 0;
    _substeps = 1;
    collect();
}

void StructureCoupling::advance(std::int64_t n, std::span<const double> c,
                                std::span<const double> Zc) {
    KOPPLA_CHECK(_n >= 0, "cosim: step {} before the first exchange", n);
    KOPPLA_CHECK(n == _n + 1, "cosim: step {} arrived, step {} was expected", n, _n + 1);
    // FE time runs from 0 at the system's t_0.
    const double dt = _config.control.dt;
    const double tau0 = double(n - 1) * dt, tau1 = double(n) * dt;
    setInputs(c, Zc, tau0, tau1);
    const std::int64_t before = _solver->cycle();
    _solver->setTimeTarget(tau1);
    while (_solver->time() < tau1) _solver->step();
    // The cycle at t_n: forces, efforts and flows at t_n, the step towards t_{n+1}.
    _solver->setTimeTarget(double(n + 1) * dt);
    _solver->step();
    _substeps = int(_solver->cycle() - before);
    _n = n;
    collect();
}

void StructureCoupling::collect() {
    for (std::size_t i = 0; i < _ports.size(); ++i) {
        const fe::PortState s = _solver->portState(_ports[i]);
        PortResult& r = _results[i];
        r.c = s.c;
        r.Zc = s.Zc;
        r.flow = s.flow;
        r.effort = s.effort;
        r.state = _config.ports[i].kind == PortKind::Hydraulic
                      ? s.area
                      : _config.ports[i].x0 + s.displacement;
    }
}

} // namespace koppla::cosim
