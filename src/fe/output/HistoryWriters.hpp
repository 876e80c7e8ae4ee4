#pragma once
// The CSV time histories of a run (docs/theory/fe-output.md §1), LS-DYNA's ASCII databases in
// CSV form: nodout.csv (*DATABASE_HISTORY_NODE at the *DATABASE_NODOUT interval), elout.csv
// (*DATABASE_HISTORY_SOLID at *DATABASE_ELOUT) and glstat.csv (energies at *DATABASE_GLSTAT).
// Plain CSV (ARCHITECTURE.md: one header line, time first, SI units); the units of the columns go
// into summary.json (`columns()` of each writer). Each output time is flushed, so a run that stops
// with an error leaves complete rows behind.

#include "fe/output/OutputState.hpp"

#include <fmt/os.h>

#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace koppla::fe {

// (name, SI unit) of each column, in order.
using CsvColumns = std::vector<std::pair<std::string, std::string>>;

// Deck node ids -> node indices of `mesh`; an unknown id is a koppla::Error naming `card`.
std::vector<int> nodeIndices(const MeshView& mesh, std::span<const int> ids, const char* card);
// Deck element ids -> element indices of `mesh`.
std::vector<int> elementIndices(const MeshView& mesh, std::span<const int> ids, const char* card);

// time,node,ux,uy,uz,vx,vy,vz: one row per history node and output time.
class NodoutWriter {
  public:
    static const CsvColumns& columns();
    NodoutWriter(const std::filesystem::path& path, const MeshView& mesh,
                 std::span<const int> nodeIds);
    void write(const OutputState& state);
    std::size_t rows() const { return _rows; }

  private:
    fmt::ostream _out;
    std::vector<int> _nodes, _ids;
    std::size_t _rows = 0;
};

// time,element,sxx,syy,szz,sxy,syz,szx,von_mises (Pa): one row per history solid and output time.
class EloutWriter {
  public:
    static const CsvColumns& columns();
    EloutWriter(const std::filesystem::path& path, const MeshView& mesh,
                std::span<const int> solidIds);
    void write(const OutputState& state);
    std::size_t rows() const { return _rows; }

  private:
    fmt::ostream _out;
    std::vector<int> _elements, _ids;
    std::size_t _rows = 0;
};

// time,dt,kinetic,internal,hourglass,contact,damping,external_work,total: one row per output time.
class GlstatWriter {
  public:
    static const CsvColumns& columns();
    explicit GlstatWriter(const std::filesystem::path& path);
    void write(double time, double dt, const Energies& energies);
    std::size_t rows() const { return _rows; }

  private:
    fmt::ostream _out;
    std::size_t _rows = 0;
};

} // namespace koppla::fe
