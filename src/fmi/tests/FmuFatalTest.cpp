// After fmi2Fatal (FMI 2.0.5, fmi2Status) no function of the FMU may be called again, not even
// fmi2FreeInstance: the instances stay allocated. This test is alone in its file because
// tools/lsan.supp suppresses the leaks of this file, which the standard forces.
#include "fmi/Fmu.hpp"

#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace koppla::fmi {
namespace {

const std::filesystem::path kFmus = KOPPLA_TEST_FMU_DIR;

void start(FmuInstance& fmu, double t0) {
    fmu.setupExperiment(t0, std::nullopt);
    fmu.enterInitializationMode();
    fmu.exitInitializationMode();
}

TEST(FmuImport, AfterFmi2FatalNoFunctionOfTheFmuIsCalled) {
    Fmu fmu(kFmus / "BouncingBall.fmu");
    auto other = fmu.instantiate("other");
    auto ball = fmu.instantiate("ball");
    ball.setReal(6, 1.5); // e > 1: the test model answers fmi2Fatal
    start(ball, 0.0);
    start(other, 0.0);
    try {
        ball.doStep(0.0, 0.01);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("fmi2DoStep returned fmi2Fatal: [logStatusError] fmi2DoStep: e = 1.5 > 1 "
                         "would create energy"),
                  std::string::npos)
            << m;
    }
    EXPECT_EQ(ball.state(), InstanceState::Fatal);
    // The standard: after fmi2Fatal no further call to any instance of the FMU.
    EXPECT_THROW(other.doStep(0.0, 0.01), Error);
    EXPECT_THROW(other.getReal(1), Error);
    EXPECT_THROW(fmu.instantiate("third"), Error);
} // the destructors skip fmi2FreeInstance

} // namespace
} // namespace koppla::fmi
