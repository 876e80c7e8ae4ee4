#pragma once
// A Gmsh model's mesh as plain data (docs/gmsh.md): its nodes and its physical groups with the
// elements of each, as Gmsh numbers and orders them. GmshReader.cpp fills it from a .geo or .msh
// file; MeshConverter.cpp turns it into an fe::Model. Nothing here depends on Gmsh's headers.

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace koppla::gmsh {

// Gmsh's element types (MSH numbers) that become LS-DYNA elements and segments.
constexpr int kLine2 = 1, kTriangle3 = 2, kQuadrangle4 = 3, kTetrahedron4 = 4, kHexahedron8 = 5;

// Elements of one type on one model entity, as gmsh::model::mesh::getElements gives them.
struct ElementBlock {
    int entity = 0;                 // the tag of the entity (of the group's dimension)
    int type = 0;                   // Gmsh element type
    std::string typeName;           // Gmsh's name of the type, e.g. "Prism 6"
    int nodesPerElement = 0;        // of this type
    std::vector<std::size_t> tags;  // element tags
    std::vector<std::size_t> nodes; // nodesPerElement per element, concatenated
};

struct PhysicalGroup {
    int dim = 0;
    int tag = 0;
    std::string name; // "" when the group has no name
    std::vector<int> entities;
    std::vector<ElementBlock> blocks;
};

struct GmshMesh {
    std::filesystem::path source; // the file it came from, for messages
    std::unordered_map<std::size_t, std::array<double, 3>> nodes; // tag -> x, y, z
    std::vector<PhysicalGroup> groups;                            // by dimension, then tag
    std::vector<std::string> warnings; // Gmsh's warnings while reading and meshing
};

// A group for messages: "physical volume 'piston' (tag 1)", "physical surface 3".
std::string describe(const PhysicalGroup& group);

} // namespace koppla::gmsh
