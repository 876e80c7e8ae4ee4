// ELFORM 10: the constant-strain four-node tetrahedron (docs/theory/fe.md, "Tet4"). With
// J = [x1 - x0, x2 - x0, x3 - x0] the gradients of N1..N3 are the rows of J^{-1}, grad N0 their
// negative sum, V = det J / 6, f_I = -V sigma grad N_I. Stable length: the smallest altitude,
// 1 / max_I |grad N_I| (OpenRadioss s4deri3.F).

#include "fe/element/BlockResult.hpp"
#include "fe/element/ElementDamping.hpp"
#include "fe/element/ElementGroup.hpp"
#include "fe/element/Gather.hpp"
#include "fe/element/StressUpdate.hpp"

#include <cmath>

namespace koppla::fe {

namespace {

void computeBlock(ElementGroup& g, int b, const KernelState& s, const DampingCoefficients& dc) {
    const double dt = s.dt; // a local: the stores to double arrays below could alias s.dt
    const std::int32_t* conn = &g.nodes[std::size_t(b) * 4 * kLanes];
    Lanes weight;
    laneWeights(g, b, weight);
    double X[4][3][kLanes], Vel[4][3][kLanes];
    for (int i = 0; i < 4; ++i) {
        gatherTriples(s.x, conn + i * kLanes, X[i]);
        gatherTriples(s.v, conn + i * kLanes, Vel[i]);
    }
    double G[4][3][kLanes]; // grad N_I
    Lanes V, lOverC, dtElement;
    MatrixLanes L;
    const ElasticConstants& m = g.material;
    KOPPLA_FE_LANES {
        double j[3][3], dv[3][3];
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) {
                j[c][k] = X[k + 1][c][l] - X[0][c][l];
                dv[c][k] = Vel[k + 1][c][l] - Vel[0][c][l];
            }
        const double c00 = j[1][1] * j[2][2] - j[1][2] * j[2][1];
        const double c01 = j[0][2] * j[2][1] - j[0][1] * j[2][2];
        const double c02 = j[0][1] * j[1][2] - j[0][2] * j[1][1];
        const double c10 = j[1][2] * j[2][0] - j[1][0] * j[2][2];
        const double c11 = j[0][0] * j[2][2] - j[0][2] * j[2][0];
        const double c12 = j[0][2] * j[1][0] - j[0][0] * j[1][2];
        const double c20 = j[1][0] * j[2][1] - j[1][1] * j[2][0];
        const double c21 = j[0][1] * j[2][0] - j[0][0] * j[2][1];
        const double c22 = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        const double det = j[0][0] * c00 + j[0][1] * c10 + j[0][2] * c20;
        const double r = 1.0 / det;
        // inverse rows: (J^{-1})_{k c} = cofactor / det
        const double inv[3][3] = {{c00 * r, c01 * r, c02 * r}, {c10 * r, c11 * r, c12 * r},
                                  {c20 * r, c21 * r, c22 * r}};
        double gmax = 0.0;
        for (int c = 0; c < 3; ++c) G[0][c][l] = 0.0;
        for (int k = 0; k < 3; ++k) {
            double g2 = 0.0;
            for (int c = 0; c < 3; ++c) {
                G[k + 1][c][l] = inv[k][c];
                G[0][c][l] -= inv[k][c];
                g2 += inv[k][c] * inv[k][c];
            }
            gmax = g2 > gmax ? g2 : gmax;
        }
        const double g0 = G[0][0][l] * G[0][0][l] + G[0][1][l] * G[0][1][l] + G[0][2][l] * G[0][2][l];
        gmax = g0 > gmax ? g0 : gmax;
        V[l] = det / 6.0;
        const double len = 1.0 / std::sqrt(gmax);
        lOverC[l] = len / m.waveSpeed;
        dtElement[l] = len / g.stepWaveSpeed;
        for (int c = 0; c < 3; ++c)
            for (int e = 0; e < 3; ++e)
                L[c][e][l] = dv[c][0] * inv[0][e] + dv[c][1] * inv[1][e] + dv[c][2] * inv[2][e];
    }
    MatrixLanes Lm, R;
    Lanes detA, work;
    midpointGradient(L, 0.5 * dt, Lm, detA);
    stepRotation(Lm, dt, R);
    StressLanes d;
    rateOfDeformation(Lm, d);
    double (*sigma)[kLanes] = reinterpret_cast<double (*)[kLanes]>(&g.stress[std::size_t(b) * 6 * kLanes]);
    updateHooke(R, d, dt, m.lambda, 2.0 * m.mu, 1.0, dt, sigma, work);
    double eInternal = 0.0, eDamping = 0.0;
    eInternal += laneSum(weight, work, V, detA);
    StressLanes total;
    for (int c = 0; c < 6; ++c) KOPPLA_FE_LANES total[c][l] = sigma[c][l];
    if (g.stiffnessDamping > 0.0 || dc.branches > 0) {
        addDampingStress(g, b, dc, d, R, dt, lOverC, total, work);
        eDamping += laneSum(weight, work, V, detA);
        const double z = g.stiffnessDamping, factor = std::sqrt(1.0 + z * z) - z;
        KOPPLA_FE_LANES dtElement[l] *= factor;
    }
    double fNode[4][3][kLanes];
    KOPPLA_FE_LANES {
        const double sx[3][3] = {{total[0][l], total[3][l], total[5][l]},
                                 {total[3][l], total[1][l], total[4][l]},
                                 {total[5][l], total[4][l], total[2][l]}};
        for (int n = 0; n < 4; ++n)
            for (int c = 0; c < 3; ++c)
                fNode[n][c][l] = -V[l] * (sx[c][0] * G[n][0][l] + sx[c][1] * G[n][1][l] +
                                          sx[c][2] * G[n][2][l]);
    }
    finishBlock(g, b, s, conn, fNode, weight, V, dtElement, eInternal, 0.0, eDamping);
}

} // namespace

void computeTet4(ElementGroup& g, int begin, int end, const KernelState& s) {
    const DampingCoefficients dc = dampingCoefficients(g, s.dt);
    for (int b = begin; b < end; ++b) computeBlock(g, b, s, dc);
}

} // namespace koppla::fe
