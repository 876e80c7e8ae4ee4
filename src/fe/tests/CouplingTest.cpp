// Coupling ports (Solver.hpp, docs/theory/fe.md "Coupling ports", COUPLING.md §2-3): a pressure
// on a segment set, the on/off region, the dashpot Zc solved inside the step (exact scheme)
// against the closed form of a mass on a dashpot, the lagged scheme's instability, motion ports on
// rigid and deformable parts, symmetry factors, shared nodes, and the cycles landing on a target.

#include "FeTestSupport.hpp"
#include "core/Error.hpp"
#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <set>

namespace koppla::fe {
namespace {

using namespace testing;

constexpr double kL = 0.2, kW = 0.04;

struct FreeBar {
    BlockMesh mesh{[] {
        BlockMeshSpec spec;
        spec.size = {kL, kW, kW};
        spec.divisions = {10, 2, 2};
        return spec;
    }()};
    Model model = makeElasticBlockModel(mesh, kRho, kE, 0.3, 1, 1.0);
    int set = addSegmentSet(model, mesh.faceSegments(BlockFace::XMin));
};

double momentumX(const Solver& s) {
    double momentum = 0.0;
    const auto v = s.velocities();
    const auto m = s.nodeMasses();
    for (std::size_t i = 0; i < m.size(); ++i) momentum += m[i] * v[3 * i];
    return momentum;
}

// Newton: a pressure p on the end face A of a free bar of mass m gives it the momentum p A t.
// In central difference the momentum after the step to t^{n+1} is p A sum_k dt^k
// = p A (t^{n+1} - dt^{n+1/2} / 2), up to the change of the face's area under the load (Poisson:
// relative nu p / E = 1.5e-6 here).
TEST(FeCoupling, PressureOnTheEndOfAFreeBarGivesMomentumPAt) {
    FreeBar bar;
    Solver s(bar.model);
    const int port = s.addPressurePort({bar.set});
    const double p = 2e6, A = kW * kW, mass = kRho * kL * A;
    s.setPortInput(port, PortInput::constant(p));
    for (int i = 0; i < 300; ++i) s.step();
    const double t = s.time() - 0.5 * s.timeStep();
    EXPECT_REL_NEAR(momentumX(s), p * A * t, 1e-5);
    EXPECT_REL_NEAR(momentumX(s) / mass / t, p * A / mass, 1e-5);
    const PortState st = s.portState(port);
    EXPECT_REL_NEAR(st.area, A, 1e-5);
    EXPECT_EQ(st.activeSegments, 4);
    EXPECT_DOUBLE_EQ(st.effort, p); // Zc = 0: e = c
    // The face (outward normal -x) moves along +x, away from the fluid: q = -A v < 0, and the
    // whole bar moves with the mean velocity momentum / mass (the face's own wave aside).
    EXPECT_LT(st.flow, 0.0);
    EXPECT_REL_NEAR(-st.flow / A, momentumX(s) / mass, 0.05);
}

// The on/off control: a segment whose centre lies outside the cavity region carries no pressure.
// The XMin face's four segments have centres at y = W/4 and 3W/4: a region y <= W/2 keeps half.
TEST(FeCoupling, SegmentsOutsideTheRegionCarryNoPressure) {
    FreeBar bar;
    Solver s(bar.model);
    PressurePortSpec spec{bar.set};
    spec.regionAxis = {0.0, 1.0, 0.0};
    spec.regionMin = -1.0;
    spec.regionMax = 0.5 * kW;
    const int port = s.addPressurePort(spec);
    const double p = 1e6;
    s.setPortInput(port, PortInput::constant(p));
    s.step();
    EXPECT_EQ(s.portState(port).activeSegments, 2);
    EXPECT_REL_NEAR(s.portState(port).area, 0.5 * kW * kW, 1e-12);
    EXPECT_REL_NEAR(momentumX(s), 0.5 * p * kW * kW * 0.5 * s.timeStep(), 1e-9); // first half step
    EXPECT_THROW(s.addPressurePort({99}), Error);
    EXPECT_THROW(s.setPortInput(7, PortInput::constant(p)), Error);
    EXPECT_THROW(s.setPortInput(port, PortInput::constant(p, -1.0)), Error);
    EXPECT_THROW(s.setPortInput(port, PortInput::constant(std::nan(""))), Error);
}

// A pressure on one face of a block held on the opposite face (x only): quasi-static uniaxial
// stress sigma_xx = -p. The pressure ramps over many periods of the block and stiffness damping
// removes what oscillation is left.
TEST(FeCoupling, PressureOnABlockGivesSigmaMinusP) {
    BlockMeshSpec spec;
    spec.size = {0.05, 0.04, 0.04};
    spec.divisions = {4, 3, 3};
    BlockMesh mesh(spec);
    Model m = makeElasticBlockModel(mesh, kRho, kE, 0.3, 2, 1.0);
    const int set = addSegmentSet(m, mesh.faceSegments(BlockFace::XMax));
    Spc spc;
    spc.nodeSet = addNodeSet(m, mesh.faceNodes(BlockFace::XMin));
    spc.dof = {true, false, false, false, false, false};
    m.spcs.push_back(spc);
    m.stiffnessDamping.push_back({1, 0, 0.1});
    Solver s(m);
    const int port = s.addPressurePort({set});
    const double p = 5e7, ramp = 2e-4; // the block's first period is ~4 L / c0 = 4e-5 s
    while (s.time() < 3.0 * ramp) {
        s.setPortInput(port, PortInput::constant(p * std::min(s.time() / ramp, 1.0)));
        s.step();
    }
    std::vector<double> st(6 * m.solids.size());
    s.elementStresses(st);
    for (std::size_t e = 0; e < m.solids.size(); ++e) {
        EXPECT_REL_NEAR(st[6 * e], -p, 0.01);
        for (int c = 1; c < 6; ++c) EXPECT_REL_NEAR_FLOOR(st[6 * e + std::size_t(c)], 0.0, 0.01, p);
    }
}

// A rigid block (2 x 2 x 2 hexes) of mass m whose XMin face (area A, outward normal -x) is wetted
// by a cavity with wave variable c and impedance Zc: b^T v = -A v, so
//   m dv/dt = A p,  p = c + Zc q,  q = -A v   =>   v(t) = c / (Zc A) (1 - exp(-t / tau)),
// tau = m / (Zc A^2); the step is set by the target (a rigid model has no other limit).
struct RigidPiston {
    BlockMesh mesh{[] {
        BlockMeshSpec spec;
        spec.size = {0.05, 0.02, 0.02};
        spec.divisions = {2, 2, 2};
        return spec;
    }()};
    Model model = [this] {
        Model m = makeElasticBlockModel(mesh, kRho, kE, 0.3, 1, 1.0);
        m.materials[0].kind = Material::Kind::Rigid;
        return m;
    }();
    int face = addSegmentSet(model, mesh.faceSegments(BlockFace::XMin));
    double A = 0.02 * 0.02, mass = kRho * 0.05 * 0.02 * 0.02;
};

struct DashpotRun {
    double vError = 0.0;      // max |v - closed form| / v_inf over the run
    double lastError = 0.0;   // the same at the end
    double consistency = 0.0; // max |p - (c + Zc q)| / c
    bool finite = true;
};

DashpotRun runDashpot(const RigidPiston& piston, double tau, double dt, CouplingScheme scheme,
                      double tEnd, double symmetry = 1.0) {
    Solver s(piston.model);
    EXPECT_EQ(s.stepLimit(), StepLimit::Target); // nothing limits a rigid model without contact
    s.setCouplingScheme(scheme);
    PressurePortSpec spec{piston.face, symmetry};
    // The closed form is the linear dashpot's, whose pressure c + Zc q tends to 0 (and overshoots
    // below it at the large steps): without cavitation.
    spec.cavitation = false;
    const int port = s.addPressurePort(spec);
    const double c = 1e6, A = symmetry * piston.A, m = symmetry * piston.mass;
    const double Zc = m / (tau * A * A);
    s.setPortInput(port, PortInput::constant(c, Zc));
    DashpotRun r;
    double lagged = 0.0;
    for (int n = 1; s.time() < tEnd - 0.5 * dt; ++n) {
        PortInput in = PortInput::constant(c, Zc);
        in.laggedFlow = lagged;
        s.setPortInput(port, in);
        s.setTimeTarget(n * dt);
        try {
            s.step();
        } catch (const Instability&) {
            r.finite = false;
            return r;
        }
        const PortState st = s.portState(port);
        lagged = st.flow;
        if (!std::isfinite(st.flow) || std::fabs(st.flow) > 1e3 * c / Zc) {
            r.finite = false;
            return r;
        }
        const double v = -st.flow / A, vInf = c / (Zc * A);
        r.lastError = std::fabs(v - vInf * (1.0 - std::exp(-st.time / tau))) / vInf;
        r.vError = std::max(r.vError, r.lastError);
        r.consistency = std::max(r.consistency, std::fabs(st.effort - (c + Zc * st.flow)) / c);
    }
    return r;
}

TEST(FeCoupling, ExactDashpotMatchesTheClosedFormAtSecondOrder) {
    RigidPiston piston;
    const double tau = 1e-4;
    const DashpotRun coarse = runDashpot(piston, tau, tau / 20, CouplingScheme::Exact, 5 * tau);
    const DashpotRun fine = runDashpot(piston, tau, tau / 40, CouplingScheme::Exact, 5 * tau);
    EXPECT_LT(coarse.vError, 2e-3);
    EXPECT_NEAR(std::log2(coarse.vError / fine.vError), 2.0, 0.15);
    EXPECT_LT(coarse.consistency, 1e-12); // p = c + Zc q at the same time level
    // With symmetry 4 the model is a quarter: the same motion (q and Zc of the whole structure).
    const DashpotRun quarter =
        runDashpot(piston, tau, tau / 20, CouplingScheme::Exact, 5 * tau, 4.0);
    EXPECT_REL_NEAR(quarter.vError, coarse.vError, 1e-6);
}

// Zc so large that the explicit (lagged) dashpot diverges (dt Zc A^2 / m = 4 > 2): the exact one
// stays stable and on the closed form.
TEST(FeCoupling, ExactDashpotIsStableWhereTheLaggedOneDiverges) {
    RigidPiston piston;
    const double tau = 1e-4, dt = 4 * tau;
    const DashpotRun exact = runDashpot(piston, tau, dt, CouplingScheme::Exact, 400 * tau);
    EXPECT_TRUE(exact.finite);
    // Trapezoidal in the dashpot: the error decays by (1 - 2) / (1 + 2) = -1/3 per step.
    EXPECT_LT(exact.vError, 0.5);
    EXPECT_LT(exact.lastError, 1e-3);
    EXPECT_LT(exact.consistency, 1e-12);
    const DashpotRun lagged =
        runDashpot(piston, tau, dt, CouplingScheme::Lagged, 400 * tau); // grows by sqrt(2) per step
    EXPECT_FALSE(lagged.finite);
    // At small steps the lagged scheme converges too, at first order.
    const DashpotRun l1 = runDashpot(piston, tau, tau / 20, CouplingScheme::Lagged, 5 * tau);
    const DashpotRun l2 = runDashpot(piston, tau, tau / 40, CouplingScheme::Lagged, 5 * tau);
    EXPECT_NEAR(std::log2(l1.vError / l2.vError), 1.0, 0.15);
    EXPECT_GT(l1.vError,
              10 * runDashpot(piston, tau, tau / 20, CouplingScheme::Exact, 5 * tau).vError);
}

// A motion port on a rigid part: the system side's node pushes back with f = c + Zc v and the
// part's friction with B v, so
//   m dv/dt = -(c + (Zc + B) v)   =>   v(t) = -c / (Zc + B) (1 - exp(-(Zc + B) t / m)),
// with the part a quarter of the structure (symmetry 4: mass and force of the whole).
TEST(FeCoupling, MotionPortOnARigidPartFollowsTheClosedForm) {
    RigidPiston piston;
    Solver s(piston.model);
    MotionPortSpec spec;
    spec.part = 1;
    spec.symmetry = 4.0;
    // Half the damping is the system side's Zc, half the part's own friction B (MotionPortSpec):
    // m dv/dt = -(c + (Zc + B) v), the system side's node f = c + Zc v.
    const double m = 4.0 * piston.mass, c = 50.0, tau = 1e-3, Zc = 0.5 * m / tau, dt = tau / 50;
    spec.damping = 0.5 * m / tau;
    const int port = s.addMotionPort(spec);
    EXPECT_REL_NEAR(s.portState(port).mass, m, 1e-12);
    double err = 0.0;
    for (int n = 1; n <= 250; ++n) {
        s.setPortInput(port, PortInput::constant(c, Zc));
        s.setTimeTarget(n * dt);
        s.step();
        const PortState st = s.portState(port);
        const double v = -c / (m / tau) * (1.0 - std::exp(-st.time / tau));
        err = std::max(err, std::fabs(st.flow - v) / (c * tau / m));
        EXPECT_NEAR(st.effort, c + Zc * st.flow, 1e-12 * c);
    }
    EXPECT_LT(err, 1e-3);
    // x^n: the centre's displacement, the integral of v (central difference: exact for v linear).
    const PortState st = s.portState(port);
    const double x = -c * tau / m * (st.time - tau * (1.0 - std::exp(-st.time / tau)));
    EXPECT_REL_NEAR(st.displacement, x, 2e-3);
    spec.damping = -1.0;
    EXPECT_THROW(s.addMotionPort(spec), Error);
}

// A motion port on a deformable bar: the mass-weighted mean velocity obeys Newton for the whole
// bar, m dv/dt = -f (elastic waves do not change the momentum), with f = c constant.
TEST(FeCoupling, MotionPortOnADeformablePartMovesItsCentreOfMass) {
    FreeBar bar;
    Solver s(bar.model);
    MotionPortSpec spec;
    spec.part = 1;
    const int port = s.addMotionPort(spec);
    const double mass = kRho * kL * kW * kW, f = 300.0;
    EXPECT_REL_NEAR(s.portState(port).mass, mass, 1e-12);
    for (int i = 0; i < 400; ++i) {
        s.setPortInput(port, PortInput::constant(f));
        s.step();
    }
    // The momentum after the step to t^{n+1}: -f (t^{n+1} - dt / 2), as for the pressure.
    const double t = s.time() - 0.5 * s.timeStep();
    EXPECT_REL_NEAR(momentumX(s), -f * t, 1e-9);
    EXPECT_REL_NEAR(s.portState(port).flow, -f * s.portState(port).time / mass, 1e-6);
}

// Two cavities on the two halves of a block's face share the face's middle nodes: the exact scheme
// solves both dashpots together (the off-diagonal mobility). By symmetry each half takes half the
// flow, q_i = q / 2, so two ports with Zc each load the block as one port on the whole face with
// Zc / 2: p_i = c + Zc q / 2.
TEST(FeCoupling, PortsSharingNodesEqualOneCombinedPort) {
    BlockMeshSpec spec;
    spec.size = {0.05, 0.02, 0.02};
    spec.divisions = {5, 2, 2};
    BlockMesh mesh(spec);
    Model m = makeElasticBlockModel(mesh, kRho, kE, 0.3, 1, 1.0);
    const auto segs = mesh.faceSegments(BlockFace::XMin);
    const int whole = addSegmentSet(m, segs);
    std::vector<std::array<int, 4>> lower, upper;
    for (const auto& sg : segs) {
        double y = 0.0;
        for (int id : sg) y += m.nodes[std::size_t(id - 1)].x[1] / 4;
        (y < 0.01 ? lower : upper).push_back(sg);
    }
    ASSERT_EQ(lower.size(), 2u);
    const int a = addSegmentSet(m, lower), b = addSegmentSet(m, upper);
    const double c = 2e6, Zc = 4e11;
    Solver one(m), two(m);
    const int p = one.addPressurePort({whole});
    const int pa = two.addPressurePort({a}), pb = two.addPressurePort({b});
    for (int i = 0; i < 200; ++i) {
        one.setPortInput(p, PortInput::constant(c, 0.5 * Zc));
        two.setPortInput(pa, PortInput::constant(c, Zc));
        two.setPortInput(pb, PortInput::constant(c, Zc));
        one.step();
        two.step();
    }
    const PortState s1 = one.portState(p), sa = two.portState(pa), sb = two.portState(pb);
    EXPECT_REL_NEAR(sa.flow + sb.flow, s1.flow, 1e-9);
    EXPECT_REL_NEAR(sa.effort, s1.effort, 1e-9);
    EXPECT_REL_NEAR(sb.effort, s1.effort, 1e-9);
}

// Subcycling: with a target every system step the cycles land on each t_n exactly, taking the
// fewest equal steps under the stable one.
TEST(FeCoupling, CyclesLandOnTheTarget) {
    FreeBar bar;
    Solver s(bar.model);
    const double stable = s.timeStep(), dts = 3.7 * stable;
    std::int64_t cycles = 0;
    for (int n = 1; n <= 20; ++n) {
        s.setTimeTarget(n * dts);
        const std::int64_t before = s.cycle();
        while (s.time() < n * dts) s.step();
        EXPECT_EQ(s.time(), n * dts);
        EXPECT_EQ(s.cycle() - before, 4);
        EXPECT_LE(s.timeStep(), stable * (1 + 1e-6));
        cycles += s.cycle() - before;
    }
    EXPECT_EQ(cycles, 80);
    // A target closer than one stable step: one cycle, limited by the target.
    s.setTimeTarget(s.time() + 0.25 * stable);
    s.step();
    EXPECT_EQ(s.stepLimit(), StepLimit::Target);
}

// A rigid 50 x 20 x 20 mm block (10 x 2 x 2 elements) sliding along x at v = 1 m/s (prescribed,
// y and the rotations held), its top face (z = 20 mm) segment set `top`.
struct SlidingBlock {
    BlockMesh mesh{[] {
        BlockMeshSpec spec;
        spec.size = {0.05, 0.02, 0.02};
        spec.divisions = {10, 2, 2};
        return spec;
    }()};
    Model model = makeModel();
    int top = addSegmentSet(model, mesh.faceSegments(BlockFace::ZMax));

    Model makeModel() const {
        Model m = makeElasticBlockModel(mesh, kRho, kE, 0.3, 1, 1.0);
        m.materials[0].kind = Material::Kind::Rigid;
        m.materials[0].cmo = 1;
        m.materials[0].con1 = 2; // y held
        m.materials[0].con2 = 7; // no rotation
        PrescribedMotion pm;
        pm.target = PrescribedMotion::Target::RigidPart;
        pm.id = 1;
        pm.dof = 1;
        pm.curve = addConstantCurve(m, 1.0);
        m.motions.push_back(pm);
        return m;
    }
};

// On/off tracking: a rigid block slides along x at v = 1 m/s (prescribed) under a cavity fixed in
// space, x in [0, 30.205 mm] (no cycle lands on an edge), that wets its top face (ten rows of
// segments, h = 5 mm, each row 1e-4 m^2). A row carries pressure while its centre x_i + d lies
// inside: the active area is
//   A(d) = 1e-4 #{i : (i + 1/2) h + d <= 30.205 mm},
// and the force -p A(d) along z is all that acts across x, so the body's z momentum is
// -p sum_k A(d_k) dt_k (closed form of the staircase, each cycle at its d_k = v t_k).
TEST(FeCoupling, ActiveAreaAndForceFollowTheLandPosition) {
    SlidingBlock block;
    const Model& m = block.model;
    const int top = block.top;
    Solver s(m);
    PressurePortSpec ps{top};
    ps.regionAxis = {1.0, 0.0, 0.0};
    ps.regionMin = 0.0;
    ps.regionMax = 0.030205;
    const int port = s.addPressurePort(ps);
    const double p = 2e6, h = 0.005, row = 1e-4, dt = 1e-5, mass = kRho * 0.05 * 0.02 * 0.02;
    const auto area = [&](double d) {
        int rows = 0;
        for (int i = 0; i < 10; ++i) rows += (i + 0.5) * h + d <= 0.030205;
        return row * rows;
    };
    double impulse = 0.0;
    for (int n = 1; n <= 3000; ++n) {
        s.setPortInput(port, PortInput::constant(p));
        s.setTimeTarget(n * dt);
        s.step();
        const PortState st = s.portState(port);
        const double d = st.time;                           // v = 1 m/s from x = 0
        impulse += -p * area(d) * (n == 1 ? 0.5 * dt : dt); // the first cycle's half step
        ASSERT_NEAR(st.area, area(d), 1e-12) << "d = " << d;
    }
    EXPECT_NEAR(s.portState(port).area, 0.0, 1e-12); // all rows have left by d = 30 mm
    // z momentum of the body (its nodes all move with it).
    double pz = 0.0;
    const auto v = s.velocities();
    const auto nm = s.nodeMasses();
    double lumped = 0.0;
    for (std::size_t i = 0; i < nm.size(); ++i) lumped += nm[i];
    for (std::size_t i = 0; i < nm.size(); ++i) pz += mass * nm[i] / lumped * v[3 * i + 2];
    EXPECT_REL_NEAR(pz, impulse, 1e-9);
}


// A region bound that follows a moving part: the same block under a cavity whose MIN is fixed at
// x = 10.105 mm (no cycle lands on an edge) and whose MAX, 30.205 mm at the start, moves with the
// block (a motion port on it: a chamber's static wall wetted up to a moving collar). Row i
// (centre (i + 1/2) h + d) is wet while (i + 1/2) h + d >= 10.105 mm and (i + 1/2) h <= 30.205 mm:
//   A(d) = 1e-4 #{i : (i + 1/2) h <= 30.205 mm, (i + 1/2) h + d >= 10.105 mm},
// 4 rows at the start, 6 from d = 7.605 mm on. A port following a pressure port, or one on another
// axis, is an error.
TEST(FeCoupling, RegionBoundFollowsAMotionPort) {
    SlidingBlock block;
    const Model& m = block.model;
    const int top = block.top;
    Solver s(m);
    MotionPortSpec ms;
    ms.part = 1;
    const int motion = s.addMotionPort(ms);
    PressurePortSpec ps{top};
    ps.regionAxis = {1.0, 0.0, 0.0};
    ps.regionMin = 0.010105;
    ps.regionMax = 0.030205;
    ps.regionMaxPort = motion;
    const int port = s.addPressurePort(ps);
    const double h = 0.005, row = 1e-4, dt = 1e-5;
    const auto area = [&](double d) {
        int rows = 0;
        for (int i = 0; i < 10; ++i) rows += (i + 0.5) * h <= 0.030205 && (i + 0.5) * h + d >= 0.010105;
        return row * rows;
    };
    std::set<int> counts;
    for (int n = 1; n <= 1500; ++n) {
        s.setPortInput(port, PortInput::constant(1e5));
        s.setTimeTarget(n * dt);
        s.step();
        const PortState st = s.portState(port);
        ASSERT_NEAR(st.area, area(st.time), 1e-12) << "d = " << st.time;
        counts.insert(st.activeSegments);
    }
    EXPECT_EQ(counts, (std::set<int>{8, 10, 12})); // 4, 5, 6 rows of 2 segments

    PressurePortSpec bad{top};
    bad.regionAxis = {1.0, 0.0, 0.0};
    bad.regionMax = 1.0;
    bad.regionMinPort = port; // a pressure port
    EXPECT_THROW(s.addPressurePort(bad), Error);
    bad.regionMinPort = motion;
    bad.regionAxis = {0.0, 1.0, 0.0}; // not the motion port's axis
    EXPECT_THROW(s.addPressurePort(bad), Error);
    bad.regionAxis = {};
    EXPECT_THROW(s.addPressurePort(bad), Error); // follows, but no region
}

} // namespace
} // namespace koppla::fe
