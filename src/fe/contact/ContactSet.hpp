#pragma once
// Penalty contact (docs/theory/contact.md): *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE (SOFT=0,
// k = SLSFAC * SFS * K * A^2 / V, VDC viscous damping in percent of critical) and
// *CONTACT_TIED_SURFACE_TO_SURFACE. The solver owns one ContactSet and calls addForces once per
// cycle; the contact code never sees the solver's internals, only what ContactMesh lends it.

#include "core/Log.hpp"
#include "fe/Model.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace koppla::fe {

// What contact needs of the mesh; indices as in Solver.hpp. Borrowed: must outlive the set.
struct ContactMesh {
    std::span<const std::array<int, 8>> elementNodes; // node indices, tets degenerate
    std::span<const int> elementParts;                // part id per element
    std::span<const double> elementVolumes;           // initial volume per element, m^3
    std::span<const double> elementBulkModuli;        // K per element, Pa (rigid: from E, PR)
    std::span<const double> nodeMasses;               // lumped element mass per node, kg
    std::span<const double> initialPositions;         // 3 per node
    std::span<const int> nodeIds;                     // node index -> deck id
};

struct ContactEnergies {
    double penalty = 0.0; // work done against the penalty springs (stored while in contact), J
    double damping = 0.0; // dissipated by VDC, J
};

class ContactSet {
  public:
    // Builds every contact of the model: surfaces from segment sets, parts (the exterior faces of
    // the part's solids) and part sets; penalty stiffness per segment. Errors name the contact.
    ContactSet(const Model& model, const ContactMesh& mesh, double slsfac);
    // The same, reporting what is read but not modelled (FS/FD friction, SOFT != 0, a tied contact
    // that ties no node) to `logger` as warnings; warnings() keeps them in either case.
    ContactSet(const Model& model, const ContactMesh& mesh, double slsfac, const Logger& logger);
    ~ContactSet();
    ContactSet(ContactSet&&) noexcept;
    ContactSet& operator=(ContactSet&&) noexcept;

    bool empty() const;
    // Adds the contact forces at positions x^n with velocities v (3 per node, the solver's
    // v^{n-1/2}) to f (3 per node), and the energy increments since the last call (work of the
    // forces on the positions). dt: the current step, for the stability limits of the penalty
    // stiffness and the damper (0: none). Search (bucket sort) is redone as needed.
    // Deterministic: the result does not depend on `threads`.
    void addForces(std::span<const double> x, std::span<const double> v, std::span<double> f,
                   double dt, int threads = 1);
    ContactEnergies energies() const;
    // The largest step at which no sliding pair's stiffness is cut by the stability limit
    // (PenaltyLaw.hpp stableStiffness): min over the node sides of sqrt(beta m* / k) with k the
    // node's penalty and m* the reduced mass of the node and the lightest node of the other
    // surface. Infinite without sliding contacts. The step of a model without deformable
    // elements, which has no other limit (docs/theory/contact.md §3).
    double stableStep() const;
    std::size_t activePairs() const; // node-segment pairs in contact after the last call

    const std::vector<std::string>& warnings() const;
    std::size_t candidatePairs() const; // node-segment pairs from the last search (all sides)
    std::size_t searchCount() const;    // how many searches addForces has done
    std::size_t tiedNodes() const;      // nodes tied by *CONTACT_TIED_SURFACE_TO_SURFACE
    // Every node the contacts can load (the mesh's node indices).
    std::span<const int> nodes() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> _impl;
};

} // namespace koppla::fe
