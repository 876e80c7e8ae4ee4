#pragma once
// One direction of a sliding penalty contact (docs/theory/contact.md §3): the nodes of one surface
// against the segments of the other. An automatic surface-to-surface contact is two of these
// (A against B and B against A). Node and segment indices are local to the ContactSet (its compact
// node list); all arrays are contiguous, nothing is allocated per cycle after the first search.

#include "fe/contact/BucketSearch.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace koppla::fe::contact {

struct SlidingSide {
    // Set up by the ContactSet.
    std::vector<int> nodes;            // local node indices of the node side
    std::vector<double> nodeStiffness; // node-side penalty (PENOPT 1: the pair takes the minimum)
    std::vector<std::array<int, 4>> segments; // local node indices, outward; triangle: [3] == [2]
    std::vector<double> segmentStiffness;     // k = SLSFAC SF K A^2 / V
    std::vector<double> segmentDepth;         // deepest penetration still treated, m
    std::vector<std::array<int, 4>> ownSegments; // the node side's own surface (for node normals)
    double vdc = 0.0;                            // percent of critical
    double tolerance = 0.02;                     // parametric extension of a segment
    // A segment is a candidate for a node only if the surfaces face each other:
    // n_node . n_segment < -facing (n_node: the mean normal of the node's own segments).
    double facing = 0.3;

    // Candidate pairs from the positions xL (3 per local node), for a re-search distance margin.
    void search(const std::vector<double>& xL, double margin, int threads);
    // Contact state of every node: among the candidates that face the node's surface and whose
    // projection lies on the segment, the closest one (smallest |gap|); in contact if the node is
    // behind it, not deeper than its depth limit. Then shape functions, normal and force.
    // vNow: the velocities v^{n-1/2}; vPredicted: those predicted for the end of the step from
    // all forces but contact (for the damper, PenaltyLaw.hpp); dt: the step they will be
    // advanced by.
    void compute(const std::vector<double>& xL, const std::vector<double>& vNow,
                 const std::vector<double>& vPredicted,
                 const std::vector<double>& mL, double dt, int threads);
    // Adds the forces (penalty and damping separately) to fp, fd (3 per local node), in node order.
    void scatter(std::vector<double>& fp, std::vector<double>& fd) const;
    std::size_t activeCount() const;
    std::size_t candidateCount() const { return _search.pairCount(); }

  private:
    BucketSearch _search;
    std::vector<double> _boxes, _points;
    std::vector<int> _slot; // local node -> position in `nodes` (-1: none)
    std::vector<std::array<double, 3>> _nodeNormal;
    // Per node: the result of compute().
    std::vector<int> _segment; // -1: no contact
    std::vector<std::array<double, 4>> _N;
    std::vector<std::array<double, 3>> _normal;
    std::vector<double> _fp, _fd;
};

} // namespace koppla::fe::contact
