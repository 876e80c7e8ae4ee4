#pragma once
// The metering edges of Hopsan's generated directional valves (HydraulicValve33, HydraulicValve43,
// HydraulicValve416; docs/components/HydraulicValve43.md), solved together: each edge k from port
// i to port j passes f_k = K_k signedSquareL(p_i - p_j, plam) (turbulent above plam, laminar
// below), each port's flow is the sum of its edges', and p_i = max(c_i + Zc_i q_i [p_i > 0], 0).
// Two damped Newton iterations on the 2P unknowns (q, p) from the previous step's solution, as
// the generated code takes them.

#include "tlm/Node.hpp"
#include "tlm/components/hydraulic/GeneratedValveFunctions.hpp"
#include "tlm/numerics/Newton.hpp"

#include <array>
#include <cstddef>

namespace koppla::tlm {

// Which ports' flow equations an edge enters: both (a metering edge), or only one (Hopsan's
// load-sensing and open-centre ports, whose flows the generated code leaves out of the other
// port's balance).
enum class EdgeCounts { Both, FromOnly, ToOnly };

struct GeneratedEdge {
    int from, to;
    double K;
    EdgeCounts counts = EdgeCounts::Both;
};

// A port whose flow is not solved for but set to minus another port's flow after each iteration
// (its pressure equation uses the value of the previous iteration, undifferentiated), as in
// HydraulicValve63OC's open-centre inlet.
struct LaggedFlow {
    int port = -1, partner = -1;
};

// The previous step's solution; load() takes the ports' start values.
template <std::size_t P>
struct GeneratedPortState {
    std::array<double, P> q{}, p{};
    void load(const std::array<HydraulicNode, P>& ports) {
        for (std::size_t i = 0; i < P; ++i) {
            q[i] = ports[i].q();
            p[i] = ports[i].p();
        }
    }
};

// Returns false when the Jacobian is singular.
template <std::size_t P, std::size_t E>
bool solveGeneratedEdges(const std::array<HydraulicNode, P>& ports,
                         const std::array<GeneratedEdge, E>& edges, double plam,
                         GeneratedPortState<P>& state, LaggedFlow lagged = {}) {
    constexpr std::size_t N = 2 * P;
    std::array<double, P> c{}, Zc{};
    std::array<double, N> s{};
    for (std::size_t i = 0; i < P; ++i) {
        c[i] = ports[i].c();
        Zc[i] = ports[i].Zc();
        s[i] = state.q[i];
        s[P + i] = state.p[i];
    }
    for (int iter = 1; iter <= 2; ++iter) {
        std::array<double, N> F{};
        NewtonMatrix<N> J{};
        for (std::size_t i = 0; i < P; ++i) {
            F[i] = s[i];
            J[i][i] = 1.0;
        }
        for (const GeneratedEdge& e : edges) {
            const std::size_t a = std::size_t(e.from), b = std::size_t(e.to);
            const double dp = s[P + a] - s[P + b];
            const double f = e.K * compgen::signedSquareL(dp, plam),
                         df = e.K * compgen::dxSignedSquareL(dp, plam);
            if (e.counts != EdgeCounts::ToOnly) {
                F[a] += f;
                J[a][P + a] += df;
                J[a][P + b] -= df;
            }
            if (e.counts != EdgeCounts::FromOnly) {
                F[b] -= f;
                J[b][P + a] -= df;
                J[b][P + b] += df;
            }
        }
        if (lagged.port >= 0) F[std::size_t(lagged.port)] = 0.0; // held during the update
        for (std::size_t i = 0; i < P; ++i) {
            const double p = s[P + i], on = onPositive(p);
            const double wave = c[i] + s[i] * Zc[i] * on;
            F[P + i] = p - compgen::lowLimit(wave, 0.0);
            if (int(i) != lagged.port) J[P + i][i] = -(Zc[i] * dxLowLimit(wave, 0.0) * on);
            J[P + i][P + i] = 1.0;
        }
        if (!newtonUpdate(J, F, s, iter)) return false;
        if (lagged.port >= 0) s[std::size_t(lagged.port)] = -s[std::size_t(lagged.partner)];
    }
    for (std::size_t i = 0; i < P; ++i) {
        state.q[i] = s[i];
        state.p[i] = s[P + i];
        ports[i].q() = s[i];
        ports[i].p() = s[P + i];
    }
    return true;
}

} // namespace koppla::tlm
