#pragma once
// The solver's state (private to src/fe/solver): nodes as xyz arrays, element groups in blocks,
// boundary conditions resolved to node indices, rigid bodies, loads and coupling surfaces.

#include "fe/Solver.hpp"
#include "fe/element/ElementGroup.hpp"
#include "fe/solver/Balance.hpp"
#include "fe/solver/RigidBody.hpp"

#include "fe/contact/ContactSet.hpp"

#include <string>
#include <unordered_map>
#include <vector>

namespace koppla::fe {

// One prescribed degree of freedom of a node (index), or of a rigid body (body >= 0).
struct NodeMotion {
    int node = -1;
    int body = -1;
    int dof = 0;  // 0, 1, 2: x, y, z translation (bodies: 3, 4, 5 rotations)
    int vad = 0;  // 0 velocity, 1 acceleration, 2 displacement
    const Curve* curve = nullptr;
    double sf = 1.0, birth = 0.0, death = 1e28;
    // For the reaction's work: the mean velocity v^{n-1} and the applied force f^{n-1} last cycle.
    double meanPrev = 0.0, forcePrev = 0.0;
    bool active = false;
};

// A pressure-loaded segment: node indices (a triangle has n[3] == n[2]).
using Segment = std::array<int, 4>;

// A segment's vector area A n = (x3 - x1) x (x4 - x2) / 2 (a triangle: (x2 - x1) x (x3 - x1) / 2)
// and centre at the positions x (SolverLoads.cpp: the sign convention).
struct SegmentGeometry {
    Vec3 area{};   // A n
    Vec3 centre{}; // mean of the nodes
    int count = 4; // 3 for a triangle
};

inline SegmentGeometry segmentGeometry(const Segment& s, const double* x) {
    SegmentGeometry g;
    const double* p[4] = {x + 3 * std::size_t(s[0]), x + 3 * std::size_t(s[1]), x + 3 * std::size_t(s[2]),
                          x + 3 * std::size_t(s[3])};
    double u[3], w[3];
    if (s[3] == s[2]) {
        g.count = 3;
        for (int c = 0; c < 3; ++c) {
            u[c] = p[1][c] - p[0][c];
            w[c] = p[2][c] - p[0][c];
        }
    } else {
        for (int c = 0; c < 3; ++c) {
            u[c] = p[2][c] - p[0][c];
            w[c] = p[3][c] - p[1][c];
        }
    }
    g.area = {0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]),
              0.5 * (u[0] * w[1] - u[1] * w[0])};
    for (int k = 0; k < g.count; ++k)
        for (int c = 0; c < 3; ++c) g.centre[std::size_t(c)] += p[k][c] / g.count;
    return g;
}

struct PressureLoad {
    std::vector<Segment> segments;
    const Curve* curve = nullptr;
    double sf = 1.0, arrival = 0.0;
};

// A coupling port's share of a rigid body: the resultant B_t = sum b_n and moment
// B_r = sum r_n x b_n of its distribution b over the body's nodes (r_n from the centre), so that
// b^T v = B_t . V + B_r . omega. A direct term (a motion port on a rigid part) acts at the centre.
struct PortBodyTerm {
    int body = -1;
    Vec3 Bt{}, Br{};
    bool direct = false;
};

// A coupling port (Solver.hpp, docs/theory/fe.md "Coupling ports"): its distribution b over the
// nodes, rebuilt each cycle at x^n, and its state.
struct CouplingPort {
    enum class Kind : std::uint8_t { Pressure, Motion };
    Kind kind = Kind::Pressure;
    std::string name; // "pressure port on segment set 3", for messages
    double k = 1.0;   // symmetry factor
    // Pressure ports: segments (node indices) with their corners as local node indices.
    std::vector<Segment> segments;
    std::vector<std::array<int, 4>> corners;
    bool region = false;
    Vec3 regionAxis{};
    double regionMin = 0.0, regionMax = 0.0;
    int regionMinPort = -1, regionMaxPort = -1; // motion ports moving the bounds (-1: fixed)
    // Motion ports: axis, mass weights per local node; body >= 0: a rigid part (direct term).
    Vec3 axis{};
    std::vector<double> weights;
    int body = -1;
    double mass = 0.0;    // the model's moving mass, kg
    double damping = 0.0; // viscous friction B along the axis (whole structure), N s/m
    bool cavitation = false; // pressure port: p >= 0 (PressurePortSpec::cavitation)
    // The port's distinct nodes (global index per local index), b this cycle (3 per local node),
    // the local indices of the deformable ones and the rigid bodies' terms.
    std::vector<int> nodes;
    std::vector<double> b;
    std::vector<int> freeLocal;
    std::vector<PortBodyTerm> bodyTerms;
    PortInput input;
    PortState state;
    double flowMinus = 0.0; // k b^T v^{n-1/2}
    double uStar = 0.0;     // b^T v* after the explicit update
    double power = 0.0;     // -e s / k at the last cycle (the model's power), W
};

// Free nodes shared by two ports (local indices in each): the off-diagonal mobility terms.
struct PortPair {
    int i = 0, j = 0;
    std::vector<std::pair<int, int>> shared;
};

// What one partition's thread found in its blocks during a force evaluation (one cache line each,
// so that the threads never write the same line).
struct alignas(64) PartitionResult {
    double dtMin = 1e300;
    int critical = -1;                  // element index of the smallest step
    int badElement = -1, badPart = 0;   // the first element with a non-positive volume
    double energy[3] = {0.0, 0.0, 0.0}; // internal, hourglass, damping increments
};

struct Solver::Impl {
    Model model; // a copy: curves and sets are referred to during the run
    SolverOptions options;

    // Mesh
    int nodeCount = 0;
    std::vector<int> nodeIds, elementIds, elementParts;
    std::vector<std::array<int, 8>> elementNodes;
    std::unordered_map<int, int> nodeIndex;
    MeshView view;

    // Nodal state, 3 per node
    std::vector<double> x0, x, v, vOld, f, fExt, fExtPrev;
    std::vector<double> mass, invMass;
    std::vector<std::uint8_t> fixed;    // bit c: translation c fixed (SPC)
    std::vector<int> nodeBody;          // rigid body index or -1
    std::vector<int> freeNodes;         // nodes integrated by the nodal loop (not rigid)
    std::vector<int> freeBegin;         // partition p's free nodes: [freeBegin[p], freeBegin[p+1])

    // Elements
    std::vector<ElementGroup> groups;
    std::vector<int> elementGroup, elementSlot; // group index (-1: rigid) and block * kLanes + lane
    std::vector<double> elementVolumes, elementBulk;
    // Partitioned assembly (one partition per thread): the nodes shared by partitions (owner
    // partition p's: [sharedBegin[p], sharedBegin[p+1])), shared node k with its slots
    // sharedSlots[sharedSlotBegin[k] .. sharedSlotBegin[k+1]) in partition order. A slot's force is
    // f[3 (nodeCount + slot) + c]: f holds nodeCount + slot triples.
    int partitionCount = 1; // = threads (1 to 64), fixed at construction
    std::vector<int> sharedNodes, sharedBegin, sharedSlots, sharedSlotBegin;
    std::vector<PartitionResult> partitionResults; // one per partition
    // Balancing (SolverOptions::balance): each partition's element time per group since the last
    // decision, [partition][group] with rows of balanceStride doubles (whole cache lines).
    std::vector<double> partitionSeconds;
    int balanceStride = 8;
    std::int64_t balanceCycles = 0;
    int rebalanceCount = 0;

    // Boundary conditions, loads, coupling, rigid bodies
    std::vector<NodeMotion> motions;
    std::vector<PressureLoad> pressureLoads;
    std::vector<CouplingPort> ports;
    std::vector<PortPair> portPairs;
    CouplingScheme scheme = CouplingScheme::Exact;
    std::vector<std::uint8_t> prescribedMask; // per node, bit c: v_c prescribed this cycle
    std::vector<double> portMatrix, portRhs;  // the k x k solve (no allocation per cycle)
    std::vector<double> portMobility, portFixed; // G (k x k) and the cavitating ports' impulses
    std::vector<std::uint8_t> portCavitating;
    std::vector<std::uint8_t> bodyTouched;    // scratch of portCorrector
    std::vector<Vec3> bodyV0, bodyW0;         // rigid bodies' v^{n-1/2}, omega^{n-1/2} (step)
    std::vector<RigidBody> bodies;
    bool external = false; // pressure loads, couplings or motions present: track fExt
    double motionWork = 0.0; // reaction work of the prescribed motions this cycle
    std::unique_ptr<ContactSet> contact;
    double contactDamping = 0.0;

    // Time
    double t = 0.0, dtPrev = 0.0, dtNext = 0.0, tssfac = 0.9;
    double timeTarget = 0.0;       // setTimeTarget (0: none)
    double contactStep = 0.0;      // TSSFAC * ContactSet::stableStep (infinite: none)
    StepLimit limit = StepLimit::Element;
    bool landing = false;          // this cycle ends on timeTarget
    double portPowerPrev = 0.0;    // the ports' power at the last cycle, W
    std::int64_t cycle = 0;
    int critical = -1;
    double criticalStep = 0.0;
    Energies energy;

    // Setup (SolverSetup.cpp)
    void buildMesh();
    void buildParts();
    void buildPartitions();
    void buildConstraints();
    void buildInitialVelocities();
    void buildLoads();
    void buildContact();
    // Each rigid body's loaded nodes (RigidBody::loaded): after the contacts, loads and each port.
    void markLoadedNodes();
    void syncBodies(); // every rigid body's nodes at its current position (RigidBody::sync)
    int nodeOf(int id, const char* card) const;
    const NodeSet& nodeSet(int id, const char* card) const;
    const SegmentSet& segmentSet(int id, const char* card) const;
    const Curve* curve(int id, const char* card) const;
    std::vector<int> partNodes(int partId) const;

    // The cycle (Solver.cpp)
    double elementForces(double dt); // returns the smallest stable step (unscaled)
    void balancePartitions();        // moves the cuts when the measured times differ
    void applyLoads(double time);
    void applyMotions(double time, double dtn, double dtNew);
    void prescribeBodies(double time, double dtn, double dtNew);
    void motionEnergy(double dtOld);
    void nodalUpdate(double dtn);
    double chooseStep(double dtStable);  // the step of this cycle: stable, target, DTINIT
    // Coupling ports (SolverCoupling.cpp): b at x^n; the explicit part of the effort on f (and on
    // the bodies' direct terms); after the explicit velocity update the implicit dashpot
    // (CouplingScheme::Exact) and the ports' flows and efforts at t^n.
    void addPort(CouplingPort&& port);
    void assemblePorts();
    void portPredictor(double w);
    void portDirectForces();
    void portCorrector(double w, double dtn);
    double portFreeMobility(int n, int c) const;
    [[noreturn]] void throwInstability(const std::string& what) const;
};

} // namespace koppla::fe
