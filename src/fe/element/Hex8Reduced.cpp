// ELFORM 1: the one-point hexahedron with Flanagan-Belytschko's uniform gradient and hourglass
// control (Flanagan & Belytschko 1981; docs/theory/fe.md, "Hex8, ELFORM 1"), computed in the
// Walsh basis of element/HexGeometry.hpp:
//   L = (1/V) sum_k w_k (x) g_k                      (w_k: Walsh coefficients of the velocities)
//   hourglass rates  q_k = 8 (w_k - L a_k), k = 4..7 (FB: zero for every linear velocity field)
//                    q_k = 8 w_k                     (IHQ 1: on the base vectors Gamma)
//   nodal forces     f_I = -sum_k H_kI F_k,  F_k = (1/8) (sigma - 8 M / V) g_k + Q_k,
// with Q_k the hourglass resistances and M = sum_k Q_k (x) a_k (the part of FB's shape vectors
// gamma_k = Gamma_k - 8 (a_k . b_I) that is not Gamma).

#include "fe/element/ElementGroup.hpp"
#include "fe/element/Gather.hpp"
#include "fe/element/HexGeometry.hpp"
#include "fe/element/StressUpdate.hpp"
#include "fe/element/ElementDamping.hpp"
#include "fe/element/BlockResult.hpp"

#include <cmath>

namespace koppla::fe {

namespace {

using namespace hex;

template <HourglassKind Hg>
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
    const double lambda = m.lambda, twoMu = 2.0 * m.mu;
    Lanes invV, len, dtElement;
    const double invStepSpeed = 1.0 / g.stepWaveSpeed;
    KOPPLA_FE_LANES {
        invV[l] = 1.0 / V[l];
        // L = V / A_max (Hallquist; OpenRadioss sdlen3.F): the element's stable step is L / c.
        len[l] = V[l] / std::sqrt(area2[l]);
        dtElement[l] = len[l] * invStepSpeed;
    }

    MatrixLanes L, Lm, R;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) KOPPLA_FE_LANES {
                double sum = 0.0;
                for (int k = 1; k <= 6; ++k) sum += w[k][i][l] * gr[k][j][l];
                L[i][j][l] = sum * invV[l];
            }
    Lanes detA, work;
    midpointGradient(L, 0.5 * dt, Lm, detA);
    stepRotation(Lm, dt, R);
    StressLanes d;
    rateOfDeformation(Lm, d);

    double (*sigma)[kLanes] = reinterpret_cast<double (*)[kLanes]>(&g.stress[std::size_t(b) * 6 * kLanes]);
    updateHooke(R, d, dt, lambda, twoMu, 1.0, dt, sigma, work);

    // Energies over the step: power per unit volume times the midpoint volume V^n det(I - dt/2 L).
    double energyInternal = 0.0, energyHourglass = 0.0, energyDamping = 0.0;
    energyInternal += laneSum(weight, work, V, detA);

    StressLanes total;
    for (int cpt = 0; cpt < 6; ++cpt) KOPPLA_FE_LANES total[cpt][l] = sigma[cpt][l];
    if (g.stiffnessDamping > 0.0 || dc.branches > 0) {
        Lanes lOverC;
        const double invSpeed = 1.0 / m.waveSpeed;
        KOPPLA_FE_LANES lOverC[l] = len[l] * invSpeed;
        addDampingStress(g, b, dc, d, R, dt, lOverC, total, work);
        energyDamping += laneSum(weight, work, V, detA);
        // Stiffness-proportional damping lowers the stability limit to
        // (2 / omega_max) (sqrt(1 + zeta^2) - zeta) with zeta = COEF at omega_max.
        const double z = g.stiffnessDamping, factor = std::sqrt(1.0 + z * z) - z;
        KOPPLA_FE_LANES dtElement[l] *= factor;
    }

    // Hourglass resistance Q_k (k = 4..7) and its M = sum_k Q_k (x) a_k.
    double Q[8][3][kLanes]; // modes 4..7 only
    MatrixLanes M;
    if constexpr (Hg == HourglassKind::None || Hg == HourglassKind::StandardViscous)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) KOPPLA_FE_LANES M[i][j][l] = 0.0;
    if constexpr (Hg == HourglassKind::None)
        for (int k = 4; k < 8; ++k)
            for (int i = 0; i < 3; ++i) KOPPLA_FE_LANES Q[k][i][l] = 0.0;
    if constexpr (Hg != HourglassKind::None) {
        const double* coef = &g.hourglassCoef[std::size_t(b) * kLanes];
        double q[8][3][kLanes];
        Lanes hgWork = {};
        for (int k = 4; k < 8; ++k)
            for (int i = 0; i < 3; ++i) KOPPLA_FE_LANES {
                    double rate = w[k][i][l];
                    if constexpr (Hg != HourglassKind::StandardViscous)
                        rate -= L[i][0][l] * a[k][0][l] + L[i][1][l] * a[k][1][l] +
                                L[i][2][l] * a[k][2][l];
                    q[k][i][l] = 8.0 * rate;
                }
        if constexpr (Hg == HourglassKind::FbStiffness) {
            double* stored = &g.hourglassForce[std::size_t(b) * 12 * kLanes];
            for (int k = 4; k < 8; ++k) {
                double* qs = stored + (k - 4) * 3 * kLanes;
                KOPPLA_FE_LANES {
                    // Rotate the stored resistance with the element (R Q), then add k dt q.
                    const double o0 = qs[0 * kLanes + l], o1 = qs[1 * kLanes + l],
                                 o2 = qs[2 * kLanes + l];
                    const double r0 = R[0][0][l] * o0 + R[0][1][l] * o1 + R[0][2][l] * o2;
                    const double r1 = R[1][0][l] * o0 + R[1][1][l] * o1 + R[1][2][l] * o2;
                    const double r2 = R[2][0][l] * o0 + R[2][1][l] * o1 + R[2][2][l] * o2;
                    const double kdt = coef[l] * dt;
                    const double n0 = r0 + kdt * q[k][0][l], n1 = r1 + kdt * q[k][1][l],
                                 n2 = r2 + kdt * q[k][2][l];
                    qs[0 * kLanes + l] = n0;
                    qs[1 * kLanes + l] = n1;
                    qs[2 * kLanes + l] = n2;
                    Q[k][0][l] = n0;
                    Q[k][1][l] = n1;
                    Q[k][2][l] = n2;
                    // Stored energy: the trapezoidal work of Q along the hourglass rate.
                    hgWork[l] += 0.5 * dt *
                                 ((r0 + n0) * q[k][0][l] + (r1 + n1) * q[k][1][l] +
                                  (r2 + n2) * q[k][2][l]);
                }
            }
        } else {
            for (int k = 4; k < 8; ++k) {
                KOPPLA_FE_LANES {
                    for (int i = 0; i < 3; ++i) Q[k][i][l] = coef[l] * q[k][i][l];
                    hgWork[l] += dt * (Q[k][0][l] * q[k][0][l] + Q[k][1][l] * q[k][1][l] +
                                       Q[k][2][l] * q[k][2][l]);
                }
            }
        }
        energyHourglass = laneSum(weight, hgWork);
        if constexpr (Hg != HourglassKind::StandardViscous)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) KOPPLA_FE_LANES {
                        M[i][j][l] = Q[4][i][l] * a[4][j][l] + Q[5][i][l] * a[5][j][l] +
                                     Q[6][i][l] * a[6][j][l] + Q[7][i][l] * a[7][j][l];
                    }
    }

    // F_k = (1/8) P g_k + Q_k with P = sigma - 8 M / V (non-symmetric), then f_I = -H^T F.
    MatrixLanes P;
    constexpr int row[3][3] = {{0, 3, 5}, {3, 1, 4}, {5, 4, 2}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            KOPPLA_FE_LANES P[i][j][l] = 0.125 * (total[row[i][j]][l] - 8.0 * M[i][j][l] * invV[l]);
    double fNode[8][3][kLanes];
    for (int i = 0; i < 3; ++i) {
        NodeLanes F, out;
        KOPPLA_FE_LANES {
            F[0][l] = 0.0;
            for (int k = 1; k <= 6; ++k)
                F[k][l] = -(P[i][0][l] * gr[k][0][l] + P[i][1][l] * gr[k][1][l] +
                            P[i][2][l] * gr[k][2][l]);
            F[7][l] = 0.0;
            for (int k = 4; k < 8; ++k) F[k][l] -= Q[k][i][l];
        }
        walshInverse(F, out);
        for (int n = 0; n < 8; ++n) KOPPLA_FE_LANES fNode[n][i][l] = out[n][l];
    }
    finishBlock(g, b, s, conn, fNode, weight, V, dtElement, energyInternal, energyHourglass, energyDamping);
}

template <HourglassKind Hg>
void computeRange(ElementGroup& g, int begin, int end, const KernelState& s) {
    const DampingCoefficients dc = dampingCoefficients(g, s.dt);
    for (int b = begin; b < end; ++b) computeBlock<Hg>(g, b, s, dc);
}

} // namespace

void computeHex8Reduced(ElementGroup& group, int begin, int end, const KernelState& state) {
    switch (group.hourglass) {
    case HourglassKind::None: computeRange<HourglassKind::None>(group, begin, end, state); break;
    case HourglassKind::StandardViscous:
        computeRange<HourglassKind::StandardViscous>(group, begin, end, state);
        break;
    case HourglassKind::FbViscous:
        computeRange<HourglassKind::FbViscous>(group, begin, end, state);
        break;
    case HourglassKind::FbStiffness:
        computeRange<HourglassKind::FbStiffness>(group, begin, end, state);
        break;
    }
}

} // namespace koppla::fe
