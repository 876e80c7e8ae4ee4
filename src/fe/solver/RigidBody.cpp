#include "fe/solver/RigidBody.hpp"

#include <cmath>

namespace koppla::fe {

namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 mul(const Mat3& A, const Vec3& x) {
    return {A[0][0] * x[0] + A[0][1] * x[1] + A[0][2] * x[2],
            A[1][0] * x[0] + A[1][1] * x[1] + A[1][2] * x[2],
            A[2][0] * x[0] + A[2][1] * x[1] + A[2][2] * x[2]};
}

Mat3 mul(const Mat3& A, const Mat3& B) {
    Mat3 C{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) C[i][j] += A[i][k] * B[k][j];
    return C;
}

// Solves A x = b restricted to the components in `mask` (others of x given): Gaussian elimination
// on the free block, A_ff x_f = b_f - A_fc x_c.
void solveFree(const Mat3& A, const Vec3& b, std::uint8_t fixedMask, Vec3& x) {
    int idx[3], n = 0;
    for (int c = 0; c < 3; ++c)
        if (!(fixedMask & (1u << c))) idx[n++] = c;
    double M[3][4] = {};
    for (int i = 0; i < n; ++i) {
        double r = b[std::size_t(idx[i])];
        for (int c = 0; c < 3; ++c)
            if (fixedMask & (1u << c)) r -= A[std::size_t(idx[i])][std::size_t(c)] * x[std::size_t(c)];
        for (int j = 0; j < n; ++j) M[i][j] = A[std::size_t(idx[i])][std::size_t(idx[j])];
        M[i][n] = r;
    }
    for (int c = 0; c < n; ++c) {
        int p = c;
        for (int r = c + 1; r < n; ++r)
            if (std::fabs(M[r][c]) > std::fabs(M[p][c])) p = r;
        for (int j = 0; j <= n; ++j) std::swap(M[c][j], M[p][j]);
        for (int r = 0; r < n; ++r) {
            if (r == c || M[c][c] == 0.0) continue;
            const double f = M[r][c] / M[c][c];
            for (int j = c; j <= n; ++j) M[r][j] -= f * M[c][j];
        }
    }
    for (int i = 0; i < n; ++i) x[std::size_t(idx[i])] = M[i][i] != 0.0 ? M[i][n] / M[i][i] : 0.0;
}

} // namespace

void integrateRigidBody(RigidBody& body, const std::vector<std::array<Vec3, 8>>& elements,
                        const std::vector<double>& rho) {
    const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    constexpr double xi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    double m = 0.0, s[3] = {}, ss[3][3] = {};
    for (std::size_t e = 0; e < elements.size(); ++e) {
        const auto& X = elements[e];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                for (int c = 0; c < 3; ++c) {
                    const double p[3] = {gp[a], gp[b], gp[c]};
                    double pos[3] = {}, J[3][3] = {};
                    for (int I = 0; I < 8; ++I) {
                        const double n[3] = {1 + xi[I][0] * p[0], 1 + xi[I][1] * p[1], 1 + xi[I][2] * p[2]};
                        const double N = 0.125 * n[0] * n[1] * n[2];
                        const double dN[3] = {0.125 * xi[I][0] * n[1] * n[2], 0.125 * xi[I][1] * n[0] * n[2],
                                              0.125 * xi[I][2] * n[0] * n[1]};
                        for (int i = 0; i < 3; ++i) {
                            pos[i] += N * X[std::size_t(I)][std::size_t(i)];
                            for (int j = 0; j < 3; ++j) J[i][j] += X[std::size_t(I)][std::size_t(i)] * dN[j];
                        }
                    }
                    const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                                       J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                                       J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
                    const double w = rho[e] * gw[a] * gw[b] * gw[c] * det;
                    m += w;
                    for (int i = 0; i < 3; ++i) {
                        s[i] += w * pos[i];
                        for (int j = 0; j < 3; ++j) ss[i][j] += w * pos[i] * pos[j];
                    }
                }
    }
    body.mass = m;
    for (int i = 0; i < 3; ++i) body.centre0[std::size_t(i)] = m > 0.0 ? s[i] / m : 0.0;
    body.centre = body.centre0;
    // I = int rho (|r|^2 1 - r r^T) about the centre: second moments shifted by the parallel axis.
    double c2[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c2[i][j] = ss[i][j] - m * body.centre0[std::size_t(i)] * body.centre0[std::size_t(j)];
    const double tr = c2[0][0] + c2[1][1] + c2[2][2];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) body.inertia0[std::size_t(i)][std::size_t(j)] = (i == j ? tr : 0.0) - c2[i][j];
}

void RigidBody::gather(const std::vector<double>& f, const std::vector<double>& x) {
    force = {0, 0, 0};
    torque = {0, 0, 0};
    for (int n : loaded) {
        const Vec3 fn = {f[3 * std::size_t(n)], f[3 * std::size_t(n) + 1], f[3 * std::size_t(n) + 2]};
        const Vec3 r = {x[3 * std::size_t(n)] - centre[0], x[3 * std::size_t(n) + 1] - centre[1],
                        x[3 * std::size_t(n) + 2] - centre[2]};
        const Vec3 t = cross(r, fn);
        for (int c = 0; c < 3; ++c) {
            force[std::size_t(c)] += fn[std::size_t(c)];
            torque[std::size_t(c)] += t[std::size_t(c)];
        }
    }
}

Mat3 RigidBody::currentInertia() const {
    Mat3 Qt{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) Qt[i][j] = Q[j][i];
    return mul(mul(Q, inertia0), Qt);
}

void RigidBody::advanceVelocity(double dtn) {
    for (int c = 0; c < 3; ++c) {
        const auto k = std::size_t(c);
        if (fixedT & (1u << c)) velocity[k] = 0.0;
        else if (prescribed & (1u << c)) velocity[k] = prescribedV[k];
        else velocity[k] += dtn * force[k] / mass;
        H[k] += dtn * torque[k];
    }
    // omega from I omega = H on the free rotations; fixed (0) and prescribed ones are given.
    const std::uint8_t given = std::uint8_t(fixedR | (prescribed >> 3));
    for (int c = 0; c < 3; ++c) {
        if (fixedR & (1u << c)) omega[std::size_t(c)] = 0.0;
        else if (prescribed & (8u << c)) omega[std::size_t(c)] = prescribedW[std::size_t(c)];
    }
    const Mat3 I = currentInertia();
    solveFree(I, H, given, omega);
    if (given) H = mul(I, omega); // reactions of the constraints change H
}

namespace {
// x = centre + offset, v = velocity + omega x offset for the node at position i of b.nodes.
void placeNode(const RigidBody& b, std::size_t i, bool turning, std::vector<double>& x,
               std::vector<double>& v) {
    const std::size_t n = 3 * std::size_t(b.nodes[i]);
    const Vec3 r = {b.offsets[3 * i], b.offsets[3 * i + 1], b.offsets[3 * i + 2]};
    const Vec3 wr = turning ? cross(b.omega, r) : Vec3{0.0, 0.0, 0.0};
    for (std::size_t c = 0; c < 3; ++c) {
        x[n + c] = b.centre[c] + r[c];
        v[n + c] = b.velocity[c] + wr[c];
    }
}
} // namespace

void RigidBody::advancePosition(double dt, std::vector<double>& x, std::vector<double>& v,
                                bool everyNode) {
    const bool translating = velocity != Vec3{0.0, 0.0, 0.0};
    const bool turning = omega != Vec3{0.0, 0.0, 0.0};
    // A body at rest whose nodes already hold its position and zero velocity: nothing to write
    // (a fixed housing costs nothing per cycle).
    if (!translating && !turning && placed && !offsets.empty()) return;
    for (int c = 0; c < 3; ++c) centre[std::size_t(c)] += dt * velocity[std::size_t(c)];
    // Rodrigues: exp(dt [omega]x).
    const Vec3 th = {dt * omega[0], dt * omega[1], dt * omega[2]};
    const double a = std::sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
    bool turned = offsets.empty();
    if (a > 0.0) {
        const Vec3 k = {th[0] / a, th[1] / a, th[2] / a};
        const double s = std::sin(a), c1 = 1.0 - std::cos(a);
        const Mat3 K = {{{0, -k[2], k[1]}, {k[2], 0, -k[0]}, {-k[1], k[0], 0}}};
        const Mat3 K2 = mul(K, K);
        Mat3 E{};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) E[i][j] = (i == j ? 1.0 : 0.0) + s * K[i][j] + c1 * K2[i][j];
        Q = mul(E, Q);
        turned = true;
    }
    if (turned) { // the offsets turn with Q; a translating body keeps them
        offsets.resize(offsets0.size());
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const Vec3 r = mul(Q, Vec3{offsets0[3 * i], offsets0[3 * i + 1], offsets0[3 * i + 2]});
            for (std::size_t c = 0; c < 3; ++c) offsets[3 * i + c] = r[c];
        }
    }
    placed = !translating && !turning;
    stale = !everyNode && !placed;
    if (stale)
        for (const int i : loadedSlots) placeNode(*this, std::size_t(i), turning, x, v);
    else
        for (std::size_t i = 0; i < nodes.size(); ++i) placeNode(*this, i, turning, x, v);
}

void RigidBody::sync(std::vector<double>& x, std::vector<double>& v) {
    if (!stale) return;
    const bool turning = omega != Vec3{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < nodes.size(); ++i) placeNode(*this, i, turning, x, v);
    stale = false;
}

void RigidBody::setVelocityFromNodes(const std::vector<double>& v, const std::vector<double>& nodeMass,
                                     const std::vector<double>& x) {
    double m = 0.0;
    Vec3 p{};
    for (int n : nodes) {
        const std::size_t i = std::size_t(n);
        m += nodeMass[i];
        for (int c = 0; c < 3; ++c) p[std::size_t(c)] += nodeMass[i] * v[3 * i + std::size_t(c)];
    }
    if (m <= 0.0) return;
    for (int c = 0; c < 3; ++c) velocity[std::size_t(c)] = p[std::size_t(c)] / m;
    Mat3 J{};
    Vec3 h{};
    for (int n : nodes) {
        const std::size_t i = std::size_t(n);
        const Vec3 r = {x[3 * i] - centre[0], x[3 * i + 1] - centre[1], x[3 * i + 2] - centre[2]};
        const Vec3 dv = {v[3 * i] - velocity[0], v[3 * i + 1] - velocity[1], v[3 * i + 2] - velocity[2]};
        const Vec3 rv = cross(r, dv);
        const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
        for (int a = 0; a < 3; ++a) {
            h[std::size_t(a)] += nodeMass[i] * rv[std::size_t(a)];
            for (int b = 0; b < 3; ++b)
                J[std::size_t(a)][std::size_t(b)] += nodeMass[i] * ((a == b ? r2 : 0.0) - r[std::size_t(a)] * r[std::size_t(b)]);
        }
    }
    omega = {0, 0, 0};
    solveFree(J, h, 0, omega);
    H = mul(currentInertia(), omega);
}

Vec3 RigidBody::angularResponse(const Vec3& dH) const {
    const std::uint8_t given = std::uint8_t(fixedR | (prescribed >> 3));
    Vec3 dw{0.0, 0.0, 0.0};
    if ((given & 7u) == 7u) return dw;
    solveFree(currentInertia(), dH, given, dw);
    return dw;
}

void RigidBody::syncMomentum() { H = mul(currentInertia(), omega); }

double RigidBody::kineticEnergy(const Vec3& vc, const Vec3& w) const {
    const Vec3 Iw = mul(currentInertia(), w);
    return 0.5 * mass * (vc[0] * vc[0] + vc[1] * vc[1] + vc[2] * vc[2]) +
           0.5 * (w[0] * Iw[0] + w[1] * Iw[1] + w[2] * Iw[2]);
}

} // namespace koppla::fe
