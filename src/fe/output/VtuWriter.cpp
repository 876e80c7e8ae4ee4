#include "fe/output/VtuWriter.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <fmt/format.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace koppla::fe {

static_assert(std::endian::native == std::endian::little, "the .vtu writer assumes little-endian");

namespace {

// One appended data block: its DataArray element, and where its bytes come from.
struct Block {
    std::string type, name;
    int components = 1;
    const void* data = nullptr;
    std::uint64_t bytes = 0;
};

template <class Range> // a vector or a span
Block block(const char* type, const char* name, int components, const Range& v) {
    return {type, name, components, std::data(v),
            std::uint64_t(std::size(v) * sizeof(*std::data(v)))};
}

std::string dataArray(const Block& b, std::uint64_t offset) {
    std::string a = fmt::format("<DataArray type=\"{}\"", b.type);
    if (!b.name.empty()) a += fmt::format(" Name=\"{}\"", b.name);
    if (b.components > 1) a += fmt::format(" NumberOfComponents=\"{}\"", b.components);
    return a + fmt::format(" format=\"appended\" offset=\"{}\"/>\n", offset);
}

} // namespace

VtuWriter::VtuWriter(const MeshView& mesh)
    : _nodeIds(mesh.nodeIds.begin(), mesh.nodeIds.end()),
      _elementIds(mesh.elementIds.begin(), mesh.elementIds.end()),
      _partIds(mesh.elementParts.begin(), mesh.elementParts.end()) {
    const std::size_t n = mesh.elementNodes.size();
    _connectivity.reserve(8 * n);
    _offsets.reserve(n);
    _types.reserve(n);
    for (const auto& e : mesh.elementNodes) {
        const bool tet = e[3] == e[4] && e[4] == e[5] && e[5] == e[6] && e[6] == e[7];
        const int count = tet ? 4 : 8;
        for (int a = 0; a < count; ++a) _connectivity.push_back(e[std::size_t(a)]);
        _offsets.push_back(std::int64_t(_connectivity.size()));
        _types.push_back(tet ? 10 : 12); // VTK_TETRA, VTK_HEXAHEDRON
    }
}

void VtuWriter::write(const std::filesystem::path& path, const OutputState& s) const {
    const std::size_t np = _nodeIds.size(), nc = _types.size();
    KOPPLA_ASSERT(s.positions.size() == 3 * np && s.velocities.size() == 3 * np);
    KOPPLA_ASSERT(s.initialPositions.size() == 3 * np && s.stresses.size() == 6 * nc);
    std::vector<double> displacement(3 * np), vm(nc);
    for (std::size_t i = 0; i < 3 * np; ++i)
        displacement[i] = s.positions[i] - s.initialPositions[i];
    for (std::size_t e = 0; e < nc; ++e) vm[e] = vonMises(s.stresses.data() + 6 * e);

    const std::vector<Block> pointData = {block("Float64", "displacement", 3, displacement),
                                          block("Float64", "velocity", 3, s.velocities),
                                          block("Int32", "node_id", 1, _nodeIds)};
    std::vector<Block> cellData = {
        block("Float64", "stress", 6, s.stresses), block("Float64", "von_mises", 1, vm),
        block("Int32", "part_id", 1, _partIds), block("Int32", "element_id", 1, _elementIds)};
    if (s.vonMisesMax.size() == nc) cellData.push_back(block("Float64", "von_mises_max", 1, s.vonMisesMax));
    const Block points = block("Float64", "", 3, s.positions);
    const std::vector<Block> cells = {block("Int64", "connectivity", 1, _connectivity),
                                      block("Int64", "offsets", 1, _offsets),
                                      block("UInt8", "types", 1, _types)};

    std::vector<const Block*> order;
    std::uint64_t offset = 0;
    auto xml = [&](const Block& b) {
        order.push_back(&b);
        const std::string a = dataArray(b, offset);
        offset += sizeof(std::uint64_t) + b.bytes;
        return a;
    };
    std::string head = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
                       "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
    head += fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, nc);
    head += "<PointData Vectors=\"displacement\" Scalars=\"node_id\">\n";
    for (const auto& b : pointData) head += xml(b);
    head += "</PointData>\n<CellData Tensors=\"stress\" Scalars=\"von_mises\">\n";
    for (const auto& b : cellData) head += xml(b);
    head += "</CellData>\n<Points>\n" + xml(points) + "</Points>\n<Cells>\n";
    for (const auto& b : cells) head += xml(b);
    head += "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";

    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    KOPPLA_CHECK(out.good(), "{}: cannot write: {}", path.string(), std::strerror(errno));
    out.write(head.data(), std::streamsize(head.size()));
    for (const Block* b : order) {
        out.write(reinterpret_cast<const char*>(&b->bytes), sizeof(b->bytes));
        out.write(static_cast<const char*>(b->data), std::streamsize(b->bytes));
    }
    const std::string tail = "\n</AppendedData>\n</VTKFile>\n";
    out.write(tail.data(), std::streamsize(tail.size()));
    out.close();
    KOPPLA_CHECK(!out.fail(), "{}: cannot write: {}", path.string(), std::strerror(errno));
}

void PvdWriter::add(double time, const std::string& file) {
    _entries.emplace_back(time, file);
    std::string text = "<?xml version=\"1.0\"?>\n"
                       "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                       "<Collection>\n";
    for (const auto& [t, f] : _entries)
        text += fmt::format("<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, f);
    text += "</Collection>\n</VTKFile>\n";
    std::filesystem::path temporary = _path;
    temporary += ".tmp";
    writeTextFile(temporary, text);
    std::error_code ec;
    std::filesystem::rename(temporary, _path, ec);
    KOPPLA_CHECK(!ec, "{}: cannot write: {}", _path.string(), ec.message());
}

} // namespace koppla::fe
