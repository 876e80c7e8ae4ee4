#include "fe/output/ModelCheck.hpp"

#include "core/Error.hpp"
#include "fe/output/ElementQuality.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace koppla::fe {

namespace {

template <class T>
std::unordered_map<int, std::size_t> indexById(const std::vector<T>& items) {
    std::unordered_map<int, std::size_t> index;
    index.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) index.emplace(items[i].id, i);
    return index;
}

constexpr std::size_t kInvertedListed = 10;

} // namespace

ModelReport checkModel(const Model& model, std::size_t criticalCount) {
    ModelReport r;
    r.nodes = model.nodes.size();
    r.tssfac = model.control.tssfac > 0.0 ? model.control.tssfac : 0.9;

    const auto nodeIndex = indexById(model.nodes);
    const auto partIndex = indexById(model.parts);
    const auto sectionIndex = indexById(model.sections);
    const auto materialIndex = indexById(model.materials);

    std::vector<double> partWaveSpeed(model.parts.size(), 0.0);
    std::vector<Vec3> partMoment(model.parts.size(), Vec3{});
    r.parts.reserve(model.parts.size());
    for (std::size_t p = 0; p < model.parts.size(); ++p) {
        const Part& part = model.parts[p];
        PartReport pr;
        pr.id = part.id;
        pr.title = part.title;
        pr.section = part.section;
        pr.material = part.material;
        const auto s = sectionIndex.find(part.section);
        KOPPLA_CHECK(s != sectionIndex.end(), "part {}: SECID {} is not a *SECTION_SOLID", part.id,
                     part.section);
        pr.elform = model.sections[s->second].elform;
        const auto m = materialIndex.find(part.material);
        KOPPLA_CHECK(m != materialIndex.end(), "part {}: MID {} is not a material", part.id,
                     part.material);
        const Material& mat = model.materials[m->second];
        pr.rigid = mat.kind == Material::Kind::Rigid;
        pr.rho = mat.rho;
        pr.E = mat.E;
        pr.nu = mat.nu;
        partWaveSpeed[p] = pr.rigid ? 0.0 : dilatationalWaveSpeed(mat.E, mat.nu, mat.rho);
        r.parts.push_back(pr);
    }

    std::vector<ElementStep> steps;
    steps.reserve(model.solids.size());
    QualityReport& q = r.quality;
    q.scaledJacobianMin = model.solids.empty() ? 0.0 : 2.0;
    double aspectSum = 0.0;
    Vec3 moment{};
    for (const SolidElement& e : model.solids) {
        const auto p = partIndex.find(e.part);
        KOPPLA_CHECK(p != partIndex.end(), "element {}: PID {} is not a *PART", e.id, e.part);
        Corners x;
        for (int a = 0; a < 8; ++a) {
            const auto n = nodeIndex.find(e.nodes[a]);
            KOPPLA_CHECK(n != nodeIndex.end(), "element {}: N{} = {} is not a *NODE", e.id, a + 1,
                         e.nodes[a]);
            x[a] = model.nodes[n->second].x;
        }
        const bool tet = e.isTetrahedron();
        const ElementGeometry g = elementGeometry(x, tet);
        PartReport& pr = r.parts[p->second];
        (tet ? pr.tets : pr.hexes) += 1;
        (tet ? r.tets : r.hexes) += 1;

        // An inverted element still has its material: its mass counts with |V|.
        pr.volume += std::fabs(g.volume);
        const double mass = pr.rho * std::fabs(g.volume);
        pr.mass += mass;
        for (int c = 0; c < 3; ++c) partMoment[p->second][c] += mass * g.centroid[c];

        aspectSum += g.aspectRatio;
        if (q.aspectRatioWorst == 0 || g.aspectRatio > q.aspectRatioMax) {
            q.aspectRatioMax = g.aspectRatio;
            q.aspectRatioWorst = e.id;
        }
        if (g.scaledJacobian < q.scaledJacobianMin) {
            q.scaledJacobianMin = g.scaledJacobian;
            q.scaledJacobianWorst = e.id;
        }
        if (g.aspectRatio > kHighAspectRatio) ++q.highAspect;
        if (g.scaledJacobian < kPoorScaledJacobian) ++q.poorJacobian;
        if (g.scaledJacobian <= 0.0 || g.volume <= 0.0) {
            ++q.inverted;
            if (q.invertedElements.size() < kInvertedListed) q.invertedElements.push_back(e.id);
        }

        const double c = partWaveSpeed[p->second];
        if (c > 0.0 && g.characteristicLength > 0.0)
            steps.push_back({e.id, e.part, g.characteristicLength, c, g.characteristicLength / c});
    }
    if (!model.solids.empty()) q.aspectRatioMean = aspectSum / double(model.solids.size());

    for (std::size_t p = 0; p < r.parts.size(); ++p) {
        PartReport& pr = r.parts[p];
        r.totalMass += pr.mass;
        for (int c = 0; c < 3; ++c) {
            moment[c] += partMoment[p][c];
            pr.centre[c] = pr.mass != 0.0 ? partMoment[p][c] / pr.mass : 0.0;
        }
    }
    for (int c = 0; c < 3; ++c) r.centre[c] = r.totalMass != 0.0 ? moment[c] / r.totalMass : 0.0;

    const std::size_t n = std::min(criticalCount, steps.size());
    std::partial_sort(steps.begin(), steps.begin() + std::ptrdiff_t(n), steps.end(),
                      [](const ElementStep& a, const ElementStep& b) {
                          return a.step < b.step || (a.step == b.step && a.element < b.element);
                      });
    r.critical.assign(steps.begin(), steps.begin() + std::ptrdiff_t(n));
    if (!r.critical.empty()) {
        r.criticalStep = r.critical.front().step;
        r.timeStep = r.tssfac * r.criticalStep;
    }
    r.segmentSets = segmentSetReports(model);
    return r;
}

} // namespace koppla::fe
