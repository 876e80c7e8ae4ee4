#pragma once
// The output of an explicit run (docs/theory/fe-output.md §1): glstat, nodout and elout histories
// and the VTU/PVD series, each written at its *DATABASE_* interval, for `koppla fe run`
// (RunDriver) and the FE side of a co-simulation (src/cosim) alike.

#include "fe/Model.hpp"
#include "fe/Solver.hpp"
#include "fe/output/HistoryWriters.hpp"
#include "fe/output/RunSummary.hpp"
#include "fe/output/VtuWriter.hpp"

#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

namespace koppla::fe {

class RunOutputs {
  public:
    // Opens the files the model's *DATABASE_* cards ask for in `dir`; their names go into
    // summary.files.
    RunOutputs(const Model& model, const Solver& solver, const std::filesystem::path& dir,
               RunSummary& summary);

    // Writes whatever is due at the solver's current state; `final` forces glstat and the VTU
    // (the final fields). `dt`: the step that led here (glstat).
    void write(const Solver& solver, double dt, bool final);
    double seconds() const { return _seconds; } // spent writing
    // Each part's most loaded element so far: the largest von Mises stress at the output times
    // (every glstat, elout and VTU time), by part id.
    std::vector<PeakStress> peakStresses() const;

  private:
    static double glstatInterval(const Model& m);
    std::filesystem::path file(const char* name);

    std::filesystem::path _dir;
    RunSummary& _summary;
    OutputSchedule _nodout, _elout, _glstat, _d3plot;
    const Curve* _d3plotCurve = nullptr; // LCDT: the VTU interval over time
    double _d3plotNext = 0.0;            // with LCDT: the next VTU time
    std::optional<GlstatWriter> _glstatWriter;
    std::optional<NodoutWriter> _nodoutWriter;
    std::optional<EloutWriter> _eloutWriter;
    std::optional<VtuWriter> _vtu;
    std::optional<PvdWriter> _pvd;
    std::vector<double> _stresses;
    std::vector<double> _vmMax, _vmMaxTime; // per element: the largest von Mises, and when
    MeshView _mesh;
    double _lastGlstat = -std::numeric_limits<double>::infinity();
    double _lastVtu = -std::numeric_limits<double>::infinity();
    double _seconds = 0.0;
};

} // namespace koppla::fe
