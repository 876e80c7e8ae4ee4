#pragma once
// A *MAT_RIGID part as a 6-degree-of-freedom body (docs/theory/fe.md, "Rigid bodies"): mass,
// centre and inertia tensor integrated exactly over the part's elements; its nodes follow the
// body, and the forces on them (elements of other parts, contact, loads) are summed into a force
// and a torque about the centre. Translation: central difference on the centre. Rotation: the
// angular momentum H (global axes) is integrated, omega = I(t)^{-1} H with I(t) = Q I0 Q^T, and
// the orientation Q advances by the exact rotation exp(dt omega) (Rodrigues).

#include "fe/Model.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace koppla::fe {

using Mat3 = std::array<std::array<double, 3>, 3>;

struct RigidBody {
    int part = 0;
    double mass = 0.0;
    Vec3 centre0{}, centre{};
    Mat3 inertia0{};                 // about the centre, initial orientation, global axes
    Mat3 Q{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}; // orientation
    Vec3 velocity{}, omega{}, H{};   // v^{n+1/2}, omega^{n+1/2}, angular momentum
    Vec3 force{}, torque{};          // at t^n
    // For the reactions' work: last cycle's applied force and torque, mean velocity, rotational
    // kinetic energy.
    Vec3 forcePrev{}, torquePrev{}, meanVPrev{};
    double keRotPrev = 0.0;
    std::uint8_t fixedT = 0, fixedR = 0; // CMO = 1: bit c fixes translation / rotation c
    // Prescribed components this cycle (bit c: translation c; bit 3 + c: rotation c).
    std::uint8_t prescribed = 0;
    Vec3 prescribedV{}, prescribedW{};
    std::vector<int> nodes;
    std::vector<double> offsets0; // X - centre0, 3 per node
    std::vector<double> offsets;  // Q (X - centre0): the current offsets, recomputed when Q turns
    bool placed = false;          // the nodes hold x = centre + offsets and v = 0 (a body at rest)
    // The nodes that anything but the body itself can load (shared with a deformable element, on
    // a contact surface, a pressure load or a coupling port): the only ones whose force can be
    // nonzero, so the force is summed and cleared over these (Solver::Impl::markLoadedNodes).
    std::vector<int> loaded;
    std::vector<int> loadedSlots; // their positions in `nodes` (and offsets)
    bool stale = false;           // only the loaded nodes hold the last position (sync() the rest)

    // Fixed in all six degrees of freedom and not prescribed: it never moves (a housing).
    bool still() const { return fixedT == 7u && fixedR == 7u && prescribed == 0u; }

    // Force and torque from the nodal forces f (3 per node) at positions x, over the loaded nodes.
    void gather(const std::vector<double>& f, const std::vector<double>& x);
    // v^{n+1/2}, omega^{n+1/2} from the force and torque at t^n over dtn (the mean of the two
    // half steps), constraints and prescribed components applied.
    void advanceVelocity(double dtn);
    // Q^{n+1}, centre^{n+1} over dt (= dt^{n+1/2}); nodal x^{n+1} and v^{n+1/2} written for every
    // node, or (everyNode false, a moving body) for the loaded ones only: the others are written
    // by sync() when someone reads them (the solver's positions() and velocities()).
    void advancePosition(double dt, std::vector<double>& x, std::vector<double>& v,
                         bool everyNode = true);
    void sync(std::vector<double>& x, std::vector<double>& v);
    // Sets the body's velocity from nodal velocities (least squares: exact for a rigid field).
    void setVelocityFromNodes(const std::vector<double>& v, const std::vector<double>& nodeMass,
                              const std::vector<double>& x);
    // The change of omega for an angular impulse dH: I_ff^{-1} dH_f on the free rotations, zero
    // on the fixed and prescribed ones (as advanceVelocity treats them).
    Vec3 angularResponse(const Vec3& dH) const;
    // The translations free this cycle (bit c): neither fixed nor prescribed.
    std::uint8_t freeTranslations() const { return std::uint8_t(~(fixedT | (prescribed & 7u)) & 7u); }
    Mat3 currentInertia() const;
    void syncMomentum(); // H = I omega (after omega was set directly)
    double kineticEnergy(const Vec3& vc, const Vec3& w) const;
};

// Mass, centre and inertia of the elements (8 node positions each, tets degenerate), density rho:
// 3 x 3 x 3 Gauss points per element, exact for the trilinear map.
void integrateRigidBody(RigidBody& body, const std::vector<std::array<Vec3, 8>>& elements,
                        const std::vector<double>& rho);

} // namespace koppla::fe
