#include "fe/element/ElementGroup.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::fe {

namespace {

// Interleaves the low 21 bits of three integers (a Morton code).
std::uint64_t spread(std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}

} // namespace

void buildBlocks(ElementGroup& g, const std::vector<int>& input,
                 const std::vector<std::array<int, 8>>& elementNodes, const std::vector<double>& x0,
                 int parts) {
    const int npe = g.nodesPerElement;
    // Morton order of the element centres.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    std::vector<std::array<double, 3>> centre(input.size());
    for (std::size_t e = 0; e < input.size(); ++e) {
        const auto& nodes = elementNodes[std::size_t(input[e])];
        for (int c = 0; c < 3; ++c) {
            double s = 0.0;
            for (int i = 0; i < npe; ++i) s += x0[3 * std::size_t(nodes[std::size_t(i)]) + std::size_t(c)];
            centre[e][std::size_t(c)] = s / npe;
            lo[c] = std::min(lo[c], s / npe);
            hi[c] = std::max(hi[c], s / npe);
        }
    }
    const double span = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
    std::vector<std::pair<std::uint64_t, int>> keyed(input.size());
    for (std::size_t e = 0; e < input.size(); ++e) {
        std::uint64_t code = 0;
        for (int c = 0; c < 3; ++c)
            code |= spread(std::uint64_t((centre[e][std::size_t(c)] - lo[c]) / span * 2097151.0)) << c;
        keyed[e] = {code, input[e]};
    }
    // Partitions: contiguous runs of elements by their lowest node index, so that each
    // partition's nodes are (nearly) a contiguous range of the node arrays and two threads share
    // only the nodes at the cuts. (Cut in Morton order instead, a structured mesh's node rows all
    // crossed the cut, and two threads ran slower than one on this VM: docs/performance.md.) Runs
    // hold whole blocks; within each, Morton order keeps the blocks spatially compact.
    parts = std::max(1, parts);
    std::vector<std::size_t> cut(std::size_t(parts) + 1, keyed.size());
    cut[0] = 0;
    if (parts > 1) {
        std::vector<std::pair<int, std::size_t>> low(keyed.size());
        for (std::size_t e = 0; e < keyed.size(); ++e) {
            const auto& nodes = elementNodes[std::size_t(keyed[e].second)];
            low[e] = {*std::min_element(nodes.begin(), nodes.begin() + npe), e};
        }
        std::stable_sort(low.begin(), low.end());
        std::vector<std::pair<std::uint64_t, int>> byNode(keyed.size());
        for (std::size_t e = 0; e < keyed.size(); ++e) byNode[e] = keyed[low[e].second];
        keyed = std::move(byNode);
        const std::size_t blocksTotal = (keyed.size() + kLanes - 1) / kLanes;
        for (int p = 1; p < parts; ++p)
            cut[std::size_t(p)] = std::min(keyed.size(), blocksTotal * std::size_t(p) / std::size_t(parts) * kLanes);
    }
    for (int p = 0; p < parts; ++p)
        std::stable_sort(keyed.begin() + std::ptrdiff_t(cut[std::size_t(p)]), keyed.begin() + std::ptrdiff_t(cut[std::size_t(p) + 1]),
                         [](const auto& a, const auto& b) { return a.first < b.first; });

    // Blocks of consecutive elements.
    g.nodes.clear();
    g.elements.clear();
    const std::size_t blocks = (keyed.size() + kLanes - 1) / kLanes;
    g.nodes.resize(blocks * std::size_t(npe) * kLanes);
    for (std::size_t b = 0; b < blocks; ++b)
        for (int l = 0; l < kLanes; ++l) {
            const std::size_t k = b * kLanes + std::size_t(l);
            const bool live = k < keyed.size();
            const int e = keyed[live ? k : b * kLanes].second;
            g.elements.push_back(live ? e : -1);
            for (int i = 0; i < npe; ++i)
                g.nodes[(b * std::size_t(npe) + std::size_t(i)) * kLanes + std::size_t(l)] = elementNodes[std::size_t(e)][std::size_t(i)];
        }
    g.blockCount = int(blocks);
    g.partitionBegin.resize(std::size_t(parts) + 1);
    for (int p = 0; p <= parts; ++p)
        g.partitionBegin[std::size_t(p)] = int((cut[std::size_t(p)] + kLanes - 1) / kLanes);
    g.scatterNodes.clear();

    const std::size_t nb = blocks;
    g.stress.assign(nb * std::size_t(g.stressPerLane) * kLanes, 0.0);
    g.hourglassForce.assign(g.hourglass == HourglassKind::FbStiffness ? nb * 12 * kLanes : 0, 0.0);
    g.hourglassCoef.assign(nb * kLanes, 0.0);
    g.branchStress.assign(nb * g.branchAlpha.size() * 6 * kLanes, 0.0);
    g.blockEnergy.assign(nb * 3, 0.0);
    g.blockTimeStep.assign(nb, 0.0);
    g.blockCritical.assign(nb, -1);
}

} // namespace koppla::fe
