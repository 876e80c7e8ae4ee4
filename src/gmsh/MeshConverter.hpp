#pragma once
// A Gmsh mesh -> the mesh of an LS-DYNA deck (docs/gmsh.md): each 3D physical group a part of
// hexahedra and tetrahedra, each 2D group a segment set oriented out of the volume and a node
// set, each 0D/1D group a node set. Node and element ids are Gmsh's tags.

#include "fe/Model.hpp"
#include "gmsh/GmshMesh.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace koppla::gmsh {

struct PartSummary {
    int id = 0;
    std::string name;
    std::size_t hexes = 0, tets = 0;
};

struct SetSummary {
    int id = 0;
    int dim = 0; // of the physical group
    std::string name;
    std::size_t segments = 0; // 2D groups only
    std::size_t nodes = 0;
};

struct MeshSummary {
    std::size_t nodes = 0, hexes = 0, tets = 0;
    std::vector<PartSummary> parts;
    std::vector<SetSummary> segmentSets; // 2D groups
    std::vector<SetSummary> nodeSets;    // every group of dimension 0, 1 or 2
};

struct Conversion {
    fe::Model model;                   // nodes, solids, parts (SECID = MID = PID), sets
    std::vector<std::string> comments; // for the deck: where each id came from
    MeshSummary summary;
};

// Bad meshes are koppla::Errors naming the file and the group, element or face: no 3D physical
// group, an element type other than 4-node tetrahedra and 8-node hexahedra in a 3D group (or
// triangles and quadrangles in a 2D group), an inverted element, a volume element in two 3D
// groups, a surface face that bounds no volume element of a 3D group or two of them, a node of a
// 0D/1D group on no volume element, two node sets with one id.
Conversion convertMesh(const GmshMesh& mesh);

} // namespace koppla::gmsh
