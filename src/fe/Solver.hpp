#pragma once
// The explicit solver's public face (docs/theory/fe.md): a fe::Model in, a central-difference
// integration of the structure out, one cycle per step(). Output writers, the CLI and the
// co-simulation read the state through the spans below; they never see the solver's internals.
//
// Indices: node i and element e are the i-th *NODE and e-th *ELEMENT_SOLID of the model, in the
// model's order; ids are the deck's ids (MeshView). Vectors are stored xyz per node (3 * i + c).

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "fe/Model.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

namespace koppla::fe {

// When and how far the threads' partitions move (SolverOptions::balancing, fe/solver/Balance.hpp).
struct BalanceSettings {
    int cycles = 100;        // the fewest cycles a measurement spans
    double seconds = 0.1;    // and the least CPU time of the slowest thread in it, s
    double gain = 0.04;      // move only if balanced cuts would cut the slowest thread's time by this share
    double relaxation = 0.5; // move this share of the way to the balanced cuts (damps timer noise)
};

struct SolverOptions {
    int threads = 1; // OpenMP threads; results do not depend on it beyond round-off
    Logger logger;   // warnings (never printing: the CLI decides)
    // With more than one thread: move the cuts between the threads' elements during the run so
    // that their measured times match (docs/theory/fe.md, "Data layout and threads"). The sums at
    // the nodes the threads share then depend on timing, so two runs agree to round-off only;
    // false keeps the first cuts and makes runs with the same thread count bit-identical.
    bool balance = true;
    BalanceSettings balancing; // when and how far the cuts move
};

// Energy accounting, J. Stored: kinetic, internal (elastic), hourglass, contact (penalty);
// dissipated: damping (structural and contact viscous damping). externalWork: the work of
// pressure loads, prescribed motions and coupling pressures. Without damping or external loads
// total() stays at its initial value.
struct Energies {
    double kinetic = 0.0, internal = 0.0, hourglass = 0.0, contact = 0.0, damping = 0.0;
    double externalWork = 0.0;
    double total() const { return kinetic + internal + hourglass + contact + damping; }
};

// The mesh as the solver holds it, for writers (VTU, histories) and checks.
struct MeshView {
    std::span<const int> nodeIds;                     // node index -> deck id
    std::span<const int> elementIds;                  // element index -> deck id
    std::span<const int> elementParts;                // element index -> part id
    std::span<const std::array<int, 8>> elementNodes; // node indices; a tet is N1 N2 N3 N4 N4 N4 N4 N4
};

// An instability or a broken state during the run: non-finite values, an inverted element.
// The message names the time, the cycle and the element or node (deck ids).
class Instability : public Error {
public:
    using Error::Error;
};

// Coupling ports (docs/theory/fe.md "Coupling ports", COUPLING.md §2-3). A port couples the
// structure to one TLM node of a system model: the node's wave variable c and characteristic
// impedance Zc give the effort
//     e = c + Zc s,
// which acts on the structure as the nodal forces -e b, where s = k b^T v is the port's flow, b
// the port's distribution over the nodes (at the current shape) and k its symmetry factor (the
// model is 1/k of the structure; c, Zc, s and e are the whole structure's).
//   pressure port: b lumps the active segments' area vectors A_s n_s (n_s the outward normal of
//     the solid, pointing into the fluid) to their nodes; e is the pressure p [Pa], s the volume
//     flow q [m^3/s] into the fluid (> 0 when the structure moves into it).
//   motion port: b is the nodes' mass weights times the axis, over k; e is the force f [N] of
//     the system side's node (the part feels -f along the axis), s the part's velocity v [m/s]
//     along the axis (Hopsan's Q-type mechanical port: f = c + Zc v).
enum class CouplingScheme : std::uint8_t {
    // e and s at the same time level: the dashpot Zc solved inside the central-difference step
    // (a k x k solve over the ports per cycle), stable for any Zc.
    Exact,
    // e = c + Zc s_lag with the flow of the previous system step (PortInput::laggedFlow), applied
    // as a known force: the paper's Eq. 4.
    Lagged,
};

struct PressurePortSpec {
    int segmentSet = 0;
    double symmetry = 1.0; // k >= 1
    // On/off control: a segment whose centre x_c has regionAxis . x_c outside [regionMin,
    // regionMax] carries no pressure and adds no flow (checked every cycle). Unused when the axis
    // is zero.
    Vec3 regionAxis{};
    double regionMin = 0.0, regionMax = 0.0;
    // A bound may follow a moving part: regionMinPort / regionMaxPort is the index of a motion
    // port (added before this port, its axis the region's) whose displacement along the axis
    // moves the bound: the region is [regionMin + u_min, regionMax + u_max]. -1: a fixed bound.
    // (A chamber's walls: the static bore is wetted up to a moving collar.)
    int regionMinPort = -1, regionMaxPort = -1;
    // Cavitation: the oil cannot pull, p >= 0. Where c + Zc q would be negative the port's
    // pressure is 0 (its c and Zc taken as zero for the cycle, Hopsan's HydraulicCylinderQ), the
    // flow still q. Off: any pressure.
    bool cavitation = true;
};

struct MotionPortSpec {
    int part = 0;    // a part (for a rigid part: its body's centre of mass) ...
    int nodeSet = 0; // ... or a node set (mass-weighted over its nodes)
    Vec3 axis{1.0, 0.0, 0.0};
    double symmetry = 1.0;
    // Viscous friction of the part along the axis (its guide or bore), N s/m for the whole
    // structure: the part feels -(c + Zc v + B v), the system side's node f = c + Zc v. Solved in
    // the step with the port's dashpot (Exact), or from v^{n-1/2} (Lagged).
    double damping = 0.0;
};

// c and Zc over one system step: linear in time between (t0, c0, Zc0) and (t1, c1, Zc1), held
// outside [t0, t1] (COUPLING.md §4: TLM makes both ends known when the step starts).
struct PortInput {
    double t0 = 0.0, c0 = 0.0, Zc0 = 0.0;
    double t1 = 0.0, c1 = 0.0, Zc1 = 0.0;
    double laggedFlow = 0.0; // CouplingScheme::Lagged: s of the previous system step
    static PortInput constant(double c, double Zc = 0.0) { return {0.0, c, Zc, 0.0, c, Zc, 0.0}; }
};

// A port at the time level t^n of the last cycle's force evaluation (the cycle's x^n and the
// velocity at t^n, interpolated between the half steps).
struct PortState {
    double time = 0.0;
    double c = 0.0, Zc = 0.0; // the inputs at t^n
    double flow = 0.0;        // s: q [m^3/s] or v [m/s], whole structure
    double effort = 0.0;      // e: p [Pa] or f [N]
    double area = 0.0;        // pressure port: active wetted area of the whole structure, m^2
    int activeSegments = 0;   // pressure port, in the model
    bool cavitating = false;  // pressure port: held at p = 0 in the last cycle
    double displacement = 0.0; // motion port: mean displacement along the axis since t = 0, m
    double mass = 0.0;        // motion port: the moving mass of the whole structure, kg
};

// What set the time step of the last cycle (or, before the first, of the first).
enum class StepLimit : std::uint8_t { Element, Contact, Target, DtInit };
std::string_view toString(StepLimit limit);

class Solver {
public:
    // Builds the solver state: node and element indices, lumped masses, rigid bodies, boundary
    // conditions, contacts, the first time step. Bad input (an inverted or zero-volume element, a
    // part without section or material, an unsupported ELFORM) is a koppla::Error naming the
    // element, part or card.
    explicit Solver(const Model& model, SolverOptions options = {});
    ~Solver();
    Solver(Solver&&) noexcept;
    Solver& operator=(Solver&&) noexcept;

    // One central-difference cycle: forces at t^n, v^{n+1/2}, x^{n+1}, the next time step.
    // Throws Instability (state kept as it was at the end of the last good cycle is not promised;
    // what was written so far by the caller stays).
    void step();

    double time() const;           // s
    std::int64_t cycle() const;
    double timeStep() const;       // s, the step the next cycle takes
    int rebalances() const;        // how often the threads' cuts have moved (SolverOptions::balance)
    double endTime() const;        // *CONTROL_TERMINATION ENDTIM
    std::int64_t endCycle() const; // ENDCYC, 0: none
    // The element that set the current time step (index) and its stable step L / c (s).
    int criticalElement() const;
    double criticalElementStep() const;

    Energies energies() const;
    const MeshView& mesh() const;
    std::span<const double> initialPositions() const; // 3 per node, m
    std::span<const double> positions() const;        // 3 per node, m (x^n)
    std::span<const double> velocities() const;       // 3 per node, m/s (v^{n-1/2} advanced to t^n where the solver keeps it)
    std::span<const double> nodeMasses() const;       // lumped, kg
    // Cauchy stress per element, mean over its integration points, xx yy zz xy yz zx (Pa):
    // 6 values per element written to `out` (size 6 * element count).
    void elementStresses(std::span<double> out) const;

    // What set the step (Element: criticalElement(); Contact: the penalty springs of a model
    // without deformable elements, contactStableStep(); Target: setTimeTarget; DtInit: the
    // *CONTROL_TIMESTEP DTINIT of a model that nothing else limits).
    StepLimit stepLimit() const;
    // The stable step of the contact springs, TSSFAC included (infinite without contact): the
    // step of a model without deformable elements (docs/theory/fe.md, "Time step").
    double contactStableStep() const;
    // The cycles land on t: a cycle that starts before t takes (t - t^n) / ceil((t - t^n) / dt)
    // with dt its stable step, so that a cycle starts exactly at t (then time() == t). 0: none.
    void setTimeTarget(double t);

    // Coupling ports, added between steps (the dashpot and the loads act from the next cycle
    // on). A bad reference (segment set, part, node set) or a non-positive symmetry factor is a
    // koppla::Error naming it.
    int addPressurePort(const PressurePortSpec& spec);
    int addMotionPort(const MotionPortSpec& spec);
    int portCount() const;
    void setCouplingScheme(CouplingScheme scheme);
    void setPortInput(int port, const PortInput& input); // non-finite values are an Error
    PortState portState(int port) const;

private:
    struct Impl;
    std::unique_ptr<Impl> _impl;
};

} // namespace koppla::fe
