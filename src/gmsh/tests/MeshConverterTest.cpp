// The converter on hand-built Gmsh meshes (no Gmsh call): the mapping of groups to parts and sets,
// the orientation of segments (a face given inward is reversed, one given outward kept), and
// every bad mesh it refuses, with the file, group, element or face in the message.

#include "gmsh/MeshConverter.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <initializer_list>

using namespace koppla;
using namespace koppla::gmsh;

namespace {

// Two unit cubes side by side along x (nodes 1..12: node 1 + i + 3 j + 6 k at (i, j, k)),
// element 101 (x in 0..1) and 102 (1..2), in physical volume "bar" (tag 1).
GmshMesh twoCubes() {
    GmshMesh m;
    m.source = "cubes.msh";
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i)
                m.nodes[std::size_t(1 + i + 3 * j + 6 * k)] = {double(i), double(j), double(k)};
    const auto n = [](int i, int j, int k) { return std::size_t(1 + i + 3 * j + 6 * k); };
    ElementBlock b{1, kHexahedron8, "Hexahedron 8", 8, {101, 102}, {}};
    for (int i = 0; i < 2; ++i)
        for (const auto node : {n(i, 0, 0), n(i + 1, 0, 0), n(i + 1, 1, 0), n(i, 1, 0), n(i, 0, 1),
                                n(i + 1, 0, 1), n(i + 1, 1, 1), n(i, 1, 1)})
            b.nodes.push_back(node);
    m.groups.push_back({3, 1, "bar", {1}, {b}});
    return m;
}

PhysicalGroup surface(int tag, std::string name, int type, std::vector<std::size_t> nodes) {
    const int k = type == kQuadrangle4 ? 4 : 3;
    ElementBlock b{5, type, type == kQuadrangle4 ? "Quadrilateral 4" : "Triangle 3", k, {}, nodes};
    for (std::size_t e = 0; e < nodes.size() / std::size_t(k); ++e) b.tags.push_back(500 + e);
    return {2, tag, std::move(name), {5}, {b}};
}

std::string errorOf(const GmshMesh& m) {
    try {
        convertMesh(m);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& text, std::initializer_list<std::string_view> parts) {
    for (const auto p : parts)
        if (text.find(p) == std::string::npos) {
            ADD_FAILURE() << "'" << p << "' not in: " << text;
            return false;
        }
    return true;
}

TEST(MeshConverter, PartsAndOrientedSegments) {
    GmshMesh m = twoCubes();
    // The end x = 0 given inward (normal +x: 1 4 10 7 is counter-clockwise seen from -x... i.e.
    // its right-hand normal is +x), the end x = 2 given outward (+x), both as Gmsh might.
    m.groups.push_back(surface(2, "ends", kQuadrangle4, {1, 4, 10, 7, 3, 6, 12, 9}));
    m.groups.push_back(surface(3, "", kQuadrangle4, {3, 6, 12, 9}));
    m.groups.push_back({0, 4, "corner", {1}, {{1, 15, "Point", 1, {900}, {1}}}});
    const Conversion c = convertMesh(m);
    ASSERT_EQ(c.model.parts.size(), 1u);
    EXPECT_EQ(c.model.parts[0].id, 1);
    EXPECT_EQ(c.model.parts[0].title, "bar");
    EXPECT_EQ(c.model.parts[0].section, 1);
    EXPECT_EQ(c.model.parts[0].material, 1);
    ASSERT_EQ(c.model.solids.size(), 2u);
    EXPECT_EQ(c.model.solids[0].id, 101);
    EXPECT_EQ(c.model.solids[1].nodes, (std::array<int, 8>{2, 3, 6, 5, 8, 9, 12, 11}));
    EXPECT_EQ(c.model.nodes.size(), 12u);
    ASSERT_EQ(c.model.segmentSets.size(), 2u);
    EXPECT_EQ(c.model.segmentSets[0].title, "ends");
    // x = 0 outward is -x: 1 7 10 4 (the given 1 4 10 7 reversed); x = 2 kept as given.
    EXPECT_EQ(c.model.segmentSets[0].segments[0], (std::array<int, 4>{1, 7, 10, 4}));
    EXPECT_EQ(c.model.segmentSets[0].segments[1], (std::array<int, 4>{3, 6, 12, 9}));
    EXPECT_EQ(c.model.segmentSets[1].segments[0], (std::array<int, 4>{3, 6, 12, 9}));
    // Node sets: the surfaces' nodes with the surfaces' ids, the point's.
    ASSERT_EQ(c.model.nodeSets.size(), 3u);
    EXPECT_EQ(c.model.nodeSets[0].id, 2);
    EXPECT_EQ(c.model.nodeSets[0].nodes, (std::vector<int>{1, 3, 4, 6, 7, 9, 10, 12}));
    EXPECT_EQ(c.model.nodeSets[2].id, 4);
    EXPECT_EQ(c.model.nodeSets[2].title, "corner");
    EXPECT_EQ(c.model.nodeSets[2].nodes, (std::vector<int>{1}));
    EXPECT_EQ(c.summary.hexes, 2u);
    EXPECT_EQ(c.summary.segmentSets.at(0).segments, 2u);
    EXPECT_EQ(c.summary.segmentSets.at(0).nodes, 8u);
    bool named = false;
    for (const auto& line : c.comments)
        named = named || line == "segment set 2 <- physical surface 'ends' (tag 2): 2 segments, "
                                 "normals out of the volume; node set 2: its 8 nodes";
    EXPECT_TRUE(named);
}

TEST(MeshConverter, TetrahedronFacesAsTriangles) {
    GmshMesh m;
    m.source = "tet.msh";
    m.nodes = {{1, {0, 0, 0}}, {2, {1, 0, 0}}, {3, {0, 1, 0}}, {4, {0, 0, 1}}, {5, {9, 9, 9}}};
    m.groups.push_back(
        {3, 2, "tet", {1}, {{1, kTetrahedron4, "Tetrahedron 4", 4, {7}, {1, 2, 3, 4}}}});
    // The face z = 0 given with normal +z (inward) and the slanted face given outward.
    m.groups.push_back(surface(5, "faces", kTriangle3, {1, 2, 3, 2, 3, 4}));
    const Conversion c = convertMesh(m);
    EXPECT_EQ(c.model.solids.at(0).nodes, (std::array<int, 8>{1, 2, 3, 4, 4, 4, 4, 4}));
    EXPECT_TRUE(c.model.solids[0].isTetrahedron());
    EXPECT_EQ(c.model.nodes.size(), 4u); // node 5 is on no element: not written
    EXPECT_EQ(c.model.segmentSets.at(0).segments[0], (std::array<int, 4>{1, 3, 2, 2}));
    EXPECT_EQ(c.model.segmentSets[0].segments[1], (std::array<int, 4>{2, 3, 4, 4}));
    EXPECT_EQ(c.summary.tets, 1u);
}

TEST(MeshConverter, NoVolumeGroup) {
    GmshMesh m = twoCubes();
    m.groups.front().dim = 2;
    EXPECT_TRUE(contains(errorOf(m), {"cubes.msh: no 3D physical group"}));
}

TEST(MeshConverter, UnsupportedVolumeElement) {
    GmshMesh m = twoCubes();
    m.groups[0].blocks.push_back({1, 6, "Prism 6", 6, {200}, {1, 2, 4, 7, 8, 10}});
    EXPECT_TRUE(contains(errorOf(m), {"cubes.msh: unsupported element type Prism 6 (Gmsh type 6) "
                                      "in physical volume 'bar' (tag 1) (volume 1)",
                                      "Recombine"}));
    m = twoCubes();
    m.groups[0].blocks[0].type = 11; // nothing but the type matters before the check
    m.groups[0].blocks[0].typeName = "Tetrahedron 10";
    EXPECT_TRUE(contains(errorOf(m), {"Tetrahedron 10 (Gmsh type 11)", "Mesh.ElementOrder = 1"}));
}

TEST(MeshConverter, InvertedElement) {
    GmshMesh m = twoCubes();
    auto& nodes = m.groups[0].blocks[0].nodes; // element 102: swap bottom and top
    std::swap_ranges(nodes.begin() + 8, nodes.begin() + 12, nodes.begin() + 12);
    EXPECT_TRUE(contains(errorOf(m), {"cubes.msh: element 102 (Hexahedron 8, nodes 8 9 12 11 2 3 "
                                      "6 5) in physical volume 'bar' (tag 1) (volume 1) is "
                                      "inverted (volume -1)"}));
    m = twoCubes(); // one corner folded through the element: node 12 moved below the bottom
    m.nodes[12] = {0.5, 0.5, -0.2};
    EXPECT_TRUE(contains(errorOf(m), {"element 102", "inverted at its node"}));
}

TEST(MeshConverter, FaceBoundingNoOrTwoElements) {
    GmshMesh m = twoCubes();
    m.groups.push_back(surface(2, "mid", kQuadrangle4, {2, 5, 11, 8})); // the shared face
    EXPECT_TRUE(contains(errorOf(m), {"cubes.msh: physical surface 'mid' (tag 2) (surface 5): face "
                                      "element 500 (nodes 2 5 11 8): it is shared by "
                                      "elements 101 (physical volume 'bar' (tag 1)) and 102"}));
    m = twoCubes();
    m.groups.push_back(surface(2, "diagonal", kTriangle3, {1, 5, 12}));
    EXPECT_TRUE(contains(errorOf(m), {"physical surface 'diagonal' (tag 2)", "nodes 1 5 12",
                                      "bounds no volume element"}));
}

TEST(MeshConverter, ElementInTwoParts) {
    GmshMesh m = twoCubes();
    PhysicalGroup again = m.groups[0];
    again.tag = 2;
    again.name = "again";
    m.groups.push_back(again);
    EXPECT_TRUE(contains(errorOf(m), {"element 101 is in physical volume 'bar' (tag 1) and in "
                                      "physical volume 'again' (tag 2)"}));
}

TEST(MeshConverter, NodeSetIdsCollide) {
    GmshMesh m = twoCubes();
    m.groups.push_back(surface(2, "end", kQuadrangle4, {3, 6, 12, 9}));
    m.groups.push_back({1, 2, "edge", {3}, {{3, kLine2, "Line 2", 2, {800}, {1, 2}}}});
    EXPECT_TRUE(contains(errorOf(m), {"physical surface 'end' (tag 2) and physical curve 'edge' "
                                      "(tag 2) would both be node set 2"}));
}

TEST(MeshConverter, NodeOffTheVolume) {
    GmshMesh m = twoCubes();
    m.nodes[50] = {5, 5, 5};
    m.groups.push_back({0, 9, "", {7}, {{7, 15, "Point", 1, {801}, {50}}}});
    EXPECT_TRUE(contains(errorOf(m), {"physical point 9: node 50 is on no volume element"}));
}

} // namespace
