// Case 2's impact, in the FE model alone: the elastic piston of examples/percussion/mesh/percussion.geo
// (TOOL = 1, the tool 0.1 mm ahead: X_TOOL = 0.0401) hits the elastic tool at v = 7.5 m/s, the
// paper's impact speed. The piston's front rod and the tool have the same section, so 1D wave
// theory (FE.md section 4, two equal bars) gives, from contact at t_c = 0.1 mm / v:
//   the interface and the tool's particles behind the front move at v / 2 (stress rho c0 v / 2),
//   the front runs down the tool at c0 = sqrt(E / rho), reaching its middle at t_c + (L_t / 2) / c0,
//   contact lasts about 2 L_p / c0 (the piston's length), until the tension reflected at the
//   piston's rear end reaches its front; the tool (0.5 m, fixed far end) sends its reflection back
//   only at t_c + 2 L_t / c0, after that. Not exactly: the piston is stepped (its rear rod's section
//   is 14 % smaller, its collar's 6 % larger than the front rod's), which spreads the returning
//   tension over the steps' partial reflections, and the penalty contact (SFS 10, VDC 60 as the
//   paper) adds its own compliance: measured 181 us against 167 us (+8 %).
// The wave speed is timed between two planes of the tool (its quarter and its middle), so that the
// contact's rise does not enter it.
#include "Tolerance.hpp"

#include "dyna/DeckReader.hpp"
#include "dyna/DeckWriter.hpp"
#include "fe/Solver.hpp"
#include "gmsh/GmshReader.hpp"
#include "gmsh/MeshConverter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

using namespace koppla;
namespace fs = std::filesystem;

namespace {

const char* kDeck = R"(*KEYWORD
*TITLE
percussion unit: the elastic piston hits the elastic tool
*INCLUDE
mesh.k
*CONTROL_TERMINATION
   2.0e-4
*SECTION_SOLID
         1         2
*SECTION_SOLID
         2         2
*SECTION_SOLID
         3         2
*SECTION_SOLID
         4         2
*SECTION_SOLID
         5         2
*SECTION_SOLID
         6         2
*MAT_ELASTIC
         1    7850.0    2.1e11       0.3
*MAT_RIGID
         2    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_RIGID
         3    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_RIGID
         4    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_RIGID
         5    7850.0    2.1e11       0.3
       1.0         7         7
*MAT_ELASTIC
         6    7850.0    2.1e11       0.3
$ symmetry planes z = 0 and y = 0; the tool's far end fixed
*BOUNDARY_SPC_SET
        51         0         0         0         1
*BOUNDARY_SPC_SET
        52         0         0         1         0
*BOUNDARY_SPC_SET
        43         0         1         1         1
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE
        41        42         0         0
       0.0       0.0       0.0       0.0      60.0
      10.0      10.0
*INITIAL_VELOCITY_GENERATION
         1         2       0.0       7.5       0.0       0.0
       0.0       0.0       0.0
*END
)";

} // namespace

TEST(PercussionImpact, PistonOnToolFollowsTheOneDimensionalWave) {
    const fs::path dir = fs::path(::testing::TempDir()) / "koppla_percussion_impact";
    fs::remove_all(dir);
    fs::create_directories(dir);
    gmsh::ReadOptions ro;
    ro.parameters = {{"TOOL", 1.0}, {"NTV", 6.0}, {"X_TOOL", 0.0401}};
    const gmsh::Conversion mesh = gmsh::convertMesh(gmsh::readGmsh(
        fs::path(KOPPLA_SOURCE_DIR) / "examples/percussion/mesh/percussion.geo", ro));
    dyna::writeDeck(mesh.model, dir / "mesh.k");
    std::ofstream(dir / "impact.k") << kDeck;
    const fe::Model model = dyna::readDeck(dir / "impact.k").model;

    const double E = 2.1e11, rho = 7850.0, c0 = std::sqrt(E / rho), v = 7.5;
    const double gap = 1e-4, tc = gap / v;
    double lPiston = 0.0, toolRear = 1e300, toolFront = -1e300, pistonRear = 1e300, pistonFront = -1e300;
    std::set<int> pistonFace, toolFace, toolMiddle, toolQuarter;
    std::set<int> pistonNodes, toolNodes;
    for (const auto& s : model.solids) {
        if (s.part == 1) pistonNodes.insert(s.nodes.begin(), s.nodes.end());
        if (s.part == 6) toolNodes.insert(s.nodes.begin(), s.nodes.end());
    }
    std::map<int, fe::Vec3> X;
    for (const auto& n : model.nodes) X[n.id] = n.x;
    for (int n : pistonNodes) {
        pistonRear = std::min(pistonRear, X[n][0]);
        pistonFront = std::max(pistonFront, X[n][0]);
    }
    for (int n : toolNodes) {
        toolRear = std::min(toolRear, X[n][0]);
        toolFront = std::max(toolFront, X[n][0]);
    }
    lPiston = pistonFront - pistonRear;
    const double lTool = toolFront - toolRear, xMiddle = 0.5 * (toolRear + toolFront);
    EXPECT_NEAR(toolRear - pistonFront, gap, 1e-9);
    for (const auto& ns : model.nodeSets) {
        if (ns.id == 41) pistonFace.insert(ns.nodes.begin(), ns.nodes.end());
        if (ns.id == 42) toolFace.insert(ns.nodes.begin(), ns.nodes.end());
    }
    // The tool's node planes nearest its quarter and its middle.
    const auto plane = [&](double xTarget, std::set<int>& out) {
        double best = 1e300, xBest = 0.0;
        for (int n : toolNodes)
            if (std::fabs(X[n][0] - xTarget) < best) {
                best = std::fabs(X[n][0] - xTarget);
                xBest = X[n][0];
            }
        for (int n : toolNodes)
            if (std::fabs(X[n][0] - xBest) < 1e-9) out.insert(n);
        return xBest;
    };
    const double xMid = plane(xMiddle, toolMiddle);
    const double xQuarter = plane(toolRear + 0.25 * lTool, toolQuarter);
    ASSERT_FALSE(pistonFace.empty());
    ASSERT_FALSE(toolFace.empty());

    fe::Solver solver(model);
    std::map<int, int> index;
    {
        const auto ids = solver.mesh().nodeIds;
        for (std::size_t i = 0; i < ids.size(); ++i) index[ids[i]] = int(i);
    }
    const auto mean = [&](const std::set<int>& nodes, bool velocity) {
        const auto a = velocity ? solver.velocities() : solver.positions();
        double s = 0.0;
        for (int n : nodes) s += a[3 * std::size_t(index[n])];
        return s / double(nodes.size());
    };
    double interfaceV = 0.0, middleV = 0.0;
    int interfaceSamples = 0, middleSamples = 0;
    double middleArrival = -1.0, quarterArrival = -1.0, separation = -1.0;
    bool touched = false;
    const double tWave = tc + (xMid - toolRear) / c0; // the front at the tool's middle
    while (solver.time() < tc + 2.5 * lPiston / c0 && separation < 0.0) {
        solver.step();
        const double t = solver.time();
        const double gapNow = mean(toolFace, false) - mean(pistonFace, false);
        if (gapNow < 0.0) touched = true;
        if (touched && separation < 0.0 && gapNow > 0.0) separation = t;
        const double vMid = mean(toolMiddle, true);
        if (middleArrival < 0.0 && vMid > 0.25 * v) middleArrival = t; // half of v / 2
        if (quarterArrival < 0.0 && mean(toolQuarter, true) > 0.25 * v) quarterArrival = t;
        // Plateaus away from the fronts: the interface from 20 us after contact to 20 us before
        // the piston's reflection, the middle after the front has passed.
        if (t > tc + 20e-6 && t < tc + 2.0 * lPiston / c0 - 20e-6) {
            interfaceV += 0.5 * (mean(pistonFace, true) + mean(toolFace, true));
            ++interfaceSamples;
        }
        if (t > tWave + 20e-6 && t < tc + 2.0 * lPiston / c0 - 20e-6) {
            middleV += vMid;
            ++middleSamples;
        }
    }
    interfaceV /= interfaceSamples;
    middleV /= middleSamples;
    const double speed = (xMid - xQuarter) / (middleArrival - quarterArrival);
    std::printf("impact: L_p %.4f m, c0 %.1f m/s; interface %.3f m/s, tool middle %.3f m/s (v/2 = %.3f); "
                "front speed %.1f m/s; contact %.2f us (2 L_p / c0 = %.2f)\n",
                lPiston, c0, interfaceV, middleV, 0.5 * v, speed, 1e6 * (separation - tc),
                1e6 * 2.0 * lPiston / c0);
    (void)tWave;
    EXPECT_REL_NEAR(interfaceV, 0.5 * v, 0.03);
    EXPECT_REL_NEAR(middleV, 0.5 * v, 0.05); // the stress rho c0 v / 2 = 152 MPa
    EXPECT_REL_NEAR(speed, c0, 0.03);
    ASSERT_GT(separation, 0.0) << "the piston never left the tool";
    EXPECT_REL_NEAR(separation - tc, 2.0 * lPiston / c0, 0.2);
}
