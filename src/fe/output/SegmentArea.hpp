#pragma once
// Areas of segment sets (docs/theory/fe-output.md §2): what `koppla fe check` reports per set so
// that a user can see a pressure surface is the one meant, and oriented as meant.

#include "fe/Model.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace koppla::fe {

struct SegmentSetReport {
    int id = 0;
    std::string title;
    std::size_t segments = 0;
    double area = 0.0; // m^2, sum of the segments' areas
    Vec3 areaVector{}; // m^2, sum of n dA (right-hand rule N1 -> N2 -> N3): the signed areas
                       // projected on the yz, zx and xy planes; 0 for a closed surface
};

// A segment's vector area: for a triangle (x2 - x1) x (x3 - x1) / 2, for a quadrangle
// (x3 - x1) x (x4 - x2) / 2 (exact for any four points: the integral of n dA over the bilinear
// patch); its area: the triangle's |vector area|, the quadrangle's integral of |x_xi x x_eta| by
// 2 x 2 Gauss points (exact for a plane quadrangle).
Vec3 segmentAreaVector(const std::array<Vec3, 4>& x, bool triangle);
double segmentArea(const std::array<Vec3, 4>& x, bool triangle);

// One report per segment set, in the model's order. A segment node that is not a node of the
// model is a koppla::Error naming the set and the node.
std::vector<SegmentSetReport> segmentSetReports(const Model& model);

} // namespace koppla::fe
