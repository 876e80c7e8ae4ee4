#pragma once
// The geometry the converter checks and orients by: solid volumes and outward faces in LS-DYNA's
// node numbering (which Gmsh's first-order tetrahedra and hexahedra share).

#include <array>
#include <cstddef>
#include <span>

namespace koppla::gmsh {

using Point = std::array<double, 3>;

// A hexahedron's faces with N1-N4 counter-clockwise seen from N5-N8 (0-based), each listed so
// that the right-hand rule gives the outward normal; a tetrahedron's (positive volume) likewise.
inline constexpr std::array<std::array<int, 4>, 6> kHexFaces{
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
inline constexpr std::array<std::array<int, 3>, 4> kTetFaces{
    {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}};

// How a solid fails the check, if it does.
struct SolidCheck {
    bool ok = true;
    double volume = 0.0; // tetrahedron: exact; hexahedron: one-point, 8 det J at the centre
    int badCorner = -1;  // hexahedron: the first node (0-based) with a non-positive Jacobian
};

// `x` holds 4 (tetrahedron) or 8 (hexahedron) points. A volume below 1e-12 h^3 (h the largest
// distance from the first node) is not ok, nor is a hexahedron's non-positive corner Jacobian
// (the solver refuses both).
SolidCheck checkSolid(std::span<const Point> x);

} // namespace koppla::gmsh
