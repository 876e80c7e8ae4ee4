// Coupling ports (Solver.hpp; docs/theory/fe.md, "Coupling ports"; COUPLING.md §2-3).
//
// A port's effort e = c + Zc s acts as the nodal forces -e b, its flow is s = k b^T v. With
// central difference the velocity at t^n lies between the half steps,
//   v^n = (1 - w) v^{n-1/2} + w v^{n+1/2},   w = dt^{n-1/2} / (2 dt^n)   (w = 1/2 for equal steps,
// 0 in the first cycle, where v^0 is known), so the dashpot part of the effort depends on the
// velocity being solved for. Exact scheme: with v* the velocity after the explicit update with the
// known part of the effort, c + Zc (1 - w) s^{n-1/2}, the ports' unknowns u_i = b_i^T v^{n+1/2}
// satisfy
//   (I + w dt^n G D) u = b^T v*,   G_ij = b_i^T M^-1 b_j (mobility),   D = diag(Zc_i k_i),
// a k x k system over the ports (G is positive semi-definite and D >= 0: never singular); then
// v^{n+1/2} = v* - M^-1 sum_i lambda_i b_i with lambda_i = w dt^n Zc_i k_i u_i, and
// s^n = (1 - w) s^{n-1/2} + w k u, e^n = c + Zc s^n hold at the same time level. M^-1 is the lumped
// mass on the free components of deformable nodes and the rigid bodies' inverse mass and inertia
// on their free degrees of freedom (fixed and prescribed ones do not move).

#include "fe/solver/SolverImpl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace koppla::fe {

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vec3 unitAxis(const Vec3& a, const std::string& what) {
    const double n = std::sqrt(dot(a, a));
    KOPPLA_CHECK(std::isfinite(n) && n > 0.0, "fe: {}: the axis ({}, {}, {}) has no direction",
                 what, a[0], a[1], a[2]);
    return {a[0] / n, a[1] / n, a[2] / n};
}

// c and Zc at time t: linear between the input's ends, held outside.
std::pair<double, double> inputAt(const PortInput& in, double t) {
    if (!(in.t1 > in.t0)) return {in.c1, in.Zc1};
    const double a = std::clamp((t - in.t0) / (in.t1 - in.t0), 0.0, 1.0);
    return {in.c0 + a * (in.c1 - in.c0), in.Zc0 + a * (in.Zc1 - in.Zc0)};
}

// Solves A x = b in place (A n x n row-major, partial pivoting); A is never singular here.
void solveDense(std::vector<double>& A, std::vector<double>& b, int n) {
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::fabs(A[std::size_t(r * n + c)]) > std::fabs(A[std::size_t(p * n + c)])) p = r;
        if (p != c) {
            for (int j = 0; j < n; ++j)
                std::swap(A[std::size_t(c * n + j)], A[std::size_t(p * n + j)]);
            std::swap(b[std::size_t(c)], b[std::size_t(p)]);
        }
        const double d = A[std::size_t(c * n + c)];
        for (int r = c + 1; r < n; ++r) {
            const double f = A[std::size_t(r * n + c)] / d;
            if (f == 0.0) continue;
            for (int j = c; j < n; ++j) A[std::size_t(r * n + j)] -= f * A[std::size_t(c * n + j)];
            b[std::size_t(r)] -= f * b[std::size_t(c)];
        }
    }
    for (int r = n - 1; r >= 0; --r) {
        double s = b[std::size_t(r)];
        for (int j = r + 1; j < n; ++j) s -= A[std::size_t(r * n + j)] * b[std::size_t(j)];
        b[std::size_t(r)] = s / A[std::size_t(r * n + r)];
    }
}

} // namespace

std::string_view toString(StepLimit limit) {
    switch (limit) {
    case StepLimit::Element:
        return "element";
    case StepLimit::Contact:
        return "contact";
    case StepLimit::Target:
        return "target";
    case StepLimit::DtInit:
        return "dtinit";
    }
    return "?";
}

// ---------------------------------------------------------------------------------------------
// Setup

namespace {

// Sorts the port's nodes into deformable ones and rigid bodies' (one term per body).
void classifyNodes(CouplingPort& p, const std::vector<int>& nodeBody) {
    p.b.assign(3 * p.nodes.size(), 0.0);
    for (std::size_t l = 0; l < p.nodes.size(); ++l) {
        const int body = nodeBody[std::size_t(p.nodes[l])];
        if (body < 0) {
            p.freeLocal.push_back(int(l));
            continue;
        }
        if (std::none_of(p.bodyTerms.begin(), p.bodyTerms.end(),
                         [&](const PortBodyTerm& t) { return t.body == body; }))
            p.bodyTerms.push_back({body, {}, {}, false});
    }
}

} // namespace

int Solver::addPressurePort(const PressurePortSpec& spec) {
    auto& s = *_impl;
    CouplingPort p;
    p.kind = CouplingPort::Kind::Pressure;
    p.name = fmt::format("pressure port on segment set {}", spec.segmentSet);
    KOPPLA_CHECK(std::isfinite(spec.symmetry) && spec.symmetry > 0.0,
                 "fe: {}: the symmetry factor must be positive, got {}", p.name, spec.symmetry);
    p.k = spec.symmetry;
    p.cavitation = spec.cavitation;
    const SegmentSet& set = s.segmentSet(spec.segmentSet, "coupling port");
    KOPPLA_CHECK(!set.segments.empty(), "fe: {}: the segment set is empty", p.name);
    std::unordered_map<int, int> local;
    for (const auto& seg : set.segments) {
        Segment idx;
        std::array<int, 4> corner{};
        for (int k = 0; k < 4; ++k) {
            idx[std::size_t(k)] = s.nodeOf(seg[std::size_t(k)], "coupling port");
            const auto [it, fresh] = local.emplace(idx[std::size_t(k)], int(p.nodes.size()));
            if (fresh) p.nodes.push_back(idx[std::size_t(k)]);
            corner[std::size_t(k)] = it->second;
        }
        p.segments.push_back(idx);
        p.corners.push_back(corner);
    }
    if (spec.regionAxis != Vec3{0.0, 0.0, 0.0}) {
        p.region = true;
        p.regionAxis = unitAxis(spec.regionAxis, p.name);
        p.regionMin = spec.regionMin;
        p.regionMax = spec.regionMax;
        KOPPLA_CHECK(
            std::isfinite(p.regionMin) && std::isfinite(p.regionMax) && p.regionMin <= p.regionMax,
            "fe: {}: the cavity region [{}, {}] is empty", p.name, p.regionMin, p.regionMax);
        const auto follower = [&](int port, const char* bound) {
            if (port < 0) return -1;
            KOPPLA_CHECK(port < int(s.ports.size()) &&
                             s.ports[std::size_t(port)].kind == CouplingPort::Kind::Motion,
                         "fe: {}: the region's {} follows port {}, which is not a motion port "
                         "added before it",
                         p.name, bound, port);
            const Vec3& a = s.ports[std::size_t(port)].axis;
            KOPPLA_CHECK(dot(a, p.regionAxis) > 1.0 - 1e-9,
                         "fe: {}: the region's {} follows a motion port whose axis ({}, {}, {}) "
                         "is not the region's (the same direction)",
                         p.name, bound, a[0], a[1], a[2]);
            return port;
        };
        p.regionMinPort = follower(spec.regionMinPort, "MIN");
        p.regionMaxPort = follower(spec.regionMaxPort, "MAX");
    } else {
        KOPPLA_CHECK(spec.regionMinPort < 0 && spec.regionMaxPort < 0,
                     "fe: {}: a bound follows a port, but there is no region axis", p.name);
    }
    classifyNodes(p, s.nodeBody);
    s.addPort(std::move(p));
    return int(s.ports.size()) - 1;
}

int Solver::addMotionPort(const MotionPortSpec& spec) {
    auto& s = *_impl;
    CouplingPort p;
    p.kind = CouplingPort::Kind::Motion;
    KOPPLA_CHECK((spec.part > 0) != (spec.nodeSet > 0),
                 "fe: a motion port needs a part or a node set (got part {}, node set {})",
                 spec.part, spec.nodeSet);
    p.name = spec.part > 0 ? fmt::format("motion port on part {}", spec.part)
                           : fmt::format("motion port on node set {}", spec.nodeSet);
    KOPPLA_CHECK(std::isfinite(spec.symmetry) && spec.symmetry > 0.0,
                 "fe: {}: the symmetry factor must be positive, got {}", p.name, spec.symmetry);
    p.k = spec.symmetry;
    p.axis = unitAxis(spec.axis, p.name);
    KOPPLA_CHECK(std::isfinite(spec.damping) && spec.damping >= 0.0,
                 "fe: {}: the viscous friction must not be negative, got {}", p.name, spec.damping);
    p.damping = spec.damping;
    for (std::size_t b = 0; b < s.bodies.size() && spec.part > 0; ++b)
        if (s.bodies[b].part == spec.part) p.body = int(b);
    if (p.body >= 0) {
        // A rigid part: its centre of mass, directly.
        p.mass = s.bodies[std::size_t(p.body)].mass;
        p.bodyTerms.push_back(
            {p.body, {p.axis[0] / p.k, p.axis[1] / p.k, p.axis[2] / p.k}, {}, true});
    } else {
        std::vector<int> nodes;
        if (spec.part > 0) {
            nodes = s.partNodes(spec.part);
            KOPPLA_CHECK(!nodes.empty(), "fe: {}: part {} has no elements", p.name, spec.part);
        } else {
            for (int id : s.nodeSet(spec.nodeSet, "coupling port").nodes)
                nodes.push_back(s.nodeOf(id, "coupling port"));
            std::sort(nodes.begin(), nodes.end());
            nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
        }
        for (int n : nodes) p.mass += s.mass[std::size_t(n)];
        KOPPLA_CHECK(p.mass > 0.0, "fe: {}: its nodes have no mass", p.name);
        p.nodes = nodes;
        for (int n : nodes) p.weights.push_back(s.mass[std::size_t(n)] / p.mass);
        classifyNodes(p, s.nodeBody);
        for (std::size_t l = 0; l < p.nodes.size(); ++l)
            for (int c = 0; c < 3; ++c)
                p.b[3 * l + std::size_t(c)] = p.weights[l] * p.axis[std::size_t(c)] / p.k;
    }
    s.addPort(std::move(p));
    return int(s.ports.size()) - 1;
}

void Solver::Impl::addPort(CouplingPort&& port) {
    const int j = int(ports.size());
    // Deformable nodes this port shares with the earlier ones (off-diagonal mobility).
    std::unordered_map<int, int> localOf;
    for (int l : port.freeLocal) localOf.emplace(port.nodes[std::size_t(l)], l);
    for (int i = 0; i < j; ++i) {
        PortPair pair{i, j, {}};
        for (int li : ports[std::size_t(i)].freeLocal) {
            const auto it = localOf.find(ports[std::size_t(i)].nodes[std::size_t(li)]);
            if (it != localOf.end()) pair.shared.emplace_back(li, it->second);
        }
        if (!pair.shared.empty()) portPairs.push_back(std::move(pair));
    }
    port.input = PortInput::constant(0.0);
    ports.push_back(std::move(port));
    markLoadedNodes();
    const std::size_t k = ports.size();
    portMatrix.assign(k * k, 0.0);
    portMobility.assign(k * k, 0.0);
    portRhs.assign(k, 0.0);
    portFixed.assign(k, 0.0);
    portCavitating.assign(k, 0);
    if (!motions.empty() && prescribedMask.empty())
        prescribedMask.assign(std::size_t(nodeCount), 0);
    bodyTouched.assign(bodies.size(), 0);
    assemblePorts(); // the state at the current time (before the first cycle: t = 0)
}

int Solver::portCount() const {
    return int(_impl->ports.size());
}

void Solver::setCouplingScheme(CouplingScheme scheme) {
    _impl->scheme = scheme;
}

void Solver::setPortInput(int port, const PortInput& in) {
    auto& s = *_impl;
    KOPPLA_CHECK(port >= 0 && port < int(s.ports.size()), "fe: no coupling port {}", port);
    const CouplingPort& p = s.ports[std::size_t(port)];
    KOPPLA_CHECK(std::isfinite(in.t0) && std::isfinite(in.t1) && std::isfinite(in.c0) &&
                     std::isfinite(in.c1) && std::isfinite(in.Zc0) && std::isfinite(in.Zc1) &&
                     std::isfinite(in.laggedFlow),
                 "fe: {}: the coupling input is not finite (c {} .. {}, Zc {} .. {})", p.name,
                 in.c0, in.c1, in.Zc0, in.Zc1);
    KOPPLA_CHECK(in.Zc0 >= 0.0 && in.Zc1 >= 0.0,
                 "fe: {}: the impedance Zc must not be negative (got {} .. {})", p.name, in.Zc0,
                 in.Zc1);
    s.ports[std::size_t(port)].input = in;
}

PortState Solver::portState(int port) const {
    const auto& s = *_impl;
    KOPPLA_CHECK(port >= 0 && port < int(s.ports.size()), "fe: no coupling port {}", port);
    return s.ports[std::size_t(port)].state;
}

// ---------------------------------------------------------------------------------------------
// The cycle

double Solver::Impl::portFreeMobility(int n, int c) const {
    const std::uint8_t bit = std::uint8_t(1u << c);
    const std::uint8_t held = std::uint8_t(
        fixed[std::size_t(n)] | (prescribedMask.empty() ? 0 : prescribedMask[std::size_t(n)]));
    return (held & bit) ? 0.0 : invMass[std::size_t(n)];
}

void Solver::Impl::assemblePorts() {
    // In the order added: a motion port that a pressure port's region follows was added before
    // it (addPressurePort checks), so its displacement is this cycle's.
    for (CouplingPort& p : ports) {
        const auto [c, Zc] = inputAt(p.input, t);
        p.state.time = t;
        p.state.c = c;
        p.state.Zc = Zc;
        if (p.kind == CouplingPort::Kind::Pressure) {
            std::fill(p.b.begin(), p.b.end(), 0.0);
            double area = 0.0;
            int active = 0;
            double lo = p.regionMin, hi = p.regionMax;
            if (p.regionMinPort >= 0) lo += ports[std::size_t(p.regionMinPort)].state.displacement;
            if (p.regionMaxPort >= 0) hi += ports[std::size_t(p.regionMaxPort)].state.displacement;
            for (std::size_t i = 0; i < p.segments.size(); ++i) {
                const SegmentGeometry g = segmentGeometry(p.segments[i], x.data());
                if (p.region) {
                    const double along = dot(p.regionAxis, g.centre);
                    if (along < lo || along > hi) continue;
                }
                ++active;
                area += std::sqrt(dot(g.area, g.area));
                for (int k = 0; k < g.count; ++k) {
                    const std::size_t l = 3 * std::size_t(p.corners[i][std::size_t(k)]);
                    for (int d = 0; d < 3; ++d)
                        p.b[l + std::size_t(d)] += g.area[std::size_t(d)] / g.count;
                }
            }
            p.state.area = p.k * area;
            p.state.activeSegments = active;
        } else if (p.body >= 0) {
            const RigidBody& rb = bodies[std::size_t(p.body)];
            p.state.displacement =
                dot(p.axis, {rb.centre[0] - rb.centre0[0], rb.centre[1] - rb.centre0[1],
                             rb.centre[2] - rb.centre0[2]});
            p.state.mass = p.k * p.mass;
        } else {
            double u = 0.0;
            for (std::size_t l = 0; l < p.nodes.size(); ++l) {
                const std::size_t n = 3 * std::size_t(p.nodes[l]);
                u += p.weights[l] *
                     (p.axis[0] * (x[n] - x0[n]) + p.axis[1] * (x[n + 1] - x0[n + 1]) +
                      p.axis[2] * (x[n + 2] - x0[n + 2]));
            }
            p.state.displacement = u;
            p.state.mass = p.k * p.mass;
        }
        // The bodies' resultants of b (not for direct terms: fixed at setup).
        for (PortBodyTerm& term : p.bodyTerms) {
            if (term.direct) continue;
            term.Bt = {0.0, 0.0, 0.0};
            term.Br = {0.0, 0.0, 0.0};
        }
        if (p.bodyTerms.empty() || (p.bodyTerms.size() == 1 && p.bodyTerms[0].direct)) continue;
        for (std::size_t l = 0; l < p.nodes.size(); ++l) {
            const int n = p.nodes[l], body = nodeBody[std::size_t(n)];
            if (body < 0) continue;
            PortBodyTerm& term =
                *std::find_if(p.bodyTerms.begin(), p.bodyTerms.end(),
                              [&](const PortBodyTerm& tb) { return tb.body == body; });
            const RigidBody& rb = bodies[std::size_t(body)];
            const Vec3 bl = {p.b[3 * l], p.b[3 * l + 1], p.b[3 * l + 2]};
            const Vec3 r = {x[3 * std::size_t(n)] - rb.centre[0],
                            x[3 * std::size_t(n) + 1] - rb.centre[1],
                            x[3 * std::size_t(n) + 2] - rb.centre[2]};
            const Vec3 m = cross(r, bl);
            for (int d = 0; d < 3; ++d) {
                term.Bt[std::size_t(d)] += bl[std::size_t(d)];
                term.Br[std::size_t(d)] += m[std::size_t(d)];
            }
        }
    }
}

// b^T v over a port: its deformable nodes' velocities and its bodies' motion.
namespace {
double portVelocity(const CouplingPort& p, const double* v, const std::vector<RigidBody>& bodies) {
    double u = 0.0;
    for (int l : p.freeLocal) {
        const std::size_t n = 3 * std::size_t(p.nodes[std::size_t(l)]), j = 3 * std::size_t(l);
        u += p.b[j] * v[n] + p.b[j + 1] * v[n + 1] + p.b[j + 2] * v[n + 2];
    }
    for (const PortBodyTerm& term : p.bodyTerms) {
        const RigidBody& rb = bodies[std::size_t(term.body)];
        u += dot(term.Bt, rb.velocity) + dot(term.Br, rb.omega);
    }
    return u;
}
} // namespace

void Solver::Impl::portPredictor(double w) {
    // The known part of the effort on the nodes (rigid nodes' forces reach their body through
    // RigidBody::gather; direct terms act in portDirectForces).
    for (CouplingPort& p : ports) {
        p.flowMinus = p.k * portVelocity(p, v.data(), bodies);
        // The force's effort: the node's c + Zc s and the port's own friction B s (motion ports).
        const double e = scheme == CouplingScheme::Exact
                             ? p.state.c + (p.state.Zc + p.damping) * (1.0 - w) * p.flowMinus
                             : p.state.c + p.state.Zc * p.input.laggedFlow + p.damping * p.flowMinus;
        // An explicit effort (Lagged, or the first cycle) is the whole effort: cavitation clamps it
        // here; the exact one is checked after the solve (portCorrector).
        const bool whole = scheme != CouplingScheme::Exact || w == 0.0;
        p.state.cavitating = p.cavitation && whole && e < 0.0;
        p.state.effort = p.state.cavitating ? 0.0 : e;
        if (p.state.effort == 0.0) continue;
        for (std::size_t l = 0; l < p.nodes.size(); ++l) { // none for a direct (rigid part) port
            const std::size_t n = 3 * std::size_t(p.nodes[l]);
            for (int d = 0; d < 3; ++d) f[n + std::size_t(d)] -= e * p.b[3 * l + std::size_t(d)];
        }
    }
}

void Solver::Impl::portDirectForces() {
    for (const CouplingPort& p : ports)
        for (const PortBodyTerm& term : p.bodyTerms) {
            if (!term.direct) continue;
            RigidBody& rb = bodies[std::size_t(term.body)];
            for (int d = 0; d < 3; ++d) {
                rb.force[std::size_t(d)] -= p.state.effort * term.Bt[std::size_t(d)];
                rb.torque[std::size_t(d)] -= p.state.effort * term.Br[std::size_t(d)];
            }
        }
}

void Solver::Impl::portCorrector(double w, double dtn) {
    const int k = int(ports.size());
    for (CouplingPort& p : ports) p.uStar = portVelocity(p, v.data(), bodies);
    const bool exact = scheme == CouplingScheme::Exact && w > 0.0;
    if (exact) {
        // G_ij = b_i^T M^-1 b_j: deformable nodes (shared ones off the diagonal) and bodies.
        std::vector<double>& A = portMatrix;
        std::fill(A.begin(), A.end(), 0.0);
        auto bodyMobility = [&](const PortBodyTerm& a, const PortBodyTerm& b) {
            const RigidBody& rb = bodies[std::size_t(a.body)];
            const std::uint8_t freeT = rb.freeTranslations();
            double g = 0.0;
            for (int d = 0; d < 3; ++d)
                if (freeT & (1u << d)) g += a.Bt[std::size_t(d)] * b.Bt[std::size_t(d)] / rb.mass;
            if (dot(a.Br, a.Br) > 0.0 && dot(b.Br, b.Br) > 0.0)
                g += dot(a.Br, rb.angularResponse(b.Br));
            return g;
        };
        for (int i = 0; i < k; ++i) {
            const CouplingPort& p = ports[std::size_t(i)];
            double g = 0.0;
            for (int l : p.freeLocal) {
                const int n = p.nodes[std::size_t(l)];
                for (int d = 0; d < 3; ++d)
                    g += portFreeMobility(n, d) * p.b[3 * std::size_t(l) + std::size_t(d)] *
                         p.b[3 * std::size_t(l) + std::size_t(d)];
            }
            for (const PortBodyTerm& term : p.bodyTerms) g += bodyMobility(term, term);
            A[std::size_t(i * k + i)] = g;
            for (int j = 0; j < i; ++j)
                for (const PortBodyTerm& ti : p.bodyTerms)
                    for (const PortBodyTerm& tj : ports[std::size_t(j)].bodyTerms)
                        if (ti.body == tj.body) {
                            const double gb = bodyMobility(ti, tj);
                            A[std::size_t(i * k + j)] += gb;
                            A[std::size_t(j * k + i)] += gb;
                        }
        }
        for (const PortPair& pp : portPairs) {
            const CouplingPort &pi = ports[std::size_t(pp.i)], &pj = ports[std::size_t(pp.j)];
            double g = 0.0;
            for (const auto& [li, lj] : pp.shared) {
                const int n = pi.nodes[std::size_t(li)];
                for (int d = 0; d < 3; ++d)
                    g += portFreeMobility(n, d) * pi.b[3 * std::size_t(li) + std::size_t(d)] *
                         pj.b[3 * std::size_t(lj) + std::size_t(d)];
            }
            A[std::size_t(pp.i * k + pp.j)] += g;
            A[std::size_t(pp.j * k + pp.i)] += g;
        }
        // (I + w dt G D) u = b^T v* - G lambda_fixed: a cavitating port's impulse is fixed, the one
        // that cancels its predicted force (its pressure is 0 over the cycle); the others are
        // dashpots. A port whose exact pressure c + Zc s comes out negative cavitates and the
        // system is solved again (at most once more per port, as Hopsan's cylinder).
        std::copy(A.begin(), A.end(), portMobility.begin());
        const std::vector<double>& G = portMobility;
        std::fill(portCavitating.begin(), portCavitating.end(), 0);
        for (;;) {
            for (int j = 0; j < k; ++j) {
                const CouplingPort& pj = ports[std::size_t(j)];
                portFixed[std::size_t(j)] = portCavitating[std::size_t(j)] ? -dtn * pj.state.effort : 0.0;
            }
            for (int i = 0; i < k; ++i) {
                double rhs = ports[std::size_t(i)].uStar;
                for (int j = 0; j < k; ++j) {
                    const CouplingPort& pj = ports[std::size_t(j)];
                    const double g = G[std::size_t(i * k + j)];
                    if (portCavitating[std::size_t(j)]) {
                        A[std::size_t(i * k + j)] = 0.0;
                        rhs -= g * portFixed[std::size_t(j)];
                    } else {
                        A[std::size_t(i * k + j)] = g * w * dtn * (pj.state.Zc + pj.damping) * pj.k;
                    }
                }
                A[std::size_t(i * k + i)] += 1.0;
                portRhs[std::size_t(i)] = rhs;
            }
            solveDense(A, portRhs, k);
            bool again = false;
            for (int i = 0; i < k; ++i) {
                const CouplingPort& p = ports[std::size_t(i)];
                if (!p.cavitation || portCavitating[std::size_t(i)]) continue;
                const double flow = (1.0 - w) * p.flowMinus + w * p.k * portRhs[std::size_t(i)];
                if (p.state.c + p.state.Zc * flow < 0.0) portCavitating[std::size_t(i)] = again = true;
            }
            if (!again) break;
        }
        // v^{n+1/2} = v* - M^-1 sum lambda_i b_i.
        std::vector<std::uint8_t>& touched = bodyTouched;
        std::fill(touched.begin(), touched.end(), 0);
        for (int i = 0; i < k; ++i) {
            CouplingPort& p = ports[std::size_t(i)];
            const double u = portRhs[std::size_t(i)];
            const double lambda = portCavitating[std::size_t(i)]
                                      ? portFixed[std::size_t(i)]
                                      : w * dtn * (p.state.Zc + p.damping) * p.k * u;
            p.uStar = u;
            p.state.cavitating = portCavitating[std::size_t(i)] != 0;
            if (lambda == 0.0) continue;
            for (int l : p.freeLocal) {
                const int n = p.nodes[std::size_t(l)];
                for (int d = 0; d < 3; ++d)
                    v[3 * std::size_t(n) + std::size_t(d)] -=
                        lambda * portFreeMobility(n, d) * p.b[3 * std::size_t(l) + std::size_t(d)];
            }
            for (const PortBodyTerm& term : p.bodyTerms) {
                RigidBody& rb = bodies[std::size_t(term.body)];
                const std::uint8_t freeT = rb.freeTranslations();
                for (int d = 0; d < 3; ++d)
                    if (freeT & (1u << d))
                        rb.velocity[std::size_t(d)] -= lambda * term.Bt[std::size_t(d)] / rb.mass;
                if (dot(term.Br, term.Br) > 0.0) {
                    const Vec3 dw = rb.angularResponse(
                        {-lambda * term.Br[0], -lambda * term.Br[1], -lambda * term.Br[2]});
                    for (int d = 0; d < 3; ++d) rb.omega[std::size_t(d)] += dw[std::size_t(d)];
                    touched[std::size_t(term.body)] = 1;
                }
            }
        }
        for (std::size_t b = 0; b < bodies.size(); ++b)
            if (touched[b]) bodies[b].syncMomentum();
    }
    // The flows at t^n, the system side's effort e = c + Zc s and the model's power (the port's
    // friction is dissipated in the structure: its power is the structure's loss, not exchanged).
    for (CouplingPort& p : ports) {
        p.state.flow = (1.0 - w) * p.flowMinus + w * p.k * p.uStar;
        if (p.state.cavitating) p.state.effort = 0.0; // held at p = 0 (the predictor's or the solve's)
        else if (scheme == CouplingScheme::Exact) p.state.effort = p.state.c + p.state.Zc * p.state.flow;
        else p.state.effort = p.state.c + p.state.Zc * p.input.laggedFlow;
        p.power = -(p.state.effort + p.damping * p.state.flow) * p.state.flow / p.k;
    }
}

} // namespace koppla::fe
