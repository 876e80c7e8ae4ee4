#include "Tolerance.hpp"

#include "core/Error.hpp"
#include "hmf/ModelFile.hpp"
#include "hmf/Validation.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace koppla;

namespace {

const std::filesystem::path kData = std::filesystem::path(KOPPLA_SOURCE_DIR) / "tests/data/hmf";

// p(t) of the divider models (see the comment in divider.hmf).
double dividerPressure(double t, double pHi = 10e5) {
    const double tau = 1e-3 / (2.0 * 1e9 * 1e-10);
    const double pInf = 0.5 * (pHi + 1e5);
    return pInf + (1e5 - pInf) * std::exp(-t / tau);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST(ModelFile, LoadsSettingsParametersAndExpressions) {
    const auto model = hmf::loadModel(kData / "divider.hmf");
    EXPECT_EQ(model.system->name(), "Divider");
    EXPECT_DOUBLE_EQ(model.settings.stopTime, 0.025);
    EXPECT_DOUBLE_EQ(model.settings.timestep, 5e-6);
    EXPECT_EQ(model.settings.numSamples, 101u);
    ASSERT_EQ(model.parameters.size(), 4u);
    EXPECT_DOUBLE_EQ(model.parameters[2].value, 1e-10); // Kc = 2*half_Kc, defined after it
    EXPECT_DOUBLE_EQ(*model.system->find("In")->numberValue("Kc#Value"), 1e-10);
    // "Kc" without #Value (older files) and a self. reference.
    EXPECT_DOUBLE_EQ(*model.system->find("Out")->numberValue("Kc#Value"), 1e-10);
    EXPECT_DOUBLE_EQ(*model.system->find("High")->numberValue("p"), 10e5);
    EXPECT_EQ(model.aliases.at("p_volume"), "Sensor#out#Value");
}

TEST(ModelFile, SimulatesTheClosedForm) {
    auto model = hmf::loadModel(kData / "divider.hmf");
    tlm::Simulation sim(*model.system, model.settings);
    sim.simulate();
    const auto p = sim.series(*sim.findVariable("Sensor#out#Value"));
    for (std::size_t i = 0; i < p.size(); i += 10)
        EXPECT_REL_NEAR(p[i], dividerPressure(sim.logTime()[i]), 3e-3) << sim.logTime()[i];
}

TEST(ModelFile, OverridesSystemAndComponentValues) {
    hmf::LoadOptions options;
    options.overrides = {{"p_hi", "2*10e5"}, {"Volume#V#Value", "2e-3"}};
    auto model = hmf::loadModel(kData / "divider.hmf", options);
    EXPECT_DOUBLE_EQ(*model.system->find("High")->numberValue("p"), 20e5);
    EXPECT_DOUBLE_EQ(*model.system->find("Volume")->numberValue("V#Value"), 2e-3);
    options.overrides = {{"no_such", "1"}};
    EXPECT_NE(errorOf([&] { hmf::loadModel(kData / "divider.hmf", options); }).find("no_such"), std::string::npos);
    options.overrides = {{"Volume#W#Value", "1"}};
    EXPECT_NE(errorOf([&] { hmf::loadModel(kData / "divider.hmf", options); }).find("W#Value"), std::string::npos);
}

TEST(ModelFile, MultirateSubsystemWithSpacesAndAmpersandInPath) {
    auto model = hmf::loadModel(kData / "divider in subsystem & co.hmf");
    tlm::Simulation sim(*model.system, model.settings);
    sim.simulate();
    const auto* v = sim.findVariable("Chamber$Sensor#out#Value");
    ASSERT_NE(v, nullptr);
    const auto p = sim.series(*v);
    for (std::size_t i = 0; i < p.size(); i += 10)
        EXPECT_REL_NEAR(p[i], dividerPressure(sim.logTime()[i]), 3e-3) << sim.logTime()[i];
    const auto* sys = dynamic_cast<tlm::System*>(model.system->find("Chamber"));
    ASSERT_NE(sys, nullptr);
    EXPECT_EQ(sys->kind(), tlm::Kind::C); // behind its ports: the volume (C)
    EXPECT_FALSE(sys->inheritsTimestep());
}

TEST(ModelFile, ValidationAgainstClosedForm) {
    const auto validation = hmf::readValidation(kData / "divider.hvc");
    ASSERT_EQ(validation.variables.size(), 2u);
    const auto report = hmf::runValidation(validation);
    EXPECT_TRUE(report.passed());
    for (const auto& v : report.variables) {
        EXPECT_GT(v.compared, 90u);
        EXPECT_LT(v.worstRelativeError, 0.005);
        EXPECT_TRUE(v.consistent);
    }
}

TEST(ModelFile, InterpolationIsLinearAndClamped) {
    const std::vector<double> x{0.0, 1.0, 3.0}, y{0.0, 10.0, 30.0};
    EXPECT_DOUBLE_EQ(hmf::interpolate(x, y, 0.5), 5.0);
    EXPECT_DOUBLE_EQ(hmf::interpolate(x, y, 2.0), 20.0);
    EXPECT_DOUBLE_EQ(hmf::interpolate(x, y, -1.0), 0.0);
    EXPECT_DOUBLE_EQ(hmf::interpolate(x, y, 9.0), 30.0);
}

// --- bad input: one message naming the file, the line and the component/port/parameter ---------

struct BadCase {
    const char* file;
    std::vector<const char*> mentions;
};

class BadModel : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadModel, NamesFileAndCulprit) {
    const auto& c = GetParam();
    const std::string message = errorOf([&] {
        auto model = hmf::loadModel(kData / "bad" / c.file);
        tlm::Simulation sim(*model.system, model.settings);
        sim.simulate();
    });
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    for (const char* m : c.mentions) EXPECT_NE(message.find(m), std::string::npos) << "'" << m << "' not in: " << message;
}

INSTANTIATE_TEST_SUITE_P(
    Hmf, BadModel,
    ::testing::Values(BadCase{"malformed.hmf", {"malformed.hmf:", "malformed XML"}},
                      BadCase{"unknown_type.hmf", {"unknown_type.hmf:10", "HydraulicWarpDrive", "Engine"}},
                      BadCase{"unknown_port.hmf", {"unknown_port.hmf:12", "P7", "'O'"}},
                      BadCase{"one_power_port.hmf", {"O#P2", "T2#P1", "nothing at its other end"}},
                      BadCase{"two_c_ports.hmf", {"two C-type ports", "T1#P1", "T2#P1"}},
                      BadCase{"nonfinite_parameter.hmf", {"nonfinite_parameter.hmf:8", "'T1'", "'p'", "finite"}},
                      BadCase{"unknown_name_in_expression.hmf", {"unknown_name_in_expression.hmf:8", "p_supply"}},
                      BadCase{"algebraic_loop.hmf", {"algebraic loop", "Sum", "Gain", "SignalUnitDelay"}}),
    [](const auto& param) {
        std::string n = param.param.file;
        return n.substr(0, n.find('.'));
    });

// A parameter the component does not have is what Hopsan warns about ("Failed to set parameter")
// and then runs the model without: a warning naming file, line, component and parameter, and
// the model's other values as written (here all defaults).
TEST(ModelFile, AnUnknownParameterIsAWarningAsInHopsan) {
    std::vector<std::string> warnings;
    hmf::LoadOptions o;
    o.logger = Logger([&](LogLevel, std::string_view m) { warnings.emplace_back(m); });
    const auto model = hmf::loadModel(kData / "bad" / "unknown_parameter.hmf", o);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("unknown_parameter.hmf:10: component 'O' (HydraulicLaminarOrifice): "
                               "no parameter 'Kq#Value'; ignored, as Hopsan does"),
              std::string::npos)
        << warnings[0];
    tlm::Simulation sim(*model.system, model.settings);
    sim.simulate();
}

TEST(ModelFile, MissingFileAndMissingReference) {
    EXPECT_NE(errorOf([] { hmf::loadModel(kData / "nope.hmf"); }).find("nope.hmf: no such file"), std::string::npos);
    const auto validation = hmf::readValidation(kData / "bad/missing_reference.hvc");
    EXPECT_NE(errorOf([&] { hmf::runValidation(validation); }).find("no_such_reference.hvd"), std::string::npos);
}

// Subsystems nest by recursion: an external model that contains itself, directly or through
// another, and nesting deeper than 64 levels are clear errors (not a stack overflow).
TEST(ModelFile, SubsystemCyclesAndDepthAreBounded) {
    const auto dir = std::filesystem::temp_directory_path() / "koppla_hmf_cycle_test";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    auto write = [&](const char* name, const std::string& objects) {
        std::ofstream(dir / name) << "<?xml version=\"1.0\"?>\n<hopsanmodelfile hmfversion=\"0.4\">\n"
                                     "<system typename=\"Subsystem\" name=\"S\"><objects>"
                                  << objects << "</objects></system></hopsanmodelfile>\n";
    };
    write("self.hmf", "<system typename=\"Subsystem\" name=\"Inner\" external_path=\"self.hmf\"/>");
    EXPECT_NE(errorOf([&] { hmf::loadModel(dir / "self.hmf"); }).find("contains itself"),
              std::string::npos);
    write("a.hmf", "<system typename=\"Subsystem\" name=\"B\" external_path=\"b.hmf\"/>");
    write("b.hmf", "<system typename=\"Subsystem\" name=\"A\" external_path=\"./a.hmf\"/>");
    const std::string cycle = errorOf([&] { hmf::loadModel(dir / "a.hmf"); });
    EXPECT_NE(cycle.find("b.hmf"), std::string::npos) << cycle;
    EXPECT_NE(cycle.find("contains itself"), std::string::npos) << cycle;
    std::string nested;
    for (int k = 0; k < 100; ++k) nested += "<system typename=\"Subsystem\" name=\"N" + std::to_string(k) + "\"><objects>";
    for (int k = 0; k < 100; ++k) nested += "</objects></system>";
    write("deep.hmf", nested);
    EXPECT_NE(errorOf([&] { hmf::loadModel(dir / "deep.hmf"); }).find("subsystems nested more than 64 deep"),
              std::string::npos);
    std::filesystem::remove_all(dir);
}
