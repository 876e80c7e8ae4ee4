// Importing the test FMUs (built and packed by this directory's CMakeLists.txt): loading, running
// against closed-form and independently computed answers, several instances, paths with spaces,
// the logger, and every broken FMU failing with a clear error and no leaked temporary folder.

#include "fmi/Fmu.hpp"
#include "fmi/TemporaryDirectory.hpp"

#include "core/Error.hpp"

#include "Tolerance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

namespace koppla::fmi {
namespace {

const std::filesystem::path kFmus = KOPPLA_TEST_FMU_DIR;

std::size_t entries(const std::filesystem::path& dir) {
    return std::size_t(std::distance(std::filesystem::directory_iterator(dir),
                                     std::filesystem::directory_iterator()));
}

// Closed-form height of a ball dropped from h0 at rest, gravity g, restitution e: the first
// impact at t1 = sqrt(2 h0 / g) with speed g t1; each later flight starts upwards at e times the
// last impact speed u and lasts 2 u / g, reaching (e u)^2 / 2g.
double ballHeight(double t, double h0, double g, double e) {
    double tImpact = std::sqrt(2.0 * h0 / g);
    if (t <= tImpact) return h0 - 0.5 * g * t * t;
    double u = e * g * tImpact; // upward speed after the first impact
    while (u > 1e-9) {
        const double flight = 2.0 * u / g;
        if (t <= tImpact + flight) {
            const double s = t - tImpact;
            return u * s - 0.5 * g * s * s;
        }
        tImpact += flight;
        u *= e;
    }
    return 0.0;
}

// Steps an initialised instance from t0 with step h, n times, recording `vr` at t0 and after
// every step; communication points t_k = t0 + k h.
std::vector<double> record(FmuInstance& fmu, fmi2ValueReference vr, double t0, double h, int n) {
    std::vector<double> out{fmu.getReal(vr)};
    for (int k = 0; k < n; ++k) {
        EXPECT_TRUE(fmu.doStep(t0 + k * h, h));
        out.push_back(fmu.getReal(vr));
    }
    return out;
}

FmuOptions inRoot(const std::filesystem::path& root) {
    FmuOptions o;
    o.temporaryRoot = root;
    return o;
}

void start(FmuInstance& fmu, double t0, std::optional<double> stop = std::nullopt) {
    fmu.setupExperiment(t0, stop);
    fmu.enterInitializationMode();
    fmu.exitInitializationMode();
}

TEST(FmuImport, LoadsAllFunctionsAndTheDescription) {
    TemporaryDirectory root("koppla-fmutest-");
    {
        Fmu fmu(kFmus / "BouncingBall.fmu", inRoot(root.path()));
        EXPECT_EQ(fmu.modelDescription().modelName, "BouncingBall");
        EXPECT_EQ(fmu.coSimulation().modelIdentifier, "BouncingBall");
        EXPECT_TRUE(fmu.ruleViolations().empty());
        const auto* slots = reinterpret_cast<void* const*>(&fmu.functions());
        for (std::size_t i = 0; i < kCoSimulationFunctions.size(); ++i)
            EXPECT_NE(slots[i], nullptr) << kCoSimulationFunctions[i];
        EXPECT_TRUE(std::filesystem::is_regular_file(fmu.directory() / "modelDescription.xml"));
        EXPECT_EQ(fmu.directory().parent_path(), root.path());
        EXPECT_EQ(fmu.resourceUri(), "file://" + (fmu.directory() / "resources").string());
        EXPECT_EQ(fmu.variable("e").valueReference, 6u);
        EXPECT_THROW(fmu.variable("nope"), Error);
        EXPECT_EQ(entries(root.path()), 1u);
    }
    EXPECT_EQ(entries(root.path()), 0u); // the unzipped folder is gone with the Fmu
}

TEST(FmuImport, ReadsArchivesPackedByCmakeTar) {
    // As the Reference FMUs are packed (libarchive: deflate with data descriptors, directories).
    Fmu fmu(kFmus / "BouncingBallTar.fmu");
    auto ball = fmu.instantiate("ball");
    start(ball, 0.0);
    ASSERT_TRUE(ball.doStep(0.0, 0.1));
    EXPECT_NEAR(ball.getReal(1), 1.0 - 0.5 * 9.81 * 0.01, 1e-12);
}

TEST(FmuImport, BouncingBallMatchesTheClosedForm) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto ball = fmu.instantiate("ball");
    start(ball, 0.0, 3.0);
    const double h = 0.01, g = 9.81, e = 0.7;
    const auto height = record(ball, 1, 0.0, h, 300);
    for (std::size_t k = 0; k < height.size(); ++k)
        ASSERT_NEAR(height[k], ballHeight(double(k) * h, 1.0, g, e), 1e-9) << "t = " << k * h;
    // First impact at sqrt(2 h0 / g) = 0.451524 s: h falls until the sample at 0.45 s, rises after
    // 0.46 s; the apex after it is e^2 h0 = 0.49 m (sampled within g (h/2)^2 / 2 = 1.2e-4 m).
    EXPECT_GT(height[45], 0.0);
    EXPECT_LT(height[45], height[44]);
    EXPECT_GT(height[46], height[45]);
    const double apex = *std::max_element(height.begin() + 46, height.begin() + 150);
    EXPECT_LE(apex, 0.49 + 1e-12);
    EXPECT_GE(apex, 0.49 - 1.3e-4);
    EXPECT_NEAR(ball.getReal(0), 3.0, 1e-12); // the FMU's time
    ball.terminate();
}

TEST(FmuImport, ATunableParameterChangesTheRebound) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto ball = fmu.instantiate("ball");
    ball.setReal(6, 0.5); // e
    start(ball, 0.0);
    const auto height = record(ball, 1, 0.0, 0.01, 150);
    for (std::size_t k = 0; k < height.size(); ++k)
        ASSERT_NEAR(height[k], ballHeight(double(k) * 0.01, 1.0, 9.81, 0.5), 1e-9);
}

// An RK4 integration of x0' = x1, x1' = mu (1 - x0^2) x1 - x0 written for this test (not the
// FMU's code), with a ten times smaller step.
std::vector<double> referenceVanDerPol(double mu, double h, int n, int substeps) {
    double x = 2.0, y = 0.0;
    auto f = [mu](double a, double b, double& da, double& db) {
        da = b;
        db = mu * (1.0 - a * a) * b - a;
    };
    std::vector<double> out{x};
    const double dt = h / substeps;
    for (int k = 0; k < n; ++k) {
        for (int s = 0; s < substeps; ++s) {
            double a1, b1, a2, b2, a3, b3, a4, b4;
            f(x, y, a1, b1);
            f(x + dt / 2 * a1, y + dt / 2 * b1, a2, b2);
            f(x + dt / 2 * a2, y + dt / 2 * b2, a3, b3);
            f(x + dt * a3, y + dt * b3, a4, b4);
            x += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
            y += dt / 6 * (b1 + 2 * b2 + 2 * b3 + b4);
        }
        out.push_back(x);
    }
    return out;
}

TEST(FmuImport, VanDerPolMatchesAnIndependentIntegration) {
    Fmu fmu(kFmus / "VanDerPol.fmu");
    auto vdp = fmu.instantiate("vdp");
    start(vdp, 0.0, 20.0);
    const auto x = record(vdp, 1, 0.0, 0.01, 2000);
    const auto ref = referenceVanDerPol(1.0, 0.01, 2000, 100);
    // RK4's global error at the FMU's internal step 1e-3 is O(1e-12) here; 1e-8 is generous.
    for (std::size_t k = 0; k < x.size(); ++k) ASSERT_NEAR(x[k], ref[k], 1e-8) << "t = " << k * 0.01;
}

TEST(FmuImport, VanDerPolReachesTheKnownLimitCycle) {
    // mu = 1: the limit cycle's amplitude is about 2.0 and its period about 6.663 s (the known
    // values); to more digits 2.00861986 and 6.66328686 s, from a separate RK4 integration at
    // dt = 2e-4 s over 60 s (a Python script, independent of the FMU and of this test's RK4).
    Fmu fmu(kFmus / "VanDerPol.fmu");
    auto vdp = fmu.instantiate("vdp");
    start(vdp, 0.0);
    const double h = 0.01;
    const auto x = record(vdp, 1, 0.0, h, 6000);
    std::vector<double> upCrossings;
    for (std::size_t k = 1; k < x.size(); ++k)
        if (x[k - 1] < 0.0 && x[k] >= 0.0)
            upCrossings.push_back(h * (double(k - 1) + x[k - 1] / (x[k - 1] - x[k])));
    ASSERT_GE(upCrossings.size(), 6u);
    const double period = upCrossings.back() - upCrossings[upCrossings.size() - 2];
    EXPECT_NEAR(period, 6.66328686, 1e-4);
    // The sampled maximum of the last cycle is within x'' (h/2)^2 / 2 = 2.5e-5 of the true one.
    const auto last = x.begin() + long(upCrossings[upCrossings.size() - 2] / h);
    EXPECT_NEAR(*std::max_element(last, x.end()), 2.00861986, 3e-5);
}

TEST(FmuImport, SeveralInstancesAndFmusRunSideBySide) {
    Fmu ballFmu(kFmus / "BouncingBall.fmu");
    Fmu ballFmu2(kFmus / "BouncingBall.fmu"); // a second copy of the same file
    Fmu vdpFmu(kFmus / "VanDerPol.fmu");
    auto a = ballFmu.instantiate("a");
    auto b = ballFmu.instantiate("b");
    auto c = ballFmu2.instantiate("c");
    auto v = vdpFmu.instantiate("v");
    b.setReal(6, 0.5);
    c.setReal(5, 1.62); // g on the moon
    for (auto* i : {&a, &b, &c, &v}) start(*i, 0.0);
    const auto ref = referenceVanDerPol(1.0, 0.01, 200, 100);
    for (int k = 0; k < 200; ++k) {
        const double t = k * 0.01;
        for (auto* i : {&a, &b, &c, &v}) ASSERT_TRUE(i->doStep(t, 0.01));
        const double t1 = (k + 1) * 0.01;
        ASSERT_NEAR(a.getReal(1), ballHeight(t1, 1.0, 9.81, 0.7), 1e-9);
        ASSERT_NEAR(b.getReal(1), ballHeight(t1, 1.0, 9.81, 0.5), 1e-9);
        ASSERT_NEAR(c.getReal(1), ballHeight(t1, 1.0, 1.62, 0.7), 1e-9);
        ASSERT_NEAR(v.getReal(1), ref[std::size_t(k + 1)], 1e-8);
    }
}

TEST(FmuImport, OncePerProcessMeansOneInstancePerLoadedLibrary) {
    Fmu fmu(kFmus / "OncePerProcess.fmu");
    EXPECT_TRUE(fmu.coSimulation().canBeInstantiatedOnlyOncePerProcess);
    {
        auto a = fmu.instantiate("a");
        EXPECT_THROW(fmu.instantiate("b"), Error);
    }
    auto again = fmu.instantiate("again"); // the first one is gone
    Fmu copy(kFmus / "OncePerProcess.fmu"); // another copy of the library: its own instance
    auto b = copy.instantiate("b");
    start(again, 0.0);
    start(b, 0.0);
    EXPECT_TRUE(again.doStep(0.0, 0.1));
    EXPECT_TRUE(b.doStep(0.0, 0.1));
}

TEST(FmuImport, WorksFromPathsWithSpaces) {
    TemporaryDirectory dir("koppla-fmutest-");
    const auto folder = dir.path() / "my models";
    const auto root = dir.path() / "unzip here";
    std::filesystem::create_directories(folder);
    std::filesystem::create_directories(root);
    std::filesystem::copy_file(kFmus / "BouncingBall.fmu", folder / "Bouncing Ball.fmu");
    Fmu fmu(folder / "Bouncing Ball.fmu", inRoot(root));
    EXPECT_NE(fmu.resourceUri().find("/unzip%20here/"), std::string::npos) << fmu.resourceUri();
    // The FMU reads resources/solver.txt through the URI: instantiation proves it decoded it.
    auto ball = fmu.instantiate("ball");
    start(ball, 0.0);
    ASSERT_TRUE(ball.doStep(0.0, 0.1));
    EXPECT_NEAR(ball.getReal(1), 1.0 - 0.5 * 9.81 * 0.01, 1e-12);
}

TEST(FmuImport, TheLoggerReceivesTheFmusMessages) {
    std::vector<std::pair<LogLevel, std::string>> messages;
    FmuOptions options;
    options.logger = Logger([&](LogLevel l, std::string_view m) { messages.emplace_back(l, m); });
    Fmu fmu(kFmus / "BouncingBall.fmu", options);
    auto ball = fmu.instantiate("ball", {.loggingOn = true});
    ASSERT_EQ(messages.size(), 1u);
    EXPECT_EQ(messages[0].first, LogLevel::Info);
    // The FMU's printf-style message "instantiated with internal step %g s", formatted.
    EXPECT_NE(messages[0].second.find("instance 'ball': [logEvents] instantiated with internal step "
                                      "0.001 s"),
              std::string::npos)
        << messages[0].second;
    EXPECT_NE(messages[0].second.find("BouncingBall.fmu"), std::string::npos);
}

TEST(FmuImport, FmuErrorsCarryTheFmusMessage) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto ball = fmu.instantiate("ball");
    ball.setReal(5, -1.0); // g < 0: the model refuses to step
    start(ball, 0.0);
    try {
        ball.doStep(0.0, 0.01);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("instance 'ball': fmi2DoStep returned fmi2Error"), std::string::npos) << m;
        EXPECT_NE(m.find("need g > 0"), std::string::npos) << m;
    }
    EXPECT_EQ(ball.state(), InstanceState::Error);
}

TEST(FmuImport, TheCallSequenceIsGuarded) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto ball = fmu.instantiate("ball");
    EXPECT_THROW(ball.doStep(0.0, 0.01), Error); // not initialised
    EXPECT_THROW(ball.exitInitializationMode(), Error);
    start(ball, 0.0);
    EXPECT_THROW(ball.enterInitializationMode(), Error);
    ball.terminate();
    EXPECT_THROW(ball.doStep(0.0, 0.01), Error);
    ball.reset(); // back to instantiated: a second run gives the same answer
    start(ball, 0.0);
    ASSERT_TRUE(ball.doStep(0.0, 0.2));
    EXPECT_NEAR(ball.getReal(1), 1.0 - 0.5 * 9.81 * 0.04, 1e-12);
}

TEST(FmuImport, SetFromTextChecksTheType) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto ball = fmu.instantiate("ball");
    ball.setFromText(fmu.variable("e"), "0.25");
    EXPECT_THROW(ball.setFromText(fmu.variable("e"), "lots"), Error);
    start(ball, 0.0);
    EXPECT_EQ(ball.getNumber(fmu.variable("e")), 0.25);
}

// Every broken FMU: a koppla::Error naming the FMU and the problem, and nothing left behind.
struct Bad {
    const char* file;
    const char* message;
    bool failsAtInstantiate = false;
};

class BadFmu : public ::testing::TestWithParam<Bad> {};

TEST_P(BadFmu, FailsClearlyAndLeavesNoTemporaryFolder) {
    const Bad bad = GetParam();
    TemporaryDirectory root("koppla-fmutest-");
    const auto path = (bad.file[0] == '/' ? std::filesystem::path(KOPPLA_TEST_FMU_SOURCES)
                                          : kFmus) /
                      (bad.file[0] == '/' ? bad.file + 1 : bad.file);
    std::string message = "(no error)";
    try {
        Fmu fmu(path, inRoot(root.path()));
        if (bad.failsAtInstantiate) fmu.instantiate("x");
    } catch (const Error& e) {
        message = e.what();
    }
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(bad.message), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(entries(root.path()), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    FmuImport, BadFmu,
    ::testing::Values(
        Bad{"/NotAZip.fmu", "not a ZIP archive"},
        Bad{"NoSuchFile.fmu", "no such file"},
        Bad{"BadNoModelDescription.fmu", "no modelDescription.xml"},
        Bad{"BadMalformedXml.fmu", "modelDescription.xml:"},
        Bad{"BadWrongGuid.fmu", "fmi2Instantiate of instance 'x' failed: [logStatusError] "
                                "fmi2Instantiate: wrong GUID {00000000",
            true},
        Bad{"BadNoBinary.fmu", "no binary binaries/linux64/BouncingBall.so"},
        Bad{"BadLibrary.fmu", "binaries/linux64/BouncingBall.so: cannot load"},
        Bad{"BadMissingSymbol.fmu", "does not export fmi2GetStringStatus"},
        Bad{"BadRuleViolation.fmu", "rule 'causality-variability': variable 'g'"},
        Bad{"BadParameterNoStart.fmu", "rule 'start-required': variable 'e'"},
        Bad{"BadDuplicateValueReference.fmu", "rule 'unique-value-references': variable 'e'"},
        Bad{"BadNoResources.fmu", "cannot open", true}),
    [](const auto& p) {
        std::string n = p.param.file;
        n.erase(std::remove_if(n.begin(), n.end(), [](char c) { return !std::isalnum(c); }),
                n.end());
        return n;
    });

TEST(FmuImport, ModelDescriptionWithoutLoadingTheBinary) {
    TemporaryDirectory root("koppla-fmutest-");
    // The missing symbol does not matter when only the XML is read.
    const auto md = readFmuModelDescription(kFmus / "BadMissingSymbol.fmu", root.path());
    EXPECT_EQ(md.modelName, "BouncingBall");
    EXPECT_EQ(entries(root.path()), 0u);
    EXPECT_THROW(readFmuModelDescription(kFmus / "BadNoModelDescription.fmu", root.path()), Error);
    EXPECT_EQ(entries(root.path()), 0u);
}

} // namespace
} // namespace koppla::fmi
