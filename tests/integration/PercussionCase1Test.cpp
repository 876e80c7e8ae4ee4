// The percussion unit's Case 1 (examples/percussion/case1) against its 1D reference
// (examples/percussion/reference.hmf): the system model is the reference with the two cylinders
// replaced by the generated FMU, and the FE model (examples/percussion/mesh/percussion.geo, meshed
// by koppla's Gmsh converter) has the reference's masses, areas and end stops.
#include "Tolerance.hpp"

#include "dyna/DeckReader.hpp"
#include "dyna/DeckWriter.hpp"
#include "fe/output/ModelCheck.hpp"
#include "fe/output/SegmentArea.hpp"
#include "gmsh/GmshReader.hpp"
#include "gmsh/MeshConverter.hpp"

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>

using namespace koppla;
namespace fs = std::filesystem;

namespace {

const fs::path kExample = fs::path(KOPPLA_SOURCE_DIR) / "examples/percussion";

pugi::xml_node systemOf(pugi::xml_document& doc, const fs::path& path) {
    const pugi::xml_parse_result r = doc.load_file(path.c_str());
    EXPECT_TRUE(r) << path << ": " << r.description();
    return doc.child("hopsanmodelfile").child("system");
}

std::map<std::string, std::string> parameters(pugi::xml_node system) {
    std::map<std::string, std::string> out;
    for (pugi::xml_node p : system.child("parameters").children("parameter"))
        out[p.attribute("name").value()] = p.attribute("value").value();
    return out;
}

// A component as text: type and parameters.
std::map<std::string, std::string> components(pugi::xml_node system) {
    std::map<std::string, std::string> out;
    for (pugi::xml_node c : system.child("objects").children("component")) {
        std::string text = c.attribute("typename").value();
        for (pugi::xml_node p : c.child("parameters").children("parameter"))
            text += std::string(" ") + p.attribute("name").value() + "=" + p.attribute("value").value();
        out[c.attribute("name").value()] = text;
    }
    return out;
}

std::set<std::string> connections(pugi::xml_node system,
                                   const std::map<std::string, std::string>& rename = {}) {
    std::set<std::string> out;
    const auto end = [&](const char* c, const char* p) {
        std::string s = std::string(c) + "." + p;
        const auto it = rename.find(s);
        return it == rename.end() ? s : it->second;
    };
    for (pugi::xml_node c : system.child("connections").children("connect")) {
        std::string a = end(c.attribute("startcomponent").value(), c.attribute("startport").value());
        std::string b = end(c.attribute("endcomponent").value(), c.attribute("endport").value());
        if (b < a) std::swap(a, b);
        out.insert(a + " -- " + b);
    }
    return out;
}

// The mesh deck `koppla fe mesh` writes for `mesh`, against the committed one.
void expectCommittedMesh(const gmsh::Conversion& mesh, const std::string& name,
                         const std::string& set) {
    dyna::WriteOptions wo;
    wo.comments = mesh.comments;
    std::ifstream in(kExample / "mesh" / name);
    const std::string committed((std::istreambuf_iterator<char>(in)), {});
    EXPECT_TRUE(committed == dyna::formatDeck(mesh.model, wo))
        << "examples/percussion/mesh/" << name << " is out of date: run koppla fe mesh "
        << "examples/percussion/mesh/percussion.geo " << set << "-o examples/percussion/mesh/" << name;
}

double parameter(const std::map<std::string, std::string>& p, const std::string& name) {
    const auto it = p.find(name);
    EXPECT_NE(it, p.end()) << name;
    return it == p.end() ? 0.0 : std::stod(it->second);
}

} // namespace

// The paper's Figure 5b: everything but the cylinders is the reference model, unchanged.
TEST(PercussionCase1, SystemModelIsTheReferenceWithTheCylindersReplacedByTheFmu) {
    pugi::xml_document refDoc, caseDoc;
    const pugi::xml_node ref = systemOf(refDoc, kExample / "reference.hmf");
    const pugi::xml_node cas = systemOf(caseDoc, kExample / "case1/system.hmf");
    EXPECT_EQ(parameters(ref), parameters(cas));
    EXPECT_EQ(std::string(ref.child("simulationtime").attribute("timestep").value()),
              std::string(cas.child("simulationtime").attribute("timestep").value()));
    auto refComponents = components(ref);
    auto caseComponents = components(cas);
    ASSERT_EQ(refComponents.count("Main_Piston"), 1u);
    ASSERT_EQ(refComponents.count("Control_Valve"), 1u);
    refComponents.erase("Main_Piston");
    refComponents.erase("Control_Valve");
    ASSERT_EQ(caseComponents.count("Link"), 1u);
    EXPECT_EQ(caseComponents["Link"].rfind("FMIWrapperQ", 0), 0u);
    caseComponents.erase("Link");
    EXPECT_EQ(refComponents, caseComponents);
    const std::map<std::string, std::string> rename = {
        {"Main_Piston.P1", "Link.A"},   {"Main_Piston.P2", "Link.B"},
        {"Main_Piston.P3", "Link.Piston"}, {"Control_Valve.P1", "Link.C"},
        {"Control_Valve.P2", "Link.D"}, {"Control_Valve.P3", "Link.Valve"}};
    EXPECT_EQ(connections(ref, rename), connections(cas));
}

// The FE model, meshed here from the .geo, equals the reference's masses and projected areas within
// 1 % (the .geo makes the meshed annuli and volumes exact: equal-area radii) and has its end stops
// where the cylinders have theirs; the committed mesh deck is what the .geo gives.
TEST(PercussionCase1, FeModelHasTheReferencesMassesAreasAndEndStops) {
    pugi::xml_document refDoc;
    const auto p = parameters(systemOf(refDoc, kExample / "reference.hmf"));

    const fs::path dir = fs::path(::testing::TempDir()) / "koppla_percussion_case1";
    fs::remove_all(dir);
    fs::create_directories(dir / "mesh");
    fs::create_directories(dir / "case1");
    const gmsh::Conversion mesh = gmsh::convertMesh(gmsh::readGmsh(kExample / "mesh/percussion.geo"));
    dyna::WriteOptions wo;
    wo.comments = mesh.comments;
    dyna::writeDeck(mesh.model, dir / "mesh/case1.k", wo);
    fs::copy_file(kExample / "case1/case1.k", dir / "case1/case1.k");
    const fe::Model model = dyna::readDeck(dir / "case1/case1.k").model;

    // The paper's counts: 7211 hexahedra and 9855 tetrahedra.
    EXPECT_NEAR(double(mesh.summary.hexes), 7211.0, 0.05 * 7211.0);
    EXPECT_NEAR(double(mesh.summary.tets), 9855.0, 0.05 * 9855.0);

    const fe::ModelReport report = fe::checkModel(model);
    std::map<int, double> mass;
    for (const auto& part : report.parts) mass[part.id] = 4.0 * part.mass; // the full model
    EXPECT_REL_NEAR(mass[1], parameter(p, "m_piston"), 0.01);
    EXPECT_REL_NEAR(mass[2], parameter(p, "m_valve"), 0.01);

    std::map<int, fe::SegmentSetReport> sets;
    for (const auto& s : fe::segmentSetReports(model)) sets[s.id] = s;
    // Outward normals: A and C on the collars' rear faces (-x), B and D on their front faces.
    EXPECT_REL_NEAR(-4.0 * sets[11].areaVector[0], parameter(p, "A_A"), 0.01);
    EXPECT_REL_NEAR(4.0 * sets[12].areaVector[0], parameter(p, "A_B"), 0.01);
    EXPECT_REL_NEAR(-4.0 * sets[13].areaVector[0], parameter(p, "A_C"), 0.01);
    EXPECT_REL_NEAR(4.0 * sets[14].areaVector[0], parameter(p, "A_D"), 0.01);
    for (int id : {11, 12, 13, 14}) { // plane faces: no area off the axis
        EXPECT_LT(std::fabs(sets[id].areaVector[1]), 1e-9) << id;
        EXPECT_LT(std::fabs(sets[id].areaVector[2]), 1e-9) << id;
    }

    // End stops: the gap from each collar face to the liner's shoulder it meets.
    std::map<int, double> nodeX;
    for (const auto& n : model.nodes) nodeX[n.id] = n.x[0];
    const auto planeX = [&](int set) {
        double lo = 1e300, hi = -1e300;
        for (const auto& ns : model.nodeSets)
            if (ns.id == set)
                for (int n : ns.nodes) {
                    lo = std::min(lo, nodeX[n]);
                    hi = std::max(hi, nodeX[n]);
                }
        EXPECT_LT(hi - lo, 1e-12) << "node set " << set << " is not a plane x = const";
        return lo;
    };
    const double x0Piston = 0.04, x0Valve = 0.005; // the reference's start positions
    EXPECT_NEAR(planeX(11) - planeX(21), x0Piston, 1e-12);
    EXPECT_NEAR(planeX(22) - planeX(12), parameter(p, "s_piston") - x0Piston, 1e-12);
    EXPECT_NEAR(planeX(13) - planeX(23), x0Valve, 1e-12);
    EXPECT_NEAR(planeX(24) - planeX(14), parameter(p, "s_valve") - x0Valve, 1e-12);

    // The committed mesh deck is the .geo's (Gmsh 4.8 meshes deterministically).
    expectCommittedMesh(mesh, "case1.k", "");
}

// Case 2's mesh deck (the .geo with TOOL = 1) is current too, and adds the tool: 1040 hex8 (the
// paper's), its far end and its impact face.
TEST(PercussionCase2, CommittedMeshIsTheGeosWithTheTool) {
    gmsh::ReadOptions ro;
    ro.parameters = {{"TOOL", 1.0}, {"NTV", 6.0}};
    const gmsh::Conversion mesh = gmsh::convertMesh(gmsh::readGmsh(kExample / "mesh/percussion.geo", ro));
    std::size_t toolHexes = 0;
    for (const auto& e : mesh.model.solids)
        if (e.part == 6) ++toolHexes;
    EXPECT_EQ(toolHexes, 1040u);
    expectCommittedMesh(mesh, "case2.k", "--set TOOL=1 --set NTV=6 ");
}
