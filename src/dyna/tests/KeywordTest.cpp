// Each keyword's fields and defaults, compared with the card tables of FE.md §1.2 (pydyna's
// schemas) and the LS-DYNA rule that 0 in a field with a non-zero default means the default.

#include "DeckTestSupport.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace koppla;
using namespace koppla::dyna;
using namespace koppla::dyna::test;

namespace {

// A unit hex (part 1, elastic, ELFORM 1) and a tetrahedron on top (part 2, rigid, ELFORM 10).
const std::string kMesh = "*KEYWORD\n"
                          "*NODE\n1,0,0,0\n2,1,0,0\n3,1,1,0\n4,0,1,0\n5,0,0,1\n6,1,0,1\n7,1,1,1\n"
                          "8,0,1,1\n9,0.5,0.5,2\n"
                          "*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n2,2,5,6,7,9,9,9,9,9\n"
                          "*PART\ncube\n1,1,1\n*PART\ntip\n2,2,2\n"
                          "*SECTION_SOLID\n1\n*SECTION_SOLID\n2,10\n"
                          "*MAT_ELASTIC\n1,7850,2.1e11,0.3\n*MAT_RIGID\n2,7850,2.1e11,0.3\n"
                          "*SET_NODE_LIST\n10\n1,2,3,4\n"
                          "*SET_PART_LIST\n20\n1,2\n"
                          "*SET_SEGMENT\n30\n5,6,7,8\n"
                          "*DEFINE_CURVE\n40\n0,0\n1,1\n";

fe::Model read(const std::string& extra) {
    return readText(kMesh + extra).model;
}

} // namespace

TEST(Keywords, MeshPartsSectionsMaterials) {
    const auto m = read("");
    ASSERT_EQ(m.nodes.size(), 9u);
    EXPECT_DOUBLE_EQ(m.nodes[8].x[0], 0.5);
    EXPECT_EQ(m.nodes[8].tc, 0); // blank TC, RC: 0
    ASSERT_EQ(m.parts.size(), 2u);
    EXPECT_EQ(m.parts[0].title, "cube");
    EXPECT_EQ(m.parts[0].section, 1);
    EXPECT_EQ(m.parts[0].material, 1);
    EXPECT_EQ(m.parts[0].hourglass, 0); // blank HGID
    EXPECT_EQ(m.sections[0].elform, 1); // blank ELFORM: 1
    EXPECT_EQ(m.materials[0].kind, fe::Material::Kind::Elastic);
    EXPECT_DOUBLE_EQ(m.materials[0].nu, 0.3);
    EXPECT_EQ(m.materials[1].kind, fe::Material::Kind::Rigid);
    EXPECT_EQ(m.materials[1].cmo, 0); // no card 2: no constraints
    // Defaults of the global controls when no *CONTROL card is given.
    EXPECT_DOUBLE_EQ(m.control.tssfac, 0.9);
    EXPECT_DOUBLE_EQ(m.control.slsfac, 0.1);
    EXPECT_EQ(m.control.ihq, 1);
}

TEST(Keywords, NodeConstraintCodes) {
    const auto m = readText("*NODE\n"
                            "       1             0.0             0.0             0.0       4"
                            "       7\n")
                       .model;
    EXPECT_EQ(m.nodes[0].tc, 4);
    EXPECT_EQ(m.nodes[0].rc, 7);
}

TEST(Keywords, OptionsAndAliases) {
    const auto m = readText("*NODE\n1,0,0,0\n"
                            "*SECTION_SOLID_TITLE\nfully integrated\n3,2\n"
                            "*MAT_001\n5,1000,1e9,0.25\n"
                            "*MAT_ELASTIC_TITLE\nsteel\n6,7850,2.1e11,0.3\n"
                            "*MAT_020_TITLE\nrigid\n7,7850,2.1e11,0.3\n1.0,7,0\n"
                            "*HOURGLASS_TITLE\nhg\n8\n"
                            "*SET_NODE_LIST_TITLE\nends\n11\n1\n"
                            "*SET_NODE\n12\n1\n"
                            "*DEFINE_CURVE_TITLE\nramp\n41\n0,0\n1,2\n")
                       .model;
    EXPECT_EQ(m.sections.at(0).id, 3);
    EXPECT_EQ(m.sections.at(0).elform, 2);
    ASSERT_EQ(m.materials.size(), 3u);
    EXPECT_DOUBLE_EQ(m.materials[0].E, 1e9);
    EXPECT_EQ(m.materials[1].id, 6);
    EXPECT_EQ(m.materials[2].kind, fe::Material::Kind::Rigid);
    EXPECT_EQ(m.materials[2].cmo, 1); // "1.0": an integral real is accepted
    EXPECT_EQ(m.materials[2].con1, 7);
    EXPECT_EQ(m.hourglasses.at(0).id, 8);
    ASSERT_EQ(m.nodeSets.size(), 2u);
    EXPECT_EQ(m.nodeSets[0].title, "ends"); // the _TITLE line names the set
    EXPECT_EQ(m.nodeSets[1].title, "");
    EXPECT_EQ(m.curves.at(0).id, 41);
}

TEST(Keywords, HourglassDefaults) {
    // *HOURGLASS: IHQ 0 (the global one), QM 0.1; *CONTROL_HOURGLASS: IHQ 0 -> 1, QH 0.1.
    const auto m = read("*HOURGLASS\n3\n4,5,0.15\n*CONTROL_HOURGLASS\n\n");
    EXPECT_EQ(m.hourglasses[0].ihq, 0);
    EXPECT_DOUBLE_EQ(m.hourglasses[0].qm, 0.1);
    EXPECT_EQ(m.hourglasses[1].ihq, 5);
    EXPECT_DOUBLE_EQ(m.hourglasses[1].qm, 0.15);
    EXPECT_EQ(m.control.ihq, 1);
    EXPECT_DOUBLE_EQ(m.control.qh, 0.1);
    const auto c = read("*CONTROL_HOURGLASS\n4,0.05\n").control;
    EXPECT_EQ(c.ihq, 4);
    EXPECT_DOUBLE_EQ(c.qh, 0.05);
}

TEST(Keywords, Sets) {
    const auto m = read("*SET_SEGMENT_TITLE\ncavity A\n31\n1,2,3\n1,2,3,3\n*SET_PART\n21\n2\n");
    EXPECT_EQ(m.nodeSets[0].nodes, (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(m.partSets[0].parts, (std::vector<int>{1, 2}));
    EXPECT_EQ(m.partSets[1].id, 21);
    EXPECT_EQ(m.segmentSets[0].segments[0], (std::array<int, 4>{5, 6, 7, 8}));
    // A triangle: blank N4 is N3, as is an explicit N4 = N3.
    EXPECT_EQ(m.segmentSets[1].segments[0], (std::array<int, 4>{1, 2, 3, 3}));
    EXPECT_EQ(m.segmentSets[1].segments[1], (std::array<int, 4>{1, 2, 3, 3}));
    EXPECT_EQ(m.segmentSets[1].title, "cavity A");
}

TEST(Keywords, GeneratedSets) {
    const auto m =
        read("*SET_NODE_LIST_GENERATE\n12\n1,3,7,9\n*SET_PART_LIST_GENERATE_TITLE\nall\n22\n1,2\n");
    EXPECT_EQ(m.nodeSets[1].id, 12);
    EXPECT_EQ(m.nodeSets[1].nodes, (std::vector<int>{1, 2, 3, 7, 8, 9}));
    EXPECT_EQ(m.partSets[1].parts, (std::vector<int>{1, 2}));
    EXPECT_TRUE(contains(errorOf(kMesh + "*SET_NODE_LIST_GENERATE\n12\n5,3\n"),
                         {"runs backwards", "field B1END"}));
    EXPECT_TRUE(contains(errorOf(kMesh + "*SET_NODE_LIST_GENERATE\n12\n8,10\n"),
                         {"node 10 is not defined", "*SET_NODE_LIST_GENERATE", "field B1BEG"}));
}

TEST(Keywords, CurveDefaultsAndScales) {
    // SFA, SFO blank -> 1, OFFA, OFFO blank -> 0 (FE.md §1.2); 0 -> 1 as well.
    const auto m = read("*DEFINE_CURVE\n42,0,0.0,2,0.5,-1\n0,1\n2,3\n");
    const auto& c0 = m.curves[0];
    EXPECT_DOUBLE_EQ(c0.sfa, 1.0);
    EXPECT_DOUBLE_EQ(c0.sfo, 1.0);
    EXPECT_DOUBLE_EQ(c0.offa, 0.0);
    EXPECT_EQ(c0.abscissa, (std::vector<double>{0, 1}));
    const auto& c1 = m.curves[1];
    EXPECT_DOUBLE_EQ(c1.sfa, 1.0);
    EXPECT_DOUBLE_EQ(c1.sfo, 2.0);
    EXPECT_DOUBLE_EQ(c1.offa, 0.5);
    EXPECT_DOUBLE_EQ(c1.offo, -1.0);
    EXPECT_EQ(c1.ordinate, (std::vector<double>{1, 3}));
}

TEST(Keywords, CurvePointsAreTwentyWide) {
    const auto m = readText("*DEFINE_CURVE\n         1\n"
                            "                 0.0                 5.0\n"
                            "              1.0e-3             -2.5e+1\n")
                       .model;
    EXPECT_DOUBLE_EQ(m.curves[0].abscissa[1], 1.0e-3);
    EXPECT_DOUBLE_EQ(m.curves[0].ordinate[1], -25.0);
}

TEST(Keywords, Spc) {
    const auto m = read("*BOUNDARY_SPC_SET\n10,0,1,0,1,0,0,1\n"
                        "*BOUNDARY_SPC_NODE_ID\n5,symmetry\n9,,0,1\n");
    ASSERT_EQ(m.spcs.size(), 2u);
    EXPECT_EQ(m.spcs[0].nodeSet, 10);
    EXPECT_EQ(m.spcs[0].dof, (std::array<bool, 6>{true, false, true, false, false, true}));
    EXPECT_EQ(m.spcs[1].node, 9);
    EXPECT_EQ(m.spcs[1].dof, (std::array<bool, 6>{false, true, false, false, false, false}));
}

TEST(Keywords, PrescribedMotionDefaults) {
    // SF blank -> 1.0, DEATH blank -> 1e28, BIRTH blank -> 0 (FE.md §1.2).
    const auto m = read("*BOUNDARY_PRESCRIBED_MOTION_SET\n10,1,0,40\n"
                        "*BOUNDARY_PRESCRIBED_MOTION_NODE\n9,2,2,40,0.5,,1e-3,1e-4\n"
                        "*BOUNDARY_PRESCRIBED_MOTION_RIGID_ID\n1,rotate\n2,7,1,40,0.0,,0.0\n");
    ASSERT_EQ(m.motions.size(), 3u);
    const auto& a = m.motions[0];
    EXPECT_EQ(a.target, fe::PrescribedMotion::Target::NodeSet);
    EXPECT_EQ(a.id, 10);
    EXPECT_EQ(a.dof, 1);
    EXPECT_EQ(a.vad, 0);
    EXPECT_EQ(a.curve, 40);
    EXPECT_DOUBLE_EQ(a.sf, 1.0);
    EXPECT_DOUBLE_EQ(a.death, 1e28);
    EXPECT_DOUBLE_EQ(a.birth, 0.0);
    const auto& b = m.motions[1];
    EXPECT_EQ(b.target, fe::PrescribedMotion::Target::Node);
    EXPECT_EQ(b.vad, 2);
    EXPECT_DOUBLE_EQ(b.sf, 0.5);
    EXPECT_DOUBLE_EQ(b.death, 1e-3);
    EXPECT_DOUBLE_EQ(b.birth, 1e-4);
    const auto& c = m.motions[2];
    EXPECT_EQ(c.target, fe::PrescribedMotion::Target::RigidPart);
    EXPECT_EQ(c.id, 2);
    EXPECT_EQ(c.dof, 7);             // rotation about z: rigid parts only
    EXPECT_DOUBLE_EQ(c.sf, 1.0);     // written 0.0: the default
    EXPECT_DOUBLE_EQ(c.death, 1e28); // written 0.0: the default
}

TEST(Keywords, InitialVelocity) {
    const auto m = read("*SET_NODE_LIST\n11\n5\n*INITIAL_VELOCITY\n10,11\n1,2,3\n4,5,6\n"
                        "0\n0,0,-10\n"
                        "*INITIAL_VELOCITY_NODE\n9,0,0,7\n");
    ASSERT_EQ(m.initialVelocities.size(), 3u);
    const auto& a = m.initialVelocities[0];
    EXPECT_EQ(a.nodeSet, 10);
    EXPECT_FALSE(a.allNodes);
    EXPECT_EQ(a.v, (fe::Vec3{1, 2, 3}));
    EXPECT_EQ(a.exemptNodeSet, 11);
    EXPECT_EQ(a.exemptV, (fe::Vec3{4, 5, 6}));
    const auto& b = m.initialVelocities[1];
    EXPECT_TRUE(b.allNodes); // NSID 0: all nodes
    EXPECT_EQ(b.v, (fe::Vec3{0, 0, -10}));
    EXPECT_EQ(m.initialVelocities[2].node, 9);
    EXPECT_EQ(m.initialVelocities[2].v, (fe::Vec3{0, 0, 7}));
}

TEST(Keywords, InitialVelocityGeneration) {
    // STYP 2 (part) with a rotation of 10 rad/s about the axis (0, 0, 2) through (0.5, 0.5, 0):
    // omega = 10 * (0, 0, 1). STYP blank: 1 (part set). ID 0: all nodes.
    const auto m = read("*INITIAL_VELOCITY_GENERATION\n2,2,10,1,0,0\n0.5,0.5,0,0,0,2\n"
                        "20,,0,0,-3\n0,0,0\n"
                        "0,3,0,5\n\n");
    ASSERT_EQ(m.initialVelocities.size(), 3u);
    const auto& a = m.initialVelocities[0];
    EXPECT_EQ(a.part, 2);
    EXPECT_EQ(a.v, (fe::Vec3{1, 0, 0}));
    EXPECT_EQ(a.omega, (fe::Vec3{0, 0, 10}));
    EXPECT_EQ(a.centre, (fe::Vec3{0.5, 0.5, 0}));
    EXPECT_EQ(m.initialVelocities[1].partSet, 20);
    EXPECT_EQ(m.initialVelocities[1].v, (fe::Vec3{0, -3, 0}));
    EXPECT_TRUE(m.initialVelocities[2].allNodes);
    EXPECT_EQ(m.initialVelocities[2].v, (fe::Vec3{5, 0, 0})); // ID 0, STYP 3, OMEGA 0, VX 5
}

TEST(Keywords, LoadSegmentSetDefaults) {
    const auto m = read("*LOAD_SEGMENT_SET\n30,40\n30,40,-2.0,1e-4\n");
    EXPECT_DOUBLE_EQ(m.segmentLoads[0].sf, 1.0); // blank SF
    EXPECT_DOUBLE_EQ(m.segmentLoads[0].arrival, 0.0);
    EXPECT_DOUBLE_EQ(m.segmentLoads[1].sf, -2.0);
    EXPECT_DOUBLE_EQ(m.segmentLoads[1].arrival, 1e-4);
}

TEST(Keywords, ContactSurfacesAndDefaults) {
    const auto m = read("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE\n1,20,3,2\n\n\n"
                        "*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n7,piston on tool\n"
                        "30,2,0,3\n0.2,0.1,0,0,60\n2.0,0.5\n0\n"
                        "*CONTACT_TIED_SURFACE_TO_SURFACE\n30,1,0,3\n");
    ASSERT_EQ(m.contacts.size(), 3u);
    const auto& a = m.contacts[0];
    EXPECT_EQ(a.kind, fe::Contact::Kind::AutomaticSurfaceToSurface);
    EXPECT_EQ(a.id, 0);
    EXPECT_EQ(a.a.type, fe::ContactSurface::Type::Part);
    EXPECT_EQ(a.a.id, 1);
    EXPECT_EQ(a.b.type, fe::ContactSurface::Type::PartSet);
    EXPECT_EQ(a.b.id, 20);
    EXPECT_DOUBLE_EQ(a.fs, 0.0);
    EXPECT_DOUBLE_EQ(a.vdc, 0.0);
    EXPECT_DOUBLE_EQ(a.sfsa, 1.0); // blank SFSA, SFSB: 1
    EXPECT_DOUBLE_EQ(a.sfsb, 1.0);
    EXPECT_EQ(a.soft, 0);
    const auto& b = m.contacts[1];
    EXPECT_EQ(b.id, 7);
    EXPECT_EQ(b.a.type, fe::ContactSurface::Type::SegmentSet);
    EXPECT_EQ(b.a.id, 30);
    EXPECT_DOUBLE_EQ(b.fs, 0.2);
    EXPECT_DOUBLE_EQ(b.fd, 0.1);
    EXPECT_DOUBLE_EQ(b.vdc, 60.0); // VDC in columns 41-50
    EXPECT_DOUBLE_EQ(b.sfsa, 2.0);
    EXPECT_DOUBLE_EQ(b.sfsb, 0.5);
    EXPECT_EQ(m.contacts[2].kind, fe::Contact::Kind::TiedSurfaceToSurface);
}

TEST(Keywords, HeadingsMayHoldCommas) {
    // ID HEADING cards: a comma inside the heading's columns does not make the card free format,
    // and in free format the heading takes the rest of the line.
    const auto m =
        read("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_ID\n         5piston, tool\n1,1,3,3\n"
             "*CONTACT_TIED_SURFACE_TO_SURFACE_TITLE\n6,tool, rock, tied\n1,1,3,3\n");
    ASSERT_EQ(m.contacts.size(), 2u);
    EXPECT_EQ(m.contacts[0].id, 5);
    EXPECT_EQ(m.contacts[1].id, 6);
}

TEST(Keywords, ContactMppCards) {
    // _MPP: MPP card 1, and MPP card 2 when its line starts with '&', come after the ID card.
    const auto m = read("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_MPP_ID\n9\n1,200,1,1\n& 0,0\n"
                        "1,2,3,3\n0,0,0,0,10\n");
    ASSERT_EQ(m.contacts.size(), 1u);
    EXPECT_EQ(m.contacts[0].id, 9);
    EXPECT_EQ(m.contacts[0].a.id, 1);
    EXPECT_DOUBLE_EQ(m.contacts[0].vdc, 10.0);
    const auto n = read("*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE_MPP\n1\n1,2,3,3\n");
    EXPECT_EQ(n.contacts.at(0).b.id, 2);
}

TEST(Keywords, Controls) {
    const auto m = read("*CONTROL_TERMINATION\n3e-4,1000\n"
                        "*CONTROL_TIMESTEP\n1e-8\n"
                        "*CONTROL_CONTACT\n0.2\n");
    EXPECT_DOUBLE_EQ(m.control.endTime, 3e-4);
    EXPECT_EQ(m.control.endCycles, 1000);
    EXPECT_DOUBLE_EQ(m.control.dtInit, 1e-8);
    EXPECT_DOUBLE_EQ(m.control.tssfac, 0.9); // blank TSSFAC
    EXPECT_DOUBLE_EQ(m.control.slsfac, 0.2);
    const auto n = read("*CONTROL_TIMESTEP\n0.0,0.0\n*CONTROL_CONTACT\n0.0\n");
    EXPECT_DOUBLE_EQ(n.control.tssfac, 0.9); // 0 -> 0.9
    EXPECT_DOUBLE_EQ(n.control.slsfac, 0.1); // 0 -> 0.1
    EXPECT_DOUBLE_EQ(read("*CONTROL_TIMESTEP\n,0.6\n").control.tssfac, 0.6);
}

TEST(Keywords, Damping) {
    const auto m = read("*DAMPING_PART_STIFFNESS\n1,0.05\n"
                        "*DAMPING_PART_STIFFNESS_SET\n20,0.1\n"
                        "*DAMPING_FREQUENCY_RANGE\n0.0075,100,3000\n"
                        "*DAMPING_FREQUENCY_RANGE\n0.01,10,300,20\n");
    ASSERT_EQ(m.stiffnessDamping.size(), 2u);
    EXPECT_EQ(m.stiffnessDamping[0].part, 1);
    EXPECT_DOUBLE_EQ(m.stiffnessDamping[0].coef, 0.05);
    EXPECT_EQ(m.stiffnessDamping[1].partSet, 20);
    ASSERT_EQ(m.frequencyDamping.size(), 2u);
    EXPECT_DOUBLE_EQ(m.frequencyDamping[0].cdamp, 0.0075);
    EXPECT_DOUBLE_EQ(m.frequencyDamping[0].flow, 100);
    EXPECT_DOUBLE_EQ(m.frequencyDamping[0].fhigh, 3000);
    EXPECT_EQ(m.frequencyDamping[0].partSet, 0); // all parts
    EXPECT_EQ(m.frequencyDamping[1].partSet, 20);
}

TEST(Keywords, Database) {
    const auto m = read("*CONTROL_TERMINATION\n3e-4\n"
                        "*DATABASE_NODOUT\n1e-6,1\n*DATABASE_ELOUT\n2e-6\n*DATABASE_GLSTAT\n3e-6\n"
                        "*DATABASE_BINARY_D3PLOT\n1e-5\n"
                        "*DATABASE_HISTORY_NODE\n9,1,2\n*DATABASE_HISTORY_NODE_SET\n10\n"
                        "*SET_SOLID\n50\n2\n"
                        "*DATABASE_HISTORY_SOLID\n1\n*DATABASE_HISTORY_SOLID_SET\n50\n");
    EXPECT_DOUBLE_EQ(m.database.nodoutDt, 1e-6);
    EXPECT_DOUBLE_EQ(m.database.eloutDt, 2e-6);
    EXPECT_DOUBLE_EQ(m.database.glstatDt, 3e-6);
    EXPECT_DOUBLE_EQ(m.database.d3plotDt, 1e-5);
    // Sets expanded into ids, no repeats, in order of appearance.
    EXPECT_EQ(m.database.historyNodes, (std::vector<int>{9, 1, 2, 3, 4}));
    EXPECT_EQ(m.database.historySolids, (std::vector<int>{1, 2}));
    // NPLTC: DT = ENDTIM / NPLTC.
    const auto n = read("*CONTROL_TERMINATION\n3e-4\n*DATABASE_BINARY_D3PLOT\n,,,30\n");
    EXPECT_DOUBLE_EQ(n.database.d3plotDt, 1e-5);
}

TEST(Keywords, UnknownKeywordsCountedAndLogged) {
    std::vector<std::string> logged;
    ReadOptions options;
    options.logger = Logger([&](LogLevel level, std::string_view message) {
        if (level == LogLevel::Warning) logged.emplace_back(message);
    });
    const auto r = readText(kMesh + "*ELEMENT_SHELL\n1,1,1,2,3,4\n*CONTROL_ENERGY\n2\n"
                                    "*ELEMENT_SHELL\n2,1,1,2,3,4\n",
                            options);
    ASSERT_EQ(r.unknownKeywords.size(), 2u);
    EXPECT_EQ(r.unknownKeywords[0], (std::pair<std::string, int>{"*ELEMENT_SHELL", 2}));
    EXPECT_EQ(r.unknownKeywords[1], (std::pair<std::string, int>{"*CONTROL_ENERGY", 1}));
    ASSERT_EQ(logged.size(), 2u); // once each
    EXPECT_TRUE(contains(logged[0], {"*ELEMENT_SHELL", "2 times", "deck.k:"}));
    EXPECT_EQ(r.warnings, logged);
}

TEST(Keywords, StrictMakesAnUnknownKeywordAnError) {
    ReadOptions options;
    options.strict = true;
    const std::string deck = kMesh + "*CONTROL_ENERGY\n2\n";
    // The keyword's line is the one after the mesh text.
    const auto line = std::count(kMesh.begin(), kMesh.end(), '\n') + 1;
    EXPECT_TRUE(contains(errorOf(deck, options),
                         {fmt::format("deck.k:{}:", line), "*CONTROL_ENERGY", "strict"}));
}

TEST(Keywords, IgnoredFieldsAreWarnedOnce) {
    const auto r = readText(kMesh + "*CONTROL_TERMINATION\n1e-3,0,1e-9\n"
                                    "*CONTROL_TERMINATION\n1e-3,0,1e-9\n");
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_TRUE(contains(r.warnings[0], {"*CONTROL_TERMINATION field DTMIN", "2 cards"}));
}
