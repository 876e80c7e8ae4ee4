// The penalty force of one node-segment pair against hand calculations: k = SLSFAC SF K A^2 / V,
// f = k d along the segment normal, the reaction distributed by the shape functions (zero net
// force), the stored energy 1/2 k d^2, and the VDC damper c = VDC/100 * 2 m omega.
#include "TestMesh.hpp"
#include "Tolerance.hpp"
#include "fe/contact/ContactSet.hpp"
#include "fe/contact/PenaltyLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace koppla::fe;
using namespace koppla::fe::contact;
using namespace koppla::fe::contact::testing;

namespace {

// B: the unit cube [0,1]^3 (part 2). A: a cube of side 0.5 (part 1) above B's top face, its
// bottom face at z = 1 + gap, shifted by (sx, sy) from the centred position.
struct Pair {
    TestMesh m;
    int firstA = 0;
    Pair(double KA, double KB, double sx, double sy, double gap, double vdc = 0.0) {
        m.addBlock({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, 2, KB, 8000);
        firstA =
            m.addBlock({0.25 + sx, 0.25 + sy, 1 + gap}, {0.5, 0.5, 0.5}, {1, 1, 1}, 1, KA, 8000);
        m.model.control.slsfac = 0.1;
        m.addContact(Contact::Kind::AutomaticSurfaceToSurface, partSurface(1), partSurface(2), vdc);
    }
    // Positions with A moved by dz; velocities: A at vz, B at rest.
    std::vector<double> moved(double dz) const {
        auto x = m.x;
        for (std::size_t i = 3 * firstA; i < x.size(); i += 3) x[i + 2] += dz;
        return x;
    }
    std::vector<double> velocity(double vz) const {
        std::vector<double> v(m.x.size(), 0.0);
        for (std::size_t i = 3 * firstA; i < v.size(); i += 3) v[i + 2] = vz;
        return v;
    }
};

} // namespace

TEST(Penalty, NodePushedIntoFlatSegmentGetsKTimesD) {
    // K_A = 4 K_B: node side 0.1 * 4e9 * 0.25^2 / 0.125 = 2e8 N/m, segment side (B's top face,
    // A = 1, V = 1) 0.1 * 1e9 * 1 / 1 = 1e8 N/m; PENOPT 1 takes the minimum, 1e8 N/m.
    Pair p(4e9, 1e9, 0.1, 0.05, 0.01);
    ContactSet set(p.m.model, p.m.view(), 0.1);
    std::vector<double> f(p.m.x.size(), 0.0);
    const auto v0 = p.velocity(0.0);
    set.addForces(p.m.x, v0, f, 1e-6);
    EXPECT_EQ(set.activePairs(), 0u);
    // Touching (d = 0, no force), then pushed in by d: the trapezoidal work over the last move is
    // exactly 1/2 k d^2 per node (over a move that starts before the touch it would not be).
    set.addForces(p.moved(-0.01), v0, f, 1e-6);
    const double d = 1e-3, k = 1e8;
    const auto x = p.moved(-0.01 - d);
    std::fill(f.begin(), f.end(), 0.0);
    set.addForces(x, v0, f, 1e-6);
    // A's four bottom nodes penetrate; B's top corners lie outside A's bottom segment.
    EXPECT_EQ(set.activePairs(), 4u);
    for (int i = 0; i < 4; ++i) {
        const int node = p.firstA + i;
        EXPECT_REL_NEAR(f[3 * node + 2], k * d, 1e-9);
        EXPECT_NEAR(f[3 * node], 0.0, 1e-9 * k * d);
        EXPECT_NEAR(f[3 * node + 1], 0.0, 1e-9 * k * d);
    }
    // Reaction on B's top nodes 4..7 at (0,0,1) (1,0,1) (0,1,1) (1,1,1): node j takes
    // -k d sum_i N_j(xi_i, eta_i) with xi = 2x - 1, eta = 2y - 1 at A's corners (0.35|0.85,
    // 0.30|0.80): sum_i N_j = (sum over x of (1 +- xi)/2) (sum over y of (1 +- eta)/2):
    // xi in {-0.3, 0.7}: (1 - xi)/2 sums to 0.65 + 0.15 = 0.8, (1 + xi)/2 to 1.2;
    // eta in {-0.4, 0.6}: (1 - eta)/2 sums to 0.7 + 0.2 = 0.9, (1 + eta)/2 to 1.1.
    const double w[4] = {0.8 * 0.9, 1.2 * 0.9, 0.8 * 1.1, 1.2 * 1.1};
    double net[3] = {0, 0, 0};
    for (std::size_t n = 0; n < p.m.nodeIds.size(); ++n)
        for (int a = 0; a < 3; ++a) net[a] += f[3 * n + a];
    for (int j = 0; j < 4; ++j) EXPECT_REL_NEAR(f[3 * (4 + j) + 2], -k * d * w[j], 1e-9);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(net[a], 0.0, 1e-9 * k * d);
    // Stored energy, trapezoidal work from the unloaded state: 4 * 1/2 k d^2.
    EXPECT_REL_NEAR(set.energies().penalty, 4 * 0.5 * k * d * d, 1e-9);
    EXPECT_EQ(set.energies().damping, 0.0);
}

TEST(Penalty, NodeSideStiffnessGovernsWhenSofter) {
    // K_A = K_B = 1e9: node side 0.05 * 1e9 = 5e7 N/m < segment side 1e8 N/m.
    Pair p(1e9, 1e9, 0.0, 0.0, 0.0);
    ContactSet set(p.m.model, p.m.view(), 0.1);
    std::vector<double> f(p.m.x.size(), 0.0);
    const double d = 2e-4;
    set.addForces(p.moved(-d), p.velocity(0.0), f, 1e-6);
    for (int i = 0; i < 4; ++i) EXPECT_REL_NEAR(f[3 * (p.firstA + i) + 2], 5e7 * d, 1e-9);
}

TEST(Penalty, DampingCoefficientFormula) {
    // omega = sqrt(1e6 * 5 / 6) = 912.870929 rad/s; c = 0.2 * 2 * min(2, 3) * omega = 730.2967
    EXPECT_REL_NEAR(dampingCoefficient(20.0, 1e6, 2.0, 3.0), 730.296743, 1e-8);
    EXPECT_REL_NEAR(dampingCoefficient(20.0, 1e6, 3.0, 2.0), 730.296743, 1e-8);
    EXPECT_EQ(dampingCoefficient(0.0, 1e6, 2.0, 3.0), 0.0);
    // The damper at t^n: -c (v0 + v*) / 2 / (1 + c dt / m*), m* = 6 / 5 kg, here v0 = v* = -0.5:
    // 730.2967 * 0.5 / (1 + 730.2967e-3 / 1.2) = 227.0004; with dt = 0 exactly -c v.
    EXPECT_REL_NEAR(dampingForce(730.296743, -0.5, -0.5, 2.0, 3.0, 1e-3), 227.000355, 1e-8);
    EXPECT_DOUBLE_EQ(dampingForce(730.0, -0.5, -0.5, 2.0, 3.0, 0.0), 365.0);
    EXPECT_EQ(dampingForce(0.0, -0.5, -0.5, 2.0, 3.0, 1e-3), 0.0);
    // Where c dt / m* > 1 the damper only stops the relative motion: m* v* / (2 dt) = 150 N.
    EXPECT_DOUBLE_EQ(dampingForce(730.296743, -0.5, -0.5, 2.0, 3.0, 2e-3), 150.0);
    // Spring 100 N, damper 100 N; the sum never pulls.
    const auto f = normalForce(1e5, 1e-3, 100.0);
    EXPECT_DOUBLE_EQ(f.penalty, 100.0);
    EXPECT_DOUBLE_EQ(f.damping, 100.0);
    const auto g = normalForce(1e5, 1e-3, -250.0);
    EXPECT_DOUBLE_EQ(g.penalty + g.damping, 0.0);
}

TEST(Penalty, ViscousDampingOnApproachingNode) {
    // Centred A, K_B = 0.25 K_A ... take K_A = 4e9, K_B = 1e9 again: k = 1e8 N/m. A approaches at
    // vn = -0.5 m/s. Node masses: A's bottom nodes rho V_A / 8 = 8000 * 0.125 / 8 = 125 kg; the
    // segment point: sum_j N_j m_j with B's corner masses 8000 / 8 = 1000 kg (weights sum to 1).
    // omega = sqrt(k (125 + 1000) / (125 * 1000)), c = 0.4 * 2 * 125 * omega.
    const double vdc = 40.0, k = 1e8, d = 1e-4, vn = -0.5, dt = 1e-6;
    Pair p(4e9, 1e9, 0.0, 0.0, 0.0, vdc);
    ContactSet set(p.m.model, p.m.view(), 0.1);
    std::vector<double> f(p.m.x.size(), 0.0);
    set.addForces(p.moved(-d), p.velocity(vn), f, dt);
    // At t^n over the step dt = 1e-6 s (no other forces: the predicted velocity is vn plus the
    // spring's dt k d / m*): F = -c (vn + v*) / 2 / (1 + c dt / m*), m* = 125 * 1000 / 1125 kg.
    const double omega = std::sqrt(k * 1125.0 / 125000.0);
    const double c = 0.4 * 2.0 * 125.0 * omega, mStar = 125.0 * 1000.0 / 1125.0;
    const double vStar = vn + dt * k * d / mStar;
    const double damper = -0.5 * c * (vn + vStar) / (1.0 + c * dt / mStar);
    for (int i = 0; i < 4; ++i) EXPECT_REL_NEAR(f[3 * (p.firstA + i) + 2], k * d + damper, 1e-9);
}

TEST(Penalty, ThreadsDoNotChangeTheResult) {
    // A tetrahedral block pressed obliquely into a hex block: many pairs on triangles and quads.
    auto build = [] {
        TestMesh m;
        m.addBlock({0, 0, 0}, {1, 1, 0.2}, {12, 12, 2}, 2, 1e9, 8000);
        m.addBlock({0.1, 0.13, 0.2}, {0.7, 0.6, 0.2}, {9, 8, 2}, 1, 2e9, 8000, true);
        m.addContact(Contact::Kind::AutomaticSurfaceToSurface, partSurface(1), partSurface(2),
                     20.0);
        return m;
    };
    const TestMesh m = build();
    auto x = m.x;
    std::vector<double> v(x.size(), 0.0);
    const std::size_t firstA = 13 * 13 * 3;
    for (std::size_t n = firstA; n < m.nodeIds.size(); ++n) {
        const double px = x[3 * n], py = x[3 * n + 1];
        x[3 * n + 2] -= 1e-3 * (1.0 + px + 0.5 * py * py); // a tilted, curved penetration
        v[3 * n + 2] = -1.0 - px;
    }
    std::vector<double> f1(x.size(), 0.0), f2(x.size(), 0.0);
    ContactSet s1(m.model, m.view(), 0.1), s2(m.model, m.view(), 0.1);
    s1.addForces(x, v, f1, 1e-6, 1);
    s2.addForces(x, v, f2, 1e-6, 2);
    EXPECT_GT(s1.activePairs(), 50u);
    EXPECT_EQ(s1.activePairs(), s2.activePairs());
    for (std::size_t i = 0; i < f1.size(); ++i) ASSERT_EQ(f1[i], f2[i]) << "component " << i;
    EXPECT_EQ(s1.energies().penalty, s2.energies().penalty);
    double net[3] = {0, 0, 0};
    double scaleF = 0.0;
    for (std::size_t n = 0; n < m.nodeIds.size(); ++n)
        for (int a = 0; a < 3; ++a) {
            net[a] += f1[3 * n + a];
            scaleF += std::fabs(f1[3 * n + a]);
        }
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(net[a], 0.0, 1e-12 * scaleF);
}

TEST(Penalty, NodePushedIntoTriangleSegment) {
    // B: the unit cube as 6 tetrahedra (each V = 1/6); its top face is two triangles of
    // A = 1/2: k = 0.1 * K_B * (1/2)^2 / (1/6) = 0.15 K_B = 1.5e8 N/m for K_B = 1e9. A: a 0.5 m
    // hex (node side 0.1 * 8e9 * 0.5 = 4e8 N/m, stiffer) centred on it, pushed in by d.
    TestMesh m;
    m.addBlock({0, 0, 0}, {1, 1, 1}, {1, 1, 1}, 2, 1e9, 8000, true);
    const int firstA = m.addBlock({0.25, 0.2, 1.0}, {0.5, 0.5, 0.5}, {1, 1, 1}, 1, 8e9, 8000);
    m.addContact(Contact::Kind::AutomaticSurfaceToSurface, partSurface(1), partSurface(2));
    ContactSet set(m.model, m.view(), 0.1);
    auto x = m.x;
    const double d = 1e-3, k = 1.5e8;
    for (std::size_t i = 3 * firstA; i < x.size(); i += 3) x[i + 2] -= d;
    std::vector<double> v(x.size(), 0.0), f(x.size(), 0.0);
    set.addForces(x, v, f, 1e-6);
    EXPECT_EQ(set.activePairs(), 4u);
    double net[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) EXPECT_REL_NEAR(f[3 * (firstA + i) + 2], k * d, 1e-9);
    for (std::size_t n = 0; n < m.nodeIds.size(); ++n)
        for (int a = 0; a < 3; ++a) net[a] += f[3 * n + a];
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(net[a], 0.0, 1e-9 * k * d);
}
