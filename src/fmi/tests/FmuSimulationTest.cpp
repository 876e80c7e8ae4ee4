// The run of one FMU (koppla fmu run's library side): experiment defaults, communication points,
// --set parsing, the recorded table and its CSV.

#include "fmi/FmuSimulation.hpp"
#include "fmi/TemporaryDirectory.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <gtest/gtest.h>

namespace koppla::fmi {
namespace {

const std::filesystem::path kFmus = KOPPLA_TEST_FMU_DIR;

TEST(FmuSimulation, CommunicationPointsAreT0PlusKH) {
    const auto t = communicationPoints({0.0, 1.0, 0.1});
    ASSERT_EQ(t.size(), 11u);
    for (std::size_t k = 0; k < 10; ++k) EXPECT_EQ(t[k], double(k) * 0.1); // not a running sum
    EXPECT_EQ(t[10], 1.0);
    // 300 * 0.01 is 3.0000000000000004 in binary: the last point is the stop time itself.
    const auto u = communicationPoints({0.0, 3.0, 0.01});
    ASSERT_EQ(u.size(), 301u);
    EXPECT_EQ(u.back(), 3.0);
}

TEST(FmuSimulation, ARemainderBecomesAShorterLastStep) {
    const auto t = communicationPoints({0.5, 0.8, 0.07}); // 4.29 steps
    ASSERT_EQ(t.size(), 6u);
    EXPECT_EQ(t[4], 0.5 + 4 * 0.07);
    EXPECT_EQ(t[5], 0.8);
    const auto one = communicationPoints({0.0, 0.05, 0.1}); // a step longer than the run
    ASSERT_EQ(one.size(), 2u);
    EXPECT_EQ(one[1], 0.05);
}

TEST(FmuSimulation, BadExperimentsAreErrors) {
    EXPECT_THROW(communicationPoints({1.0, 1.0, 0.1}), Error);
    EXPECT_THROW(communicationPoints({0.0, 1.0, -0.1}), Error);
    EXPECT_THROW(communicationPoints({0.0, 1.0, 0.0}), Error);
    EXPECT_THROW(communicationPoints({0.0, 1e3, 1e-9}), Error); // 1e12 steps
}

TEST(FmuSimulation, ExperimentFallbacks) {
    ModelDescription md;
    Experiment e = experimentFor(md); // no DefaultExperiment: 0 to 1 s in 500 steps
    EXPECT_EQ(e.startTime, 0.0);
    EXPECT_EQ(e.stopTime, 1.0);
    EXPECT_EQ(e.stepSize, 0.002);
    e = experimentFor(md, 2.0); // a start of its own: the run still lasts 1 s
    EXPECT_EQ(e.stopTime, 3.0);
    md.defaultExperiment = DefaultExperiment{std::nullopt, 10.0, std::nullopt, std::nullopt};
    e = experimentFor(md);
    EXPECT_EQ(e.stopTime, 10.0);
    EXPECT_EQ(e.stepSize, 0.02);
    e = experimentFor(md, std::nullopt, 5.0, 0.5);
    EXPECT_EQ(e.stopTime, 5.0);
    EXPECT_EQ(e.stepSize, 0.5);
}

TEST(FmuSimulation, Assignments) {
    const Assignment a = parseAssignment("e=0.5");
    EXPECT_EQ(a.name, "e");
    EXPECT_EQ(a.value, "0.5");
    EXPECT_EQ(parseAssignment("der(x)=1=2").value, "1=2");
    EXPECT_THROW(parseAssignment("e"), Error);
    EXPECT_THROW(parseAssignment("=1"), Error);
    EXPECT_THROW(parseAssignment("e="), Error);
}

TEST(FmuSimulation, RecordsEveryOutputAtEveryPoint) {
    const Fmu fmu(kFmus / "BouncingBall.fmu");
    const auto r = simulateFmu(fmu, {0.0, 0.2, 0.05}, {{"g", "2"}});
    EXPECT_EQ(r.table.names, (std::vector<std::string>{"time", "h", "v"}));
    EXPECT_EQ(r.units, (std::vector<std::string>{"s", "m", "m/s"}));
    ASSERT_EQ(r.table.rowCount(), 5u);
    EXPECT_EQ(r.steps, 4u);
    EXPECT_FALSE(r.endedByFmuAt.has_value());
    // Free fall with g = 2: h = 1 - t^2, v = -2 t (no impact before 1 s).
    for (std::size_t k = 0; k < 5; ++k) {
        const double t = r.table.columns[0][k];
        EXPECT_NEAR(r.table.columns[1][k], 1.0 - t * t, 1e-12);
        EXPECT_NEAR(r.table.columns[2][k], -2.0 * t, 1e-12);
    }
    TemporaryDirectory dir("koppla-simtest-");
    writeSimulationCsv(dir.path() / "r.csv", r);
    const Table back = readCsv(dir.path() / "r.csv");
    EXPECT_EQ(back.names, r.table.names);
    EXPECT_EQ(back.columns, r.table.columns); // full precision
    EXPECT_EQ(readTextFile(dir.path() / "r.csv").substr(0, 9), "time,h,v\n"); // a plain CSV
}

TEST(FmuSimulation, AnFmuMayEndTheRunItself) {
    // BouncingBallStops ends the simulation once a step reaches 0.25 s: the step to 0.3 s is done
    // (fmi2Discard, fmi2LastSuccessfulTime 0.3, fmi2Terminated true), so its outputs are the last row.
    const Fmu fmu(kFmus / "BouncingBallStops.fmu");
    const auto r = simulateFmu(fmu, {0.0, 1.0, 0.1}, {});
    ASSERT_TRUE(r.endedByFmuAt.has_value());
    EXPECT_NEAR(*r.endedByFmuAt, 0.3, 1e-12);
    ASSERT_EQ(r.table.rowCount(), 4u);
    EXPECT_EQ(r.steps, 3u);
    EXPECT_NEAR(r.table.columns[1][3], 1.0 - 0.5 * 9.81 * 0.09, 1e-12); // free fall, h(0.3 s)
}

} // namespace
} // namespace koppla::fmi
