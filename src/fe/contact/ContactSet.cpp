#include "fe/contact/ContactSet.hpp"

#include "core/Error.hpp"
#include "fe/contact/PenaltyLaw.hpp"
#include "fe/contact/SegmentGeometry.hpp"
#include "fe/contact/SlidingSide.hpp"
#include "fe/contact/SurfaceBuilder.hpp"
#include "fe/contact/TiedSide.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace koppla::fe {

using namespace contact;

namespace {

// The tie tolerance, relative to the thickness V/A of the element under the segment.
constexpr double kTieTolerance = 0.1;
// Penetrations deeper than this fraction of the element thickness V/A, or of the segment size
// sqrt(A) if smaller, are not treated (a node that far is taken to belong to the other side of
// the solid; the size bound keeps the search reach local for flat elements).
constexpr double kDepthLimit = 0.5;
// Re-search margin, relative to the smallest segment size sqrt(A) of the set.
constexpr double kMarginFactor = 0.1;

// A surface with, per segment, its penalty stiffness and element thickness.
struct Surface {
    SegmentSurface s;
    std::vector<double> stiffness, thickness, size; // k, V / A, sqrt(A) per segment
    double minSize = 0.0;                           // smallest sqrt(A)
};

} // namespace

struct ContactSet::Impl {
    std::vector<int> contactNodes; // local -> global node index
    std::vector<double> xL, vL, vLast, vMean, vPredicted, mL, xPrev, xSearch, fp, fd, fpPrev, fdPrev;
    std::vector<SlidingSide> sliding;
    std::vector<TiedSide> tied;
    double margin = 0.0;
    bool searched = false;
    std::size_t searches = 0, active = 0;
    ContactEnergies energies;
    std::vector<std::string> warnings;

    void build(const Model& model, const ContactMesh& mesh, double slsfac, const Logger& logger);
};

namespace {

std::string contactName(const Contact& c, std::size_t index) {
    const char* kind = c.kind == Contact::Kind::TiedSurfaceToSurface
                           ? "*CONTACT_TIED_SURFACE_TO_SURFACE"
                           : "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE";
    if (c.id > 0) return fmt::format("{} id {}", kind, c.id);
    return fmt::format("{} (contact {} of the model)", kind, index + 1);
}

Surface makeSurface(const Model& model, const ContactMesh& mesh, const SurfaceBuilder& builder,
                    const std::unordered_map<int, int>& nodeIndex, const ContactSurface& cs,
                    const std::string& name, const char* which, double slsfac, double sf) {
    Surface out;
    const auto part = [&](int pid, std::vector<int>& elements) {
        for (std::size_t e = 0; e < mesh.elementParts.size(); ++e)
            if (mesh.elementParts[e] == pid) elements.push_back(static_cast<int>(e));
    };
    if (cs.type == ContactSurface::Type::SegmentSet) {
        const auto it = std::find_if(model.segmentSets.begin(), model.segmentSets.end(),
                                     [&](const SegmentSet& s) { return s.id == cs.id; });
        KOPPLA_CHECK(it != model.segmentSets.end(), "{}: {} segment set {} does not exist", name,
                     which, cs.id);
        std::vector<std::array<int, 4>> segs;
        for (const auto& seg : it->segments) {
            std::array<int, 4> idx{};
            for (int j = 0; j < 4; ++j) {
                const auto n = nodeIndex.find(seg[j]);
                KOPPLA_CHECK(n != nodeIndex.end(), "{}: {} segment set {}: node {} does not exist",
                             name, which, cs.id, seg[j]);
                idx[j] = n->second;
            }
            segs.push_back(idx);
        }
        int bad = -1;
        KOPPLA_CHECK(builder.fromSegments(segs, out.s, bad),
                     "{}: {} segment set {}: segment {} {} {} {} is not a face of a solid element",
                     name, which, cs.id, it->segments[bad][0], it->segments[bad][1],
                     it->segments[bad][2], it->segments[bad][3]);
    } else if (cs.type == ContactSurface::Type::Part || cs.type == ContactSurface::Type::PartSet) {
        std::vector<int> elements;
        if (cs.type == ContactSurface::Type::Part) {
            part(cs.id, elements);
            KOPPLA_CHECK(!elements.empty(), "{}: {} part {} has no solid elements", name, which,
                         cs.id);
        } else {
            const auto it = std::find_if(model.partSets.begin(), model.partSets.end(),
                                         [&](const PartSet& s) { return s.id == cs.id; });
            KOPPLA_CHECK(it != model.partSets.end(), "{}: {} part set {} does not exist", name,
                         which, cs.id);
            for (const int pid : it->parts) part(pid, elements);
            std::sort(elements.begin(), elements.end());
            KOPPLA_CHECK(!elements.empty(), "{}: {} part set {} has no solid elements", name, which,
                         cs.id);
        }
        out.s = builder.exterior(elements);
    } else {
        KOPPLA_CHECK(false, "{}: {} type {} is not supported (0 segment set, 2 part set, 3 part)",
                     name, which, static_cast<int>(cs.type));
    }
    KOPPLA_CHECK(!out.s.segments.empty(), "{}: {} has no segments", name, which);
    out.minSize = 1e300;
    for (std::size_t k = 0; k < out.s.segments.size(); ++k) {
        const int e = out.s.elements[k];
        SegmentPoints pts;
        pts.tri = out.s.segments[k][3] == out.s.segments[k][2];
        for (int j = 0; j < 4; ++j) {
            const int n = out.s.segments[k][j];
            pts.c[j] = {mesh.initialPositions[3 * n], mesh.initialPositions[3 * n + 1],
                        mesh.initialPositions[3 * n + 2]};
        }
        const double area = segmentArea(pts);
        const double volume = mesh.elementVolumes[e], bulk = mesh.elementBulkModuli[e];
        const int eid =
            static_cast<std::size_t>(e) < model.solids.size() ? model.solids[e].id : e + 1;
        KOPPLA_CHECK(area > 0.0, "{}: {}: a segment of element {} has zero area", name, which, eid);
        KOPPLA_CHECK(volume > 0.0 && bulk > 0.0,
                     "{}: {}: element {} needs a positive volume and bulk modulus for the contact "
                     "stiffness (volume {}, K {})",
                     name, which, eid, volume, bulk);
        out.stiffness.push_back(segmentStiffness(slsfac, sf, bulk, area, volume));
        out.thickness.push_back(volume / area);
        out.size.push_back(std::sqrt(area));
        out.minSize = std::min(out.minSize, std::sqrt(area));
    }
    return out;
}

// PENOPT 1: a node's own stiffness is the smallest of the segments of its surface around it.
std::vector<double> nodeStiffness(const Surface& s) {
    std::unordered_map<int, double> k;
    for (std::size_t i = 0; i < s.s.segments.size(); ++i)
        for (const int n : s.s.segments[i]) {
            auto [it, fresh] = k.emplace(n, s.stiffness[i]);
            if (!fresh) it->second = std::min(it->second, s.stiffness[i]);
        }
    std::vector<double> out;
    out.reserve(s.s.nodes.size());
    for (const int n : s.s.nodes) out.push_back(k.at(n));
    return out;
}

} // namespace

void ContactSet::Impl::build(const Model& model, const ContactMesh& mesh, double slsfac,
                             const Logger& logger) {
    const int nodeCount = static_cast<int>(mesh.nodeIds.size());
    if (model.contacts.empty()) return;
    KOPPLA_CHECK(slsfac > 0.0, "*CONTROL_CONTACT: SLSFAC must be positive, got {}", slsfac);
    std::unordered_map<int, int> nodeIndex;
    for (int i = 0; i < nodeCount; ++i) nodeIndex.emplace(mesh.nodeIds[i], i);
    const SurfaceBuilder builder(mesh.elementNodes, mesh.initialPositions, nodeCount);
    const auto warn = [&](std::string message) {
        logger.warning(message);
        warnings.push_back(std::move(message));
    };

    struct Pending {
        Surface a, b;
        const Contact* c;
        std::string name;
    };
    std::vector<Pending> pending;
    std::vector<int> local(static_cast<std::size_t>(nodeCount), -1);
    margin = 1e300;
    for (std::size_t ci = 0; ci < model.contacts.size(); ++ci) {
        const Contact& c = model.contacts[ci];
        const std::string name = contactName(c, ci);
        KOPPLA_CHECK(c.vdc >= 0.0 && c.vdc <= 100.0, "{}: VDC must be in [0, 100] %, got {}", name,
                     c.vdc);
        KOPPLA_CHECK(c.sfsa > 0.0 && c.sfsb > 0.0, "{}: SFSA and SFSB must be positive", name);
        if (c.fs != 0.0 || c.fd != 0.0)
            warn(fmt::format("{}: friction (FS {}, FD {}) is not modelled; the contact is "
                             "frictionless",
                             name, c.fs, c.fd));
        if (c.soft != 0 && c.kind == Contact::Kind::AutomaticSurfaceToSurface)
            warn(fmt::format("{}: SOFT = {} is not supported; SOFT = 0 (segment stiffness) is used",
                             name, c.soft));
        Pending p{makeSurface(model, mesh, builder, nodeIndex, c.a, name, "SURFA", slsfac, c.sfsa),
                  makeSurface(model, mesh, builder, nodeIndex, c.b, name, "SURFB", slsfac, c.sfsb),
                  &c, name};
        for (const auto* s : {&p.a, &p.b})
            for (const int n : s->s.nodes) local[n] = 0;
        margin = std::min({margin, p.a.minSize, p.b.minSize});
        pending.push_back(std::move(p));
    }
    margin *= kMarginFactor;
    for (int n = 0; n < nodeCount; ++n)
        if (local[n] == 0) {
            local[n] = static_cast<int>(contactNodes.size());
            contactNodes.push_back(n);
        }
    const std::size_t nl = contactNodes.size();
    xL.resize(3 * nl);
    vL.assign(3 * nl, 0.0);
    vLast.assign(3 * nl, 0.0);
    vMean.assign(3 * nl, 0.0);
    vPredicted.assign(3 * nl, 0.0);
    mL.resize(nl);
    for (std::size_t l = 0; l < nl; ++l) {
        mL[l] = mesh.nodeMasses[contactNodes[l]];
        for (int a = 0; a < 3; ++a) xL[3 * l + a] = mesh.initialPositions[3 * contactNodes[l] + a];
    }
    xPrev = xL;
    fp.assign(3 * nl, 0.0);
    fd.assign(3 * nl, 0.0);
    fpPrev = fp;
    fdPrev = fd;

    const auto toLocal = [&](Surface& s) {
        for (auto& n : s.s.nodes) n = local[n];
        for (auto& seg : s.s.segments)
            for (auto& n : seg) n = local[n];
    };
    for (auto& p : pending) {
        const auto kA = nodeStiffness(p.a), kB = nodeStiffness(p.b);
        toLocal(p.a);
        toLocal(p.b);
        if (p.c->kind == Contact::Kind::TiedSurfaceToSurface) {
            TiedSide t;
            const std::size_t n = t.build(xL, mL, p.a.s.nodes, kA, p.b.s.segments, p.b.stiffness,
                                          p.b.thickness, kTieTolerance, p.c->vdc);
            if (n == 0)
                warn(fmt::format("{}: no node of SURFA is within the tie tolerance of SURFB",
                                 p.name));
            tied.push_back(std::move(t));
            continue;
        }
        // Automatic contacts are symmetric: A's nodes on B's segments and B's nodes on A's.
        for (int dir = 0; dir < 2; ++dir) {
            const Surface& nodesOf = dir == 0 ? p.a : p.b;
            const Surface& segsOf = dir == 0 ? p.b : p.a;
            SlidingSide side;
            side.nodes = nodesOf.s.nodes;
            side.nodeStiffness = dir == 0 ? kA : kB;
            side.segments = segsOf.s.segments;
            side.ownSegments = nodesOf.s.segments;
            side.segmentStiffness = segsOf.stiffness;
            side.segmentDepth.resize(segsOf.thickness.size());
            for (std::size_t k = 0; k < segsOf.thickness.size(); ++k)
                side.segmentDepth[k] = kDepthLimit * std::min(segsOf.thickness[k], segsOf.size[k]);
            side.vdc = p.c->vdc;
            sliding.push_back(std::move(side));
        }
    }
}

ContactSet::ContactSet(const Model& model, const ContactMesh& mesh, double slsfac)
    : ContactSet(model, mesh, slsfac, Logger{}) {}

ContactSet::ContactSet(const Model& model, const ContactMesh& mesh, double slsfac,
                       const Logger& logger)
    : _impl(std::make_unique<Impl>()) {
    _impl->build(model, mesh, slsfac, logger);
}

ContactSet::~ContactSet() = default;
ContactSet::ContactSet(ContactSet&&) noexcept = default;
ContactSet& ContactSet::operator=(ContactSet&&) noexcept = default;

double ContactSet::stableStep() const {
    const Impl& m = *_impl;
    double dt = std::numeric_limits<double>::infinity();
    for (const SlidingSide& side : m.sliding) {
        double lightest = std::numeric_limits<double>::infinity();
        for (const auto& seg : side.segments)
            for (const int n : seg) lightest = std::min(lightest, m.mL[std::size_t(n)]);
        for (std::size_t i = 0; i < side.nodes.size(); ++i) {
            const double mn = m.mL[std::size_t(side.nodes[i])], k = side.nodeStiffness[i];
            if (!(mn > 0.0 && lightest > 0.0 && k > 0.0)) continue;
            const double mStar = mn * lightest / (mn + lightest);
            dt = std::min(dt, std::sqrt(kStiffnessStabilityLimit * mStar / k));
        }
    }
    return dt;
}

bool ContactSet::empty() const {
    return _impl->sliding.empty() && _impl->tied.empty();
}

void ContactSet::addForces(std::span<const double> x, std::span<const double> v,
                           std::span<double> f, double dt, int threads) {
    Impl& m = *_impl;
    if (empty()) return;
    KOPPLA_ASSERT(x.size() == v.size() && x.size() == f.size());
    KOPPLA_ASSERT(m.contactNodes.empty() || 3 * std::size_t(m.contactNodes.back()) + 2 < x.size());
    threads = std::max(1, threads);
    const auto nl = static_cast<std::int64_t>(m.contactNodes.size());
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t l = 0; l < nl; ++l)
        for (int a = 0; a < 3; ++a) {
            m.xL[3 * l + a] = x[3 * m.contactNodes[l] + a];
            m.vL[3 * l + a] = v[3 * m.contactNodes[l] + a];
        }
    // The sliding contacts' dampers are implicit (PenaltyLaw.hpp): they act on the velocities
    // v^{n+1/2} that the forces so far in f (the elements') would give, v + dt f / m.
    for (std::int64_t l = 0; l < nl; ++l) {
        const double w = m.mL[std::size_t(l)] > 0.0 ? dt / m.mL[std::size_t(l)] : 0.0;
        for (int a = 0; a < 3; ++a)
            m.vPredicted[3 * l + a] = m.vL[3 * l + a] + w * f[3 * m.contactNodes[l] + a];
    }
    // The tied contacts' dampers (explicit) see the mean of the last two half-step velocities
    // (docs/theory/contact.md §5): an odd-even (Nyquist) oscillation of the mesh has zero mean, so
    // the damper cannot feed it.
    if (!m.searched) m.vLast = m.vL;
    for (std::size_t i = 0; i < m.vL.size(); ++i) m.vMean[i] = 0.5 * (m.vL[i] + m.vLast[i]);
    std::swap(m.vLast, m.vL); // vLast: this call's velocities, for the next call
    // Re-search when any contact node has moved more than the margin since the last search
    // (docs/theory/contact.md §4: then no pair can have come within reach unseen).
    bool research = !m.searched;
    if (!research) {
        const double m2 = m.margin * m.margin;
        for (std::int64_t l = 0; l < nl && !research; ++l) {
            double d2 = 0.0;
            for (int a = 0; a < 3; ++a) {
                const double d = m.xL[3 * l + a] - m.xSearch[3 * l + a];
                d2 += d * d;
            }
            research = d2 > m2;
        }
    }
    if (research) {
        for (auto& s : m.sliding) s.search(m.xL, m.margin, threads);
        m.xSearch = m.xL;
        m.searched = true;
        ++m.searches;
    }
    std::fill(m.fp.begin(), m.fp.end(), 0.0);
    std::fill(m.fd.begin(), m.fd.end(), 0.0);
    m.active = 0;
    for (auto& s : m.sliding) {
        s.compute(m.xL, m.vLast, m.vPredicted, m.mL, dt, threads); // vLast: this call's v
        s.scatter(m.fp, m.fd);
        m.active += s.activeCount();
    }
    for (auto& t : m.tied) {
        t.compute(m.xL, m.vMean, m.fp, m.fd, dt, threads);
        m.active += t.nodes.size();
    }
    // Energies: minus the work of the contact forces on the nodes, trapezoidal in time between
    // the previous call and this one (docs/theory/contact.md §6).
    double dEp = 0.0, dEd = 0.0;
    for (std::int64_t i = 0; i < 3 * nl; ++i) {
        const double dx = m.xL[i] - m.xPrev[i];
        dEp -= 0.5 * (m.fp[i] + m.fpPrev[i]) * dx;
        dEd -= 0.5 * (m.fd[i] + m.fdPrev[i]) * dx;
        f[3 * m.contactNodes[i / 3] + i % 3] += m.fp[i] + m.fd[i];
    }
    m.energies.penalty += dEp;
    m.energies.damping += dEd;
    std::swap(m.fp, m.fpPrev);
    std::swap(m.fd, m.fdPrev);
    std::swap(m.xL, m.xPrev); // xL is overwritten by the next call
}

ContactEnergies ContactSet::energies() const {
    return _impl->energies;
}
std::size_t ContactSet::activePairs() const {
    return _impl->active;
}
const std::vector<std::string>& ContactSet::warnings() const {
    return _impl->warnings;
}
std::span<const int> ContactSet::nodes() const { return _impl->contactNodes; }

std::size_t ContactSet::tiedNodes() const {
    std::size_t n = 0;
    for (const auto& t : _impl->tied) n += t.nodes.size();
    return n;
}
std::size_t ContactSet::candidatePairs() const {
    std::size_t n = 0;
    for (const auto& s : _impl->sliding) n += s.candidateCount();
    return n;
}
std::size_t ContactSet::searchCount() const {
    return _impl->searches;
}

} // namespace koppla::fe
