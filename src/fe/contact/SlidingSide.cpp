#include "fe/contact/SlidingSide.hpp"

#include "fe/contact/PenaltyLaw.hpp"
#include "fe/contact/SegmentGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace koppla::fe::contact {

namespace {
V3 at(const std::vector<double>& a, int i) {
    return {a[3 * i], a[3 * i + 1], a[3 * i + 2]};
}
} // namespace

void SlidingSide::search(const std::vector<double>& xL, double margin, int threads) {
    const auto nSeg = static_cast<std::int64_t>(segments.size());
    const auto nNode = static_cast<std::int64_t>(nodes.size());
    _boxes.resize(6 * segments.size());
    _points.resize(3 * nodes.size());
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t s = 0; s < nSeg; ++s) {
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        for (const int n : segments[s])
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], xL[3 * n + a]);
                hi[a] = std::max(hi[a], xL[3 * n + a]);
            }
        const double diag =
            std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
        // Reach (docs/theory/contact.md §4): a node in contact lies within the depth limit plus
        // the parametric tolerance band of the segment; until the next search every node moves
        // less than `margin`, so the box grows by margin per side and the node by margin.
        const double reach =
            segmentDepth[s] + 2.0 * tolerance * (diag + 2.0 * margin) + 3.0 * margin;
        for (int a = 0; a < 3; ++a) {
            _boxes[6 * s + a] = lo[a] - reach;
            _boxes[6 * s + 3 + a] = hi[a] + reach;
        }
    }
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t i = 0; i < nNode; ++i)
        for (int a = 0; a < 3; ++a) _points[3 * i + a] = xL[3 * nodes[i] + a];
    _search.run(_boxes, _points, threads);
    _segment.assign(nodes.size(), -1);
    _N.resize(nodes.size());
    _normal.resize(nodes.size());
    _fp.assign(nodes.size(), 0.0);
    _fd.assign(nodes.size(), 0.0);
}

void SlidingSide::compute(const std::vector<double>& xL, const std::vector<double>& vNow,
                          const std::vector<double>& vPredicted,
                          const std::vector<double>& mL, double dt, int threads) {
    const auto nNode = static_cast<std::int64_t>(nodes.size());
    // No candidate pair since the last search (the surfaces are apart by more than the reach):
    // no node can be in contact until the next search, so there is nothing to compute.
    if (_search.pairCount() == 0) {
        std::fill(_segment.begin(), _segment.end(), -1);
        return;
    }
    // Node normals: the area-weighted mean of the own segments' normals (fixed order), for the
    // nodes that have candidates.
    if (_slot.size() != mL.size()) {
        _slot.assign(mL.size(), -1);
        for (std::size_t i = 0; i < nodes.size(); ++i) _slot[nodes[i]] = static_cast<int>(i);
    }
    _nodeNormal.assign(nodes.size(), {0.0, 0.0, 0.0});
    for (const auto& sn : ownSegments) {
        const int count = sn[3] == sn[2] ? 3 : 4;
        bool wanted = false;
        for (int j = 0; j < count && !wanted; ++j)
            wanted = !_search.candidates(std::size_t(_slot[sn[j]])).empty();
        if (!wanted) continue;
        SegmentPoints pts;
        pts.tri = count == 3;
        for (int j = 0; j < 4; ++j) pts.c[j] = at(xL, sn[j]);
        const V3 n = segmentNormalVector(pts);
        for (int j = 0; j < count; ++j) {
            auto& a = _nodeNormal[_slot[sn[j]]];
            a = add(a, n);
        }
    }
    for (auto& n : _nodeNormal) {
        const double l = norm(n);
        if (l > 0.0) n = scale(n, 1.0 / l);
    }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
    for (std::int64_t i = 0; i < nNode; ++i) {
        const int node = nodes[i];
        const V3 p = at(xL, node);
        int best = -1;
        double bestDepth = 0.0;
        Projection bestProj;
        bool bestTri = false;
        for (const int s : _search.candidates(static_cast<std::size_t>(i))) {
            const auto& sn = segments[s];
            if (sn[0] == node || sn[1] == node || sn[2] == node || sn[3] == node) continue;
            SegmentPoints pts;
            pts.tri = sn[3] == sn[2];
            for (int j = 0; j < 4; ++j) pts.c[j] = at(xL, sn[j]);
            // Cheap rejection before the projection: a node that can be in contact (or closer
            // than the depth limit in front) lies within the segment's current box inflated by
            // the depth limit and the parametric band.
            double lo[3], hi[3];
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(std::min(pts.c[0][a], pts.c[1][a]),
                                 std::min(pts.c[2][a], pts.c[3][a]));
                hi[a] = std::max(std::max(pts.c[0][a], pts.c[1][a]),
                                 std::max(pts.c[2][a], pts.c[3][a]));
            }
            const double ext = (hi[0] - lo[0]) + (hi[1] - lo[1]) + (hi[2] - lo[2]);
            const double reach = segmentDepth[s] + 2.0 * tolerance * ext;
            if (p[0] < lo[0] - reach || p[0] > hi[0] + reach || p[1] < lo[1] - reach ||
                p[1] > hi[1] + reach || p[2] < lo[2] - reach || p[2] > hi[2] + reach)
                continue;
            const Projection pr = projectOnSegment(pts, p, tolerance);
            if (!pr.inside || dot(pr.normal, _nodeNormal[i]) > -facing) continue;
            // The closest facing segment (smallest |gap|) tells inside from outside: a node just
            // above a face is also "behind" the extended planes of the side faces, but farther
            // from them (and those do not face it).
            if (best < 0 || std::fabs(pr.gap) < std::fabs(bestProj.gap)) {
                best = s;
                bestProj = pr;
                bestTri = pts.tri;
            }
        }
        if (best >= 0) {
            bestDepth = -bestProj.gap;
            if (bestDepth < 0.0 || bestDepth > segmentDepth[best]) best = -1;
        }
        _segment[i] = best;
        if (best < 0) {
            _fp[i] = _fd[i] = 0.0;
            continue;
        }
        const auto N = clampedShapeFunctions(bestTri, bestProj.xi, bestProj.eta);
        const auto& sn = segments[best];
        double ms = 0.0;
        for (int j = 0; j < 4; ++j) ms += N[j] * mL[sn[j]];
        const double k =
            stableStiffness(std::min(segmentStiffness[best], nodeStiffness[i]), mL[node], ms, dt);
        const double c = dampingCoefficient(vdc, k, mL[node], ms);
        double damper = 0.0;
        if (c > 0.0) {
            // The normal relative velocity (node minus segment point) in a velocity field.
            const auto normalVelocity = [&](const std::vector<double>& v) {
                V3 vs{0, 0, 0};
                for (int j = 0; j < 4; ++j) vs = add(vs, scale(at(v, sn[j]), N[j]));
                return dot(sub(at(v, node), vs), bestProj.normal);
            };
            // At the end of the step without contact forces, plus the pair's spring, dt k d / m*.
            const double vStar = normalVelocity(vPredicted) +
                                 dt * k * bestDepth * (mL[node] + ms) / (mL[node] * ms);
            damper = dampingForce(c, normalVelocity(vNow), vStar, mL[node], ms, dt);
        }
        const NormalForce f = normalForce(k, bestDepth, damper);
        _N[i] = N;
        _normal[i] = bestProj.normal;
        _fp[i] = f.penalty;
        _fd[i] = f.damping;
    }
}

void SlidingSide::scatter(std::vector<double>& fp, std::vector<double>& fd) const {
    // Node force +f n (out of the segment's solid); the segment nodes take -N_j f n: zero net
    // force.
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const int s = _segment[i];
        if (s < 0) continue;
        const auto& n = _normal[i];
        const int node = nodes[i];
        for (int a = 0; a < 3; ++a) {
            fp[3 * node + a] += _fp[i] * n[a];
            fd[3 * node + a] += _fd[i] * n[a];
        }
        const auto& sn = segments[s];
        const int count = sn[3] == sn[2] ? 3 : 4;
        for (int j = 0; j < count; ++j)
            for (int a = 0; a < 3; ++a) {
                fp[3 * sn[j] + a] -= _N[i][j] * _fp[i] * n[a];
                fd[3 * sn[j] + a] -= _N[i][j] * _fd[i] * n[a];
            }
    }
}

std::size_t SlidingSide::activeCount() const {
    return static_cast<std::size_t>(
        std::count_if(_segment.begin(), _segment.end(), [](int s) { return s >= 0; }));
}

} // namespace koppla::fe::contact
