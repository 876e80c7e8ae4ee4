// Physical groups -> parts and sets (docs/gmsh.md §2). Segments are oriented by topology, not by
// geometry: each surface face is matched (by its node set) to the face of the one volume element
// it bounds, and written in the cyclic order that the element's outward face has.

#include "gmsh/MeshConverter.hpp"

#include "core/Error.hpp"
#include "gmsh/ElementShape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <span>
#include <unordered_map>

namespace koppla::gmsh {

namespace {

// A face by its sorted node tags (a triangle's fourth is 0).
using FaceKey = std::array<std::size_t, 4>;

struct FaceKeyHash {
    std::size_t operator()(const FaceKey& k) const {
        std::size_t h = 1469598103934665603ull;
        for (const std::size_t v : k) h = (h ^ v) * 1099511628211ull;
        return h;
    }
};

FaceKey keyOf(std::span<const std::size_t> nodes) {
    FaceKey k{};
    std::copy(nodes.begin(), nodes.end(), k.begin());
    std::sort(k.begin(), k.begin() + std::ptrdiff_t(nodes.size()));
    return k;
}

std::string nodeList(std::span<const std::size_t> nodes) {
    return fmt::format("{}", fmt::join(nodes, " "));
}

std::string where(const GmshMesh& mesh) {
    return mesh.source.string();
}

int toId(std::size_t tag, const GmshMesh& mesh, std::string_view what) {
    KOPPLA_CHECK(tag <= 99'999'999, "{}: {} tag {} does not fit LS-DYNA's 8-character id fields",
                 where(mesh), what, tag);
    return int(tag);
}

// The hint for an element type the deck cannot hold.
std::string unsupportedHint(int type, int dim) {
    if (dim == 3) {
        if (type == 6 || type == 7)
            return "mesh with hexahedra and tetrahedra only: recombine the layers of extruded or "
                   "revolved volumes (Layers{...}; Recombine;) and mesh their cross-sections with "
                   "quadrangles (an O-grid around holes), or mesh the volume with tetrahedra; "
                   "koppla's solver has no prism or pyramid element";
        return "koppla's solver takes first-order elements only: 8-node hexahedra (Gmsh type 5) "
               "and 4-node tetrahedra (type 4); set Mesh.ElementOrder = 1";
    }
    return "segments are 3-node triangles (Gmsh type 2) and 4-node quadrangles (type 3) only; set "
           "Mesh.ElementOrder = 1";
}

// A volume element's place: which face of which solid.
struct FaceUse {
    std::size_t solid = 0; // index into the model's solids
    int face = 0;
};

class Converter {
  public:
    explicit Converter(const GmshMesh& mesh) : _mesh(mesh) {}

    Conversion run() {
        bool anyVolume = false;
        for (const auto& g : _mesh.groups) anyVolume = anyVolume || g.dim == 3;
        KOPPLA_CHECK(anyVolume,
                     "{}: no 3D physical group: the deck's parts are the physical volumes; add "
                     "one, e.g. Physical Volume(\"body\") = {{1}};",
                     where(_mesh));
        _out.comments.push_back(fmt::format("mesh of {} by koppla fe mesh; node and element ids "
                                            "are Gmsh's tags",
                                            _mesh.source.filename().string()));
        _out.comments.push_back("each part needs *SECTION_SOLID and *MAT_* with the part's id "
                                "(SECID = MID = PID) in the including deck");
        for (const auto& g : _mesh.groups)
            if (g.dim == 3) addPart(g);
        for (const auto& g : _mesh.groups)
            if (g.dim == 2) addSegmentSet(g);
        for (const auto& g : _mesh.groups)
            if (g.dim < 2) addNodeSet(g);
        addNodes();
        const auto byId = [](const auto& a, const auto& b) { return a.id < b.id; };
        std::sort(_out.model.nodeSets.begin(), _out.model.nodeSets.end(), byId);
        std::sort(_out.summary.nodeSets.begin(), _out.summary.nodeSets.end(), byId);
        return std::move(_out);
    }

  private:
    Point nodeAt(std::size_t tag) const {
        const auto it = _mesh.nodes.find(tag);
        KOPPLA_CHECK(it != _mesh.nodes.end(), "{}: node {} of an element is not in the mesh",
                     where(_mesh), tag);
        return it->second;
    }

    void addPart(const PhysicalGroup& g) {
        fe::Part part;
        part.id = g.tag;
        part.title = g.name;
        part.section = g.tag;
        part.material = g.tag;
        PartSummary ps{g.tag, g.name, 0, 0};
        for (const auto& b : g.blocks) {
            KOPPLA_CHECK(b.type == kHexahedron8 || b.type == kTetrahedron4,
                         "{}: unsupported element type {} (Gmsh type {}) in {} (volume {}): {}",
                         where(_mesh), b.typeName, b.type, describe(g), b.entity,
                         unsupportedHint(b.type, 3));
            const std::size_t n = b.type == kHexahedron8 ? 8 : 4;
            for (std::size_t e = 0; e < b.tags.size(); ++e)
                addSolid(g, b, std::span(b.nodes).subspan(e * n, n), b.tags[e], ps);
        }
        KOPPLA_CHECK(ps.hexes + ps.tets > 0,
                     "{}: {} has no elements (a .msh without its volume mesh, or a .geo whose "
                     "volumes Gmsh did not mesh)",
                     where(_mesh), describe(g));
        _out.comments.push_back(fmt::format("part {} <- {}: {} hexahedra, {} tetrahedra{}", g.tag,
                                            describe(g), ps.hexes, ps.tets,
                                            ps.hexes == 0 ? " (ELFORM 10 fits)" : ""));
        _out.summary.hexes += ps.hexes;
        _out.summary.tets += ps.tets;
        _out.summary.parts.push_back(ps);
        _out.model.parts.push_back(std::move(part));
    }

    void addSolid(const PhysicalGroup& g, const ElementBlock& b, std::span<const std::size_t> nodes,
                  std::size_t tag, PartSummary& ps) {
        const auto [seen, fresh] = _solidGroup.emplace(tag, &g);
        KOPPLA_CHECK(fresh,
                     "{}: element {} is in {} and in {}: a volume element belongs to one part; "
                     "put each volume in one physical volume",
                     where(_mesh), tag, describe(*seen->second), describe(g));
        std::array<Point, 8> x{};
        for (std::size_t i = 0; i < nodes.size(); ++i) x[i] = nodeAt(nodes[i]);
        const SolidCheck c = checkSolid(std::span<const Point>(x.data(), nodes.size()));
        if (!c.ok) {
            const std::string what =
                c.badCorner >= 0
                    ? fmt::format("inverted at its node {} (a non-positive corner Jacobian)",
                                  nodes[std::size_t(c.badCorner)])
                : c.volume < 0.0 ? fmt::format("inverted (volume {:.6g})", c.volume)
                                 : fmt::format("degenerate (volume {:.6g})", c.volume);
            throw Error(fmt::format("{}: element {} ({}, nodes {}) in {} (volume {}) is {}",
                                    where(_mesh), tag, b.typeName, nodeList(nodes), describe(g),
                                    b.entity, what));
        }
        fe::SolidElement s;
        s.id = toId(tag, _mesh, "element");
        s.part = g.tag;
        for (std::size_t i = 0; i < 8; ++i)
            s.nodes[i] = toId(nodes[std::min(i, nodes.size() - 1)], _mesh, "node");
        (nodes.size() == 8 ? ps.hexes : ps.tets) += 1;
        for (const std::size_t n : nodes) _used.insert(n);
        _solidNodes.emplace_back(nodes.begin(), nodes.end());
        _out.model.solids.push_back(s);
    }

    // The faces of every solid, by key (built once, for the first surface group).
    void indexFaces() {
        if (_facesIndexed) return;
        _facesIndexed = true;
        for (std::size_t s = 0; s < _solidNodes.size(); ++s) {
            const auto& n = _solidNodes[s];
            const auto add = [&](auto faces) {
                for (std::size_t f = 0; f < faces.size(); ++f) {
                    std::array<std::size_t, 4> v{};
                    for (std::size_t i = 0; i < faces[f].size(); ++i)
                        v[i] = n[std::size_t(faces[f][i])];
                    auto& uses = _faces[keyOf(std::span(v.data(), faces[f].size()))];
                    uses.push_back({s, int(f)});
                }
            };
            if (n.size() == 8)
                add(kHexFaces);
            else
                add(kTetFaces);
        }
    }

    // The face's node tags in the outward cyclic order of solid `use`.
    std::vector<std::size_t> outwardFace(const FaceUse& use) const {
        const auto& n = _solidNodes[use.solid];
        std::vector<std::size_t> out;
        if (n.size() == 8)
            for (const int i : kHexFaces[std::size_t(use.face)]) out.push_back(n[std::size_t(i)]);
        else
            for (const int i : kTetFaces[std::size_t(use.face)]) out.push_back(n[std::size_t(i)]);
        return out;
    }

    void addSegmentSet(const PhysicalGroup& g) {
        indexFaces();
        fe::SegmentSet set;
        set.id = g.tag;
        set.title = g.name;
        std::set<std::size_t> nodes;
        for (const auto& b : g.blocks) {
            KOPPLA_CHECK(b.type == kTriangle3 || b.type == kQuadrangle4,
                         "{}: unsupported element type {} (Gmsh type {}) in {} (surface {}): {}",
                         where(_mesh), b.typeName, b.type, describe(g), b.entity,
                         unsupportedHint(b.type, 2));
            const std::size_t k = b.type == kQuadrangle4 ? 4 : 3;
            for (std::size_t e = 0; e < b.tags.size(); ++e) {
                const auto face = std::span(b.nodes).subspan(e * k, k);
                set.segments.push_back(orient(g, b, face, b.tags[e]));
                nodes.insert(face.begin(), face.end());
            }
        }
        _out.comments.push_back(fmt::format("segment set {} <- {}: {} segments, normals out of "
                                            "the volume; node set {}: its {} nodes",
                                            g.tag, describe(g), set.segments.size(), g.tag,
                                            nodes.size()));
        _out.summary.segmentSets.push_back({g.tag, 2, g.name, set.segments.size(), nodes.size()});
        _out.model.segmentSets.push_back(std::move(set));
        pushNodeSet(g, nodes);
    }

    std::array<int, 4> orient(const PhysicalGroup& g, const ElementBlock& b,
                              std::span<const std::size_t> face, std::size_t tag) {
        const auto it = _faces.find(keyOf(face));
        const std::size_t count = it == _faces.end() ? 0 : it->second.size();
        if (count != 1) {
            std::string why =
                "it bounds no volume element of a 3D physical group (is its volume in a "
                "Physical Volume? a surface of a volume that was not meshed?)";
            if (count > 1) {
                const auto& u = it->second;
                why = fmt::format(
                    "it is shared by elements {} ({}) and {} ({}): a face between two volume "
                    "elements has no outward side (for an interface, give each volume its own "
                    "surface and nodes and tie them with a contact)",
                    _out.model.solids[u[0].solid].id,
                    describe(*_solidGroup.at(std::size_t(_out.model.solids[u[0].solid].id))),
                    _out.model.solids[u[1].solid].id,
                    describe(*_solidGroup.at(std::size_t(_out.model.solids[u[1].solid].id))));
            }
            throw Error(fmt::format("{}: {} (surface {}): face element {} (nodes {}): {}",
                                    where(_mesh), describe(g), b.entity, tag, nodeList(face), why));
        }
        const std::vector<std::size_t> out = outwardFace(it->second.front());
        const std::size_t k = face.size();
        const std::size_t i = std::size_t(std::find(out.begin(), out.end(), face[0]) - out.begin());
        const bool same = out[(i + 1) % k] == face[1];
        std::array<int, 4> seg{};
        for (std::size_t j = 0; j < k; ++j)
            seg[j] = toId(same ? face[j] : face[(k - j) % k], _mesh, "node");
        if (k == 3) seg[3] = seg[2];
        return seg;
    }

    void addNodeSet(const PhysicalGroup& g) {
        std::set<std::size_t> nodes;
        for (const auto& b : g.blocks) nodes.insert(b.nodes.begin(), b.nodes.end());
        for (const std::size_t n : nodes)
            KOPPLA_CHECK(_used.count(n),
                         "{}: {}: node {} is on no volume element of a 3D physical group (the "
                         "deck has only the nodes of its parts)",
                         where(_mesh), describe(g), n);
        KOPPLA_CHECK(!nodes.empty(), "{}: {} has no nodes", where(_mesh), describe(g));
        _out.comments.push_back(
            fmt::format("node set {} <- {}: {} nodes", g.tag, describe(g), nodes.size()));
        _out.summary.nodeSets.push_back({g.tag, g.dim, g.name, 0, nodes.size()});
        pushNodeSet(g, nodes);
    }

    void pushNodeSet(const PhysicalGroup& g, const std::set<std::size_t>& nodes) {
        const auto [seen, fresh] = _nodeSetGroup.emplace(g.tag, &g);
        KOPPLA_CHECK(fresh,
                     "{}: {} and {} would both be node set {}: give physical groups of "
                     "dimensions 0, 1 and 2 different tags",
                     where(_mesh), describe(*seen->second), describe(g), g.tag);
        fe::NodeSet set;
        set.id = g.tag;
        set.title = g.name;
        for (const std::size_t n : nodes) set.nodes.push_back(toId(n, _mesh, "node"));
        _out.model.nodeSets.push_back(std::move(set));
    }

    void addNodes() {
        std::vector<std::size_t> tags(_used.begin(), _used.end()); // sorted (std::set)
        _out.model.nodes.reserve(tags.size());
        for (const std::size_t t : tags) {
            fe::Node n;
            n.id = toId(t, _mesh, "node");
            n.x = nodeAt(t);
            _out.model.nodes.push_back(n);
        }
        _out.summary.nodes = tags.size();
    }

    const GmshMesh& _mesh;
    Conversion _out;
    std::set<std::size_t> _used;                                       // nodes of the solids
    std::vector<std::vector<std::size_t>> _solidNodes;                 // parallel to solids
    std::unordered_map<std::size_t, const PhysicalGroup*> _solidGroup; // element tag -> group
    std::map<int, const PhysicalGroup*> _nodeSetGroup;
    std::unordered_map<FaceKey, std::vector<FaceUse>, FaceKeyHash> _faces;
    bool _facesIndexed = false;
};

} // namespace

std::string describe(const PhysicalGroup& g) {
    static constexpr const char* kKind[] = {"physical point", "physical curve", "physical surface",
                                            "physical volume"};
    const char* kind = g.dim >= 0 && g.dim <= 3 ? kKind[g.dim] : "physical group";
    return g.name.empty() ? fmt::format("{} {}", kind, g.tag)
                          : fmt::format("{} '{}' (tag {})", kind, g.name, g.tag);
}

Conversion convertMesh(const GmshMesh& mesh) {
    return Converter(mesh).run();
}

} // namespace koppla::gmsh
