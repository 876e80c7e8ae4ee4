// Rigid parts (*MAT_RIGID): a 6-DOF body with the mass and inertia of its elements.
// Closed forms for a box a x b x c of density rho: m = rho a b c, I_zz = m (a^2 + b^2) / 12.

#include "FeTestSupport.hpp"
#include "Tolerance.hpp"

#include <gtest/gtest.h>

namespace koppla::fe {
namespace {

using namespace testing;

constexpr double kA = 0.3, kB = 0.2, kC = 0.1;

Model rigidBox(bool tets, int cmo = 0, int con1 = 0, int con2 = 0) {
    BlockMeshSpec spec;
    spec.size = {kA, kB, kC};
    spec.divisions = {3, 2, 2};
    spec.tetrahedra = tets;
    BlockMesh mesh(spec);
    Model m = makeElasticBlockModel(mesh, kRho, kE, 0.3, tets ? 10 : 1, 1.0);
    m.materials[0].kind = Material::Kind::Rigid;
    m.materials[0].cmo = cmo;
    m.materials[0].con1 = con1;
    m.materials[0].con2 = con2;
    m.control.dtInit = 1e-6; // nothing else limits the step of a rigid model without contact
    return m;
}

InitialVelocity generation(const Vec3& v, const Vec3& w, const Vec3& centre) {
    InitialVelocity iv;
    iv.part = 1;
    iv.v = v;
    iv.omega = w;
    iv.centre = centre;
    return iv;
}

// Spinning about z through the centre: KE = I_zz w^2 / 2 tests the integrated inertia; the free
// body keeps its momentum and angular momentum, so KE stays.
void spin(bool tets) {
    Model m = rigidBox(tets);
    const Vec3 centre = {kA / 2, kB / 2, kC / 2};
    m.initialVelocities.push_back(generation({1.0, 0.5, 0.0}, {0.0, 0.0, 20.0}, centre));
    Solver s(m);
    const double mass = kRho * kA * kB * kC, izz = mass * (kA * kA + kB * kB) / 12.0;
    const double ke = 0.5 * mass * 1.25 + 0.5 * izz * 400.0;
    for (int i = 0; i < 2000; ++i) s.step();
    EXPECT_REL_NEAR(s.energies().kinetic, ke, 1e-9);
    // The centre (the mean of the corner nodes) moves with v t.
    const auto x = s.positions();
    Vec3 mean{};
    const std::size_t n = x.size() / 3;
    for (std::size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) mean[std::size_t(c)] += x[3 * i + std::size_t(c)] / double(n);
    EXPECT_REL_NEAR(mean[0], centre[0] + 1.0 * s.time(), 1e-9);
    EXPECT_REL_NEAR(mean[1], centre[1] + 0.5 * s.time(), 1e-9);
    // Momentum of the nodes (lumped masses) stays m v.
    double px = 0.0;
    const auto v = s.velocities();
    const auto nm = s.nodeMasses();
    for (std::size_t i = 0; i < n; ++i) px += nm[i] * v[3 * i];
    EXPECT_REL_NEAR(px, mass * 1.0, 1e-9);
}

TEST(FeRigidBody, FreeSpinningBoxKeepsEnergyAndMomentum) { spin(false); }
TEST(FeRigidBody, FreeSpinningTetBoxKeepsEnergyAndMomentum) { spin(true); }

// An asymmetric tumbling body (rotation about two axes): the angular momentum about the centre
// is conserved by the integrator whatever the orientation.
TEST(FeRigidBody, TumblingBoxConservesEnergy) {
    Model m = rigidBox(false);
    m.initialVelocities.push_back(generation({0, 0, 0}, {5.0, 0.0, 30.0}, {kA / 2, kB / 2, kC / 2}));
    Solver s(m);
    const double mass = kRho * kA * kB * kC;
    const double ixx = mass * (kB * kB + kC * kC) / 12.0, izz = mass * (kA * kA + kB * kB) / 12.0;
    const double e0 = 0.5 * (ixx * 25.0 + izz * 900.0);
    EXPECT_REL_NEAR(s.energies().kinetic, e0, 1e-9);
    for (int i = 0; i < 20000; ++i) s.step();
    EXPECT_REL_NEAR(s.energies().kinetic, e0, 1e-6);
}

// CMO = 1, CON1 = 4 (x and y translation fixed), CON2 = 7 (all rotations fixed): only z moves.
TEST(FeRigidBody, GlobalConstraintsHoldTheirDegreesOfFreedom) {
    Model m = rigidBox(false, 1, 4, 7);
    m.initialVelocities.push_back(generation({1.0, 2.0, 3.0}, {4.0, 5.0, 6.0}, {0, 0, 0}));
    Solver s(m);
    for (int i = 0; i < 200; ++i) s.step();
    const auto v = s.velocities();
    const auto x = s.positions(), x0 = s.initialPositions();
    for (std::size_t i = 0; i < v.size() / 3; ++i) {
        EXPECT_EQ(v[3 * i], 0.0);
        EXPECT_EQ(v[3 * i + 1], 0.0);
        EXPECT_NEAR(x[3 * i], x0[3 * i], 1e-15);
        EXPECT_NEAR(x[3 * i + 1], x0[3 * i + 1], 1e-15);
    }
    // v_z of the centre: the initial field's v_z = 3 + omega_x y - omega_y x (omega about the
    // origin) at the centre (a/2, b/2): 3 + 4 b/2 - 5 a/2; the rotations are then held at zero.
    double mz = 0.0;
    for (std::size_t i = 0; i < v.size() / 3; ++i) mz += v[3 * i + 2] / double(v.size() / 3);
    EXPECT_REL_NEAR(mz, 3.0 + 4.0 * kB / 2 - 5.0 * kA / 2, 1e-9);
    for (std::size_t i = 1; i < v.size() / 3; ++i) EXPECT_DOUBLE_EQ(v[3 * i + 2], v[2]); // no rotation
}

// *BOUNDARY_PRESCRIBED_MOTION_RIGID, VAD 2: the displacement curve is followed exactly.
TEST(FeRigidBody, PrescribedDisplacement) {
    Model m = rigidBox(false);
    const int curve = addCurve(m, {0.0, 1e-3}, {0.0, 2e-3});
    PrescribedMotion pm;
    pm.target = PrescribedMotion::Target::RigidPart;
    pm.id = 1;
    pm.dof = 2;
    pm.vad = 2;
    pm.curve = curve;
    m.motions.push_back(pm);
    Solver s(m);
    while (s.time() < 5e-4) s.step();
    const auto x = s.positions(), x0 = s.initialPositions();
    EXPECT_REL_NEAR(x[1] - x0[1], 2.0 * s.time(), 1e-9);
    EXPECT_REL_NEAR(s.velocities()[1], 2.0, 1e-9);
    // The work of the reaction is the kinetic energy it gave: m v^2 / 2.
    EXPECT_REL_NEAR(s.energies().externalWork, s.energies().kinetic, 1e-6);
}

// An elastic bar hanging off a rigid block (shared nodes): the block's prescribed velocity sends a
// wave down the bar, sigma = -rho c0 v (PR = 0).
TEST(FeRigidBody, RigidPartDrivesAnElasticBar) {
    BlockMeshSpec rs;
    rs.size = {0.02, 0.02, 0.02};
    rs.origin = {-0.02, 0.0, 0.0};
    rs.divisions = {1, 2, 2};
    rs.part = 2;
    rs.firstNodeId = 10001;
    rs.firstElementId = 10001;
    BlockMesh rigid(rs);
    BlockMeshSpec bs;
    bs.size = {0.5, 0.02, 0.02};
    bs.divisions = {50, 2, 2};
    BlockMesh bar(bs);
    Model m = makeElasticBlockModel(bar, kRho, kE, 0.0, 1, 1.0);
    rigid.appendTo(m);
    // Merge the rigid block's face x = 0 into the bar's face x = 0 (same positions).
    for (auto& e : m.solids)
        if (e.part == 2)
            for (int& n : e.nodes)
                for (int j = 0; j <= 2; ++j)
                    for (int k = 0; k <= 2; ++k)
                        if (n == rigid.nodeId(1, j, k)) n = bar.nodeId(0, j, k);
    std::erase_if(m.nodes, [&](const Node& n) {
        for (int j = 0; j <= 2; ++j)
            for (int k = 0; k <= 2; ++k)
                if (n.id == rigid.nodeId(1, j, k)) return true;
        return false;
    });
    m.parts.push_back({2, "rigid", 1, 2, 0});
    Material r;
    r.id = 2;
    r.kind = Material::Kind::Rigid;
    r.rho = kRho;
    r.E = kE;
    r.nu = 0.3;
    m.materials.push_back(r);
    PrescribedMotion pm;
    pm.target = PrescribedMotion::Target::RigidPart;
    pm.id = 2;
    pm.dof = 1;
    pm.vad = 0;
    pm.curve = addConstantCurve(m, 1.0);
    m.motions.push_back(pm);
    Solver s(m);
    const double c0 = std::sqrt(kE / kRho);
    while (s.time() < 0.3 / c0) s.step();
    std::vector<double> st(6 * m.solids.size());
    s.elementStresses(st);
    double sum = 0.0;
    int count = 0;
    const auto x0 = s.initialPositions();
    const auto en = s.mesh().elementNodes;
    for (std::size_t e = 0; e < m.solids.size(); ++e) {
        if (m.solids[e].part != 1) continue;
        const double xc = x0[3 * std::size_t(en[e][0])];
        if (xc > 0.05 && xc < 0.2) {
            sum += st[6 * e];
            ++count;
        }
    }
    EXPECT_REL_NEAR(sum / count, -kRho * c0 * 1.0, 0.01);
}

// Two rigid cubes (one hex each) meeting face to face through a penalty contact with VDC damping.
// Nothing but the contact springs limits the step, which must be TSSFAC sqrt(beta m* / k)
// (PenaltyLaw.hpp: k = SLSFAC K A^2 / V for a face, beta = 1/4, m* the reduced mass of a contact
// node of the moving cube, its body's mass shared by its 8 contact nodes m_n = m / 8, and the fixed
// wall's, infinite: m* = m_n), the largest step at which no pair's stiffness is cut. The body then
// sees 8 pairs (4 nodes of each cube on the other's face) of stiffness k and damping
// c = VDC/100 2 m_n sqrt(k / m_n), a linear spring-dashpot of damping ratio
// zeta = 8 c / (2 sqrt(8 k 8 m_n)) = VDC/100 (VDC is the body's share of critical), whose rebound with
// a force that never pulls is e = exp(-zeta / sqrt(1 - zeta^2) (pi - atan(2 zeta sqrt(1 - zeta^2)
// / (1 - 2 zeta^2)))) (Schwager & Poeschel, Phys. Rev. E 75, 2007, zeta < 1/sqrt 2).
double cubeRebound(double vdc, int refine, double* step = nullptr, StepLimit* limit = nullptr) {
    const double a = 0.01;
    BlockMeshSpec spec;
    spec.size = {a, a, a};
    BlockMesh mover(spec);
    spec.origin = {a + 1e-5, 0.0, 0.0};
    spec.part = 2;
    spec.firstNodeId = 101;
    spec.firstElementId = 101;
    BlockMesh wall(spec);
    Model m = makeElasticBlockModel(mover, kRho, kE, 0.3, 1, 1.0);
    wall.appendTo(m);
    m.materials[0].kind = Material::Kind::Rigid;
    Material fixedWall = m.materials[0];
    fixedWall.id = 2;
    fixedWall.cmo = 1;
    fixedWall.con1 = 7;
    fixedWall.con2 = 7;
    m.materials.push_back(fixedWall);
    m.parts.push_back({2, "wall", 1, 2, 0});
    Contact c;
    c.a = {ContactSurface::Type::Part, 1};
    c.b = {ContactSurface::Type::Part, 2};
    c.vdc = vdc;
    m.contacts.push_back(c);
    m.initialVelocities.push_back(generation({1.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {a / 2, a / 2, a / 2}));
    Solver s(m);
    if (step) *step = s.timeStep();
    if (limit) *limit = s.stepLimit();
    const double dt = s.timeStep() / refine;
    while (s.time() < 1e-4) {
        if (refine > 1) s.setTimeTarget(s.time() + dt);
        s.step();
    }
    return -s.velocities()[0]; // the rebound speed, v0 = 1 m/s
}

TEST(FeRigidBody, RigidContactSetsTheStep) {
    double step = 0.0;
    StepLimit limit = StepLimit::Element;
    const double e = cubeRebound(0.0, 1, &step, &limit);
    EXPECT_EQ(limit, StepLimit::Contact);
    const double a = 0.01, K = kE / (3.0 * (1.0 - 2.0 * 0.3)), k = 0.1 * K * a * a * a * a / (a * a * a);
    const double mNode = kRho * a * a * a / 8.0, mStar = mNode; // the wall is fixed: infinite mass
    EXPECT_REL_NEAR(step, 0.9 * std::sqrt(0.25 * mStar / k), 1e-12);
    EXPECT_REL_NEAR(e, 1.0, 0.01); // undamped: elastic (the springs are not cut)
}

// With damping the stability step resolves the impact in ~10 cycles only (docs/theory/fe.md, "Time
// step"); smaller steps converge, at first order, on the closed form.
TEST(FeRigidBody, RigidContactReboundConvergesOnTheSpringDashpot) {
    const double a = 0.01, K = kE / (3.0 * (1.0 - 2.0 * 0.3)), k = 0.1 * K * a;
    const double mNode = kRho * a * a * a / 8.0, vdc = 40.0;
    const double c = vdc / 100.0 * 2.0 * mNode * std::sqrt(k / mNode);
    const double zeta = 8.0 * c / (2.0 * std::sqrt(8.0 * k * 8.0 * mNode));
    EXPECT_REL_NEAR(zeta, vdc / 100.0, 1e-12);
    const double r = std::sqrt(1.0 - zeta * zeta);
    const double e = std::exp(-zeta / r * (std::acos(-1.0) - std::atan(2.0 * zeta * r / (1.0 - 2.0 * zeta * zeta))));
    const double e1 = cubeRebound(vdc, 1), e32 = cubeRebound(vdc, 32), e8 = cubeRebound(vdc, 8);
    std::printf("rebound at VDC %g: closed form %.4f, step/1 %.4f, /8 %.4f, /32 %.4f\n", vdc, e, e1,
                e8, e32);
    EXPECT_REL_NEAR(e32, e, 0.02);
    EXPECT_LT(std::fabs(e32 - e), 0.7 * std::fabs(e8 - e)); // converging
}

} // namespace
} // namespace koppla::fe
