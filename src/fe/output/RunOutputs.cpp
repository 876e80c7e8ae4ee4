#include "fe/output/RunOutputs.hpp"

#include "core/Error.hpp"
#include "fe/load/Curve.hpp"

#include <fmt/format.h>

#include <chrono>
#include <map>

namespace koppla::fe {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}
} // namespace

RunOutputs::RunOutputs(const Model& model, const Solver& solver, const std::filesystem::path& dir,
                       RunSummary& summary)
    : _dir(dir), _summary(summary), _nodout(model.database.nodoutDt),
      _elout(model.database.eloutDt), _glstat(glstatInterval(model)),
      _d3plot(model.database.d3plotDt) {
    const Database& db = model.database;
    const MeshView& mesh = solver.mesh();
    _glstatWriter.emplace(file("glstat.csv"));
    _summary.units["glstat.csv"] = GlstatWriter::columns();
    if (_nodout.enabled() && !db.historyNodes.empty()) {
        _nodoutWriter.emplace(file("nodout.csv"), mesh, db.historyNodes);
        _summary.units["nodout.csv"] = NodoutWriter::columns();
    }
    if (_elout.enabled() && !db.historySolids.empty()) {
        _eloutWriter.emplace(file("elout.csv"), mesh, db.historySolids);
        _summary.units["elout.csv"] = EloutWriter::columns();
    }
    if (db.d3plotCurve > 0) {
        for (const Curve& c : model.curves)
            if (c.id == db.d3plotCurve) _d3plotCurve = &c;
        KOPPLA_CHECK(_d3plotCurve, "*DATABASE_BINARY_D3PLOT: LCDT curve {} does not exist",
                     db.d3plotCurve);
    }
    if (_d3plot.enabled() || _d3plotCurve) {
        _vtu.emplace(mesh);
        _pvd.emplace(_dir / "results.pvd");
    }
    _stresses.resize(6 * mesh.elementIds.size());
    _vmMax.assign(mesh.elementIds.size(), 0.0);
    _vmMaxTime.assign(mesh.elementIds.size(), 0.0);
    _mesh = mesh;
}

void RunOutputs::write(const Solver& solver, double dt, bool final) {
    const double t = solver.time();
    const bool glstat = _glstat.due(t) || (final && _lastGlstat < t);
    const bool nodout = _nodoutWriter && _nodout.due(t);
    const bool elout = _eloutWriter && _elout.due(t);
    const bool vtuDue = _d3plotCurve ? t >= _d3plotNext : _d3plot.due(t);
    const bool vtu = _vtu && (vtuDue || (final && _lastVtu < t));
    if (!(glstat || nodout || elout || vtu)) return;
    const auto t0 = Clock::now();
    // Stresses at every output time, glstat's too: they feed the running maximum.
    solver.elementStresses(_stresses);
    for (std::size_t e = 0; e < _vmMax.size(); ++e) {
        const double vm = vonMises(_stresses.data() + 6 * e);
        if (vm > _vmMax[e]) {
            _vmMax[e] = vm;
            _vmMaxTime[e] = t;
        }
    }
    const OutputState state{t, solver.initialPositions(), solver.positions(), solver.velocities(),
                            _stresses, _vmMax};
    if (glstat) {
        _glstatWriter->write(t, dt, solver.energies());
        _glstat.advance(t);
        _lastGlstat = t;
    }
    if (nodout) {
        _nodoutWriter->write(state);
        _nodout.advance(t);
    }
    if (elout) {
        _eloutWriter->write(state);
        _elout.advance(t);
    }
    if (vtu) {
        const std::string name = fmt::format("results_{:04d}.vtu", _pvd->size());
        _vtu->write(_dir / name, state);
        _summary.files.push_back(name);
        _pvd->add(t, name);
        if (_pvd->size() == 1) _summary.files.push_back("results.pvd");
        if (_d3plotCurve) {
            const double interval = evaluateCurve(*_d3plotCurve, t);
            KOPPLA_CHECK(interval > 0.0,
                         "*DATABASE_BINARY_D3PLOT: LCDT curve {} gives the interval {} s at t = {} s "
                         "(it must be positive)",
                         _d3plotCurve->id, interval, t);
            _d3plotNext = t + interval;
        } else {
            _d3plot.advance(t);
        }
        _lastVtu = t;
    }
    _seconds += secondsSince(t0);
}

std::vector<PeakStress> RunOutputs::peakStresses() const {
    std::map<int, PeakStress> byPart;
    for (std::size_t e = 0; e < _vmMax.size(); ++e) {
        const int part = _mesh.elementParts[e];
        auto [it, fresh] = byPart.try_emplace(part, PeakStress{part, _mesh.elementIds[e], 0.0, 0.0});
        if (_vmMax[e] > it->second.value)
            it->second = {part, _mesh.elementIds[e], _vmMax[e], _vmMaxTime[e]};
    }
    std::vector<PeakStress> out;
    for (const auto& [part, peak] : byPart)
        if (peak.value > 0.0) out.push_back(peak); // not the rigid parts
    return out;
}

double RunOutputs::glstatInterval(const Model& m) {
    if (m.database.glstatDt > 0.0) return m.database.glstatDt;
    if (m.database.d3plotDt > 0.0) return m.database.d3plotDt;
    return m.control.endTime / 100.0; // 0 (none but the first and last) for a cycle-limited run
}

std::filesystem::path RunOutputs::file(const char* name) {
    _summary.files.push_back(name);
    return _dir / name;
}

} // namespace koppla::fe
