// Impacts through the solver (koppla::fe) against 1D wave theory (FE.md §4 item 1): two equal
// bars, restitution against VDC, a rigid mass on a long bar, a tied interface.
#include "ImpactSupport.hpp"
#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace koppla::fe;
using namespace koppla::fe::contact::testing;

namespace {

constexpr double kWidth = 0.02, kH = 0.0025; // square section, element size

Body bar(double x0, double length, double nu, int elform = 1) {
    Body b;
    b.spec.origin = {x0, 0.0, 0.0};
    b.spec.size = {length, kWidth, kWidth};
    b.spec.divisions = {int(std::lround(length / kH)), int(kWidth / kH), int(kWidth / kH)};
    b.material = elastic(0, kRho, kE, nu);
    b.elform = elform;
    return b;
}

int nodeCount(const Body& b) {
    return (b.spec.divisions[0] + 1) * (b.spec.divisions[1] + 1) * (b.spec.divisions[2] + 1);
}

// Times where y crosses `level` upwards (first) and downwards (last after it), interpolated.
struct Pulse {
    double up = -1.0, down = -1.0;
};
Pulse halfLevelCrossings(const std::vector<double>& t, const std::vector<double>& y, double level) {
    Pulse p;
    for (std::size_t i = 1; i < y.size(); ++i) {
        if (p.up < 0.0 && y[i - 1] < level && y[i] >= level)
            p.up = t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
        if (p.up >= 0.0 && y[i - 1] >= level && y[i] < level)
            p.down = t[i - 1] + (t[i] - t[i - 1]) * (level - y[i - 1]) / (y[i] - y[i - 1]);
    }
    return p;
}

} // namespace

TEST(Impact, EqualBarsStressPlateauAndContactDuration) {
    // Striker [-L - g, -g] at v hits the bar [0, L] at rest. 1D theory: sigma = rho c0 v / 2
    // behind the interface for 2 L / c0, then the striker is at rest and the bar moves at v.
    const double L = 0.2, v0 = 10.0, gap = 1e-6, c0 = std::sqrt(kE / kRho);
    const Body a = bar(-L - gap, L, 0.3), b = bar(0.0, L, 0.3);
    Model m = twoBodyModel(a, b, Contact::Kind::AutomaticSurfaceToSurface, 0.0, 1.0);
    partVelocity(m, 1, {v0, 0.0, 0.0});
    Solver s(m);
    const int nA = nodeCount(a), nB = nodeCount(b);
    // The struck bar's layer of elements 2.5 mm to 5 mm behind the interface.
    LayerStress layer(s, kH, 2 * kH);
    const double t0 = gap / v0, duration = 2 * L / c0;
    std::vector<double> t, sigma;
    const double e0 = s.energies().total();
    double worstEnergy = 0.0;
    while (s.time() < t0 + duration + 40e-6) {
        s.step();
        t.push_back(s.time());
        sigma.push_back(-layer.mean(s));
        worstEnergy = std::max(worstEnergy, std::fabs(s.energies().total() - e0) / e0);
    }
    const double plateau = kRho * c0 * v0 / 2.0; // 203.0 MPa
    const Pulse p = halfLevelCrossings(t, sigma, 0.5 * plateau);
    ASSERT_GT(p.up, 0.0);
    ASSERT_GT(p.down, p.up);
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t[i] > p.up + 0.25 * duration && t[i] < p.up + 0.75 * duration) {
            sum += sigma[i];
            ++n;
        }
    const double vStriker = meanVelocityX(s, 0, nA), vBar = meanVelocityX(s, nA, nA + nB);
    std::printf("equal bars: plateau %.4g Pa (theory %.4g), duration %.4g s (theory %.4g), "
                "striker %.3g m/s, bar %.4g m/s, energy error %.3g, cycles %lld\n",
                sum / n, plateau, p.down - p.up, duration, vStriker, vBar, worstEnergy,
                static_cast<long long>(s.cycle()));
    EXPECT_REL_NEAR(sum / n, plateau, 0.03);
    EXPECT_REL_NEAR(p.down - p.up, duration, 0.03);
    EXPECT_LT(std::fabs(vStriker), 0.03 * v0);
    EXPECT_REL_NEAR(vBar, v0, 0.03);
    // Stable at TSSFAC 0.9 with the contact springs (no contact time step for SOFT = 0): the
    // total energy (kinetic + internal + hourglass + contact) stays put.
    EXPECT_LT(worstEnergy, 0.01);
}

namespace {

struct Rebound {
    double restitution = 0.0; // (v_b - v_a) / v0 after separation
    double penetration = 0.0; // largest x_a - x_b over the aligned interface node pairs, m
    double dampingEnergy = 0.0, initialEnergy = 0.0;
    double energyError = 0.0; // largest |E_total - E_0| / E_0
};

// Two equal short bars (L = 0.05 m): elastic theory gives full exchange of velocity, e = 1.
Rebound shortBarImpact(double vdc) {
    const double L = 0.05, v0 = 10.0, gap = 1e-6, c0 = std::sqrt(kE / kRho);
    const Body a = bar(-L - gap, L, 0.3), b = bar(0.0, L, 0.3);
    Model m = twoBodyModel(a, b, Contact::Kind::AutomaticSurfaceToSurface, vdc, 1.0);
    partVelocity(m, 1, {v0, 0.0, 0.0});
    Solver s(m);
    const int nA = nodeCount(a), nB = nodeCount(b);
    // Interface pairs: node (nx, j, k) of a (its x-max face) and (0, j, k) of b: same y, z.
    const int nx = a.spec.divisions[0], ny = a.spec.divisions[1], nz = a.spec.divisions[2];
    std::vector<std::pair<int, int>> pairs;
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            pairs.push_back(
                {nx + (nx + 1) * (j + (ny + 1) * k), nA + (nx + 1) * (j + (ny + 1) * k)});
    Rebound r;
    r.initialEnergy = s.energies().total();
    while (s.time() < gap / v0 + 2 * L / c0 + 40e-6) {
        s.step();
        const auto x = s.positions();
        for (const auto& [ia, ib] : pairs)
            r.penetration =
                std::max(r.penetration, x[3 * std::size_t(ia)] - x[3 * std::size_t(ib)]);
        r.energyError = std::max(r.energyError, std::fabs(s.energies().total() - r.initialEnergy) /
                                                    r.initialEnergy);
    }
    r.restitution = (meanVelocityX(s, nA, nA + nB) - meanVelocityX(s, 0, nA)) / v0;
    r.dampingEnergy = s.energies().damping;
    return r;
}

} // namespace

TEST(Impact, RestitutionFallsAsVdcRisesAndPenetrationStaysSmall) {
    const Rebound r0 = shortBarImpact(0.0), r20 = shortBarImpact(20.0), r60 = shortBarImpact(60.0);
    std::printf("restitution: VDC 0: %.4f, 20: %.4f, 60: %.4f; penetration at VDC 0: %.3g m "
                "(%.3g %% of h); contact damping energy %.3g, %.3g, %.3g J of %.3g J; energy "
                "errors %.2g %.2g %.2g\n",
                r0.restitution, r20.restitution, r60.restitution, r0.penetration,
                100 * r0.penetration / kH, r0.dampingEnergy, r20.dampingEnergy, r60.dampingEnergy,
                r0.initialEnergy, r0.energyError, r20.energyError, r60.energyError);
    // 1D theory: e = 1 for equal elastic bars; these are short (L / width = 2.5) 3D bars, which
    // keep a few per cent of the energy as lateral vibration after separation.
    EXPECT_GT(r0.restitution, 0.95);
    EXPECT_LT(r20.restitution, r0.restitution - 0.01);
    EXPECT_LT(r60.restitution, r20.restitution);
    EXPECT_EQ(r0.dampingEnergy, 0.0);
    EXPECT_GT(r20.dampingEnergy, 0.0);
    EXPECT_GT(r60.dampingEnergy, r20.dampingEnergy);
    // Stable with the damper (energy of all kinds, dissipated included, conserved).
    for (const Rebound* r : {&r0, &r20, &r60}) EXPECT_LT(r->energyError, 0.01);
    // Interface spring per unit area, two-way: 2 * 0.1 K / h; at sigma = rho c0 v / 2 that is a
    // penetration of 0.58 % of h (docs/theory/contact.md §3); asked: below 1 %.
    EXPECT_LT(r0.penetration, 0.01 * kH);
}

TEST(Impact, RigidMassOnALongBarFollowsTheImpedanceSolution) {
    // A rigid cube (M = 1 kg, face = the bar's section) at v0 hits a bar at rest (PR = 0: the 3D
    // bar carries the 1D wave exactly). 1D: the bar's end is a dashpot Z = rho c0 A; with a rigid
    // contact F(t) = Z v0 exp(-Z t / M). The penalty interface adds a spring k_i in series:
    // M V' = -F, F = k_i u, u' = V - F / Z, so V'' + (k_i / Z) V' + (k_i / M) V = 0 with V(0) = v0,
    // V'(0) = 0: V = (lambda1 e^{lambda1 t} - lambda2 e^{lambda2 t}) v0 / (lambda1 - lambda2),
    // lambda^2 + (k_i / Z) lambda + k_i / M = 0. k_i: 81 nodes of each face, two-way, each pair
    // k = 0.1 K h (cube elements: K A^2 / V = K h), K = E / 3 at PR = 0, all equal on both sides.
    // Valid until the reflection from the far end returns, 2 L / c0.
    const double L = 0.4, v0 = 5.0, gap = 1e-7, M = 1.0, c0 = std::sqrt(kE / kRho);
    Body striker = bar(-kWidth - gap, kWidth, 0.0);
    striker.material.kind = Material::Kind::Rigid;
    striker.material.rho = M / (kWidth * kWidth * kWidth);
    const Body b = bar(0.0, L, 0.0);
    Model m = twoBodyModel(striker, b, Contact::Kind::AutomaticSurfaceToSurface, 0.0, 1.0);
    partVelocity(m, 1, {v0, 0.0, 0.0});
    Solver s(m);
    const int nA = nodeCount(striker);
    const double Z = kRho * c0 * kWidth * kWidth;
    const double ki = 2 * 81 * 0.1 * (kE / 3.0) * kH;
    const double p = ki / Z, q = ki / M, root = std::sqrt(p * p - 4 * q);
    const double l1 = 0.5 * (-p + root), l2 = 0.5 * (-p - root);
    const auto closedForm = [&](double t) {
        return v0 * (l1 * std::exp(l2 * t) - l2 * std::exp(l1 * t)) / (l1 - l2);
    };
    const double t0 = gap / v0;
    double worst = 0.0, worstRigid = 0.0;
    while (s.time() < t0 + 0.95 * 2 * L / c0) {
        s.step();
        const double t = s.time() - t0;
        if (t < 0.0) continue;
        const double V = meanVelocityX(s, 0, nA);
        worst = std::max(worst, std::fabs(V - closedForm(t)) / v0);
        worstRigid = std::max(worstRigid, std::fabs(V - v0 * std::exp(-Z * t / M)) / v0);
    }
    const double V = meanVelocityX(s, 0, nA), t = s.time() - t0;
    std::printf("rigid striker at t = %.4g s: V = %.4g m/s, with the interface spring %.4g, rigid "
                "contact %.4g; largest error over the run %.3g (%.3g against the rigid contact "
                "formula) of v0; decay rates %.4g and %.4g 1/s, Z/M = %.4g 1/s\n",
                t, V, closedForm(t), v0 * std::exp(-Z * t / M), worst, worstRigid, -l1, -l2, Z / M);
    EXPECT_LT(worst, 0.02);
    // Momentum given to the bar by then, M (v0 - V), against the rigid-contact 1D theory
    // M v0 (1 - exp(-Z t / M)): the penalty spring delays the transfer but hardly changes it.
    const double transferred = M * (v0 - V), theory = M * v0 * (1.0 - std::exp(-Z * t / M));
    std::printf("momentum transferred %.4g kg m/s, 1D rigid-contact theory %.4g\n", transferred,
                theory);
    EXPECT_REL_NEAR(transferred, theory, 0.02);
}

// The rigid striker of RigidMassOnALongBar... with VDC: each node pair gets a dashpot
// c = VDC/100 * 2 min(m1, m2) omega, omega = sqrt(k (m1 + m2) / (m1 m2)) (the LS-DYNA definition)
// from the bar node's lumped mass m2 and, for the rigid striker's node, its body's mass shared by
// the body's contact nodes, m1 = M / N (docs/theory/contact.md §3), in parallel with its spring. The interface is then k_i
// parallel c_i (sums over the 81 face-node pairs, two-way), in series with the bar's end Z:
//   M V' = -F,  F = k_i u + c_i (V - F / Z)  (no pull: F >= 0),  u' = V - F / Z,
// integrated by RK4 with a step 1/400 of the FE one, with the dashpot's dissipation.
struct StrikerWithVdc {
    double worst = 0.0;        // largest |V_FE - V| over the run, of v0
    double apart = 0.0;        // largest |V - V_undamped|, of v0
    double feDamping = 0.0;    // contact damping energy of the FE run, J
    double dashpotWork = 0.0;  // the same of the spring-dashpot solution, J
    double ci = 0.0, Z = 0.0, ki = 0.0;
};

StrikerWithVdc strikerWithVdc(double vdc, double tssfac) {
    const double L = 0.4, v0 = 5.0, gap = 1e-7, M = 1.0, c0 = std::sqrt(kE / kRho);
    Body striker = bar(-kWidth - gap, kWidth, 0.0);
    striker.material.kind = Material::Kind::Rigid;
    striker.material.rho = M / (kWidth * kWidth * kWidth);
    const Body b = bar(0.0, L, 0.0);
    Model m = twoBodyModel(striker, b, Contact::Kind::AutomaticSurfaceToSurface, vdc, 1.0);
    partVelocity(m, 1, {v0, 0.0, 0.0});
    m.control.tssfac = tssfac;
    Solver s(m);
    const int nA = nodeCount(striker);
    // The face nodes: the striker's at x = -gap, the bar's at x = 0, matched by position.
    const auto x0 = s.initialPositions();
    const auto mass = s.nodeMasses();
    const double kPair = 0.1 * (kE / 3.0) * kH;
    StrikerWithVdc r;
    int pairs = 0;
    // The striker's contact nodes: its exterior (the part is the contact surface).
    int exterior = 0;
    for (int i = 0; i < nA; ++i) {
        const double* p = &x0[3 * std::size_t(i)];
        const auto onFace = [](double v, double lo, double hi) {
            return std::fabs(v - lo) < 1e-12 || std::fabs(v - hi) < 1e-12;
        };
        if (onFace(p[0], -kWidth - gap, -gap) || onFace(p[1], 0.0, kWidth) || onFace(p[2], 0.0, kWidth))
            ++exterior;
    }
    EXPECT_EQ(exterior, 9 * 9 * 9 - 7 * 7 * 7);
    for (int i = 0; i < nA; ++i) {
        if (std::fabs(x0[3 * std::size_t(i)] + gap) > 1e-12) continue;
        for (std::size_t j = std::size_t(nA); j < mass.size(); ++j)
            if (std::fabs(x0[3 * j]) < 1e-12 && std::fabs(x0[3 * j + 1] - x0[3 * std::size_t(i) + 1]) < 1e-9 &&
                std::fabs(x0[3 * j + 2] - x0[3 * std::size_t(i) + 2]) < 1e-9) {
                const double m1 = M / double(exterior), m2 = mass[j];
                r.ci += 2.0 * vdc / 100.0 * 2.0 * std::min(m1, m2) * std::sqrt(kPair * (m1 + m2) / (m1 * m2));
                ++pairs;
            }
    }
    EXPECT_EQ(pairs, 81);
    r.Z = kRho * c0 * kWidth * kWidth;
    r.ki = 2 * 81 * kPair;
    const double Z = r.Z, ki = r.ki;
    auto force = [&](double u, double V, double c) { return std::max(0.0, (ki * u + c * V) / (1.0 + c / Z)); };
    struct State {
        double u = 0.0, V = 0.0;
    };
    const double t0 = gap / v0, tEnd = 0.95 * 2 * L / c0, h = s.timeStep() / 400.0;
    auto solve = [&](double c, double& dissipated) {
        std::vector<double> out;
        State y{0.0, v0};
        auto rhs = [&](const State& z) {
            const double F = force(z.u, z.V, c);
            return State{z.V - F / Z, -F / M};
        };
        auto damperPower = [&](const State& z) {
            const double F = force(z.u, z.V, c);
            return (F - ki * z.u) * (z.V - F / Z);
        };
        dissipated = 0.0;
        for (double t = 0.0; t < tEnd + h; t += h) {
            out.push_back(y.V);
            const State k1 = rhs(y), y2{y.u + 0.5 * h * k1.u, y.V + 0.5 * h * k1.V};
            const State k2 = rhs(y2), y3{y.u + 0.5 * h * k2.u, y.V + 0.5 * h * k2.V};
            const State k3 = rhs(y3), y4{y.u + h * k3.u, y.V + h * k3.V};
            const State k4 = rhs(y4);
            dissipated += h / 6.0 * (damperPower(y) + 2 * damperPower(y2) + 2 * damperPower(y3) + damperPower(y4));
            y.u += h / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u);
            y.V += h / 6.0 * (k1.V + 2 * k2.V + 2 * k3.V + k4.V);
        }
        return out;
    };
    double none = 0.0;
    const std::vector<double> undamped = solve(0.0, none), damped = solve(r.ci, r.dashpotWork);
    auto at = [&](const std::vector<double>& y, double t) {
        const double k = t / h;
        const auto i = std::min(std::size_t(k), y.size() - 2);
        return y[i] + (k - double(i)) * (y[i + 1] - y[i]);
    };
    while (s.time() < t0 + tEnd) {
        s.step();
        const double t = s.time() - t0;
        if (t < 0.0) continue;
        const double V = meanVelocityX(s, 0, nA);
        r.worst = std::max(r.worst, std::fabs(V - at(damped, t)) / v0);
        r.apart = std::max(r.apart, std::fabs(at(damped, t) - at(undamped, t)) / v0);
    }
    r.feDamping = s.energies().damping;
    return r;
}

TEST(Impact, RigidMassOnALongBarWithVdcFollowsTheSpringDashpotSolution) {
    // VDC 60 (the paper's end stops). VDC must act at its nominal value: V follows the
    // spring-dashpot solution much closer than the undamped one, and the energy the dampers
    // dissipate converges to the dashpot's as the step shrinks (at TSSFAC 0.9 a pair's c dt / m*
    // is about 0.3, where one step's discrete damper dissipates less than the continuous one).
    const StrikerWithVdc r = strikerWithVdc(60.0, 0.9), fine = strikerWithVdc(60.0, 0.3);
    for (const auto* x : {&r, &fine})
        std::printf("VDC 60, TSSFAC %.1f: c_i = %.4g N s/m (c_i / Z = %.3f); V against the "
                    "spring-dashpot solution: largest error %.3g of v0 (the undamped solution is "
                    "up to %.3g away); damper energy FE %.4g J, dashpot %.4g J (ratio %.3f)\n",
                    x == &r ? 0.9 : 0.3, x->ci, x->ci / x->Z, x->worst, x->apart, x->feDamping,
                    x->dashpotWork, x->feDamping / x->dashpotWork);
    EXPECT_GT(r.apart, 0.008);
    EXPECT_LT(r.worst, 0.4 * r.apart);
    EXPECT_LT(fine.worst, 0.2 * fine.apart);
    EXPECT_REL_NEAR(fine.feDamping, fine.dashpotWork, 0.05);
    EXPECT_LT(std::fabs(fine.feDamping - fine.dashpotWork), 0.5 * std::fabs(r.feDamping - r.dashpotWork));
}

TEST(Impact, TiedNonMatchingBlocksCarryAWaveAsOneBar) {
    // Two bars tied end to end across a non-matching interface (8 x 8 against 7 x 7 elements in
    // the section), PR = 0. A pressure p ramped over 10 us on the free end of the first sends a
    // 1D wave: behind it sigma_xx = -p, uniform (patch-test-like), in both parts; as in one bar
    // it is at half level at x at x / c0 + 5 us. The penalty tie is a spring in series, which
    // delays the front by about Z / (2 k) per unit area, a few us (docs/theory/contact.md §5).
    const double La = 0.1, Lb = 0.3, p = 50e6, c0 = std::sqrt(kE / kRho);
    Body a = bar(0.0, La, 0.0), b = bar(La, Lb, 0.0);
    b.spec.divisions = {105, 7, 7};
    Model m = twoBodyModel(a, b, Contact::Kind::TiedSurfaceToSurface, 0.0, 1.0);
    {
        BlockMeshSpec spec = a.spec;
        spec.part = 1;
        spec.firstNodeId = spec.firstElementId = 1;
        SegmentSet set;
        set.id = 1;
        set.segments = BlockMesh(spec).faceSegments(BlockFace::XMin);
        m.segmentSets.push_back(set);
        Curve c;
        c.id = 1;
        c.abscissa = {0.0, 10e-6, 1.0};
        c.ordinate = {0.0, p, p};
        m.curves.push_back(c);
        m.segmentLoads.push_back({1, 1, 1.0, 0.0});
    }
    Solver s(m);
    ASSERT_EQ(m.contacts.size(), 1u);
    LayerStress tiedSide(s, La + 0.01, La + 0.05); // part b, behind the interface
    const double xProbe = 0.2;
    LayerStress probe(s, xProbe - 0.5 * Lb / 105, xProbe + 0.5 * Lb / 105);
    std::vector<double> t, y;
    // Until 60 us: the tie's small reflection, sent back to the loaded end and reflected there,
    // reaches the measured layer at about (0.1 + 0.1 + 0.01) / c0 + 24 us = 65 us.
    while (s.time() < 60e-6) {
        s.step();
        t.push_back(s.time());
        y.push_back(-probe.mean(s));
    }
    const Pulse arrival = halfLevelCrossings(t, y, 0.5 * p);
    const double behind = -tiedSide.mean(s);
    double worst = 0.0;
    for (std::size_t e : tiedSide.elements())
        worst = std::max(worst, std::fabs(-tiedSide.all()[6 * e] - p) / p);
    // Tie lag tau = Z / (2 k) per unit area (first-order lag of a spring between two equal
    // impedances), k = 0.25 m* / dt^2 per tied node of tributary area h^2, interior nodes:
    // m_node = rho h^3 / 2 (part a, h = 2.5 mm), m_seg = rho hb^3 / 2 (part b, hb = 20/7 mm).
    const double mA = 0.5 * kRho * kH * kH * kH, hb = kWidth / 7;
    const double mB = 0.5 * kRho * hb * hb * hb, mStar = mA * mB / (mA + mB);
    const double kArea = 0.25 * mStar / (s.timeStep() * s.timeStep()) / (kH * kH);
    const double tau = kRho * c0 / (2 * kArea);
    const double oneBar = xProbe / c0 + 5e-6;
    std::printf("tied: sigma behind the interface %.4g Pa (p = %.4g), worst element %.3g; half "
                "level at x = %.2g m at %.4g s (one bar %.4g s, tie lag %.3g s)\n",
                behind, p, worst, xProbe, arrival.up, oneBar, tau);
    EXPECT_REL_NEAR(behind, p, 0.02);
    EXPECT_LT(worst, 0.05);
    EXPECT_REL_NEAR(arrival.up, oneBar + tau, 0.03);
}

TEST(Impact, ThreadCountDoesNotChangeAnImpact) {
    // The short-bar impact with VDC 20 on 1 and 2 threads: contact forces are summed in a fixed
    // order and the solver's partitioned assembly differs from one thread only in how the sums at
    // shared nodes associate. Contact is not smooth in that round-off: a node whose penetration is
    // zero to 1e-21 m (the symmetric faces make that happen) engages one cycle earlier or later,
    // and from then on the runs differ by a few 1e-5 of the displacement, as a different element
    // order on one thread would. A lost or doubled force at a shared node would differ by O(1).
    const double L = 0.05, v0 = 10.0, gap = 1e-6;
    const Body a = bar(-L - gap, L, 0.3), b = bar(0.0, L, 0.3);
    Model m = twoBodyModel(a, b, Contact::Kind::AutomaticSurfaceToSurface, 20.0, 1.0);
    partVelocity(m, 1, {v0, 0.0, 0.0});
    SolverOptions one, two;
    one.threads = 1;
    two.threads = 2;
    Solver s1(m, one), s2(m, two);
    for (int i = 0; i < 40; ++i) {
        s1.step();
        s2.step();
    }
    const auto x0 = s1.initialPositions(), x1 = s1.positions(), x2 = s2.positions();
    double diff = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < x1.size(); ++i) {
        diff = std::max(diff, std::abs(x1[i] - x2[i]));
        scale = std::max(scale, std::abs(x1[i] - x0[i]));
    }
    std::printf("2 threads against 1: displacement %.2e (relative), contact energy %.6e / %.6e J\n",
                diff / scale, s1.energies().contact, s2.energies().contact);
    EXPECT_LT(diff, 1e-4 * scale);
    EXPECT_NEAR(s1.energies().contact, s2.energies().contact, 1e-5 * s1.energies().contact);
    EXPECT_GT(s1.energies().contact, 0.0);
}
