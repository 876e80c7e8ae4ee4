// The exported FMU's binary (koppla_fmu_runtime.so) through koppla's importer, and through raw
// fmi2* calls where the importer would refuse the call itself (the FMU's own state table).

#include "ExportTestSupport.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "fmi/Fmu.hpp"

using namespace koppla;
using koppla::testing::kExportData;

namespace {

// laminar.hmf's value references: 0 timestep, 1 Pin.P1.q, 2 Pin.P1.p, 3 Pin.P1.T, 4 Pin.P1.c,
// 5 Pin.P1.Zc, 6 Pin.P1.Qdot, 7 u, 8 y, 9 Kc, 10 p_t, 11 gain.
enum Vr : fmi2ValueReference { kStep, kQ, kP, kT, kC, kZc, kQdot, kU, kY, kKc, kPt, kGain };

// TLM.md §4, laminar orifice between (c, Zc) and a tank (c2 = p_t, Zc2 = 0).
double flow(double c, double Zc, double Kc, double pt) {
    return -Kc * (c - pt) / (1.0 + Kc * Zc);
}

struct Fixture {
    koppla::testing::SpacedTempDir dir{"runtime"};
    std::filesystem::path fmuFile =
        koppla::testing::exportTo(kExportData / "laminar.hmf", dir.path(), "laminar model");
    fmi::Fmu fmu{fmuFile, [this] {
                     fmi::FmuOptions o;
                     o.temporaryRoot = dir.path(); // unzipped below a path with spaces
                     return o;
                 }()};
};

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

void start(fmi::FmuInstance& i, double c, double Zc) {
    i.setupExperiment(0.0, 1.0);
    i.enterInitializationMode();
    i.setReal(kC, c);
    i.setReal(kZc, Zc);
    i.exitInitializationMode();
}

} // namespace

TEST(FmuRuntime, ResourcePathWithSpacesIsDecoded) {
    Fixture f;
    EXPECT_NE(f.fmu.resourceUri().find("%20"), std::string::npos); // the importer encodes it
    auto i = f.fmu.instantiate("one");
    EXPECT_EQ(i.state(), fmi::InstanceState::Instantiated);
}

// After every step the outputs are the closed form of the inputs set before it.
TEST(FmuRuntime, StepGivesTheClosedForm) {
    Fixture f;
    auto i = f.fmu.instantiate("one");
    const double Kc = 1e-10, pt = 2e5;
    start(i, 50e5, 1e9);
    EXPECT_EQ(i.getReal(kQ),
              0.0); // the start value: a laminar orifice computes from its first step
    double t = 0.0;
    for (int k = 0; k < 20; ++k) {
        const double c = 10e5 + 1e5 * k, Zc = 1e8 * (k + 1);
        i.setReal(kC, c);
        i.setReal(kZc, Zc);
        i.setReal(kU, 0.5 * k);
        ASSERT_TRUE(i.doStep(t, 1e-3));
        t += 1e-3;
        const double q = flow(c, Zc, Kc, pt);
        EXPECT_REL_NEAR(i.getReal(kQ), q, 1e-14);
        EXPECT_REL_NEAR(i.getReal(kP), c + Zc * q, 1e-14);
        EXPECT_EQ(i.getReal(kY), 3.0 * 0.5 * k); // u -> gain 3 -> y within the step
    }
    EXPECT_REL_NEAR(i.lastSuccessfulTime(), 20e-3, 1e-12);
}

TEST(FmuRuntime, TwoInstancesAtOnceKeepTheirOwnState) {
    Fixture f;
    auto a = f.fmu.instantiate("a");
    auto b = f.fmu.instantiate("b");
    a.setReal(kKc, 2e-10); // a parameter of one instance only
    start(a, 30e5, 1e9);
    start(b, 40e5, 2e9);
    for (int k = 0; k < 5; ++k) {
        ASSERT_TRUE(a.doStep(k * 1e-3, 1e-3));
        ASSERT_TRUE(b.doStep(k * 1e-3, 1e-3));
    }
    EXPECT_REL_NEAR(a.getReal(kQ), flow(30e5, 1e9, 2e-10, 2e5), 1e-14);
    EXPECT_REL_NEAR(b.getReal(kQ), flow(40e5, 2e9, 1e-10, 2e5), 1e-14);
}

// A communication step of n model steps takes n steps; anything else is fmi2Error with a
// message. The time step parameter changes the model's step.
TEST(FmuRuntime, CommunicationStepMustBeAWholeMultiple) {
    Fixture f;
    auto i = f.fmu.instantiate("one");
    start(i, 30e5, 1e9);
    ASSERT_TRUE(i.doStep(0.0, 3e-3));
    EXPECT_REL_NEAR(i.lastSuccessfulTime(), 3e-3, 1e-12);
    const std::string e = errorOf([&] { i.doStep(3e-3, 1.5e-3); });
    EXPECT_NE(
        e.find(
            "communicationStepSize 0.0015 is not a whole multiple of the model's time step 0.001"),
        std::string::npos)
        << e;

    auto j = f.fmu.instantiate("two");
    j.setReal(kStep, 5e-4);
    start(j, 30e5, 1e9);
    EXPECT_TRUE(j.doStep(0.0, 1.5e-3)); // three steps of 0.5 ms
    EXPECT_NE(errorOf([&] { j.doStep(0.0, 1e-3); }).find("currentCommunicationPoint 0 is not"),
              std::string::npos);
}

TEST(FmuRuntime, ResetReturnsToTheStartValues) {
    Fixture f;
    auto i = f.fmu.instantiate("one");
    i.setReal(kKc, 5e-10);
    start(i, 30e5, 1e9);
    ASSERT_TRUE(i.doStep(0.0, 1e-3));
    i.reset();
    start(i, 30e5, 1e9);
    ASSERT_TRUE(i.doStep(0.0, 1e-3));
    EXPECT_REL_NEAR(i.getReal(kQ), flow(30e5, 1e9, 1e-10, 2e5), 1e-14);
}

// The FMU's own checks, called past the importer: the call sequence, read-only variables,
// unsupported functions. Each returns fmi2Error and logs why.
TEST(FmuRuntime, StateTableAndUnsupportedFunctions) {
    Fixture f;
    const auto& fn = f.fmu.functions();
    EXPECT_STREQ(fn.getVersion(), "2.0");
    EXPECT_STREQ(fn.getTypesPlatform(), "default");
    {
        auto i = f.fmu.instantiate("raw");
        fmi2Component c = i.component();
        EXPECT_EQ(fn.doStep(c, 0.0, 1e-3, fmi2True), fmi2Error); // not initialized
    }
    {
        auto i = f.fmu.instantiate("raw");
        fmi2Component c = i.component();
        const fmi2ValueReference q = kQ;
        const double value = 1.0;
        EXPECT_EQ(fn.setReal(c, &q, 1, &value), fmi2Error); // an output
    }
    {
        auto i = f.fmu.instantiate("raw");
        fmi2Component c = i.component();
        fmi2FMUstate state = nullptr;
        EXPECT_EQ(fn.getFMUstate(c, &state), fmi2Error);
        const fmi2ValueReference unknown = 99;
        double value = 0.0;
        EXPECT_EQ(fn.setReal(c, &unknown, 1, &value), fmi2Error);
    }
    // A wrong GUID does not instantiate.
    EXPECT_EQ(fn.instantiate("x", fmi2CoSimulation, "{wrong}", f.fmu.resourceUri().c_str(), nullptr,
                             fmi2False, fmi2False),
              nullptr);
}

// System parameters of every type become FMU parameters of that type, settable until
// fmi2ExitInitializationMode and read back by type; a read of the wrong type is an error.
TEST(FmuRuntime, IntegerBooleanAndStringParameters) {
    koppla::testing::SpacedTempDir dir("types");
    std::string text = readTextFile(kExportData / "laminar.hmf");
    const std::string anchor = "    </parameters>";
    text.replace(text.find(anchor), 0,
                 R"(      <parameter name="count" value="3" type="integer"/>
      <parameter name="enabled" value="false" type="bool"/>
      <parameter name="label" value="first" type="string"/>
)");
    writeTextFile(dir.path() / "typed.hmf", text);
    const auto result = fmi::exportFmu(dir.path() / "typed.hmf", dir.path() / "typed.fmu");
    const auto& md = result.description;
    const auto* count = md.find("count");
    const auto* enabled = md.find("enabled");
    const auto* label = md.find("label");
    ASSERT_TRUE(count && enabled && label);
    EXPECT_EQ(count->type, fmi::VariableType::Integer);
    EXPECT_EQ(*count->start, "3");
    EXPECT_EQ(enabled->type, fmi::VariableType::Boolean);
    EXPECT_EQ(*enabled->start, "false");
    EXPECT_EQ(label->type, fmi::VariableType::String);
    EXPECT_EQ(*label->start, "first");

    fmi::Fmu fmu(dir.path() / "typed.fmu");
    auto i = fmu.instantiate("typed");
    i.setInteger(count->valueReference, 7);
    i.setBoolean(enabled->valueReference, true);
    i.setString(label->valueReference, "second");
    i.setupExperiment(0.0, 1.0);
    i.enterInitializationMode(); // reloads the model with the three values as overrides
    i.exitInitializationMode();
    EXPECT_EQ(i.getInteger(count->valueReference), 7);
    EXPECT_TRUE(i.getBoolean(enabled->valueReference));
    EXPECT_EQ(i.getString(label->valueReference), "second");
    const auto& fn = fmu.functions();
    const fmi2ValueReference vr = count->valueReference;
    double wrong = 0.0;
    EXPECT_EQ(fn.getReal(i.component(), &vr, 1, &wrong), fmi2Error); // an Integer
}
