// `koppla fmu run|info|check` on the test FMUs, through the koppla binary: CSV layout, the
// experiment's communication points, --set, paths with spaces, and every broken FMU giving one
// line on stderr, exit code 2 (run) or 1 (check), and no temporary folder left behind.

#include "fmi/FmuCheck.hpp"
#include "fmi/TemporaryDirectory.hpp"

#include "core/Table.hpp"
#include "core/TextFile.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>
#include <sys/wait.h>

namespace koppla::fmi {
namespace {

const std::filesystem::path kFmus = KOPPLA_TEST_FMU_DIR;

struct Result {
    int exit = -1;
    std::string out, err;
    std::size_t leftInTmp = 0; // entries of the child's TMPDIR afterwards
};

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs koppla with its own empty TMPDIR, so that a leaked unzip folder shows.
Result koppla(const std::vector<std::string>& args) {
    TemporaryDirectory dir("koppla-clitest-");
    const auto tmp = dir.path() / "tmp";
    std::filesystem::create_directory(tmp);
    std::string cmd = "TMPDIR=" + quoted(tmp.string()) + " " + quoted(KOPPLA_CLI);
    for (const auto& a : args) cmd += " " + quoted(a);
    cmd += " >" + quoted((dir.path() / "out").string()) + " 2>" +
           quoted((dir.path() / "err").string());
    const int status = std::system(cmd.c_str());
    Result r;
    r.exit = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = readTextFile(dir.path() / "out");
    r.err = readTextFile(dir.path() / "err");
    r.leftInTmp = std::size_t(std::distance(std::filesystem::directory_iterator(tmp),
                                            std::filesystem::directory_iterator()));
    return r;
}

std::size_t lines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

// The ball's closed form (as in FmuImportTest): dropped from 1 m at rest, flights after each
// impact start at e times the impact speed.
double ballHeight(double t, double g, double e) {
    double tImpact = std::sqrt(2.0 / g);
    if (t <= tImpact) return 1.0 - 0.5 * g * t * t;
    for (double u = e * g * tImpact; u > 1e-9; u *= e) {
        if (t <= tImpact + 2.0 * u / g) return u * (t - tImpact) - 0.5 * g * (t - tImpact) * (t - tImpact);
        tImpact += 2.0 * u / g;
    }
    return 0.0;
}

class FmuCli : public ::testing::Test {
protected:
    TemporaryDirectory _dir{"koppla-clitest-"};
    std::string csv(const char* name) const { return (_dir.path() / name).string(); }
};

TEST_F(FmuCli, RunWritesTimeThenEveryOutputFromTheDefaultExperiment) {
    const auto r = koppla({"fmu", "run", (kFmus / "BouncingBall.fmu").string(), "-o", csv("b.csv")});
    ASSERT_EQ(r.exit, 0) << r.err;
    EXPECT_NE(r.out.find("300 steps"), std::string::npos) << r.out;
    const std::string text = readTextFile(csv("b.csv"));
    EXPECT_EQ(text.rfind("time,h,v\n0,1,0\n", 0), 0u) << text.substr(0, 300); // a plain CSV
    // The units beside it, in b.json.
    const auto summary = nlohmann::json::parse(readTextFile(csv("b.json")));
    EXPECT_EQ(summary["units"]["b.csv"]["h"], "m");
    EXPECT_EQ(summary["units"]["b.csv"]["v"], "m/s");
    EXPECT_EQ(summary["units"]["b.csv"]["time"], "s");
    const Table t = readCsv(csv("b.csv"));
    ASSERT_EQ(t.names, (std::vector<std::string>{"time", "h", "v"}));
    // DefaultExperiment 0 to 3 s, step 0.01 s: 301 rows including t0.
    ASSERT_EQ(t.rowCount(), 301u);
    for (std::size_t k = 0; k < 301; ++k) {
        ASSERT_EQ(t.columns[0][k], k < 300 ? double(k) * 0.01 : 3.0); // t_k = t0 + k h
        ASSERT_NEAR(t.columns[1][k], ballHeight(t.columns[0][k], 9.81, 0.7), 1e-9);
    }
    EXPECT_EQ(r.leftInTmp, 0u);
}

TEST_F(FmuCli, RunHonoursStartStopStepAndAShorterLastStep) {
    const auto r = koppla({"fmu", "run", (kFmus / "BouncingBall.fmu").string(), "--start", "0.5",
                           "--stop", "0.8", "--step", "0.07", "-o", csv("b.csv"), "-q"});
    ASSERT_EQ(r.exit, 0) << r.err;
    EXPECT_EQ(r.out, "");
    const Table t = readCsv(csv("b.csv"));
    // 0.3 s / 0.07 s = 4.29 steps: 0.5 + k 0.07 for k = 0..4, then 0.8.
    ASSERT_EQ(t.rowCount(), 6u);
    for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(t.columns[0][k], 0.5 + double(k) * 0.07);
    EXPECT_EQ(t.columns[0][5], 0.8);
    // The FMU starts from its start values at t0 = 0.5 s (h = 1 m at rest) and falls freely for
    // 0.3 s, less than the sqrt(2/g) = 0.4515 s to the first impact.
    EXPECT_EQ(t.columns[1][0], 1.0);
    EXPECT_NEAR(t.columns[1][5], ballHeight(0.3, 9.81, 0.7), 1e-9);
}

TEST_F(FmuCli, SetChangesAParameterAsPredicted) {
    const auto r = koppla({"fmu", "run", (kFmus / "BouncingBall.fmu").string(), "--set", "e=0.5",
                           "--set", "g=1.62", "-o", csv("b.csv")});
    ASSERT_EQ(r.exit, 0) << r.err;
    const Table t = readCsv(csv("b.csv"));
    for (std::size_t k = 0; k < t.rowCount(); ++k)
        ASSERT_NEAR(t.columns[1][k], ballHeight(t.columns[0][k], 1.62, 0.5), 1e-9);
    // With g = 1.62 the first impact is at sqrt(2/1.62) = 1.1111 s (with 9.81: 0.4515 s); just
    // before it, h(1.11 s) = 1 - 0.81 * 1.11^2 = 0.001999 m.
    EXPECT_NEAR(t.columns[1][111], 0.001999, 1e-12);
}

TEST_F(FmuCli, SetErrorsAreOneLineAndExitTwo) {
    const std::string fmu = (kFmus / "BouncingBall.fmu").string();
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--set", "zz=1"}, "BouncingBall.fmu: the FMU has no variable 'zz'"},
        {{"--set", "e=lots"}, "variable 'e' is a Real: 'lots' is not a number"},
        {{"--set", "h=2"}, "--set h: the variable is a continuous (causality output); only "
                           "parameters and inputs can be set"},
        {{"--set", "e=1.5"}, "--set e=1.5: outside the variable's range [0, 1]"},
        {{"--set", "e"}, "--set: expected NAME=VALUE, got 'e'"},
        {{"--stop", "-1"}, "the stop time -1 s is not after the start time 0 s"},
        {{"--step", "0"}, "the communication step 0 s is not positive"}};
    for (const auto& [extra, message] : cases) {
        std::vector<std::string> args{"fmu", "run", fmu, "-o", csv("x.csv")};
        args.insert(args.end(), extra.begin(), extra.end());
        const auto r = koppla(args);
        SCOPED_TRACE(message);
        EXPECT_EQ(r.exit, 2);
        EXPECT_EQ(lines(r.err), 1u) << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_EQ(r.leftInTmp, 0u);
    }
}

TEST_F(FmuCli, RunsAnFmuAtAPathWithSpaces) {
    const auto dir = _dir.path() / "my models";
    std::filesystem::create_directory(dir);
    std::filesystem::copy_file(kFmus / "VanDerPol.fmu", dir / "Van der Pol.fmu");
    const auto r = koppla({"fmu", "run", (dir / "Van der Pol.fmu").string(), "--stop", "1", "-o",
                           (dir / "out put.csv").string()});
    ASSERT_EQ(r.exit, 0) << r.err;
    const Table t = readCsv(dir / "out put.csv");
    EXPECT_EQ(t.names, (std::vector<std::string>{"time", "x0", "x1"}));
    EXPECT_EQ(t.rowCount(), 101u);
}

TEST_F(FmuCli, VerboseRunShowsTheFmusLogMessages) {
    const auto r = koppla({"fmu", "run", (kFmus / "BouncingBall.fmu").string(), "--stop", "0.1",
                           "-v", "-o", csv("b.csv")});
    ASSERT_EQ(r.exit, 0) << r.err;
    EXPECT_NE(r.err.find("koppla: info: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("[logEvents] instantiated with internal step 0.001 s"), std::string::npos)
        << r.err;
}

TEST_F(FmuCli, RunEndsWhereTheFmuEndsIt) {
    // BouncingBallStops ends the simulation at 0.25 s: 25 steps of 0.01 s, 26 rows, exit 0.
    const auto r = koppla({"fmu", "run", (kFmus / "BouncingBallStops.fmu").string(), "-o", csv("s.csv")});
    ASSERT_EQ(r.exit, 0) << r.err;
    EXPECT_NE(r.out.find("25 steps (the FMU ended the run at 0.25 s)"), std::string::npos) << r.out;
    const Table t = readCsv(csv("s.csv"));
    ASSERT_EQ(t.rowCount(), 26u);
    EXPECT_NEAR(t.columns[0].back(), 0.25, 1e-12);
}

TEST_F(FmuCli, InfoListsTheDescription) {
    const auto r = koppla({"fmu", "info", (kFmus / "BouncingBall.fmu").string()});
    ASSERT_EQ(r.exit, 0) << r.err;
    for (const char* s : {"FMI version  2.0", "GUID         {5f1c2e0a-7d3b-4c59-9a8e-0b6f4d2c1a01}",
                          "modelIdentifier BouncingBall", "canHandleVariableCommunicationStepSize",
                          "start 0 s, stop 3 s, step 0.01 s", "koppla tests (hand-written)"})
        EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
    EXPECT_NE(r.out.find(" e "), std::string::npos);
    EXPECT_EQ(r.leftInTmp, 0u);
}

TEST_F(FmuCli, InfoAsJson) {
    const auto r = koppla({"fmu", "info", (kFmus / "VanDerPol.fmu").string(), "--json"});
    ASSERT_EQ(r.exit, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["modelName"], "Van der Pol oscillator");
    EXPECT_EQ(j["coSimulation"]["modelIdentifier"], "VanDerPol");
    EXPECT_EQ(j["coSimulation"]["canGetAndSetFMUstate"], false);
    EXPECT_EQ(j["defaultExperiment"]["stopTime"], 20.0);
    ASSERT_EQ(j["variables"].size(), 6u);
    EXPECT_EQ(j["variables"][5]["name"], "mu");
    EXPECT_EQ(j["variables"][5]["causality"], "parameter");
    EXPECT_EQ(j["variables"][5]["start"], "1");
    EXPECT_EQ(j["variables"][0]["start"], nullptr);
}

TEST_F(FmuCli, CheckPassesTheGoodFmus) {
    for (const char* f : {"BouncingBall.fmu", "VanDerPol.fmu", "OncePerProcess.fmu",
                          "BouncingBallTar.fmu", "BouncingBallStops.fmu"}) {
        const auto r = koppla({"fmu", "check", (kFmus / f).string()});
        EXPECT_EQ(r.exit, 0) << f << "\n" << r.out << r.err;
        EXPECT_NE(r.out.find("10 step(s) of 0.01 s"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("passed: 0 error(s), 0 warning(s)"), std::string::npos) << r.out;
        EXPECT_EQ(r.leftInTmp, 0u);
    }
}

// Each broken FMU: `run` fails with one line naming the FMU and the problem (exit 2), `check`
// reports the failed stage (exit 1); neither leaves an unzipped folder.
TEST_F(FmuCli, BrokenFmusFailClearly) {
    const std::pair<std::string, std::string> cases[] = {
        {std::string(KOPPLA_TEST_FMU_SOURCES) + "/NotAZip.fmu", "not a ZIP archive"},
        {"BadNoModelDescription.fmu", "no modelDescription.xml"},
        {"BadMalformedXml.fmu", "modelDescription.xml:37: malformed XML"},
        {"BadWrongGuid.fmu", "wrong GUID"},
        {"BadNoBinary.fmu", "no binary binaries/linux64/BouncingBall.so"},
        {"BadLibrary.fmu", "binaries/linux64/BouncingBall.so: cannot load"},
        {"BadMissingSymbol.fmu", "does not export fmi2GetStringStatus"},
        {"BadRuleViolation.fmu", "rule 'causality-variability': variable 'g'"},
        {"BadParameterNoStart.fmu", "rule 'start-required': variable 'e'"},
        {"BadDuplicateValueReference.fmu", "rule 'unique-value-references': variable 'e'"},
        {"BadNoResources.fmu", "resources/solver.txt"}};
    for (const auto& [name, message] : cases) {
        const std::string fmu = name[0] == '/' ? name : (kFmus / name).string();
        SCOPED_TRACE(fmu);
        const auto run = koppla({"fmu", "run", fmu, "-o", csv("x.csv")});
        EXPECT_EQ(run.exit, 2);
        EXPECT_EQ(lines(run.err), 1u) << run.err;
        EXPECT_EQ(run.err.rfind("koppla: error: " + fmu + ": ", 0), 0u) << run.err;
        EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
        EXPECT_EQ(run.leftInTmp, 0u);
        const auto check = koppla({"fmu", "check", fmu});
        EXPECT_EQ(check.exit, 1) << check.out << check.err;
        EXPECT_NE(check.out.find(message), std::string::npos) << check.out;
        EXPECT_NE(check.out.find("FAILED: "), std::string::npos) << check.out;
        EXPECT_EQ(check.leftInTmp, 0u);
    }
    const auto missing = koppla({"fmu", "check", (kFmus / "NoSuch.fmu").string()});
    EXPECT_EQ(missing.exit, 2);
    EXPECT_NE(missing.err.find("NoSuch.fmu: no such file"), std::string::npos) << missing.err;
}

// An FMU whose own code crashes or never returns: `check` runs it in a child process, names the
// signal (or the time out) and the FMI call, keeps the stages before it, exits 1 and leaves no
// unzipped folder behind. fmuCheck and FMPy die with such an FMU.
TEST_F(FmuCli, CheckSurvivesAnFmuThatCrashesOrHangs) {
    const auto crash = koppla({"fmu", "check", (kFmus / "BadCrashInDoStep.fmu").string()});
    EXPECT_EQ(crash.exit, 1) << crash.out << crash.err;
    EXPECT_NE(crash.out.find("instantiate  ok"), std::string::npos) << crash.out;
    EXPECT_NE(crash.out.find("initialize   ok"), std::string::npos) << crash.out;
    EXPECT_NE(crash.out.find("step         FAILED the FMU's code crashed the check's process with "
                             "SIGSEGV (Segmentation fault) in fmi2DoStep"),
              std::string::npos)
        << crash.out;
    EXPECT_NE(crash.out.find("FAILED: 1 error(s)"), std::string::npos) << crash.out;
    EXPECT_EQ(crash.leftInTmp, 0u);

    const auto start = std::chrono::steady_clock::now();
    const auto hang =
        koppla({"fmu", "check", (kFmus / "BadHangInDoStep.fmu").string(), "--timeout", "0.5"});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(hang.exit, 1) << hang.out << hang.err;
    EXPECT_NE(hang.out.find("step         FAILED no answer in fmi2DoStep within 0.5 s"),
              std::string::npos)
        << hang.out;
    EXPECT_LT(seconds, 20.0);
    EXPECT_EQ(hang.leftInTmp, 0u);

    // The same check in the library, in-process for the good FMU: the same stages as isolated.
    FmuCheckOptions inProcess;
    inProcess.isolate = false;
    const FmuCheckReport a = checkFmu(kFmus / "BouncingBall.fmu", inProcess);
    const FmuCheckReport b = checkFmu(kFmus / "BouncingBall.fmu");
    ASSERT_EQ(a.stages.size(), b.stages.size());
    for (std::size_t k = 0; k < a.stages.size(); ++k) {
        EXPECT_EQ(a.stages[k].name, b.stages[k].name);
        EXPECT_EQ(a.stages[k].passed, b.stages[k].passed);
        EXPECT_EQ(a.stages[k].detail, b.stages[k].detail);
    }
    EXPECT_TRUE(b.passed());
}

} // namespace
} // namespace koppla::fmi
