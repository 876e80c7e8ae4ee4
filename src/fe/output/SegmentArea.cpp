#include "fe/output/SegmentArea.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <unordered_map>

namespace koppla::fe {

namespace {

Vec3 sub(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double norm(const Vec3& a) {
    return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

} // namespace

Vec3 segmentAreaVector(const std::array<Vec3, 4>& x, bool triangle) {
    const Vec3 c = triangle ? cross(sub(x[1], x[0]), sub(x[2], x[0]))
                            : cross(sub(x[2], x[0]), sub(x[3], x[1]));
    return {0.5 * c[0], 0.5 * c[1], 0.5 * c[2]};
}

double segmentArea(const std::array<Vec3, 4>& x, bool triangle) {
    if (triangle) return norm(segmentAreaVector(x, true));
    // Bilinear map x(xi, eta) = sum N_a x_a over [-1, 1]^2, N_a = (1 + xi_a xi)(1 + eta_a eta)/4.
    constexpr double kXi[4] = {-1, 1, 1, -1}, kEta[4] = {-1, -1, 1, 1};
    const double g = 1.0 / std::sqrt(3.0);
    double area = 0.0;
    for (const double xi : {-g, g})
        for (const double eta : {-g, g}) {
            Vec3 dxi{}, deta{};
            for (int a = 0; a < 4; ++a)
                for (int k = 0; k < 3; ++k) {
                    dxi[k] += 0.25 * kXi[a] * (1 + kEta[a] * eta) * x[a][k];
                    deta[k] += 0.25 * kEta[a] * (1 + kXi[a] * xi) * x[a][k];
                }
            area += norm(cross(dxi, deta)); // Gauss weights 1
        }
    return area;
}

std::vector<SegmentSetReport> segmentSetReports(const Model& model) {
    std::unordered_map<int, std::size_t> nodeIndex;
    nodeIndex.reserve(model.nodes.size());
    for (std::size_t i = 0; i < model.nodes.size(); ++i) nodeIndex.emplace(model.nodes[i].id, i);
    std::vector<SegmentSetReport> out;
    out.reserve(model.segmentSets.size());
    for (const SegmentSet& set : model.segmentSets) {
        SegmentSetReport r;
        r.id = set.id;
        r.title = set.title;
        r.segments = set.segments.size();
        for (const auto& seg : set.segments) {
            std::array<Vec3, 4> x{};
            for (int a = 0; a < 4; ++a) {
                const auto n = nodeIndex.find(seg[a]);
                KOPPLA_CHECK(n != nodeIndex.end(), "segment set {}: node {} is not a *NODE", set.id,
                             seg[a]);
                x[a] = model.nodes[n->second].x;
            }
            const bool triangle = seg[3] == seg[2];
            const Vec3 v = segmentAreaVector(x, triangle);
            for (int k = 0; k < 3; ++k) r.areaVector[k] += v[k];
            r.area += segmentArea(x, triangle);
        }
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace koppla::fe
