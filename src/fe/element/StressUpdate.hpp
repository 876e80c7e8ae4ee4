#pragma once
// The objective stress update shared by all solid elements (docs/theory/fe.md, "Stress update"):
// Hughes & Winget (1980) incremental rotation,
//   sigma^{n+1} = R sigma^n R^T + dt C : D,   R = (I - dt/2 W)^{-1} (I + dt/2 W),
// with D and W the symmetric and skew parts of the velocity gradient in the configuration at the
// middle of the step, x^{n-1/2} = x^n - dt/2 v^{n-1/2}. That gradient follows from the one in x^n
// exactly: L_mid = L (I - dt/2 L)^{-1}. For a rigid rotation L_mid is skew and R is exactly the
// rotation of the step (a Cayley transform), so a rigidly rotating element keeps its stress
// rotated with it and gains none: R is orthogonal to round-off, unlike the explicit Jaumann form
// sigma += dt (W sigma - sigma W), which grows the stress by O((omega dt)^2) per step.
//
// Stress components are stored Voigt-ordered xx, yy, zz, xy, yz, zx, each over lanes.

#include "fe/element/Lanes.hpp"

namespace koppla::fe {

using MatrixLanes = double[3][3][kLanes];
using StressLanes = double[6][kLanes];

// Lm = L (I - h L)^{-1} and det(I - h L) (the volume ratio V^{n-1/2} / V^n).
KOPPLA_FE_INLINE void midpointGradient(const MatrixLanes& L, double h, MatrixLanes& Lm, Lanes& detA) {
    KOPPLA_FE_LANES {
        const double a00 = 1.0 - h * L[0][0][l], a01 = -h * L[0][1][l], a02 = -h * L[0][2][l];
        const double a10 = -h * L[1][0][l], a11 = 1.0 - h * L[1][1][l], a12 = -h * L[1][2][l];
        const double a20 = -h * L[2][0][l], a21 = -h * L[2][1][l], a22 = 1.0 - h * L[2][2][l];
        const double c00 = a11 * a22 - a12 * a21, c01 = a02 * a21 - a01 * a22,
                     c02 = a01 * a12 - a02 * a11;
        const double c10 = a12 * a20 - a10 * a22, c11 = a00 * a22 - a02 * a20,
                     c12 = a02 * a10 - a00 * a12;
        const double c20 = a10 * a21 - a11 * a20, c21 = a01 * a20 - a00 * a21,
                     c22 = a00 * a11 - a01 * a10;
        const double det = a00 * c00 + a01 * c10 + a02 * c20;
        const double r = 1.0 / det;
        detA[l] = det;
        for (int i = 0; i < 3; ++i) {
            const double l0 = L[i][0][l], l1 = L[i][1][l], l2 = L[i][2][l];
            Lm[i][0][l] = r * (l0 * c00 + l1 * c10 + l2 * c20);
            Lm[i][1][l] = r * (l0 * c01 + l1 * c11 + l2 * c21);
            Lm[i][2][l] = r * (l0 * c02 + l1 * c12 + l2 * c22);
        }
    }
}

// The Hughes-Winget rotation of the step: K = dt/2 W (skew, axial vector h),
// R = (I - K)^{-1} (I + K) = I + 2 (K + K^2) / (1 + |h|^2).
KOPPLA_FE_INLINE void stepRotation(const MatrixLanes& Lm, double dt, MatrixLanes& R) {
    KOPPLA_FE_LANES {
        const double k01 = 0.25 * dt * (Lm[0][1][l] - Lm[1][0][l]);
        const double k02 = 0.25 * dt * (Lm[0][2][l] - Lm[2][0][l]);
        const double k12 = 0.25 * dt * (Lm[1][2][l] - Lm[2][1][l]);
        const double s = 2.0 / (1.0 + k01 * k01 + k02 * k02 + k12 * k12);
        // K = [[0, k01, k02], [-k01, 0, k12], [-k02, -k12, 0]]; K^2 symmetric.
        const double q00 = -(k01 * k01 + k02 * k02), q11 = -(k01 * k01 + k12 * k12),
                     q22 = -(k02 * k02 + k12 * k12);
        const double q01 = -k02 * k12, q02 = k01 * k12, q12 = -k01 * k02;
        R[0][0][l] = 1.0 + s * q00;
        R[1][1][l] = 1.0 + s * q11;
        R[2][2][l] = 1.0 + s * q22;
        R[0][1][l] = s * (k01 + q01);
        R[1][0][l] = s * (-k01 + q01);
        R[0][2][l] = s * (k02 + q02);
        R[2][0][l] = s * (-k02 + q02);
        R[1][2][l] = s * (k12 + q12);
        R[2][1][l] = s * (-k12 + q12);
    }
}

// sigma <- R sigma R^T for a symmetric tensor stored as 6 components at stride kLanes. Written
// out term by term (no local arrays) so that the lane loop vectorises.
KOPPLA_FE_INLINE void rotateStress(const MatrixLanes& R, double (*sg)[kLanes]) {
    KOPPLA_FE_LANES {
        const double s00 = sg[0][l], s11 = sg[1][l], s22 = sg[2][l];
        const double s01 = sg[3][l], s12 = sg[4][l], s02 = sg[5][l];
        const double r00 = R[0][0][l], r01 = R[0][1][l], r02 = R[0][2][l];
        const double r10 = R[1][0][l], r11 = R[1][1][l], r12 = R[1][2][l];
        const double r20 = R[2][0][l], r21 = R[2][1][l], r22 = R[2][2][l];
        // t = R s
        const double t00 = r00 * s00 + r01 * s01 + r02 * s02;
        const double t01 = r00 * s01 + r01 * s11 + r02 * s12;
        const double t02 = r00 * s02 + r01 * s12 + r02 * s22;
        const double t10 = r10 * s00 + r11 * s01 + r12 * s02;
        const double t11 = r10 * s01 + r11 * s11 + r12 * s12;
        const double t12 = r10 * s02 + r11 * s12 + r12 * s22;
        const double t20 = r20 * s00 + r21 * s01 + r22 * s02;
        const double t21 = r20 * s01 + r21 * s11 + r22 * s12;
        const double t22 = r20 * s02 + r21 * s12 + r22 * s22;
        // (R s R^T)_ij = sum_k t_ik R_jk
        sg[0][l] = t00 * r00 + t01 * r01 + t02 * r02;
        sg[1][l] = t10 * r10 + t11 * r11 + t12 * r12;
        sg[2][l] = t20 * r20 + t21 * r21 + t22 * r22;
        sg[3][l] = t00 * r10 + t01 * r11 + t02 * r12;
        sg[4][l] = t10 * r20 + t11 * r21 + t12 * r22;
        sg[5][l] = t20 * r00 + t21 * r01 + t22 * r02;
    }
}

// The rate of deformation D = sym(Lm) as 6 Voigt components (tensor shear, not engineering).
KOPPLA_FE_INLINE void rateOfDeformation(const MatrixLanes& Lm, StressLanes& d) {
    KOPPLA_FE_LANES {
        d[0][l] = Lm[0][0][l];
        d[1][l] = Lm[1][1][l];
        d[2][l] = Lm[2][2][l];
        d[3][l] = 0.5 * (Lm[0][1][l] + Lm[1][0][l]);
        d[4][l] = 0.5 * (Lm[1][2][l] + Lm[2][1][l]);
        d[5][l] = 0.5 * (Lm[2][0][l] + Lm[0][2][l]);
    }
}

// s : d for symmetric tensors in Voigt storage (tensor shear).
KOPPLA_FE_INLINE double contract(const double s[6], const double d[6]) {
    return s[0] * d[0] + s[1] * d[1] + s[2] * d[2] + 2.0 * (s[3] * d[3] + s[4] * d[4] + s[5] * d[5]);
}

// Hooke in rate form for the full stress (elastic and Maxwell branches):
// sigma <- R sigma R^T * decay + gain (lambda tr(D) I + 2 mu D); returns in `work` the stress
// power per unit volume over the step, dt (sigma_rotated + sigma_new) / 2 : D.
KOPPLA_FE_INLINE void updateHooke(const MatrixLanes& R, const StressLanes& d, double dt, double lambda,
                                   double twoMu, double decay, double gain, double (*sg)[kLanes],
                                   Lanes& work) {
    rotateStress(R, sg);
    KOPPLA_FE_LANES {
        const double d0 = d[0][l], d1 = d[1][l], d2 = d[2][l], d3 = d[3][l], d4 = d[4][l], d5 = d[5][l];
        const double lt = lambda * (d0 + d1 + d2);
        const double o0 = sg[0][l], o1 = sg[1][l], o2 = sg[2][l], o3 = sg[3][l], o4 = sg[4][l], o5 = sg[5][l];
        const double n0 = decay * o0 + gain * (twoMu * d0 + lt);
        const double n1 = decay * o1 + gain * (twoMu * d1 + lt);
        const double n2 = decay * o2 + gain * (twoMu * d2 + lt);
        const double n3 = decay * o3 + gain * (twoMu * d3);
        const double n4 = decay * o4 + gain * (twoMu * d4);
        const double n5 = decay * o5 + gain * (twoMu * d5);
        sg[0][l] = n0;
        sg[1][l] = n1;
        sg[2][l] = n2;
        sg[3][l] = n3;
        sg[4][l] = n4;
        sg[5][l] = n5;
        work[l] = 0.5 * dt *
                  ((o0 + n0) * d0 + (o1 + n1) * d1 + (o2 + n2) * d2 +
                   2.0 * ((o3 + n3) * d3 + (o4 + n4) * d4 + (o5 + n5) * d5));
    }
}

} // namespace koppla::fe
