// Building the solver state from a fe::Model: node and element indices, element groups, lumped
// masses, rigid bodies, constraints and initial velocities (docs/theory/fe.md, "Setup").

#include "fe/element/HexGeometry.hpp"
#include "fe/load/Curve.hpp"
#include "fe/material/FrequencyDamping.hpp"
#include "fe/solver/SolverImpl.hpp"
#include "fe/mesh/NodeOrder.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace koppla::fe {

namespace {

// Volume, sum |g_k|^2 (the hourglass stiffness scale) and the smallest corner Jacobian of a
// (possibly degenerate) hex, from the Walsh coefficients.
struct HexShape {
    double volume = 0.0, gradSum = 0.0, minCornerJacobian = 0.0;
};

HexShape hexShape(const std::array<Vec3, 8>& X) {
    hex::ModeLanes x, a, g;
    for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c)
            for (int l = 0; l < kLanes; ++l) x[i][c][l] = X[std::size_t(i)][std::size_t(c)];
    hex::walshCoefficients(x, a);
    Lanes V;
    hex::volumeGradients(a, g, V);
    HexShape s;
    s.volume = V[0];
    for (int k = 1; k <= 6; ++k)
        for (int c = 0; c < 3; ++c) s.gradSum += g[k][c][0] * g[k][c][0];
    s.minCornerJacobian = 1e300;
    for (const auto& p : hex::kNodeXi) {
        const double xi = p[0], eta = p[1], zeta = p[2];
        double J[3][3];
        for (int c = 0; c < 3; ++c) {
            J[c][0] = a[1][c][0] + a[4][c][0] * eta + a[6][c][0] * zeta + a[7][c][0] * eta * zeta;
            J[c][1] = a[2][c][0] + a[4][c][0] * xi + a[5][c][0] * zeta + a[7][c][0] * xi * zeta;
            J[c][2] = a[3][c][0] + a[5][c][0] * eta + a[6][c][0] * xi + a[7][c][0] * xi * eta;
        }
        const double det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                           J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        s.minCornerJacobian = std::min(s.minCornerJacobian, det);
    }
    return s;
}

std::uint8_t translationMask(int code) {
    switch (code) {
    case 1: return 1;
    case 2: return 2;
    case 3: return 4;
    case 4: return 3;
    case 5: return 6;
    case 6: return 5;
    case 7: return 7;
    default: return 0;
    }
}

template <class T> const T* findId(const std::vector<T>& v, int id) {
    for (const auto& x : v)
        if (x.id == id) return &x;
    return nullptr;
}

} // namespace

int Solver::Impl::nodeOf(int id, const char* card) const {
    const auto it = nodeIndex.find(id);
    KOPPLA_CHECK(it != nodeIndex.end(), "{}: node {} does not exist", card, id);
    return it->second;
}

const NodeSet& Solver::Impl::nodeSet(int id, const char* card) const {
    const NodeSet* s = findId(model.nodeSets, id);
    KOPPLA_CHECK(s, "{}: node set {} does not exist", card, id);
    return *s;
}

const SegmentSet& Solver::Impl::segmentSet(int id, const char* card) const {
    const SegmentSet* s = findId(model.segmentSets, id);
    KOPPLA_CHECK(s, "{}: segment set {} does not exist", card, id);
    return *s;
}

const Curve* Solver::Impl::curve(int id, const char* card) const {
    const Curve* c = findId(model.curves, id);
    KOPPLA_CHECK(c, "{}: curve {} does not exist", card, id);
    return c;
}

std::vector<int> Solver::Impl::partNodes(int partId) const {
    std::vector<std::uint8_t> seen(std::size_t(nodeCount), 0);
    std::vector<int> out;
    for (std::size_t e = 0; e < elementNodes.size(); ++e) {
        if (elementParts[e] != partId) continue;
        for (int n : elementNodes[e])
            if (!seen[std::size_t(n)]) {
                seen[std::size_t(n)] = 1;
                out.push_back(n);
            }
    }
    return out;
}

void Solver::Impl::buildMesh() {
    nodeCount = int(model.nodes.size());
    KOPPLA_CHECK(nodeCount > 0 && !model.solids.empty(), "fe: the model has no nodes or no solid elements");
    nodeIds.resize(std::size_t(nodeCount));
    x0.resize(3 * std::size_t(nodeCount));
    for (int i = 0; i < nodeCount; ++i) {
        const Node& n = model.nodes[std::size_t(i)];
        KOPPLA_CHECK(nodeIndex.emplace(n.id, i).second, "*NODE: node {} is defined twice", n.id);
        nodeIds[std::size_t(i)] = n.id;
        for (int c = 0; c < 3; ++c) x0[3 * std::size_t(i) + std::size_t(c)] = n.x[std::size_t(c)];
    }
    const std::size_t ne = model.solids.size();
    elementIds.resize(ne);
    elementParts.resize(ne);
    elementNodes.resize(ne);
    for (std::size_t e = 0; e < ne; ++e) {
        const SolidElement& s = model.solids[e];
        elementIds[e] = s.id;
        elementParts[e] = s.part;
        for (int i = 0; i < 8; ++i) {
            const auto it = nodeIndex.find(s.nodes[std::size_t(i)]);
            KOPPLA_CHECK(it != nodeIndex.end(), "*ELEMENT_SOLID {}: node {} does not exist", s.id,
                         s.nodes[std::size_t(i)]);
            elementNodes[e][std::size_t(i)] = it->second;
        }
    }
    x = x0;
    v.assign(x0.size(), 0.0);
    f.assign(x0.size(), 0.0);
    mass.assign(std::size_t(nodeCount), 0.0);
    fixed.assign(std::size_t(nodeCount), 0);
    nodeBody.assign(std::size_t(nodeCount), -1);
    view.nodeIds = nodeIds;
    view.elementIds = elementIds;
    view.elementParts = elementParts;
    view.elementNodes = elementNodes;
}

void Solver::Impl::buildParts() {
    const std::size_t ne = elementIds.size();
    elementVolumes.assign(ne, 0.0);
    elementBulk.assign(ne, 0.0);
    elementGroup.assign(ne, -1);
    elementSlot.assign(ne, -1);
    std::vector<double> hgScale(ne, 0.0); // per element: V (viscous) or sum |g|^2 / V (stiffness)

    // Frequency-range damping: the parts it covers.
    std::map<int, const FrequencyRangeDamping*> freqDamping;
    for (const auto& d : model.frequencyDamping) {
        if (d.partSet == 0) {
            for (const auto& p : model.parts) freqDamping[p.id] = &d;
        } else {
            const PartSet* ps = findId(model.partSets, d.partSet);
            KOPPLA_CHECK(ps, "*DAMPING_FREQUENCY_RANGE: part set {} does not exist", d.partSet);
            for (int p : ps->parts) freqDamping[p] = &d;
        }
    }
    std::map<int, double> stiffDamping;
    for (const auto& d : model.stiffnessDamping) {
        KOPPLA_CHECK(d.coef >= 0.0, "*DAMPING_PART_STIFFNESS: COEF {} < 0 (Rayleigh beta) is not supported", d.coef);
        if (d.partSet != 0) {
            const PartSet* ps = findId(model.partSets, d.partSet);
            KOPPLA_CHECK(ps, "*DAMPING_PART_STIFFNESS_SET: part set {} does not exist", d.partSet);
            for (int p : ps->parts) stiffDamping[p] = d.coef;
        } else {
            stiffDamping[d.part] = d.coef;
        }
    }

    std::map<int, std::vector<int>> byPart;
    for (std::size_t e = 0; e < ne; ++e) byPart[elementParts[e]].push_back(int(e));
    for (const auto& entry : byPart) {
        // Not a structured binding: lambdas below capture these (clang before 16 cannot).
        const int pid = entry.first;
        const std::vector<int>& elems = entry.second;
        const Part* part = findId(model.parts, pid);
        KOPPLA_CHECK(part, "*ELEMENT_SOLID {}: part {} does not exist", elementIds[std::size_t(elems[0])], pid);
        const Section* sec = findId(model.sections, part->section);
        KOPPLA_CHECK(sec, "*PART {}: section {} does not exist", pid, part->section);
        const Material* mat = findId(model.materials, part->material);
        KOPPLA_CHECK(mat, "*PART {}: material {} does not exist", pid, part->material);
        KOPPLA_CHECK(mat->rho > 0.0 && mat->E > 0.0 && mat->nu > -1.0 && mat->nu < 0.5,
                     "*MAT {} (part {}): need RO > 0, E > 0, -1 < PR < 0.5 (got {}, {}, {})", mat->id,
                     pid, mat->rho, mat->E, mat->nu);
        const bool rigid = mat->kind == Material::Kind::Rigid;
        const int elform = sec->elform == 0 ? 1 : sec->elform;
        KOPPLA_CHECK(rigid || elform == 1 || elform == 2 || elform == 10,
                     "*SECTION_SOLID {} (part {}): ELFORM {} is not supported (1, 2, 10)", sec->id, pid,
                     sec->elform);
        const ElasticConstants ec = ElasticConstants::fromYoung(mat->rho, mat->E, mat->nu);

        // Volumes, validity, lumped mass.
        std::vector<int> hexes, tets;
        for (int e : elems) {
            const auto& en = elementNodes[std::size_t(e)];
            std::array<Vec3, 8> X;
            for (int i = 0; i < 8; ++i)
                for (int c = 0; c < 3; ++c) X[std::size_t(i)][std::size_t(c)] = x0[3 * std::size_t(en[std::size_t(i)]) + std::size_t(c)];
            const bool tet = model.solids[std::size_t(e)].isTetrahedron();
            // LS-DYNA's tetrahedron N1 N2 N3 N4 N4 N4 N4 N4 is not a degenerate trilinear hex
            // (its bottom face would be N1 N2 N3 N4): as a hex it is N1 N2 N3 N3 N4 N4 N4 N4.
            if (tet) X = {X[0], X[1], X[2], X[2], X[3], X[3], X[3], X[3]};
            const HexShape sh = hexShape(X);
            KOPPLA_CHECK(std::isfinite(sh.volume) && sh.volume > 0.0,
                         "*ELEMENT_SOLID {}: the element is inverted or has zero volume (V = {:g})",
                         elementIds[std::size_t(e)], sh.volume);
            KOPPLA_CHECK(tet || sh.minCornerJacobian > 0.0,
                         "*ELEMENT_SOLID {}: the element is inverted at a corner (negative Jacobian)",
                         elementIds[std::size_t(e)]);
            KOPPLA_CHECK(!(elform == 10 && !tet && !rigid),
                         "*ELEMENT_SOLID {}: part {} has ELFORM 10 but the element is not a tetrahedron",
                         elementIds[std::size_t(e)], pid);
            elementVolumes[std::size_t(e)] = sh.volume;
            elementBulk[std::size_t(e)] = ec.bulk;
            const double m = mat->rho * sh.volume;
            if (tet) {
                for (int i = 0; i < 4; ++i) mass[std::size_t(en[std::size_t(i)])] += 0.25 * m;
                tets.push_back(e);
            } else {
                for (int i = 0; i < 8; ++i) mass[std::size_t(en[std::size_t(i)])] += 0.125 * m;
                hexes.push_back(e);
            }
            hgScale[std::size_t(e)] = sh.gradSum / sh.volume;
        }
        if (rigid) {
            RigidBody body;
            body.part = pid;
            std::vector<std::array<Vec3, 8>> X;
            std::vector<double> rho;
            for (int e : elems) {
                std::array<Vec3, 8> xe;
                for (int i = 0; i < 8; ++i)
                    for (int c = 0; c < 3; ++c)
                        xe[std::size_t(i)][std::size_t(c)] = x0[3 * std::size_t(elementNodes[std::size_t(e)][std::size_t(i)]) + std::size_t(c)];
                if (model.solids[std::size_t(e)].isTetrahedron()) xe = {xe[0], xe[1], xe[2], xe[2], xe[3], xe[3], xe[3], xe[3]};
                X.push_back(xe);
                rho.push_back(mat->rho);
            }
            integrateRigidBody(body, X, rho);
            if (mat->cmo == 1) {
                body.fixedT = translationMask(mat->con1);
                body.fixedR = translationMask(mat->con2);
            } else {
                KOPPLA_CHECK(mat->cmo == 0, "*MAT_RIGID {}: CMO {} is not supported (0 or 1)", mat->id, mat->cmo);
            }
            const int b = int(bodies.size());
            for (int n : partNodes(pid)) {
                KOPPLA_CHECK(nodeBody[std::size_t(n)] < 0 || nodeBody[std::size_t(n)] == b,
                             "*MAT_RIGID: node {} belongs to two rigid parts ({} and {})",
                             nodeIds[std::size_t(n)], bodies[std::size_t(nodeBody[std::size_t(n)])].part, pid);
                nodeBody[std::size_t(n)] = b;
                body.nodes.push_back(n);
                for (int c = 0; c < 3; ++c)
                    body.offsets0.push_back(x0[3 * std::size_t(n) + std::size_t(c)] - body.centre0[std::size_t(c)]);
            }
            bodies.push_back(std::move(body));
            continue;
        }

        // Hourglass control of the part.
        int ihq = model.control.ihq == 0 ? 1 : model.control.ihq;
        double qm = model.control.qh;
        if (part->hourglass != 0) {
            const Hourglass* hg = findId(model.hourglasses, part->hourglass);
            KOPPLA_CHECK(hg, "*PART {}: hourglass {} does not exist", pid, part->hourglass);
            if (hg->ihq != 0) ihq = hg->ihq;
            qm = hg->qm;
        }
        HourglassKind hk = HourglassKind::None;
        if (elform == 1 && !hexes.empty()) {
            if (ihq == 1) hk = HourglassKind::StandardViscous;
            else if (ihq == 2 || ihq == 3) hk = HourglassKind::FbViscous;
            else if (ihq == 4 || ihq == 5) hk = HourglassKind::FbStiffness;
            else KOPPLA_CHECK(false, "*PART {}: hourglass type IHQ {} is not supported (1-5)", pid, ihq);
            if (qm == 0.0) hk = HourglassKind::None;
        }

        auto makeGroup = [&](ElementKind kind, const std::vector<int>& list) {
            if (list.empty()) return;
            ElementGroup g;
            g.kind = kind;
            g.partIndex = pid;
            g.material = ec;
            g.hourglass = kind == ElementKind::Hex8Reduced ? hk : HourglassKind::None;
            g.hourglassQm = qm;
            const auto sd = stiffDamping.find(pid);
            g.stiffnessDamping = sd != stiffDamping.end() ? sd->second : 0.0;
            double alphaSum = 0.0;
            const auto fd = freqDamping.find(pid);
            if (fd != freqDamping.end()) {
                const MaxwellBranches br = fitFrequencyRangeDamping(fd->second->cdamp, fd->second->flow, fd->second->fhigh);
                g.branchAlpha = br.alpha;
                g.branchTau = br.tau;
                for (double a : br.alpha) alphaSum += a;
            }
            g.stepWaveSpeed = ec.waveSpeed * std::sqrt(1.0 + alphaSum);
            g.nodesPerElement = kind == ElementKind::Tet4 ? 4 : 8;
            g.stressPerLane = kind == ElementKind::Hex8SelectiveReduced ? 49 : 6;
            buildBlocks(g, list, elementNodes, x0, partitionCount);
            if (partitionCount > 1 && !g.nodeOrder)
                options.logger.warning(fmt::format(
                    "fe: the nodes of part {} are not numbered coherently (its median element spans more "
                    "than {} node indices): the {} threads will share the nodes' cache lines; renumber "
                    "them (fe::renumberNodes, as koppla fe run does)",
                    pid, kCoherentNodeSpan, partitionCount));
            const int gi = int(groups.size());
            for (int b = 0; b < g.blockCount; ++b)
                for (int l = 0; l < kLanes; ++l) {
                    const int e = g.elements[std::size_t(b) * kLanes + std::size_t(l)];
                    if (e < 0) continue;
                    elementGroup[std::size_t(e)] = gi;
                    elementSlot[std::size_t(e)] = b * kLanes + l;
                    const double V = elementVolumes[std::size_t(e)];
                    double& coef = g.hourglassCoef[std::size_t(b) * kLanes + std::size_t(l)];
                    // IHQ 1-3 (LS-DYNA's viscous form): a = QM rho c V^{2/3} / 4; IHQ 4-5: an
                    // elastic stiffness QM 2 mu sum_I |b_I|^2 / (8 V), b_I = V grad N_I, i.e.
                    // QM 2 mu sum_k |g_k|^2 / (64 V) (Flanagan & Belytschko's shear-modulus
                    // scaling; at QM = 0.1 a cube's hourglass stiffness is 0.69 of its exact
                    // bending stiffness, docs/theory/fe.md), from the initial shape.
                    if (g.hourglass == HourglassKind::FbStiffness)
                        coef = qm * 2.0 * ec.mu * hgScale[std::size_t(e)] / 64.0;
                    else
                        coef = qm * ec.rho * ec.waveSpeed * std::cbrt(V * V) / 4.0;
                }
            groups.push_back(std::move(g));
        };
        if (elform == 2) makeGroup(ElementKind::Hex8SelectiveReduced, hexes);
        else makeGroup(ElementKind::Hex8Reduced, hexes);
        makeGroup(ElementKind::Tet4, tets);
    }
    invMass.resize(mass.size());
    for (std::size_t i = 0; i < mass.size(); ++i) invMass[i] = mass[i] > 0.0 ? 1.0 / mass[i] : 0.0;
    for (int i = 0; i < nodeCount; ++i)
        if (nodeBody[std::size_t(i)] < 0) freeNodes.push_back(i);
}

// Every group's blocks are cut into one contiguous run per thread (partitionBegin: buildBlocks
// cuts them equally, balancePartitions moves the cuts) and each node that two partitions share
// gets a slot per partition, so that threads never add to the same force triple; elementForces
// sums the slots in partition order. The result depends on the cuts only through that order of
// the sums at shared nodes. Called again when the cuts move, at the start of a cycle (f is zero).
void Solver::Impl::buildPartitions() {
    const int parts = partitionCount;
    partitionResults.assign(std::size_t(parts), PartitionResult{});
    f.assign(3 * std::size_t(nodeCount), 0.0);
    sharedNodes.clear();
    sharedSlots.clear();
    sharedSlotBegin.assign(1, 0);
    sharedBegin.assign(std::size_t(parts) + 1, 0);
    std::sort(freeNodes.begin(), freeNodes.end()); // node order within each owner's run
    freeBegin = {0, int(freeNodes.size())};
    if (parts == 1) return;
    std::vector<std::uint64_t> touched(std::size_t(nodeCount), 0);
    auto forEntries = [&](auto&& fn) {
        for (auto& g : groups) {
            const std::size_t perBlock = std::size_t(g.nodesPerElement) * kLanes;
            for (int p = 0; p < parts; ++p)
                for (int b = g.partitionBegin[std::size_t(p)]; b < g.partitionBegin[std::size_t(p) + 1]; ++b)
                    for (std::size_t i = std::size_t(b) * perBlock; i < std::size_t(b + 1) * perBlock; ++i) fn(g, p, i);
        }
    };
    forEntries([&](ElementGroup& g, int p, std::size_t i) { touched[std::size_t(g.nodes[i])] |= std::uint64_t(1) << p; });
    // A node's owner sums the node's slots and updates the node; it is a partition that touches
    // it, so each thread updates nodes its elements wrote (still in its cache). Which one: the
    // node index is cut into one range per partition, at the middle of the overlap between
    // partition p-1's highest and partition p's lowest node, and a node goes to its range's
    // partition if that touches it, else to the first that does (a node of no element: to its
    // range's). So the shared nodes at a cut are split between the two threads by index, the
    // nodal loops get even shares, and only the line at the cut is written by both.
    std::vector<int> lowest(std::size_t(parts), nodeCount), highest(std::size_t(parts), -1);
    for (int n = 0; n < nodeCount; ++n)
        for (std::uint64_t m = touched[std::size_t(n)]; m; m &= m - 1) {
            const auto q = std::size_t(__builtin_ctzll(m));
            lowest[q] = std::min(lowest[q], n);
            highest[q] = std::max(highest[q], n);
        }
    std::vector<int> rangeBegin(std::size_t(parts), 0); // partition p's range: [rangeBegin[p], rangeBegin[p+1])
    for (int p = 1; p < parts; ++p) {
        const int lo = lowest[std::size_t(p)]; // nodeCount for a partition without nodes
        const int hi = highest[std::size_t(p) - 1] >= 0 ? highest[std::size_t(p) - 1] : rangeBegin[std::size_t(p) - 1];
        rangeBegin[std::size_t(p)] = std::max(rangeBegin[std::size_t(p) - 1], (lo + hi + 1) / 2);
    }
    const auto owner = [&](int n) {
        const int home = int(std::upper_bound(rangeBegin.begin(), rangeBegin.end(), n) - rangeBegin.begin()) - 1;
        const std::uint64_t mask = touched[std::size_t(n)];
        if (!mask || (mask >> home & 1u)) return home;
        return __builtin_ctzll(mask);
    };
    auto groupByOwner = [&](std::vector<int>& list, std::vector<int>& begin) {
        std::vector<std::vector<int>> of(static_cast<std::size_t>(parts));
        for (int n : list) of[std::size_t(owner(n))].push_back(n);
        list.clear();
        begin.assign(1, 0);
        for (const auto& part : of) {
            list.insert(list.end(), part.begin(), part.end());
            begin.push_back(int(list.size()));
        }
    };
    // Shared nodes: touched by two or more partitions, or within 3 indices (72 bytes of f) of a
    // node another partition touches, so that no two threads add to triples in the same 64-byte
    // cache line (on a structured mesh every row of nodes crosses the partition boundary; without
    // this margin the lines there bounced between the cores at every element's scatter).
    for (int n = 0; n < nodeCount; ++n) {
        std::uint64_t near = 0;
        for (int m = std::max(0, n - 3); m <= std::min(nodeCount - 1, n + 3); ++m) near |= touched[std::size_t(m)];
        if (touched[std::size_t(n)] && __builtin_popcountll(near) >= 2) sharedNodes.push_back(n);
    }
    groupByOwner(sharedNodes, sharedBegin);
    // Slots: each partition's contiguous, starting on a fresh cache line (so that two threads
    // never write the same line), in node order within the partition.
    std::vector<int> slotCount(std::size_t(parts), 0), sharedIndex(std::size_t(nodeCount), -1);
    for (std::size_t k = 0; k < sharedNodes.size(); ++k) {
        sharedIndex[std::size_t(sharedNodes[k])] = int(k);
        for (int p = 0; p < parts; ++p)
            if (touched[std::size_t(sharedNodes[k])] >> p & 1u) ++slotCount[std::size_t(p)];
    }
    std::vector<int> next(std::size_t(parts), 0);
    int slots = 0;
    for (int p = 0; p < parts; ++p) {
        next[std::size_t(p)] = slots;
        slots += (slotCount[std::size_t(p)] + 7) / 8 * 8; // 8 triples: whole 64-byte lines
    }
    std::vector<int> slotOf(sharedNodes.size() * std::size_t(parts), -1); // [shared node][partition]
    for (int p = 0; p < parts; ++p)
        for (std::size_t k = 0; k < sharedNodes.size(); ++k)
            if (touched[std::size_t(sharedNodes[k])] >> p & 1u) slotOf[k * std::size_t(parts) + std::size_t(p)] = next[std::size_t(p)]++;
    for (std::size_t k = 0; k < sharedNodes.size(); ++k) {
        for (int p = 0; p < parts; ++p)
            if (slotOf[k * std::size_t(parts) + std::size_t(p)] >= 0) sharedSlots.push_back(slotOf[k * std::size_t(parts) + std::size_t(p)]);
        sharedSlotBegin.push_back(int(sharedSlots.size()));
    }
    for (auto& g : groups) g.scatterNodes = g.nodes;
    forEntries([&](ElementGroup& g, int p, std::size_t i) {
        const int k = sharedIndex[std::size_t(g.nodes[i])];
        if (k >= 0) g.scatterNodes[i] = nodeCount + slotOf[std::size_t(k) * std::size_t(parts) + std::size_t(p)];
    });
    f.assign(3 * (std::size_t(nodeCount) + std::size_t(slots)), 0.0);
    groupByOwner(freeNodes, freeBegin);
}

void Solver::Impl::buildConstraints() {
    for (int i = 0; i < nodeCount; ++i) fixed[std::size_t(i)] |= translationMask(model.nodes[std::size_t(i)].tc);
    for (const Spc& s : model.spcs) {
        std::uint8_t m = 0;
        for (int c = 0; c < 3; ++c)
            if (s.dof[std::size_t(c)]) m |= std::uint8_t(1u << c);
        if (s.nodeSet != 0) {
            for (int id : nodeSet(s.nodeSet, "*BOUNDARY_SPC_SET").nodes) fixed[std::size_t(nodeOf(id, "*BOUNDARY_SPC_SET"))] |= m;
        } else {
            fixed[std::size_t(nodeOf(s.node, "*BOUNDARY_SPC_NODE"))] |= m;
        }
    }
    for (int i = 0; i < nodeCount; ++i)
        if (fixed[std::size_t(i)] && nodeBody[std::size_t(i)] >= 0)
            options.logger.warning(fmt::format("fe: the SPC on node {} of rigid part {} is ignored (use CMO)",
                                               nodeIds[std::size_t(i)], bodies[std::size_t(nodeBody[std::size_t(i)])].part));

    for (const PrescribedMotion& pm : model.motions) {
        const char* card = pm.target == PrescribedMotion::Target::RigidPart ? "*BOUNDARY_PRESCRIBED_MOTION_RIGID"
                           : pm.target == PrescribedMotion::Target::Node    ? "*BOUNDARY_PRESCRIBED_MOTION_NODE"
                                                                              : "*BOUNDARY_PRESCRIBED_MOTION_SET";
        KOPPLA_CHECK(pm.vad >= 0 && pm.vad <= 2, "{} {}: VAD {} is not supported (0, 1, 2)", card, pm.id, pm.vad);
        NodeMotion nm;
        nm.vad = pm.vad;
        nm.curve = curve(pm.curve, card);
        nm.sf = pm.sf;
        nm.birth = pm.birth;
        nm.death = pm.death;
        if (pm.target == PrescribedMotion::Target::RigidPart) {
            KOPPLA_CHECK((pm.dof >= 1 && pm.dof <= 3) || (pm.dof >= 5 && pm.dof <= 7),
                         "{} {}: DOF {} is not supported (1-3, 5-7)", card, pm.id, pm.dof);
            int b = -1;
            for (std::size_t i = 0; i < bodies.size(); ++i)
                if (bodies[i].part == pm.id) b = int(i);
            KOPPLA_CHECK(b >= 0, "{}: part {} is not a rigid part", card, pm.id);
            KOPPLA_CHECK(pm.vad != 2 || pm.dof <= 3, "{} {}: prescribed rotation angles (VAD 2) are not supported", card, pm.id);
            nm.body = b;
            nm.dof = pm.dof <= 3 ? pm.dof - 1 : pm.dof - 2;
            motions.push_back(nm);
            continue;
        }
        KOPPLA_CHECK(pm.dof >= 1 && pm.dof <= 3, "{} {}: DOF {} is not supported for nodes (1, 2, 3)", card, pm.id, pm.dof);
        nm.dof = pm.dof - 1;
        std::vector<int> ids;
        if (pm.target == PrescribedMotion::Target::Node) ids.push_back(pm.id);
        else ids = nodeSet(pm.id, card).nodes;
        for (int id : ids) {
            nm.node = nodeOf(id, card);
            KOPPLA_CHECK(nodeBody[std::size_t(nm.node)] < 0, "{}: node {} belongs to a rigid part (use _RIGID)", card, id);
            motions.push_back(nm);
        }
    }
    if (!motions.empty()) external = true;
}

void Solver::Impl::buildInitialVelocities() {
    for (const InitialVelocity& iv : model.initialVelocities) {
        std::vector<int> nodes;
        const char* card = "*INITIAL_VELOCITY";
        if (iv.allNodes) { // *INITIAL_VELOCITY with NSID 0, *INITIAL_VELOCITY_GENERATION with ID 0
            nodes.resize(std::size_t(nodeCount));
            for (int n = 0; n < nodeCount; ++n) nodes[std::size_t(n)] = n;
        } else if (iv.nodeSet != 0) {
            for (int id : nodeSet(iv.nodeSet, card).nodes) nodes.push_back(nodeOf(id, card));
        } else if (iv.node != 0) {
            nodes.push_back(nodeOf(iv.node, "*INITIAL_VELOCITY_NODE"));
        } else {
            std::vector<int> parts;
            if (iv.partSet != 0) {
                const PartSet* ps = findId(model.partSets, iv.partSet);
                KOPPLA_CHECK(ps, "*INITIAL_VELOCITY_GENERATION: part set {} does not exist", iv.partSet);
                parts = ps->parts;
            } else {
                KOPPLA_CHECK(findId(model.parts, iv.part), "*INITIAL_VELOCITY_GENERATION: part {} does not exist", iv.part);
                parts.push_back(iv.part);
            }
            std::vector<std::uint8_t> seen(std::size_t(nodeCount), 0);
            for (int p : parts)
                for (int n : partNodes(p))
                    if (!seen[std::size_t(n)]) {
                        seen[std::size_t(n)] = 1;
                        nodes.push_back(n);
                    }
        }
        std::vector<std::uint8_t> exempt; // only when there is an exempted set (cards per node are common)
        if (iv.exemptNodeSet != 0) {
            exempt.assign(std::size_t(nodeCount), 0);
            for (int id : nodeSet(iv.exemptNodeSet, card).nodes) exempt[std::size_t(nodeOf(id, card))] = 1;
        }
        for (int n : nodes) {
            double* vn = &v[3 * std::size_t(n)];
            if (!exempt.empty() && exempt[std::size_t(n)]) {
                for (int c = 0; c < 3; ++c) vn[c] = iv.exemptV[std::size_t(c)];
                continue;
            }
            // v + omega x (x - centre): the GENERATION form; omega = 0 for the plain cards.
            const double r[3] = {x0[3 * std::size_t(n)] - iv.centre[0], x0[3 * std::size_t(n) + 1] - iv.centre[1],
                                 x0[3 * std::size_t(n) + 2] - iv.centre[2]};
            const auto& w = iv.omega;
            vn[0] = iv.v[0] + w[1] * r[2] - w[2] * r[1];
            vn[1] = iv.v[1] + w[2] * r[0] - w[0] * r[2];
            vn[2] = iv.v[2] + w[0] * r[1] - w[1] * r[0];
        }
    }
    for (int i = 0; i < nodeCount; ++i)
        for (int c = 0; c < 3; ++c)
            if (fixed[std::size_t(i)] & (1u << c)) v[3 * std::size_t(i) + std::size_t(c)] = 0.0;
    for (auto& b : bodies) {
        b.setVelocityFromNodes(v, mass, x);
        for (int c = 0; c < 3; ++c) {
            if (b.fixedT & (1u << c)) b.velocity[std::size_t(c)] = 0.0;
            if (b.fixedR & (1u << c)) b.omega[std::size_t(c)] = 0.0;
        }
        b.syncMomentum();
        b.advancePosition(0.0, x, v); // nodal velocities of the rigid field
    }
}

} // namespace koppla::fe
