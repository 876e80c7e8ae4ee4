#include "fe/output/HistoryWriters.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <unordered_map>

namespace koppla::fe {

namespace {

std::vector<int> indicesOf(std::span<const int> all, std::span<const int> ids, const char* card,
                           const char* what) {
    std::unordered_map<int, int> index;
    index.reserve(all.size());
    for (std::size_t i = 0; i < all.size(); ++i) index.emplace(all[i], int(i));
    std::vector<int> out;
    out.reserve(ids.size());
    for (int id : ids) {
        const auto it = index.find(id);
        KOPPLA_CHECK(it != index.end(), "{}: {} {} is not in the model", card, what, id);
        out.push_back(it->second);
    }
    return out;
}

// The header line of `columns`.
std::string header(const CsvColumns& columns) {
    std::string line;
    for (const auto& [name, unit] : columns) line += (line.empty() ? "" : ",") + name;
    return line + "\n";
}

} // namespace

const CsvColumns& NodoutWriter::columns() {
    static const CsvColumns c = {{"time", "s"}, {"node", "1"},  {"ux", "m"},   {"uy", "m"},
                                 {"uz", "m"},   {"vx", "m/s"}, {"vy", "m/s"}, {"vz", "m/s"}};
    return c;
}

const CsvColumns& EloutWriter::columns() {
    static const CsvColumns c = {{"time", "s"},  {"element", "1"}, {"sxx", "Pa"},
                                 {"syy", "Pa"},  {"szz", "Pa"},    {"sxy", "Pa"},
                                 {"syz", "Pa"},  {"szx", "Pa"},    {"von_mises", "Pa"}};
    return c;
}

const CsvColumns& GlstatWriter::columns() {
    static const CsvColumns c = {{"time", "s"},    {"dt", "s"},      {"kinetic", "J"},
                                 {"internal", "J"}, {"hourglass", "J"}, {"contact", "J"},
                                 {"damping", "J"},  {"external_work", "J"}, {"total", "J"}};
    return c;
}

std::vector<int> nodeIndices(const MeshView& mesh, std::span<const int> ids, const char* card) {
    return indicesOf(mesh.nodeIds, ids, card, "node");
}

std::vector<int> elementIndices(const MeshView& mesh, std::span<const int> ids, const char* card) {
    return indicesOf(mesh.elementIds, ids, card, "element");
}

NodoutWriter::NodoutWriter(const std::filesystem::path& path, const MeshView& mesh,
                           std::span<const int> nodeIds)
    : _out(openOutputFile(path)), _nodes(nodeIndices(mesh, nodeIds, "*DATABASE_HISTORY_NODE")),
      _ids(nodeIds.begin(), nodeIds.end()) {
    _out.print("{}", header(columns()));
    _out.flush();
}

void NodoutWriter::write(const OutputState& s) {
    for (std::size_t k = 0; k < _nodes.size(); ++k) {
        const std::size_t i = 3 * std::size_t(_nodes[k]);
        _out.print("{},{},{},{},{},{},{},{}\n", s.time, _ids[k],
                   s.positions[i] - s.initialPositions[i],
                   s.positions[i + 1] - s.initialPositions[i + 1],
                   s.positions[i + 2] - s.initialPositions[i + 2], s.velocities[i],
                   s.velocities[i + 1], s.velocities[i + 2]);
    }
    _rows += _nodes.size();
    _out.flush();
}

EloutWriter::EloutWriter(const std::filesystem::path& path, const MeshView& mesh,
                         std::span<const int> solidIds)
    : _out(openOutputFile(path)),
      _elements(elementIndices(mesh, solidIds, "*DATABASE_HISTORY_SOLID")),
      _ids(solidIds.begin(), solidIds.end()) {
    _out.print("{}", header(columns()));
    _out.flush();
}

void EloutWriter::write(const OutputState& s) {
    for (std::size_t k = 0; k < _elements.size(); ++k) {
        const double* t = s.stresses.data() + 6 * std::size_t(_elements[k]);
        _out.print("{},{},{},{},{},{},{},{},{}\n", s.time, _ids[k], t[0], t[1], t[2], t[3], t[4],
                   t[5], vonMises(t));
    }
    _rows += _elements.size();
    _out.flush();
}

GlstatWriter::GlstatWriter(const std::filesystem::path& path) : _out(openOutputFile(path)) {
    _out.print("{}", header(columns()));
    _out.flush();
}

void GlstatWriter::write(double time, double dt, const Energies& e) {
    _out.print("{},{},{},{},{},{},{},{},{}\n", time, dt, e.kinetic, e.internal, e.hourglass,
               e.contact, e.damping, e.externalWork, e.total());
    ++_rows;
    _out.flush();
}

} // namespace koppla::fe
