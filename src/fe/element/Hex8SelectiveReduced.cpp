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

    // Deviatoric part at the eight Gauss points.
    constexpr double gp = 0.57735026918962576; // 1 / sqrt(3)
    constexpr int row[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
    double F[8][3][kLanes]; // F[0], the translation mode, carries no force: not used
    // One lane loop over the eight points, all of it in locals: the Jacobian J and the velocity
    // gradient G (natural coordinates) from the Walsh coefficients, adj(J) = det J J^{-1},
    // L = G adj(J) / det J, the mid-step gradient Lm = L Ainv, the rotated and updated deviatoric
    // stress, and its contribution P = s adj(J)^T to the Walsh force sums F (kept in registers).
    KOPPLA_FE_LANES {
        double f10 = 0.0, f11 = 0.0, f12 = 0.0, f20 = 0.0, f21 = 0.0, f22 = 0.0, f30 = 0.0;
        double f31 = 0.0, f32 = 0.0, f40 = 0.0, f41 = 0.0, f42 = 0.0, f50 = 0.0, f51 = 0.0;
        double f52 = 0.0, f60 = 0.0, f61 = 0.0, f62 = 0.0, f70 = 0.0, f71 = 0.0, f72 = 0.0;
        double wsum = 0.0;
        for (int p = 0; p < 8; ++p) {
            const double xi = gp * kNodeXi[p][0], eta = gp * kNodeXi[p][1], zeta = gp * kNodeXi[p][2];
            const double ez = eta * zeta, xz = xi * zeta, xe = xi * eta;
            double (*sp)[kLanes] =
                reinterpret_cast<double (*)[kLanes]>(stress + std::size_t(6 * p) * kLanes);
            const double J00 = a[1][0][l] + a[4][0][l] * eta + a[6][0][l] * zeta + a[7][0][l] * ez;
            const double J01 = a[2][0][l] + a[4][0][l] * xi + a[5][0][l] * zeta + a[7][0][l] * xz;
            const double J02 = a[3][0][l] + a[5][0][l] * eta + a[6][0][l] * xi + a[7][0][l] * xe;
            const double J10 = a[1][1][l] + a[4][1][l] * eta + a[6][1][l] * zeta + a[7][1][l] * ez;
            const double J11 = a[2][1][l] + a[4][1][l] * xi + a[5][1][l] * zeta + a[7][1][l] * xz;
            const double J12 = a[3][1][l] + a[5][1][l] * eta + a[6][1][l] * xi + a[7][1][l] * xe;
            const double J20 = a[1][2][l] + a[4][2][l] * eta + a[6][2][l] * zeta + a[7][2][l] * ez;
            const double J21 = a[2][2][l] + a[4][2][l] * xi + a[5][2][l] * zeta + a[7][2][l] * xz;
            const double J22 = a[3][2][l] + a[5][2][l] * eta + a[6][2][l] * xi + a[7][2][l] * xe;
            const double G00 = w[1][0][l] + w[4][0][l] * eta + w[6][0][l] * zeta + w[7][0][l] * ez;
            const double G01 = w[2][0][l] + w[4][0][l] * xi + w[5][0][l] * zeta + w[7][0][l] * xz;
            const double G02 = w[3][0][l] + w[5][0][l] * eta + w[6][0][l] * xi + w[7][0][l] * xe;
            const double G10 = w[1][1][l] + w[4][1][l] * eta + w[6][1][l] * zeta + w[7][1][l] * ez;
            const double G11 = w[2][1][l] + w[4][1][l] * xi + w[5][1][l] * zeta + w[7][1][l] * xz;
            const double G12 = w[3][1][l] + w[5][1][l] * eta + w[6][1][l] * xi + w[7][1][l] * xe;
            const double G20 = w[1][2][l] + w[4][2][l] * eta + w[6][2][l] * zeta + w[7][2][l] * ez;
            const double G21 = w[2][2][l] + w[4][2][l] * xi + w[5][2][l] * zeta + w[7][2][l] * xz;
            const double G22 = w[3][2][l] + w[5][2][l] * eta + w[6][2][l] * xi + w[7][2][l] * xe;
            const double A00 = J11 * J22 - J12 * J21;
            const double A01 = J02 * J21 - J01 * J22;
            const double A02 = J01 * J12 - J02 * J11;
            const double A10 = J12 * J20 - J10 * J22;
            const double A11 = J00 * J22 - J02 * J20;
            const double A12 = J02 * J10 - J00 * J12;
            const double A20 = J10 * J21 - J11 * J20;
            const double A21 = J01 * J20 - J00 * J21;
            const double A22 = J00 * J11 - J01 * J10;
            const double detJ = J00 * A00 + J01 * A10 + J02 * A20;
            const double rdet = 1.0 / detJ;
            const double L00 = rdet * (G00 * A00 + G01 * A10 + G02 * A20);
            const double L01 = rdet * (G00 * A01 + G01 * A11 + G02 * A21);
            const double L02 = rdet * (G00 * A02 + G01 * A12 + G02 * A22);
            const double L10 = rdet * (G10 * A00 + G11 * A10 + G12 * A20);
            const double L11 = rdet * (G10 * A01 + G11 * A11 + G12 * A21);
            const double L12 = rdet * (G10 * A02 + G11 * A12 + G12 * A22);
            const double L20 = rdet * (G20 * A00 + G21 * A10 + G22 * A20);
            const double L21 = rdet * (G20 * A01 + G21 * A11 + G22 * A21);
            const double L22 = rdet * (G20 * A02 + G21 * A12 + G22 * A22);
            const double M00 = L00 * Ainv[0][0][l] + L01 * Ainv[1][0][l] + L02 * Ainv[2][0][l];
            const double M01 = L00 * Ainv[0][1][l] + L01 * Ainv[1][1][l] + L02 * Ainv[2][1][l];
            const double M02 = L00 * Ainv[0][2][l] + L01 * Ainv[1][2][l] + L02 * Ainv[2][2][l];
            const double M10 = L10 * Ainv[0][0][l] + L11 * Ainv[1][0][l] + L12 * Ainv[2][0][l];
            const double M11 = L10 * Ainv[0][1][l] + L11 * Ainv[1][1][l] + L12 * Ainv[2][1][l];
            const double M12 = L10 * Ainv[0][2][l] + L11 * Ainv[1][2][l] + L12 * Ainv[2][2][l];
            const double M20 = L20 * Ainv[0][0][l] + L21 * Ainv[1][0][l] + L22 * Ainv[2][0][l];
            const double M21 = L20 * Ainv[0][1][l] + L21 * Ainv[1][1][l] + L22 * Ainv[2][1][l];
            const double M22 = L20 * Ainv[0][2][l] + L21 * Ainv[1][2][l] + L22 * Ainv[2][2][l];
            // sigma <- R sigma R^T (Hughes-Winget, the element's mean rotation)
            const double s00 = sp[0][l], s11 = sp[1][l], s22 = sp[2][l];
            const double s01 = sp[3][l], s12 = sp[4][l], s02 = sp[5][l];
            const double r00 = Rb[0][0][l], r01 = Rb[0][1][l], r02 = Rb[0][2][l];
            const double r10 = Rb[1][0][l], r11 = Rb[1][1][l], r12 = Rb[1][2][l];
            const double r20 = Rb[2][0][l], r21 = Rb[2][1][l], r22 = Rb[2][2][l];
            const double t00 = r00 * s00 + r01 * s01 + r02 * s02;
            const double t01 = r00 * s01 + r01 * s11 + r02 * s12;
            const double t02 = r00 * s02 + r01 * s12 + r02 * s22;
            const double t10 = r10 * s00 + r11 * s01 + r12 * s02;
            const double t11 = r10 * s01 + r11 * s11 + r12 * s12;
            const double t12 = r10 * s02 + r11 * s12 + r12 * s22;
            const double t20 = r20 * s00 + r21 * s01 + r22 * s02;
            const double t21 = r20 * s01 + r21 * s11 + r22 * s12;
            const double t22 = r20 * s02 + r21 * s12 + r22 * s22;
            const double o0 = t00 * r00 + t01 * r01 + t02 * r02;
            const double o1 = t10 * r10 + t11 * r11 + t12 * r12;
            const double o2 = t20 * r20 + t21 * r21 + t22 * r22;
            const double o3 = t00 * r10 + t01 * r11 + t02 * r12;
            const double o4 = t10 * r20 + t11 * r21 + t12 * r22;
            const double o5 = t20 * r00 + t21 * r01 + t22 * r02;
            const double tr3 = (M00 + M11 + M22) / 3.0;
            const double d0 = M00 - tr3, d1 = M11 - tr3, d2 = M22 - tr3;
            const double d3 = 0.5 * (M01 + M10), d4 = 0.5 * (M12 + M21), d5 = 0.5 * (M20 + M02);
            const double k = dt * twoMu;
            const double n0 = o0 + k * d0, n1 = o1 + k * d1, n2 = o2 + k * d2, n3 = o3 + k * d3,
                         n4 = o4 + k * d4, n5 = o5 + k * d5;
            sp[0][l] = n0;
            sp[1][l] = n1;
            sp[2][l] = n2;
            sp[3][l] = n3;
            sp[4][l] = n4;
            sp[5][l] = n5;
            wsum += 0.5 * dt *
                      ((o0 + n0) * d0 + (o1 + n1) * d1 + (o2 + n2) * d2 +
                       2.0 * ((o3 + n3) * d3 + (o4 + n4) * d4 + (o5 + n5) * d5)) *
                      detJ * detB[l];
            // P = s adj(J)^T: P_ik = sum_j s_ij adj_kj; then the Walsh sums.
            const double P00 = n0 * A00 + n3 * A01 + n5 * A02;
            const double P01 = n0 * A10 + n3 * A11 + n5 * A12;
            const double P02 = n0 * A20 + n3 * A21 + n5 * A22;
            f10 += P00;
            f20 += P01;
            f30 += P02;
            f40 += eta * P00 + xi * P01;
            f50 += zeta * P01 + eta * P02;
            f60 += zeta * P00 + xi * P02;
            f70 += ez * P00 + xz * P01 + xe * P02;
            const double P10 = n3 * A00 + n1 * A01 + n4 * A02;
            const double P11 = n3 * A10 + n1 * A11 + n4 * A12;
            const double P12 = n3 * A20 + n1 * A21 + n4 * A22;
            f11 += P10;
            f21 += P11;
            f31 += P12;
            f41 += eta * P10 + xi * P11;
            f51 += zeta * P11 + eta * P12;
            f61 += zeta * P10 + xi * P12;
            f71 += ez * P10 + xz * P11 + xe * P12;
            const double P20 = n5 * A00 + n4 * A01 + n2 * A02;
            const double P21 = n5 * A10 + n4 * A11 + n2 * A12;
            const double P22 = n5 * A20 + n4 * A21 + n2 * A22;
            f12 += P20;
            f22 += P21;
            f32 += P22;
            f42 += eta * P20 + xi * P21;
            f52 += zeta * P21 + eta * P22;
            f62 += zeta * P20 + xi * P22;
            f72 += ez * P20 + xz * P21 + xe * P22;
        }
        F[1][0][l] = f10;
        F[1][1][l] = f11;
        F[1][2][l] = f12;
        F[2][0][l] = f20;
        F[2][1][l] = f21;
        F[2][2][l] = f22;
        F[3][0][l] = f30;
        F[3][1][l] = f31;
        F[3][2][l] = f32;
        F[4][0][l] = f40;
        F[4][1][l] = f41;
        F[4][2][l] = f42;
        F[5][0][l] = f50;
        F[5][1][l] = f51;
        F[5][2][l] = f52;
        F[6][0][l] = f60;
        F[6][1][l] = f61;
        F[6][2][l] = f62;
        F[7][0][l] = f70;
        F[7][1][l] = f71;
        F[7][2][l] = f72;
        work[l] = wsum;
    }
    eInternal += laneSum(weight, work);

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
