#pragma once
// The end of every element kernel: scatter the nodal forces of the live lanes, record the block's
// energy increments and its smallest stable step (negative when an element has a non-positive or
// non-finite volume: the solver then names it). A dead lane (only in a group's last block)
// repeats the block's first element: it has weight 0 and cannot lower the block's step.

#include "fe/element/ElementGroup.hpp"
#include "fe/element/Gather.hpp"

#include <cmath>

namespace koppla::fe {

// 1 for a live lane, 0 for a dead one.
KOPPLA_FE_INLINE void laneWeights(const ElementGroup& g, int b, Lanes& w) {
    for (int l = 0; l < kLanes; ++l) w[l] = g.live(b, l) ? 1.0 : 0.0;
}

// sum_l w_l x_l y_l ..., lane after lane (the weights first: dead lanes add 0).
template <class... Factors>
KOPPLA_FE_INLINE double laneSum(const Lanes& w, const Factors&... x) {
    double sum = 0.0;
    for (int l = 0; l < kLanes; ++l) sum += (w[l] * ... * x[l]);
    return sum;
}

template <int Npe>
KOPPLA_FE_INLINE void finishBlock(ElementGroup& g, int b, const KernelState& s, const std::int32_t* conn,
                        const double (&fNode)[Npe][3][kLanes], const Lanes& weight, const Lanes& V,
                        const Lanes& dtElement, double eInternal, double eHourglass,
                        double eDamping) {
    double dtMin = 1e300;
    int critical = -1;
    const std::int32_t* target =
        g.scatterNodes.empty() ? conn : &g.scatterNodes[std::size_t(b) * Npe * kLanes];
    for (int n = 0; n < Npe; ++n) scatterAddTriples(s.f, target + n * kLanes, fNode[n], weight);
    for (int l = 0; l < kLanes; ++l) {
        if (weight[l] == 0.0) continue;
        const int e = g.elements[std::size_t(b) * kLanes + std::size_t(l)];
        if (!(V[l] > 0.0) || !(dtElement[l] > 0.0)) {
            if (dtMin > 0.0) critical = e;
            dtMin = -1.0;
        } else if (dtElement[l] < dtMin) {
            dtMin = dtElement[l];
            critical = e;
        }
    }
    g.blockTimeStep[std::size_t(b)] = dtMin;
    g.blockCritical[std::size_t(b)] = critical;
    g.blockEnergy[3 * std::size_t(b) + 0] = eInternal;
    g.blockEnergy[3 * std::size_t(b) + 1] = eHourglass;
    g.blockEnergy[3 * std::size_t(b) + 2] = eDamping;
}

} // namespace koppla::fe
