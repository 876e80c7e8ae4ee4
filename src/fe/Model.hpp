#pragma once
// The plain description of a structural model for the explicit FE solver (docs/theory/fe.md). The
// solver never sees file syntax: src/dyna turns LS-DYNA keyword decks into this. Ids are the deck's
// ids (positive integers); references between entities are by id and are checked by the reader
// (it knows the file and line). Units: one consistent system, SI (m, kg, s, N, Pa) expected.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace koppla::fe {

using Vec3 = std::array<double, 3>;

struct Node {
    int id = 0;
    Vec3 x{};
    int tc = 0; // translational constraint code 0-7 (1 x, 2 y, 3 z, 4 xy, 5 yz, 6 zx, 7 all)
    int rc = 0; // rotational constraint code (solids: ignored)
};

// A solid element: 8 node ids; a tetrahedron is written as a degenerate hex N1 N2 N3 N4 N4 N4 N4 N4.
struct SolidElement {
    int id = 0;
    int part = 0;
    std::array<int, 8> nodes{};
    bool isTetrahedron() const {
        return nodes[3] == nodes[4] && nodes[4] == nodes[5] && nodes[5] == nodes[6] && nodes[6] == nodes[7];
    }
};

struct Section {
    int id = 0;
    int elform = 1; // 1 one-point hex, 2 selectively reduced 8-point hex, 10 one-point tetrahedron
};

struct Material {
    enum class Kind { Elastic, Rigid };
    int id = 0;
    Kind kind = Kind::Elastic;
    double rho = 0.0, E = 0.0, nu = 0.0;
    // *MAT_RIGID global constraints (CMO = 1): translational and rotational codes 0-7 as for nodes.
    int cmo = 0, con1 = 0, con2 = 0;
};

struct Hourglass {
    int id = 0;
    int ihq = 0;     // 0: the global *CONTROL_HOURGLASS value
    double qm = 0.1; // coefficient
};

struct Part {
    int id = 0;
    std::string title;
    int section = 0;
    int material = 0;
    int hourglass = 0; // 0: none given
};

struct NodeSet {
    int id = 0;
    std::vector<int> nodes;
    std::string title; // *SET_NODE_LIST_TITLE's title line ("" without one)
};

// A segment: 4 node ids (a triangle repeats its third node: N4 = N3).
struct SegmentSet {
    int id = 0;
    std::vector<std::array<int, 4>> segments;
    std::string title; // *SET_SEGMENT_TITLE's title line ("" without one)
};

struct PartSet {
    int id = 0;
    std::vector<int> parts;
};

// f(t) = sfo * table(t / sfa - offa) + offo, linear between points, constant beyond the ends.
struct Curve {
    int id = 0;
    std::vector<double> abscissa, ordinate; // strictly increasing abscissae
    double sfa = 1.0, sfo = 1.0, offa = 0.0, offo = 0.0;
};

struct Spc {
    int nodeSet = 0; // either a node set ...
    int node = 0;    // ... or one node (*BOUNDARY_SPC_NODE)
    std::array<bool, 6> dof{}; // x, y, z, rx, ry, rz fixed
};

struct PrescribedMotion {
    enum class Target { NodeSet, Node, RigidPart };
    Target target = Target::NodeSet;
    int id = 0;        // node set id, node id or part id
    int dof = 1;       // 1 x, 2 y, 3 z translation (others: see the reader's documentation)
    int vad = 0;       // 0 velocity, 1 acceleration, 2 displacement
    int curve = 0;
    double sf = 1.0;
    double birth = 0.0, death = 1e28;
};

struct InitialVelocity {
    int nodeSet = 0;         // 0 with node != 0: a single node (*INITIAL_VELOCITY_NODE)
    int node = 0;
    int partSet = 0;         // *INITIAL_VELOCITY_GENERATION by part set ...
    int part = 0;            // ... or part
    Vec3 v{};
    Vec3 omega{};            // rotation rate about `centre` (GENERATION)
    Vec3 centre{};
    int exemptNodeSet = 0;   // NSIDEX
    Vec3 exemptV{};
    bool allNodes = false;   // added by src/dyna: every node (*INITIAL_VELOCITY NSID 0, _GENERATION ID 0)
};

struct SegmentLoad {
    int segmentSet = 0;
    int curve = 0;
    double sf = 1.0;
    double arrival = 0.0; // AT: the load starts here
};

struct ContactSurface {
    enum class Type { SegmentSet = 0, PartSet = 2, Part = 3 };
    Type type = Type::SegmentSet;
    int id = 0;
};

struct Contact {
    enum class Kind { AutomaticSurfaceToSurface, TiedSurfaceToSurface };
    Kind kind = Kind::AutomaticSurfaceToSurface;
    int id = 0;
    ContactSurface a, b; // SURFA (secondary/slave), SURFB (main/master)
    double fs = 0.0, fd = 0.0;
    double vdc = 0.0;    // viscous damping, percent of critical
    double sfsa = 1.0, sfsb = 1.0;
    int soft = 0;
};

struct PartStiffnessDamping {
    int part = 0, partSet = 0;
    double coef = 0.0;
};

struct FrequencyRangeDamping {
    double cdamp = 0.0, flow = 0.0, fhigh = 0.0;
    int partSet = 0; // 0: all parts
};

struct Control {
    double endTime = 0.0;
    int endCycles = 0;
    double tssfac = 0.9;
    double dtInit = 0.0;
    double slsfac = 0.1;
    int ihq = 1;     // *CONTROL_HOURGLASS
    double qh = 0.1;
};

struct Database {
    double nodoutDt = 0.0, eloutDt = 0.0, glstatDt = 0.0, d3plotDt = 0.0;
    // *DATABASE_BINARY_D3PLOT LCDT: a curve of the interval (s) over time, in place of DT: after
    // the state at t the next is at t + f(t) (0: DT).
    int d3plotCurve = 0;
    std::vector<int> historyNodes, historySolids;
};

struct Model {
    std::string title;
    std::vector<Node> nodes;
    std::vector<SolidElement> solids;
    std::vector<Part> parts;
    std::vector<Section> sections;
    std::vector<Material> materials;
    std::vector<Hourglass> hourglasses;
    std::vector<NodeSet> nodeSets;
    std::vector<SegmentSet> segmentSets;
    std::vector<PartSet> partSets;
    std::vector<Curve> curves;
    std::vector<Spc> spcs;
    std::vector<PrescribedMotion> motions;
    std::vector<InitialVelocity> initialVelocities;
    std::vector<SegmentLoad> segmentLoads;
    std::vector<Contact> contacts;
    std::vector<PartStiffnessDamping> stiffnessDamping;
    std::vector<FrequencyRangeDamping> frequencyDamping;
    Control control;
    Database database;
};

} // namespace koppla::fe
