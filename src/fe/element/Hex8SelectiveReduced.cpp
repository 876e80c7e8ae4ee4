// ELFORM 2: the selectively reduced hexahedron (docs/theory/fe.md, "Hex8, ELFORM 2"): the
// deviatoric stress at the 2 x 2 x 2 Gauss points, the mean stress at one point from the uniform
// (mean-dilatation) gradient of Flanagan & Belytschko, so the element neither hourglasses nor
// locks volumetrically. Everything in the Walsh basis of HexGeometry.hpp: at a point xi,
//   dx/dxi = a1 + a4 eta + a6 zeta + a7 eta zeta,  dx/deta = a2 + a4 xi + a5 zeta + a7 xi zeta,
//   dx/dzeta = a3 + a5 eta + a6 xi + a7 xi eta       (and the same with the velocities' w_k),
// L_p = (dv/dxi) J^{-1}, and with P_p = det J_p s_p J_p^{-T} the nodal forces are
//   f_I = -(1/8) sum_k H_kI F_k,  F_1..3 = sum_p P_p e_1..3,  F_4 = sum_p (eta P e1 + xi P e2), ...
// plus the mean-stress part -(1/8) sum_k H_kI sigma_m g_k.

#include "fe/element/BlockResult.hpp"
#include "fe/element/ElementDamping.hpp"
#include "fe/element/ElementGroup.hpp"
#include "fe/element/Gather.hpp"
#include "fe/element/HexGeometry.hpp"
#include "fe/element/StressUpdate.hpp"

#include <cmath>

namespace koppla::fe {

namespace {

using namespace hex;

void computeBlock(ElementGroup& g, int b, const KernelState& s, const DampingCoefficients& dc) {
    const double dt = s.dt; // a local: the stores to double arrays below could alias s.dt
    const std::int32_t* conn = &g.nodes[std::size_t(b) * 8 * kLanes];
    Lanes weight;
    laneWeights(g, b, weight);
    ModeLanes X, Vel, a, w, gr;
    for (int i = 0; i < 8; ++i) {
        gatherTriples(s.x, conn + i * kLanes, X[i]);
        gatherTriples(s.v, conn + i * kLanes, Vel[i]);
    }
    walshCoefficients(X, a);
    walshCoefficients(Vel, w);
    Lanes V, area2;
    volumeGradients(a, gr, V);
    maxFaceAreaSquared(a, area2);
    const ElasticConstants& m = g.material;
    const double twoMu = 2.0 * m.mu, h = 0.5 * dt;
    Lanes invV, lOverC, dtElement;
    KOPPLA_FE_LANES {
        invV[l] = 1.0 / V[l];
        const double len = V[l] / std::sqrt(area2[l]);
        lOverC[l] = len / m.waveSpeed;
        dtElement[l] = len / g.stepWaveSpeed;
    }
    double* stress = &g.stress[std::size_t(b) * 49 * kLanes];

    // Mean (uniform-gradient) velocity gradient: the volumetric part and the damping.
    MatrixLanes Lb, Lbm, Rb;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) KOPPLA_FE_LANES {
                double sum = 0.0;
                for (int k = 1; k <= 6; ++k) sum += w[k][i][l] * gr[k][j][l];
                Lb[i][j][l] = sum * invV[l];
            }
    Lanes detB, work;
    midpointGradient(Lb, h, Lbm, detB);
    // The mid-step map (I - dt/2 L)^{-1} and the rotation of the step are taken from the mean
    // gradient for all eight points: exact for every affine motion (patch test, rigid rotation),
    // and one 3 x 3 inverse and one rotation per element instead of eight.
    MatrixLanes Ainv;
    KOPPLA_FE_LANES {
        const double a00 = 1.0 - h * Lb[0][0][l], a01 = -h * Lb[0][1][l], a02 = -h * Lb[0][2][l];
        const double a10 = -h * Lb[1][0][l], a11 = 1.0 - h * Lb[1][1][l], a12 = -h * Lb[1][2][l];
        const double a20 = -h * Lb[2][0][l], a21 = -h * Lb[2][1][l], a22 = 1.0 - h * Lb[2][2][l];
        const double r = 1.0 / detB[l];
        Ainv[0][0][l] = r * (a11 * a22 - a12 * a21);
        Ainv[0][1][l] = r * (a02 * a21 - a01 * a22);
        Ainv[0][2][l] = r * (a01 * a12 - a02 * a11);
        Ainv[1][0][l] = r * (a12 * a20 - a10 * a22);
        Ainv[1][1][l] = r * (a00 * a22 - a02 * a20);
        Ainv[1][2][l] = r * (a02 * a10 - a00 * a12);
        Ainv[2][0][l] = r * (a10 * a21 - a11 * a20);
        Ainv[2][1][l] = r * (a01 * a20 - a00 * a21);
        Ainv[2][2][l] = r * (a00 * a11 - a01 * a10);
    }
    stepRotation(Lbm, dt, Rb);
    double eInternal = 0.0, eDamping = 0.0;
    StressLanes total = {}; // the element-constant stress: mean stress and damping
    KOPPLA_FE_LANES {
        const double trD = Lbm[0][0][l] + Lbm[1][1][l] + Lbm[2][2][l];
        const double old = stress[48 * kLanes + l];
        const double nw = old + dt * m.bulk * trD;
        stress[48 * kLanes + l] = nw;
        work[l] = 0.5 * dt * (old + nw) * trD * V[l] * detB[l]; // (sigma_m I) : D = sigma_m tr D
        for (int c = 0; c < 3; ++c) total[c][l] = nw;
    }
    eInternal += laneSum(weight, work);
    if (g.stiffnessDamping > 0.0 || dc.branches > 0) {
        StressLanes d;
        rateOfDeformation(Lbm, d);
        addDampingStress(g, b, dc, d, Rb, dt, lOverC, total, work);
        eDamping += laneSum(weight, work, V, detB);
        const double z = g.stiffnessDamping, factor = std::sqrt(1.0 + z * z) - z;
        KOPPLA_FE_LANES dtElement[l] *= factor;
    }

    // Deviatoric part at the eight Gauss points. Every lane loop below is free of local arrays,
    // so that it vectorises.
    constexpr double gp = 0.57735026918962576; // 1 / sqrt(3)
    constexpr int row[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
    double F[8][3][kLanes] = {};
    for (int p = 0; p < 8; ++p) {
        const double xi = gp * kNodeXi[p][0], eta = gp * kNodeXi[p][1], zeta = gp * kNodeXi[p][2];
        MatrixLanes J, G, A, L, Lm; // A: the adjugate det J J^{-1}
        Lanes detJ, rdet;
        for (int c = 0; c < 3; ++c) KOPPLA_FE_LANES {
                J[c][0][l] = a[1][c][l] + a[4][c][l] * eta + a[6][c][l] * zeta + a[7][c][l] * eta * zeta;
                J[c][1][l] = a[2][c][l] + a[4][c][l] * xi + a[5][c][l] * zeta + a[7][c][l] * xi * zeta;
                J[c][2][l] = a[3][c][l] + a[5][c][l] * eta + a[6][c][l] * xi + a[7][c][l] * xi * eta;
                G[c][0][l] = w[1][c][l] + w[4][c][l] * eta + w[6][c][l] * zeta + w[7][c][l] * eta * zeta;
                G[c][1][l] = w[2][c][l] + w[4][c][l] * xi + w[5][c][l] * zeta + w[7][c][l] * xi * zeta;
                G[c][2][l] = w[3][c][l] + w[5][c][l] * eta + w[6][c][l] * xi + w[7][c][l] * xi * eta;
            }
        KOPPLA_FE_LANES {
            const double j00 = J[0][0][l], j01 = J[0][1][l], j02 = J[0][2][l];
            const double j10 = J[1][0][l], j11 = J[1][1][l], j12 = J[1][2][l];
            const double j20 = J[2][0][l], j21 = J[2][1][l], j22 = J[2][2][l];
            A[0][0][l] = j11 * j22 - j12 * j21;
            A[0][1][l] = j02 * j21 - j01 * j22;
            A[0][2][l] = j01 * j12 - j02 * j11;
            A[1][0][l] = j12 * j20 - j10 * j22;
            A[1][1][l] = j00 * j22 - j02 * j20;
            A[1][2][l] = j02 * j10 - j00 * j12;
            A[2][0][l] = j10 * j21 - j11 * j20;
            A[2][1][l] = j01 * j20 - j00 * j21;
            A[2][2][l] = j00 * j11 - j01 * j10;
            const double det = j00 * A[0][0][l] + j01 * A[1][0][l] + j02 * A[2][0][l];
            detJ[l] = det;
            rdet[l] = 1.0 / det;
        }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                KOPPLA_FE_LANES L[i][j][l] = rdet[l] * (G[i][0][l] * A[0][j][l] + G[i][1][l] * A[1][j][l] + G[i][2][l] * A[2][j][l]);
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                KOPPLA_FE_LANES Lm[i][j][l] = L[i][0][l] * Ainv[0][j][l] + L[i][1][l] * Ainv[1][j][l] + L[i][2][l] * Ainv[2][j][l];
        double (*sp)[kLanes] = reinterpret_cast<double (*)[kLanes]>(stress + std::size_t(6 * p) * kLanes);
        rotateStress(Rb, sp);
        KOPPLA_FE_LANES {
            const double tr3 = (Lm[0][0][l] + Lm[1][1][l] + Lm[2][2][l]) / 3.0;
            const double d0 = Lm[0][0][l] - tr3, d1 = Lm[1][1][l] - tr3, d2 = Lm[2][2][l] - tr3;
            const double d3 = 0.5 * (Lm[0][1][l] + Lm[1][0][l]), d4 = 0.5 * (Lm[1][2][l] + Lm[2][1][l]),
                         d5 = 0.5 * (Lm[2][0][l] + Lm[0][2][l]);
            const double k = dt * twoMu;
            const double o0 = sp[0][l], o1 = sp[1][l], o2 = sp[2][l], o3 = sp[3][l], o4 = sp[4][l], o5 = sp[5][l];
            const double n0 = o0 + k * d0, n1 = o1 + k * d1, n2 = o2 + k * d2, n3 = o3 + k * d3, n4 = o4 + k * d4,
                         n5 = o5 + k * d5;
            sp[0][l] = n0;
            sp[1][l] = n1;
            sp[2][l] = n2;
            sp[3][l] = n3;
            sp[4][l] = n4;
            sp[5][l] = n5;
            work[l] = 0.5 * dt *
                      ((o0 + n0) * d0 + (o1 + n1) * d1 + (o2 + n2) * d2 +
                       2.0 * ((o3 + n3) * d3 + (o4 + n4) * d4 + (o5 + n5) * d5)) *
                      detJ[l] * detB[l];
        }
        eInternal += laneSum(weight, work);
        // P = det J s J^{-T} = s adj(J)^T: P_ik = sum_j s_ij adj_kj; then the Walsh sums.
        for (int i = 0; i < 3; ++i) {
            const double* s0 = sp[row[i][0]];
            const double* s1 = sp[row[i][1]];
            const double* s2 = sp[row[i][2]];
            KOPPLA_FE_LANES {
                const double P0 = s0[l] * A[0][0][l] + s1[l] * A[0][1][l] + s2[l] * A[0][2][l];
                const double P1 = s0[l] * A[1][0][l] + s1[l] * A[1][1][l] + s2[l] * A[1][2][l];
                const double P2 = s0[l] * A[2][0][l] + s1[l] * A[2][1][l] + s2[l] * A[2][2][l];
                F[1][i][l] += P0;
                F[2][i][l] += P1;
                F[3][i][l] += P2;
                F[4][i][l] += eta * P0 + xi * P1;
                F[5][i][l] += zeta * P1 + eta * P2;
                F[6][i][l] += zeta * P0 + xi * P2;
                F[7][i][l] += eta * zeta * P0 + xi * zeta * P1 + xi * eta * P2;
            }
        }
    }

    double fNode[8][3][kLanes];
    for (int i = 0; i < 3; ++i) {
        NodeLanes Fi, out;
        KOPPLA_FE_LANES {
            Fi[0][l] = 0.0;
            for (int k = 1; k < 8; ++k) {
                double tg = 0.0;
                if (k <= 6)
                    tg = total[row[i][0]][l] * gr[k][0][l] + total[row[i][1]][l] * gr[k][1][l] +
                         total[row[i][2]][l] * gr[k][2][l];
                Fi[k][l] = -0.125 * (F[k][i][l] + tg);
            }
        }
        walshInverse(Fi, out);
        for (int n = 0; n < 8; ++n) KOPPLA_FE_LANES fNode[n][i][l] = out[n][l];
    }
    finishBlock(g, b, s, conn, fNode, weight, V, dtElement, eInternal, 0.0, eDamping);
}

} // namespace

void computeHex8SelectiveReduced(ElementGroup& g, int begin, int end, const KernelState& s) {
    const DampingCoefficients dc = dampingCoefficients(g, s.dt);
    for (int b = begin; b < end; ++b) computeBlock(g, b, s, dc);
}

} // namespace koppla::fe
