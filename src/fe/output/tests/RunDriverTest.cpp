// A whole run with output, on models whose answers are known without the solver.

#include "fe/output/RunDriver.hpp"

#include "core/Error.hpp"
#include "core/Table.hpp"
#include "core/TextFile.hpp"
#include "fe/Solver.hpp"
#include "fe/mesh/BlockMesh.hpp"

#include "Tolerance.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <random>

using namespace koppla;
using namespace koppla::fe;

namespace {

std::filesystem::path tempDir(const char* name) {
    auto d = std::filesystem::temp_directory_path() / "koppla_fe_run_tests" / name;
    std::filesystem::remove_all(d);
    return d;
}

// A 2 x 2 x 2 steel block of 10 mm cubes, every node moving at v, nothing else: a rigid
// translation, so u = v t, the kinetic energy m v^2 / 2 with m = rho V, and no stress.
Model flyingBlock(const Vec3& v, double endTime) {
    BlockMeshSpec spec;
    spec.size = {0.02, 0.02, 0.02};
    spec.divisions = {2, 2, 2};
    const BlockMesh mesh(spec);
    Model m = makeElasticBlockModel(mesh, 7850.0, 2.1e11, 0.3, 1, endTime);
    NodeSet all{1, {}, {}};
    for (const auto& n : mesh.nodes()) all.nodes.push_back(n.id);
    m.nodeSets.push_back(all);
    InitialVelocity iv;
    iv.nodeSet = 1;
    iv.v = v;
    m.initialVelocities.push_back(iv);
    // Intervals above the step (L/c = 0.01 / 6001 s, x 0.9 = 1.5 us): one state per output time.
    m.database.nodoutDt = 1e-5;
    m.database.eloutDt = 2e-5;
    m.database.glstatDt = 2.5e-5;
    m.database.d3plotDt = 5e-5;
    m.database.historyNodes = {mesh.nodeId(2, 2, 2), mesh.nodeId(0, 0, 0)};
    m.database.historySolids = {mesh.solids().front().id};
    return m;
}

} // namespace

TEST(RunDriver, RigidTranslationWritesEveryFile) {
    const auto dir = tempDir("flying");
    const Vec3 v{3.0, -4.0, 0.0}; // |v| = 5 m/s
    const Model model = flyingBlock(v, 1e-4);
    RunOptions o;
    o.outputDir = dir;
    o.unknownKeywords = {"*DATABASE_BNDOUT"};
    const RunSummary s = runModel(model, o);

    EXPECT_EQ(s.status, "completed");
    EXPECT_EQ(s.elements, 8u);
    EXPECT_EQ(s.nodes, 27u);
    EXPECT_GE(s.time, 1e-4);
    // 0.02^3 m^3 * 7850 kg/m^3 = 0.0628 kg; E_k = 0.0628 * 25 / 2 = 0.785 J, constant.
    EXPECT_REL_NEAR(s.energies.kinetic, 0.785, 1e-12);
    EXPECT_NEAR(s.energies.internal, 0.0, 1e-12);

    // nodout every 10 us to 100 us: 11 times x 2 nodes; elout every 20 us: 6 x 1; glstat every
    // 25 us: 5 rows; d3plot every 50 us: 3 .vtu files.
    const Table nodout = readCsv(dir / "nodout.csv");
    ASSERT_EQ(nodout.rowCount(), 22u);
    const auto& t = nodout.column("time", "nodout");
    const auto& ux = nodout.column("ux", "nodout");
    const auto& vy = nodout.column("vy", "nodout");
    for (std::size_t r = 0; r < nodout.rowCount(); ++r) {
        EXPECT_REL_NEAR_FLOOR(ux[r], v[0] * t[r], 1e-9, 1e-15);
        EXPECT_REL_NEAR(vy[r], v[1], 1e-12);
    }
    EXPECT_EQ(nodout.column("node", "nodout")[1], double(model.database.historyNodes[1]));
    EXPECT_EQ(readCsv(dir / "elout.csv").rowCount(), 6u);
    const Table glstat = readCsv(dir / "glstat.csv");
    ASSERT_EQ(glstat.rowCount(), 5u);
    EXPECT_REL_NEAR(glstat.column("kinetic", "glstat")[4], 0.785, 1e-12);
    EXPECT_REL_NEAR(glstat.column("total", "glstat")[0], 0.785, 1e-12);
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(std::filesystem::exists(dir / fmt::format("results_{:04d}.vtu", k))) << k;
    EXPECT_FALSE(std::filesystem::exists(dir / "results_0003.vtu"));

    const auto j = nlohmann::json::parse(readTextFile(dir / "summary.json"));
    EXPECT_EQ(j["status"], "completed");
    EXPECT_EQ(j["cycles"], s.cycles);
    EXPECT_EQ(j["unknown_keywords"][0], "*DATABASE_BNDOUT");
    EXPECT_EQ(j["units"]["nodout.csv"]["ux"], "m"); // a plain CSV: the units are here
    EXPECT_EQ(j["units"]["glstat.csv"]["total"], "J");
    EXPECT_EQ(j["units"]["elout.csv"]["von_mises"], "Pa");
    EXPECT_EQ(readTextFile(dir / "glstat.csv").substr(0, 8), "time,dt,");
    const auto files = j["files"].get<std::vector<std::string>>();
    for (const char* f : {"glstat.csv", "nodout.csv", "elout.csv", "results.pvd",
                          "results_0002.vtu", "summary.json"})
        EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
}

TEST(RunDriver, InstabilityKeepsTheFilesWrittenSoFar) {
    // One corner node of the block at rest, the rest flying at 1e5 m/s: 0.15 m per cycle for
    // elements of 10 mm, so the corner element turns inside out within the first cycles and the
    // solver stops. What was written before (the t = 0 outputs at least) stays readable.
    const auto dir = tempDir("unstable");
    Model model = flyingBlock({1e5, 0.0, 0.0}, 1e-4);
    model.spcs.push_back(Spc{0, model.nodes.front().id, {true, true, true, false, false, false}});
    RunOptions o;
    o.outputDir = dir;
    EXPECT_THROW(runModel(model, o), Instability);
    const Table glstat = readCsv(dir / "glstat.csv");
    EXPECT_GE(glstat.rowCount(), 2u); // t = 0, and the state it stopped at
    EXPECT_EQ(readCsv(dir / "nodout.csv").column("time", "nodout")[0], 0.0);
    EXPECT_TRUE(std::filesystem::exists(dir / "results.pvd"));
    EXPECT_TRUE(std::filesystem::exists(dir / "results_0001.vtu")); // the final fields
    const auto j = nlohmann::json::parse(readTextFile(dir / "summary.json"));
    EXPECT_EQ(j["status"], "failed");
    EXPECT_EQ(j["failure"], "instability");
    EXPECT_NE(j["error"].get<std::string>().find("cycle"), std::string::npos);
    EXPECT_EQ(glstat.column("time", "glstat").back(), j["time"].get<double>());
}

TEST(RunDriver, AStopRequestEndsTheRunWithItsOutputComplete) {
    // Asked to stop after its 7th cycle: the run ends there, "interrupted", with glstat and the
    // fields written at that state and the summary saying so.
    const auto dir = tempDir("stopped");
    const Model model = flyingBlock({1.0, 0.0, 0.0}, 1e-4);
    RunOptions o;
    o.outputDir = dir;
    int asked = 0;
    o.stopRequested = [&] { return ++asked == 7; };
    const RunSummary s = runModel(model, o);
    EXPECT_EQ(s.status, "interrupted");
    EXPECT_EQ(s.cycles, 7);
    EXPECT_LT(s.time, 1e-4);
    const Table glstat = readCsv(dir / "glstat.csv");
    EXPECT_EQ(glstat.column("time", "glstat").back(), s.time);
    EXPECT_TRUE(std::filesystem::exists(dir / "results_0001.vtu"));
    const auto j = nlohmann::json::parse(readTextFile(dir / "summary.json"));
    EXPECT_EQ(j["status"], "interrupted");
    EXPECT_EQ(j["time"].get<double>(), s.time);
    EXPECT_EQ(j["cycles"], 7);
}

TEST(RunDriver, NoEndIsAnError) {
    Model model = flyingBlock({1.0, 0.0, 0.0}, 0.0);
    RunOptions o;
    o.outputDir = tempDir("noend");
    try {
        runModel(model, o);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("*CONTROL_TERMINATION"), std::string::npos);
    }
}

// Nodes in random order (a 24^3 block of 1 mm cubes, 15,625 nodes shuffled): the run renumbers
// them for the solver and says so; the output goes by id, so a rigid translation still reads
// u = v t at the history nodes, and a coherently numbered block is left alone.
TEST(RunDriver, NodesNumberedAtRandomAreRenumberedAndTheOutputKeepsTheIds) {
    BlockMeshSpec spec;
    spec.size = {0.024, 0.024, 0.024};
    spec.divisions = {24, 24, 24};
    const BlockMesh mesh(spec);
    const Vec3 v{0.0, 2.0, -1.0};
    const std::vector<int> history = {mesh.nodeId(24, 24, 24), mesh.nodeId(0, 0, 0), mesh.nodeId(3, 17, 9)};
    auto model = [&](bool shuffled) {
        Model m = makeElasticBlockModel(mesh, 7850.0, 2.1e11, 0.3, 1, 1e-6);
        InitialVelocity iv;
        iv.allNodes = true;
        iv.v = v;
        m.initialVelocities.push_back(iv);
        m.database.nodoutDt = 1e-6;
        m.database.historyNodes = history;
        if (shuffled) {
            std::mt19937 random(5);
            std::shuffle(m.nodes.begin(), m.nodes.end(), random);
        }
        return m;
    };
    for (bool shuffled : {true, false}) {
        const auto dir = tempDir(shuffled ? "renumbered" : "kept");
        RunOptions o;
        o.outputDir = dir;
        const RunSummary s = runModel(model(shuffled), o);
        EXPECT_EQ(s.status, "completed");
        EXPECT_EQ(s.nodesRenumbered, shuffled);
        const auto j = nlohmann::json::parse(readTextFile(dir / "summary.json"));
        EXPECT_EQ(j["nodes_renumbered"].get<bool>(), shuffled);
        const Table nodout = readCsv(dir / "nodout.csv");
        ASSERT_EQ(nodout.rowCount(), 6u); // t = 0 and the end, 3 nodes each
        const auto& t = nodout.column("time", "nodout");
        const auto& node = nodout.column("node", "nodout");
        const auto& uy = nodout.column("uy", "nodout");
        const auto& uz = nodout.column("uz", "nodout");
        for (std::size_t r = 0; r < nodout.rowCount(); ++r) {
            EXPECT_EQ(int(node[r]), history[r % 3]);
            EXPECT_REL_NEAR_FLOOR(uy[r], v[1] * t[r], 1e-9, 1e-15);
            EXPECT_REL_NEAR_FLOOR(uz[r], v[2] * t[r], 1e-9, 1e-15);
        }
    }
}

// One cube in uniaxial strain (y and z held at every node), its faces x = 0 and x = L set moving
// apart at -v and +v: an oscillator of the two faces' masses (m/2 each) on the spring
// (lambda + 2 mu) A / L, omega = 2 c / L (c the plane-wave speed), strain eps = (v / c) sin(omega t).
// The stresses are sxx = (lambda + 2 mu) eps, syy = szz = lambda eps, so von Mises 2 mu eps: the
// summary's most loaded element reaches 2 mu v / c at t = pi / (2 omega) = pi L / (4 c).
TEST(RunDriver, PeakStressIsTheOscillatorsAmplitude) {
    const auto dir = tempDir("peak");
    BlockMeshSpec spec;
    spec.size = {0.01, 0.01, 0.01};
    spec.divisions = {1, 1, 1};
    const BlockMesh mesh(spec);
    const double rho = 7850.0, E = 2.1e11, nu = 0.3, L = 0.01, v = 2.0;
    Model m = makeElasticBlockModel(mesh, rho, E, nu, 2, 2e-6);
    m.control.tssfac = 0.05; // omega dt = 0.09: the discrete peak within 0.1 %
    NodeSet all{1, {}, {}}, left{2, {}, {}}, right{3, {}, {}};
    for (const auto& n : mesh.nodes()) {
        all.nodes.push_back(n.id);
        (n.x[0] < 0.5 * L ? left : right).nodes.push_back(n.id);
    }
    m.nodeSets = {all, left, right};
    Spc spc;
    spc.nodeSet = 1;
    spc.dof = {false, true, true, false, false, false};
    m.spcs = {spc};
    InitialVelocity a, b;
    a.nodeSet = 2;
    a.v = {-v, 0.0, 0.0};
    b.nodeSet = 3;
    b.v = {v, 0.0, 0.0};
    m.initialVelocities = {a, b};
    m.database.glstatDt = 1e-9; // a sample every cycle
    RunOptions o;
    o.outputDir = dir;
    const RunSummary s = runModel(m, o);
    ASSERT_EQ(s.status, "completed") << s.error;
    const double mu = E / (2.0 * (1.0 + nu)), lambda = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const double c = std::sqrt((lambda + 2.0 * mu) / rho);
    ASSERT_EQ(s.peakStresses.size(), 1u);
    EXPECT_EQ(s.peakStresses[0].part, m.parts.front().id);
    EXPECT_EQ(s.peakStresses[0].element, mesh.solids().front().id);
    EXPECT_REL_NEAR(s.peakStresses[0].value, 2.0 * mu * v / c, 2e-3);
    // Within two cycles: the stresses at an output time are those of the cycle's force
    // evaluation, one step back.
    EXPECT_NEAR(s.peakStresses[0].time, std::acos(-1.0) * L / (4.0 * c), 2.0 * s.dtFirst);
    const nlohmann::json j = nlohmann::json::parse(readTextFile(dir / "summary.json"));
    EXPECT_REL_NEAR(j["von_mises_max"][0]["von_mises_Pa"].get<double>(), s.peakStresses[0].value, 1e-15);
}

// *DATABASE_BINARY_D3PLOT LCDT: the VTU interval follows a curve (10 us, then 30 us from
// t = 50 us): after the state at t the next is the first cycle at or beyond t + f(t).
TEST(RunDriver, D3plotIntervalFollowsItsCurve) {
    const auto dir = tempDir("lcdt");
    Model model = flyingBlock({1.0, 0.0, 0.0}, 1.5e-4);
    model.database.d3plotDt = 0.0;
    Curve curve;
    curve.id = 7;
    curve.abscissa = {0.0, 4.9e-5, 5.1e-5, 1.0};
    curve.ordinate = {1e-5, 1e-5, 3e-5, 3e-5};
    model.curves.push_back(curve);
    model.database.d3plotCurve = 7;
    RunOptions o;
    o.outputDir = dir;
    const RunSummary s = runModel(model, o);
    ASSERT_EQ(s.status, "completed") << s.error;
    const std::string pvd = readTextFile(dir / "results.pvd");
    std::vector<double> times;
    for (std::size_t at = pvd.find("timestep=\""); at != std::string::npos;
         at = pvd.find("timestep=\"", at + 1))
        times.push_back(std::stod(pvd.substr(at + 10)));
    ASSERT_GE(times.size(), 8u);
    EXPECT_EQ(times.front(), 0.0);
    for (std::size_t i = 1; i + 1 < times.size(); ++i) { // the last is the final state
        const double t = times[i - 1];
        const double interval = t < 4.9e-5 ? 1e-5 : t > 5.1e-5 ? 3e-5 : 1e-5 + (t - 4.9e-5) * 1e-5 / 1e-6;
        EXPECT_GE(times[i], t + interval * (1.0 - 1e-12)) << i;
        EXPECT_LT(times[i], t + interval + s.dtFirst * 1.0001) << i;
    }
    EXPECT_GE(times.back(), 1.5e-4);

    model.database.d3plotCurve = 8; // no such curve: a clear error, not a run without fields
    o.outputDir = tempDir("lcdt_missing");
    try {
        runModel(model, o);
        ADD_FAILURE() << "no error for a missing LCDT curve";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("LCDT curve 8 does not exist"), std::string::npos) << e.what();
    }
}
