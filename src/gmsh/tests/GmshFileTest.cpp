// Gmsh models from tests/data/gmsh through Gmsh, the converter, the deck writer, koppla's deck
// reader (with its geometry check) and the model check: counts, volumes (mass = rho V) and the
// segment sets' areas and area vectors against closed forms, and the files Gmsh cannot read.

#include "gmsh/GmshReader.hpp"
#include "gmsh/MeshConverter.hpp"

#include "core/Error.hpp"
#include "dyna/DeckReader.hpp"
#include "dyna/DeckWriter.hpp"
#include "fe/output/ModelCheck.hpp"

#include "Tolerance.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

using namespace koppla;
using namespace koppla::gmsh;

namespace {

constexpr double kRho = 7850.0;

std::filesystem::path data(const std::string& name) {
    return std::filesystem::path(KOPPLA_SOURCE_DIR) / "tests/data/gmsh" / name;
}

// A temporary folder for one test.
struct TempDir {
    std::filesystem::path path;
    TempDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = std::filesystem::temp_directory_path() /
               fmt::format("koppla_gmsh_{}_{}", info->test_suite_name(), info->name());
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

struct Converted {
    Conversion conversion;
    fe::Model deck; // the written deck as read back, with sections and materials
    fe::ModelReport report;
};

// Converts `file`, writes the mesh deck, includes it from a deck with *SECTION_SOLID (ELFORM 1)
// and steel *MAT_ELASTIC for every part, and reads and checks that.
Converted convert(const std::filesystem::path& file, const ReadOptions& options = {}) {
    Converted c;
    c.conversion = convertMesh(readGmsh(file, options));
    TempDir dir;
    dyna::writeDeck(c.conversion.model, dir.path / "mesh.k", {c.conversion.comments});
    std::string main = "*KEYWORD\n*INCLUDE\nmesh.k\n";
    for (const auto& p : c.conversion.model.parts)
        main +=
            fmt::format("*SECTION_SOLID\n{},1\n*MAT_ELASTIC\n{},{},2.1e11,0.3\n", p.id, p.id, kRho);
    main += "*END\n";
    std::ofstream(dir.path / "main.k") << main;
    dyna::ReadOptions ro;
    ro.checkGeometry = true;
    c.deck = dyna::readDeck(dir.path / "main.k", ro).model;
    c.report = fe::checkModel(c.deck);
    return c;
}

const fe::SegmentSetReport& segmentSet(const fe::ModelReport& r, int id) {
    for (const auto& s : r.segmentSets)
        if (s.id == id) return s;
    throw Error(fmt::format("no segment set {}", id));
}

std::string errorOf(const std::filesystem::path& file, const ReadOptions& options = {}) {
    try {
        convertMesh(readGmsh(file, options));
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

// Box Lx x Ly x Lz = 0.1 x 0.05 x 0.02 m, 5 x 4 x 2 hexahedra (box.geo).
TEST(GmshFile, BoxOfHexahedra) {
    const Converted c = convert(data("box.geo"));
    const double lx = 0.1, ly = 0.05, lz = 0.02;
    EXPECT_EQ(c.deck.nodes.size(), 6u * 5u * 3u);
    EXPECT_EQ(c.report.hexes, 40u);
    EXPECT_EQ(c.report.tets, 0u);
    ASSERT_EQ(c.report.parts.size(), 1u);
    EXPECT_EQ(c.report.parts[0].id, 1);
    EXPECT_EQ(c.report.parts[0].title, "block");
    EXPECT_REL_NEAR(c.report.parts[0].mass, kRho * lx * ly * lz, 1e-13);
    EXPECT_EQ(c.report.quality.inverted, 0u);
    // The closed skin: area 2 (LxLy + LyLz + LzLx), sum n dA = 0 (outward everywhere, or the
    // face pairs would not cancel... and the single faces say which way).
    const auto& skin = segmentSet(c.report, 11);
    EXPECT_EQ(skin.title, "skin");
    EXPECT_EQ(skin.segments, 2u * (20 + 8 + 10));
    EXPECT_REL_NEAR(skin.area, 2 * (lx * ly + ly * lz + lz * lx), 1e-13);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(skin.areaVector[k], 0.0, 1e-15);
    const auto& xmax = segmentSet(c.report, 12);
    EXPECT_REL_NEAR(xmax.area, ly * lz, 1e-13);
    EXPECT_REL_NEAR(xmax.areaVector[0], ly * lz, 1e-13); // +x: out of the box
    EXPECT_NEAR(xmax.areaVector[1], 0.0, 1e-18);
    EXPECT_NEAR(xmax.areaVector[2], 0.0, 1e-18);
    const auto& bottom = segmentSet(c.report, 13);
    EXPECT_REL_NEAR(bottom.areaVector[2], -lx * ly, 1e-13); // -z: out of the box
    // Node sets: the faces' (same ids), the edge's 3 nodes, the corner's 1; titles kept.
    ASSERT_EQ(c.deck.nodeSets.size(), 5u);
    EXPECT_EQ(c.deck.nodeSets[1].id, 12);
    EXPECT_EQ(c.deck.nodeSets[1].nodes.size(), 5u * 3u);
    EXPECT_EQ(c.deck.nodeSets[3].title, "z axis edge");
    EXPECT_EQ(c.deck.nodeSets[3].nodes.size(), 3u);
    EXPECT_EQ(c.deck.nodeSets[4].nodes.size(), 1u);
    EXPECT_EQ(c.deck.segmentSets[1].title, "x = Lx");
}

TEST(GmshFile, SetParameters) {
    ReadOptions o;
    o.parameters = {{"Lx", 0.3}, {"nx", 3}};
    const Converted c = convert(data("box.geo"), o);
    EXPECT_EQ(c.report.hexes, 3u * 4u * 2u);
    EXPECT_REL_NEAR(c.report.parts[0].volume, 0.3 * 0.05 * 0.02, 1e-13);
    // The same file again without: the parameters do not outlive a read.
    EXPECT_EQ(convertMesh(readGmsh(data("box.geo"))).summary.hexes, 40u);
}

TEST(GmshFile, UnknownParameter) {
    ReadOptions o;
    o.parameters = {{"Lq", 1.0}};
    EXPECT_TRUE(contains(
        errorOf(data("box.geo"), o),
        {"box.geo: --set Lq: the .geo defines no parameter Lq", "it defines Lx, Ly, Lz, nx"}));
}

// The annular quarter ri = 0.01, ro = 0.02, h = 0.03 m revolved in m = 12 layers: hexahedra only.
// Its nodes lie on the circles, so the mesh is the polygon of m chords of dtheta = pi / 24: the
// volume is h m (ro^2 - ri^2) sin(dtheta) / 2, within 1 - sin(dtheta) / dtheta = 2.9e-3 of the
// circle's pi/4 (ro^2 - ri^2) h, and the outer area m 2 ro sin(dtheta / 2) h, within
// 1 - sin(dtheta/2) / (dtheta/2) = 7.1e-4 of ro h pi / 2. The chords' area vectors add up
// exactly to the arcs': (ro h, ro h, 0).
TEST(GmshFile, RevolvedAnnulusIsAllHexahedra) {
    const Converted c = convert(data("annulus_quarter.geo"));
    const double ri = 0.01, ro = 0.02, h = 0.03, m = 12, dt = std::numbers::pi / 2 / m;
    EXPECT_EQ(c.report.tets, 0u);
    EXPECT_EQ(c.report.hexes, 4u * 6u * 12u);
    EXPECT_EQ(c.deck.nodes.size(), 5u * 7u * 13u);
    const double volume = h * m * (ro * ro - ri * ri) * std::sin(dt) / 2;
    EXPECT_REL_NEAR(c.report.parts[0].volume, volume, 1e-12);
    EXPECT_REL_NEAR(c.report.parts[0].mass, kRho * volume, 1e-12);
    const double chordal = 1 - std::sin(dt / 2) / (dt / 2);
    EXPECT_LT(chordal, 7.2e-4);
    // The sector's chordal error: 1 - sin(dtheta) / dtheta = 2.9e-3.
    EXPECT_REL_NEAR(volume, std::numbers::pi / 4 * (ro * ro - ri * ri) * h,
                    1.01 * (1 - std::sin(dt) / dt));
    const auto& outer = segmentSet(c.report, 2);
    EXPECT_REL_NEAR(outer.area, m * 2 * ro * std::sin(dt / 2) * h, 1e-12);
    EXPECT_REL_NEAR(outer.area, ro * h * std::numbers::pi / 2, 1.01 * chordal);
    EXPECT_REL_NEAR(outer.areaVector[0], ro * h, 1e-12);
    EXPECT_REL_NEAR(outer.areaVector[1], ro * h, 1e-12);
    EXPECT_NEAR(outer.areaVector[2], 0.0, 1e-17);
    const auto& inner = segmentSet(c.report, 3); // out of the volume: towards the axis
    EXPECT_REL_NEAR(inner.areaVector[0], -ri * h, 1e-12);
    EXPECT_REL_NEAR(inner.areaVector[1], -ri * h, 1e-12);
    const auto& bottom = segmentSet(c.report, 4);
    EXPECT_REL_NEAR(bottom.areaVector[2], -volume / h, 1e-12);
    const auto& closed = segmentSet(c.report, 5);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(closed.areaVector[k], 0.0, 1e-17);
}

// A hexahedral and a tetrahedral box of side a = 0.01 m in one model (mixed.geo).
TEST(GmshFile, MixedHexAndTetParts) {
    const Converted c = convert(data("mixed.geo"));
    const double a = 0.01;
    ASSERT_EQ(c.report.parts.size(), 2u);
    EXPECT_EQ(c.report.parts[0].title, "hex box");
    EXPECT_EQ(c.report.parts[0].hexes, 27u);
    EXPECT_EQ(c.report.parts[0].tets, 0u);
    EXPECT_EQ(c.report.parts[1].title, "tet box");
    EXPECT_EQ(c.report.parts[1].hexes, 0u);
    EXPECT_GT(c.report.parts[1].tets, 20u);
    for (const auto& p : c.report.parts) EXPECT_REL_NEAR(p.volume, a * a * a, 1e-12);
    const auto& face = segmentSet(c.report, 3);
    EXPECT_REL_NEAR(face.area, a * a, 1e-12);
    EXPECT_REL_NEAR(face.areaVector[0], a * a, 1e-12);
    for (const auto& s : c.deck.segmentSets[0].segments) EXPECT_EQ(s[3], s[2]); // triangles
    const auto& skin = segmentSet(c.report, 4);
    EXPECT_REL_NEAR(skin.area, 6 * a * a, 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(skin.areaVector[k], 0.0, 1e-18);
    // The boxes share no node: 64 nodes of the hexahedral one, the rest the other's.
    std::size_t hexNodes = 0;
    for (const auto& n : c.deck.nodes) hexNodes += n.x[0] < 1.5 * a;
    EXPECT_EQ(hexNodes, 64u);
}

TEST(GmshFile, SizeFactor) {
    // Mesh.MeshSizeFactor 2 doubles the tetrahedral box's element size a / 3: fewer elements.
    const MeshSummary fine = convertMesh(readGmsh(data("mixed.geo"))).summary;
    ReadOptions o;
    o.sizeFactor = 2.0;
    const MeshSummary coarse = convertMesh(readGmsh(data("mixed.geo"), o)).summary;
    EXPECT_EQ(coarse.hexes, 27u); // the layers do not depend on sizes
    EXPECT_LT(2 * coarse.tets, fine.tets);
    o.sizeFactor = 0.0;
    EXPECT_TRUE(contains(errorOf(data("mixed.geo"), o), {"--size-factor: expected a positive"}));
}

TEST(GmshFile, NoVolumeGroup) {
    EXPECT_TRUE(contains(errorOf(data("no_volume_group.geo")),
                         {"no_volume_group.geo: no 3D physical group"}));
}

TEST(GmshFile, Prisms) {
    EXPECT_TRUE(contains(errorOf(data("prisms.geo")),
                         {"prisms.geo: unsupported element type Prism 6 (Gmsh type 6) in physical "
                          "volume 'wedge' (tag 7)"}));
}

TEST(GmshFile, SecondOrder) {
    EXPECT_TRUE(contains(errorOf(data("second_order.geo")),
                         {"second_order.geo: unsupported element type Tetrahedron 10 (Gmsh type "
                          "11) in physical volume 'quadratic' (tag 1)",
                          "Mesh.ElementOrder = 1"}));
}

TEST(GmshFile, InvertedElement) {
    EXPECT_TRUE(contains(errorOf(data("inverted.msh")),
                         {"inverted.msh: element 1 (Hexahedron 8, nodes 5 6 7 8 1 2 3 4) in "
                          "physical volume 'flipped' (tag 1)",
                          "is inverted (volume -1)"}));
}

TEST(GmshFile, UnreadableFiles) {
    EXPECT_TRUE(contains(errorOf(data("not_a_mesh.msh")),
                         {"not_a_mesh.msh: Gmsh could not read the .msh file"}));
    EXPECT_TRUE(contains(errorOf(data("syntax_error.geo")),
                         {"syntax_error.geo: Gmsh could not read the .geo file", "syntax error"}));
    EXPECT_TRUE(contains(errorOf(data("no_such.geo")), {"no_such.geo: no such file"}));
    EXPECT_TRUE(contains(errorOf(data("README.md")), {"README.md: expected a Gmsh .geo or .msh"}));
    ReadOptions o;
    o.parameters = {{"a", 1.0}};
    EXPECT_TRUE(contains(errorOf(data("inverted.msh"), o), {"--set applies to .geo files"}));
    // Gmsh is usable after its errors.
    EXPECT_EQ(convertMesh(readGmsh(data("box.geo"))).summary.hexes, 40u);
}

TEST(GmshFile, ParameterSyntax) {
    EXPECT_EQ(parseParameter("Lx=0.25"), (std::pair<std::string, double>{"Lx", 0.25}));
    EXPECT_THROW(parseParameter("Lx"), Error);
    EXPECT_THROW(parseParameter("Lx=abc"), Error);
    EXPECT_THROW(parseParameter("=1"), Error);
}

} // namespace
