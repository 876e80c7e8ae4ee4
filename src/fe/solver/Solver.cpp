// The explicit cycle (docs/theory/fe.md, "Central difference"): at t^n with x^n and v^{n-1/2},
//   element forces (stress sigma^{n-1} -> sigma^n over dt^{n-1/2}) and the stable step from x^n,
//   contact, loads;  dt^{n+1/2} = TSSFAC min_e L_e / c_e;  dt^n = (dt^{n-1/2} + dt^{n+1/2}) / 2,
//   v^{n+1/2} = v^{n-1/2} + dt^n f^n / m (SPC, prescribed motion, rigid bodies),
//   x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2}.
// The first cycle has dt^{-1/2} = 0, so v^{1/2} = v^0 + dt/2 a^0 (the usual half-step start).

#include "fe/solver/SolverImpl.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>


namespace koppla::fe {

void Solver::Impl::throwInstability(const std::string& what) const {
    throw Instability(fmt::format("fe: instability at t = {:.6g} s, cycle {}: {}", t, cycle, what));
}

namespace {
// The calling thread's CPU time: the balancing compares the threads' work, not the time another
// process or the hypervisor took their CPU away (wall time would chase such preemptions).
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}
} // namespace

double Solver::Impl::elementForces(double dt) {
    KernelState st{x.data(), v.data(), f.data(), dt};
    const int parts = partitionCount;
    const bool timed = !partitionSeconds.empty();
    double* fs = f.data();
    // Partitioned assembly: partition p's blocks on thread p, adding to their own nodes and to
    // their slots of the shared ones; then each shared node's slots summed in partition order
    // (one barrier per cycle).
#pragma omp parallel num_threads(parts)
    {
#pragma omp for schedule(static, 1)
        for (int p = 0; p < parts; ++p) {
            // The partition's blocks, then their reduction on the same thread (the block results
            // are still in its cache): smallest step, its element, energy increments, and the
            // first block with a non-positive volume.
            PartitionResult r;
            for (int gi = 0; gi < int(groups.size()); ++gi) {
                ElementGroup& g = groups[std::size_t(gi)];
                const int begin = g.partitionBegin[std::size_t(p)], end = g.partitionBegin[std::size_t(p) + 1];
                const double t0 = timed ? threadCpuSeconds() : 0.0;
                computeBlocks(g, begin, end, st);
                if (timed) partitionSeconds[std::size_t(p * balanceStride + gi)] += threadCpuSeconds() - t0;
                for (int b = begin; b < end; ++b) {
                    const double d = g.blockTimeStep[std::size_t(b)];
                    if (!(d > 0.0)) {
                        if (r.badElement < 0) {
                            r.badElement = g.blockCritical[std::size_t(b)];
                            r.badPart = g.partIndex;
                        }
                    } else if (d < r.dtMin) {
                        r.dtMin = d;
                        r.critical = g.blockCritical[std::size_t(b)];
                    }
                    for (int c = 0; c < 3; ++c) r.energy[c] += g.blockEnergy[3 * std::size_t(b) + std::size_t(c)];
                }
            }
            partitionResults[std::size_t(p)] = r;
        }
#pragma omp for schedule(static, 1)
        for (int p = 0; p < parts; ++p)
            for (int k = sharedBegin[std::size_t(p)]; k < sharedBegin[std::size_t(p) + 1]; ++k) {
                double* fn = fs + 3 * std::size_t(sharedNodes[std::size_t(k)]);
                for (int j = sharedSlotBegin[std::size_t(k)]; j < sharedSlotBegin[std::size_t(k) + 1]; ++j) {
                    double* fp = fs + 3 * (std::size_t(nodeCount) + std::size_t(sharedSlots[std::size_t(j)]));
                    for (int c = 0; c < 3; ++c) {
                        fn[c] += fp[c];
                        fp[c] = 0.0;
                    }
                }
            }
    }
    ++balanceCycles;
    // The partitions' results in partition order (for one thread: block order).
    double dtMin = 1e300;
    critical = -1;
    for (int p = 0; p < parts; ++p) {
        const PartitionResult& r = partitionResults[std::size_t(p)];
        if (r.badElement >= 0)
            throwInstability(fmt::format("element {} (part {}) has a negative or zero volume",
                                         elementIds[std::size_t(r.badElement)], r.badPart));
        if (r.dtMin < dtMin) {
            dtMin = r.dtMin;
            critical = r.critical;
        }
        energy.internal += r.energy[0];
        energy.hourglass += r.energy[1];
        energy.damping += r.energy[2];
    }
    if (!std::isfinite(energy.internal + energy.hourglass + energy.damping))
        for (const auto& g : groups)
            for (int b = 0; b < g.blockCount; ++b) {
                const double* e = &g.blockEnergy[3 * std::size_t(b)];
                if (std::isfinite(e[0] + e[1] + e[2])) continue;
                int lane = 0; // the lane whose stress is not finite
                for (int l = 0; l < kLanes; ++l)
                    for (int c = 0; c < g.stressPerLane; ++c)
                        if (g.live(b, l) && !std::isfinite(g.stress[(std::size_t(b) * std::size_t(g.stressPerLane) + std::size_t(c)) * kLanes + std::size_t(l)]))
                            lane = l;
                throwInstability(fmt::format("element {} (part {}) has a non-finite stress",
                                             elementIds[std::size_t(g.elements[std::size_t(b) * kLanes + std::size_t(lane)])], g.partIndex));
            }
    criticalStep = dtMin;
    return dtMin;
}

// Balancing the threads (Balance.hpp): the measured times since the last decision, once they
// span settings.cycles cycles and settings.seconds of the slowest thread; the shared nodes' slots
// are rebuilt for new cuts.
void Solver::Impl::balancePartitions() {
    const BalanceSettings& bs = options.balancing;
    if (balanceCycles < bs.cycles) return; // keep measuring (no allocation in the cycles between)
    const auto P = std::size_t(partitionCount), G = groups.size();
    const auto T = [&](std::size_t p, std::size_t g) { return partitionSeconds[p * std::size_t(balanceStride) + g]; };
    double slowest = 0.0;
    for (std::size_t p = 0; p < P; ++p) {
        double total = 0.0;
        for (std::size_t g = 0; g < G; ++g) total += T(p, g);
        slowest = std::max(slowest, total);
    }
    if (slowest < bs.seconds) return;
    std::vector<double> seconds(P * G);
    for (std::size_t p = 0; p < P; ++p)
        for (std::size_t g = 0; g < G; ++g) seconds[p * G + g] = T(p, g);
    std::fill(partitionSeconds.begin(), partitionSeconds.end(), 0.0);
    balanceCycles = 0;
    std::vector<std::vector<int>> cuts(G);
    for (std::size_t g = 0; g < G; ++g) cuts[g] = groups[g].partitionBegin;
    const auto moved = balancedCuts(cuts, seconds, bs);
    if (!moved) return;
    for (std::size_t g = 0; g < G; ++g) groups[g].partitionBegin = (*moved)[g];
    buildPartitions();
    ++rebalanceCount;
}

Solver::Solver(const Model& model, SolverOptions options) : _impl(std::make_unique<Impl>()) {
    auto& s = *_impl;
    s.model = model;
    s.options = std::move(options);
    s.tssfac = model.control.tssfac > 0.0 ? model.control.tssfac : 0.9;
    s.partitionCount = std::clamp(s.options.threads, 1, 64);
    KOPPLA_CHECK(s.tssfac <= 1.0, "*CONTROL_TIMESTEP: TSSFAC {} > 1 is unstable", s.tssfac);
    s.buildMesh();
    s.buildParts();
    s.buildPartitions();
    s.buildConstraints();
    s.buildInitialVelocities();
    s.buildLoads();
    s.buildContact();
    s.markLoadedNodes();
    s.vOld = s.v;
    if (s.external) {
        s.fExt.assign(s.x.size(), 0.0);
        s.fExtPrev.assign(s.x.size(), 0.0);
    }
    s.energy = Energies{};
    // The first step from the initial shape (dt = 0: no stress change, forces discarded). A model
    // without deformable elements is limited by its contact springs only, or by nothing
    // (docs/theory/fe.md, "Time step").
    std::vector<double> keep = s.f;
    s.contactStep = s.contact ? s.tssfac * s.contact->stableStep() : std::numeric_limits<double>::infinity();
    if (!s.groups.empty()) {
        s.dtNext = s.tssfac * s.elementForces(0.0);
        s.limit = StepLimit::Element;
    } else if (std::isfinite(s.contactStep)) {
        s.dtNext = s.contactStep;
        s.limit = StepLimit::Contact;
    } else {
        s.dtNext = s.model.control.dtInit > 0.0 ? s.model.control.dtInit : std::numeric_limits<double>::infinity();
        s.limit = s.model.control.dtInit > 0.0 ? StepLimit::DtInit : StepLimit::Target;
    }
    s.energy = Energies{};
    s.f = keep;
    s.bodyV0.resize(s.bodies.size());
    s.bodyW0.resize(s.bodies.size());
    if (s.options.balance && s.partitionCount > 1 && !s.groups.empty()) {
        s.balanceStride = int((s.groups.size() + 7) / 8 * 8);
        s.partitionSeconds.assign(std::size_t(s.partitionCount * s.balanceStride), 0.0);
        s.balanceCycles = 0;
    }
    for (int i : s.freeNodes)
        for (int c = 0; c < 3; ++c) {
            const double vi = s.v[3 * std::size_t(i) + std::size_t(c)];
            s.energy.kinetic += 0.5 * s.mass[std::size_t(i)] * vi * vi;
        }
    for (auto& b : s.bodies) {
        s.energy.kinetic += b.kineticEnergy(b.velocity, b.omega);
        b.meanVPrev = b.velocity;
        b.keRotPrev = b.kineticEnergy({0, 0, 0}, b.omega);
    }
    for (auto& m : s.motions)
        if (m.body < 0) m.meanPrev = s.v[3 * std::size_t(m.node) + std::size_t(m.dof)];
}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

double Solver::Impl::chooseStep(double dtStable) {
    landing = false;
    limit = !groups.empty() ? StepLimit::Element : std::isfinite(contactStep) ? StepLimit::Contact : StepLimit::DtInit;
    double dt = dtStable;
    if (!std::isfinite(dt) && model.control.dtInit > 0.0) dt = model.control.dtInit;
    if (timeTarget > t) {
        // Land on the target: the fewest equal steps that fit (round-off never adds a cycle).
        const double remaining = timeTarget - t;
        const double n = std::isfinite(dt) ? std::max(1.0, std::ceil(remaining / dt - 1e-9)) : 1.0;
        if (n == 1.0 && !(remaining >= dt)) limit = StepLimit::Target;
        dt = remaining / n;
        landing = n == 1.0;
    }
    KOPPLA_CHECK(std::isfinite(dt) && dt > 0.0,
                 "fe: nothing limits the time step at t = {:.6g} s: the model has no deformable element and no "
                 "sliding contact; set DTINIT on *CONTROL_TIMESTEP, or couple it to a system step",
                 t);
    return dt;
}

void Solver::step() {
    auto& s = *_impl;
    const double dtOld = s.dtPrev;
    // f is zero here: the last cycle cleared it node by node once it had been used.
    if (s.external) std::fill(s.fExt.begin(), s.fExt.end(), 0.0);

    if (!s.partitionSeconds.empty()) s.balancePartitions(); // f is zero here, as the cuts need
    const double dtStable = s.groups.empty() ? s.contactStep : s.tssfac * s.elementForces(dtOld);
    const double dtNew = s.chooseStep(dtStable);
    if (s.contact) {
        // dt: the step about to be taken (for the contact's stability limits).
        s.contact->addForces(s.x, s.v, std::span(s.f).first(s.x.size()), dtNew, s.options.threads);
        const ContactEnergies ce = s.contact->energies();
        s.energy.contact = ce.penalty;
        s.contactDamping = ce.damping;
    }
    s.applyLoads(s.t);
    const double dtn = s.cycle == 0 ? 0.5 * dtNew : 0.5 * (dtOld + dtNew);
    // The weight of v^{n+1/2} in the velocity at t^n (SolverCoupling.cpp).
    const double w = s.cycle == 0 ? 0.0 : dtOld / (2.0 * dtn);
    const bool coupled = !s.ports.empty();
    if (coupled) {
        s.assemblePorts();
        s.portPredictor(w);
    }

    // Velocities of the deformable nodes (v^{n-1/2} kept in vOld on the way).
    double* v = s.v.data();
    double* f = s.f.data();
    double* vOld = s.vOld.data();
    const int* freeBegin = s.freeBegin.data();
    const int parts = s.partitionCount;
    // Each partition's thread updates the nodes its elements wrote (still in its cache).
#pragma omp parallel for num_threads(parts) schedule(static, 1)
    for (int p = 0; p < parts; ++p)
    for (int k = freeBegin[p]; k < freeBegin[p + 1]; ++k) {
        const int i = s.freeNodes[std::size_t(k)];
        const double wi = dtn * s.invMass[std::size_t(i)];
        const std::uint8_t fx = s.fixed[std::size_t(i)];
        for (int c = 0; c < 3; ++c) {
            const std::size_t j = 3 * std::size_t(i) + std::size_t(c);
            const double vi = v[j];
            vOld[j] = vi;
            v[j] = (fx & (1u << c)) ? 0.0 : vi + wi * f[j];
        }
    }
    for (const auto& b : s.bodies) { // v^{n-1/2} where the external work needs it
        if (b.still() && b.placed) continue; // v = vOld = 0 on its nodes
        for (int n : b.loaded)
            for (int c = 0; c < 3; ++c) vOld[3 * std::size_t(n) + std::size_t(c)] = v[3 * std::size_t(n) + std::size_t(c)];
    }
    s.applyMotions(s.t, dtn, dtNew);
    if (!s.motions.empty()) s.motionEnergy(dtOld);

    // Rigid bodies: forces on their nodes, prescribed components, the velocity update.
    if (!s.bodies.empty()) s.prescribeBodies(s.t, dtn, dtNew);
    for (std::size_t bi = 0; bi < s.bodies.size(); ++bi) {
        RigidBody& b = s.bodies[bi];
        // A still body's force and torque do no work (its velocities are zero): not summed.
        if (!b.still()) b.gather(s.f, s.x);
        for (int n : b.loaded)
            for (int c = 0; c < 3; ++c) f[3 * std::size_t(n) + std::size_t(c)] = 0.0;
        s.bodyV0[bi] = b.velocity;
        s.bodyW0[bi] = b.omega;
    }
    if (coupled) s.portDirectForces();
    for (auto& b : s.bodies) b.advanceVelocity(dtn);

    // The coupling ports' dashpot inside the step, their flows and efforts at t^n.
    if (coupled) {
        s.portCorrector(w, dtn);
        double power = 0.0;
        for (const CouplingPort& p : s.ports) power += p.power;
        if (s.cycle > 0) s.energy.externalWork += 0.5 * dtOld * (s.portPowerPrev + power);
        s.portPowerPrev = power;
    }

    // Rigid bodies: the reactions' work, the position update.
    double bodyKinetic = 0.0, bodyWork = 0.0;
    for (std::size_t bi = 0; bi < s.bodies.size(); ++bi) {
        RigidBody& b = s.bodies[bi];
        const Vec3 vc0 = s.bodyV0[bi], w0 = s.bodyW0[bi];
        // The reactions of constraints and prescribed motion do the work that closes the body's
        // balance on those degrees of freedom: the change of their kinetic energy (t^n, mean
        // velocities) minus the trapezoidal work of the applied force and torque.
        const Vec3 vmean = {0.5 * (vc0[0] + b.velocity[0]), 0.5 * (vc0[1] + b.velocity[1]), 0.5 * (vc0[2] + b.velocity[2])};
        const Vec3 wmean = {0.5 * (w0[0] + b.omega[0]), 0.5 * (w0[1] + b.omega[1]), 0.5 * (w0[2] + b.omega[2])};
        const std::uint8_t tMask = std::uint8_t(b.fixedT | (b.prescribed & 7u));
        for (int c = 0; c < 3; ++c) {
            const auto k = std::size_t(c);
            if (tMask & (1u << c))
                bodyWork += 0.5 * b.mass * (vmean[k] * vmean[k] - b.meanVPrev[k] * b.meanVPrev[k]) -
                            0.5 * (b.forcePrev[k] + b.force[k]) * dtOld * vc0[k];
        }
        const double keRot = b.kineticEnergy({0, 0, 0}, wmean);
        if (b.fixedR | (b.prescribed >> 3))
            for (int c = 0; c < 3; ++c) {
                const auto k = std::size_t(c);
                bodyWork -= 0.5 * (b.torquePrev[k] + b.torque[k]) * dtOld * w0[k];
                if (c == 0) bodyWork += keRot - b.keRotPrev;
            }
        b.meanVPrev = vmean;
        b.keRotPrev = keRot;
        b.forcePrev = b.force;
        b.torquePrev = b.torque;
        bodyKinetic += b.kineticEnergy(vmean, wmean);
        b.advancePosition(dtNew, s.x, s.v, false); // the loaded nodes; the rest on demand
    }

    // Energies at t^n (mean velocities) and the external work over the cycle; x^{n+1}.
    double kinetic = 0.0, work = 0.0;
    bool finite = true;
    double* x = s.x.data();
    const double* vo = s.vOld.data();
    const double* fe = s.external ? s.fExt.data() : nullptr;
    const double* fp = s.external ? s.fExtPrev.data() : nullptr;
    const int* freeNodes = s.freeNodes.data();
    const double* mass = s.mass.data();
    if (fe) {
#pragma omp parallel for num_threads(parts) schedule(static, 1) reduction(+ : kinetic, work)
        for (int p = 0; p < parts; ++p)
        for (int k = freeBegin[p]; k < freeBegin[p + 1]; ++k) {
            const std::size_t j = 3 * std::size_t(freeNodes[k]);
            const double m0 = 0.5 * (vo[j] + v[j]), m1 = 0.5 * (vo[j + 1] + v[j + 1]), m2 = 0.5 * (vo[j + 2] + v[j + 2]);
            kinetic += 0.5 * mass[j / 3] * (m0 * m0 + m1 * m1 + m2 * m2);
            // trapezoidal external work, x^n - x^{n-1} = dt v^{n-1/2}
            work += (fe[j] + fp[j]) * vo[j] + (fe[j + 1] + fp[j + 1]) * vo[j + 1] + (fe[j + 2] + fp[j + 2]) * vo[j + 2];
            for (int c = 0; c < 3; ++c) {
                x[j + std::size_t(c)] += dtNew * v[j + std::size_t(c)];
                f[j + std::size_t(c)] = 0.0; // ready for the next cycle
            }
        }
    } else {
#pragma omp parallel for num_threads(parts) schedule(static, 1) reduction(+ : kinetic)
        for (int p = 0; p < parts; ++p)
        for (int k = freeBegin[p]; k < freeBegin[p + 1]; ++k) {
            const std::size_t j = 3 * std::size_t(freeNodes[k]);
            const double m0 = 0.5 * (vo[j] + v[j]), m1 = 0.5 * (vo[j + 1] + v[j + 1]), m2 = 0.5 * (vo[j + 2] + v[j + 2]);
            kinetic += 0.5 * mass[j / 3] * (m0 * m0 + m1 * m1 + m2 * m2);
            for (int c = 0; c < 3; ++c) {
                x[j + std::size_t(c)] += dtNew * v[j + std::size_t(c)];
                f[j + std::size_t(c)] = 0.0; // ready for the next cycle
            }
        }
    }
    // A non-finite velocity anywhere makes the kinetic energy non-finite (NaN and inf propagate).
    finite = std::isfinite(kinetic);
    if (fe) // loads on rigid-body nodes (the body moved them)
        for (const auto& b : s.bodies)
            for (int n : b.loaded)
                for (int c = 0; c < 3; ++c) {
                    const std::size_t j = 3 * std::size_t(n) + std::size_t(c);
                    work += (fe[j] + fp[j]) * vo[j];
                }
    if (!finite || !std::isfinite(bodyKinetic)) {
        for (int i = 0; i < s.nodeCount; ++i)
            for (int c = 0; c < 3; ++c)
                if (!std::isfinite(v[3 * std::size_t(i) + std::size_t(c)]) || !std::isfinite(x[3 * std::size_t(i) + std::size_t(c)]))
                    s.throwInstability(fmt::format("node {} has a non-finite velocity", s.nodeIds[std::size_t(i)]));
        s.throwInstability("a rigid body has a non-finite velocity");
    }
    s.energy.kinetic = kinetic + bodyKinetic;
    s.energy.externalWork += 0.5 * dtOld * work + bodyWork + s.motionWork;
    if (s.external) std::swap(s.fExt, s.fExtPrev);

    s.t = s.landing ? s.timeTarget : s.t + dtNew; // a landing cycle ends exactly on the target
    s.dtPrev = dtNew;
    s.dtNext = dtNew;
    ++s.cycle;
}

double Solver::time() const { return _impl->t; }
std::int64_t Solver::cycle() const { return _impl->cycle; }
double Solver::timeStep() const { return _impl->dtNext; }
int Solver::rebalances() const { return _impl->rebalanceCount; }
double Solver::endTime() const { return _impl->model.control.endTime; }
std::int64_t Solver::endCycle() const { return _impl->model.control.endCycles; }
int Solver::criticalElement() const { return _impl->critical; }
StepLimit Solver::stepLimit() const { return _impl->limit; }
double Solver::contactStableStep() const { return _impl->contactStep; }
void Solver::setTimeTarget(double target) {
    KOPPLA_CHECK(std::isfinite(target), "fe: the time target {} is not finite", target);
    _impl->timeTarget = target;
}
double Solver::criticalElementStep() const { return _impl->criticalStep; }

Energies Solver::energies() const {
    Energies e = _impl->energy;
    e.damping += _impl->contactDamping;
    return e;
}

const MeshView& Solver::mesh() const { return _impl->view; }
std::span<const double> Solver::initialPositions() const { return _impl->x0; }
std::span<const double> Solver::positions() const {
    _impl->syncBodies();
    return _impl->x;
}
std::span<const double> Solver::velocities() const {
    _impl->syncBodies();
    return _impl->v;
}
std::span<const double> Solver::nodeMasses() const { return _impl->mass; }

void Solver::elementStresses(std::span<double> out) const {
    const auto& s = *_impl;
    KOPPLA_CHECK(out.size() == 6 * s.elementIds.size(), "fe: elementStresses needs {} values, got {}",
                 6 * s.elementIds.size(), out.size());
    for (std::size_t e = 0; e < s.elementIds.size(); ++e) {
        double* o = &out[6 * e];
        std::fill(o, o + 6, 0.0);
        const int gi = s.elementGroup[e];
        if (gi < 0) continue;
        const ElementGroup& g = s.groups[std::size_t(gi)];
        const int slot = s.elementSlot[e], b = slot / kLanes, l = slot % kLanes;
        const double* st = &g.stress[std::size_t(b) * std::size_t(g.stressPerLane) * kLanes];
        if (g.kind == ElementKind::Hex8SelectiveReduced) {
            // 8 deviatoric stresses, then the mean stress (components 48).
            for (int p = 0; p < 8; ++p)
                for (int c = 0; c < 6; ++c) o[c] += 0.125 * st[std::size_t(6 * p + c) * kLanes + std::size_t(l)];
            for (int c = 0; c < 3; ++c) o[c] += st[48 * kLanes + std::size_t(l)];
        } else {
            for (int c = 0; c < 6; ++c) o[c] = st[std::size_t(c) * kLanes + std::size_t(l)];
        }
    }
}

void Solver::Impl::syncBodies() {
    for (RigidBody& b : bodies) b.sync(x, v);
}

void Solver::Impl::markLoadedNodes() {
    if (bodies.empty()) return;
    syncBodies(); // nodes that stop being loaded must hold the body's position
    std::vector<std::uint8_t> load(std::size_t(nodeCount), 0);
    for (std::size_t e = 0; e < elementNodes.size(); ++e)
        if (elementGroup[e] >= 0)
            for (int n : elementNodes[e]) load[std::size_t(n)] = 1;
    if (contact)
        for (int n : contact->nodes()) load[std::size_t(n)] = 1;
    for (const PressureLoad& pl : pressureLoads)
        for (const Segment& seg : pl.segments)
            for (int n : seg) load[std::size_t(n)] = 1;
    for (const CouplingPort& p : ports)
        for (int n : p.nodes) load[std::size_t(n)] = 1;
    for (RigidBody& b : bodies) {
        b.loaded.clear();
        b.loadedSlots.clear();
        for (std::size_t i = 0; i < b.nodes.size(); ++i)
            if (load[std::size_t(b.nodes[i])]) {
                b.loaded.push_back(b.nodes[i]);
                b.loadedSlots.push_back(int(i));
            }
    }
}

void Solver::Impl::buildContact() {
    if (model.contacts.empty()) return;
    ContactMesh cm;
    cm.elementNodes = elementNodes;
    cm.elementParts = elementParts;
    cm.elementVolumes = elementVolumes;
    cm.elementBulkModuli = elementBulk; // rigid parts too: K from their E and PR
    cm.nodeMasses = mass;
    cm.initialPositions = x0;
    cm.nodeIds = nodeIds;
    contact = std::make_unique<ContactSet>(model, cm, model.control.slsfac, options.logger);
    if (contact->empty()) {
        contact.reset();
        return;
    }
    // A rigid body's node does not move with its own lumped mass but with the body: the contact's
    // masses (its springs' stability limit, the VDC damper, the rigid model's step) take the
    // body's mass shared by its contact nodes, M / N (a flat face hitting with all N nodes then
    // has exactly the body's spring-mass frequency and VDC of its critical damping; fewer nodes
    // in contact see a heavier, safer share), and a still body (fixed in all six degrees of
    // freedom) an infinite one. Built twice: the surfaces tell which nodes are in contact.
    if (bodies.empty()) return;
    std::vector<int> contactCount(bodies.size(), 0);
    for (int n : contact->nodes())
        if (nodeBody[std::size_t(n)] >= 0) ++contactCount[std::size_t(nodeBody[std::size_t(n)])];
    std::vector<double> contactMass = mass;
    bool changed = false;
    for (int n : contact->nodes()) {
        const int b = nodeBody[std::size_t(n)];
        if (b < 0) continue;
        const RigidBody& body = bodies[std::size_t(b)];
        contactMass[std::size_t(n)] =
            body.still() ? 1e30 : body.mass / double(contactCount[std::size_t(b)]);
        changed = true;
    }
    if (!changed) return;
    cm.nodeMasses = contactMass;
    contact = std::make_unique<ContactSet>(model, cm, model.control.slsfac, options.logger);
}

} // namespace koppla::fe
