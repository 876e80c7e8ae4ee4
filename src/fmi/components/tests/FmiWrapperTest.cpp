// FMIWrapper and FMIWrapperQ on the import side's C test FMUs (src/fmi/tests/fmus: Van der Pol,
// bouncing ball) against their closed forms, on an exported koppla FMU with inputs, and their
// errors for bad input.

#include "Tolerance.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "fmi/components/FmiComponents.hpp"
#include "fmi/export/FmuExport.hpp"
#include "hmf/ModelFile.hpp"
#include "tlm/Simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unistd.h>

using namespace koppla;

namespace {

const std::filesystem::path kFmus = KOPPLA_TEST_FMU_DIR;
const std::filesystem::path kExportData =
    std::filesystem::path(KOPPLA_SOURCE_DIR) / "src/fmi/export/tests/data";

struct Harness {
    tlm::System system;
    std::unique_ptr<tlm::Simulation> sim;
    Harness() { system.setName("test"); }
    tlm::Component& add(std::string_view type, std::string_view name) {
        return system.add(fmi::fmiRegistry().create(type, name));
    }
    void run(double stop, double dt) {
        tlm::SimulationSettings s;
        s.stopTime = stop;
        s.timestep = dt;
        s.numSamples = static_cast<std::size_t>(stop / dt + 1.5);
        sim = std::make_unique<tlm::Simulation>(system, s);
        sim->simulate();
    }
    std::vector<double> series(const std::string& name) const {
        const auto* v = sim->findVariable(name);
        EXPECT_NE(v, nullptr) << name;
        return v ? sim->series(*v) : std::vector<double>{};
    }
};

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

// The FMU's variables become ports and parameters under Hopsan's names ("der(x0)" -> "der_x0_").
TEST(FMIWrapper, DeclaresTheFmusVariablesWhenPathIsSet) {
    Harness h;
    auto& w = h.add("FMIWrapper", "VdP");
    EXPECT_EQ(w.spec().findPort("x0"), nullptr);
    w.setText("path", (kFmus / "VanDerPol.fmu").string());
    for (const char* port : {"x0", "x1", "der_x0_", "der_x1_"}) {
        ASSERT_NE(w.spec().findPort(port), nullptr) << port;
        EXPECT_EQ(w.spec().findPort(port)->role, tlm::PortRole::Output);
    }
    ASSERT_NE(w.spec().findParameter("mu"), nullptr);
    EXPECT_EQ(*w.numberValue("mu"), 1.0); // the FMU's start value
    // Another FMU replaces them.
    w.setText("path", (kFmus / "BouncingBall.fmu").string());
    EXPECT_EQ(w.spec().findPort("x0"), nullptr);
    EXPECT_NE(w.spec().findPort("h"), nullptr);
    EXPECT_EQ(*w.numberValue("g"), 9.81);
}

// mu = 0: the harmonic oscillator x'' + x = 0 from x = 2, x' = 0: x0 = 2 cos t, x1 = -2 sin t.
// RK4 with 1 ms steps has a global error of order 1e-13 over a period.
TEST(FMIWrapper, VanDerPolWithMuZeroIsTheHarmonicOscillator) {
    Harness h;
    auto& w = h.add("FMIWrapper", "VdP");
    w.setText("path", (kFmus / "VanDerPol.fmu").string());
    w.setValue("mu", 0.0);
    h.run(2.0 * std::numbers::pi, 1e-3);
    const auto& t = h.sim->logTime();
    const auto x0 = h.series("VdP#x0#Value"), x1 = h.series("VdP#x1#Value");
    ASSERT_EQ(x0.size(), t.size());
    EXPECT_EQ(x0.front(), 2.0);
    for (std::size_t i = 0; i < t.size(); i += 50) {
        EXPECT_NEAR(x0[i], 2.0 * std::cos(t[i]), 1e-9) << t[i];
        EXPECT_NEAR(x1[i], -2.0 * std::sin(t[i]), 1e-9) << t[i];
    }
}

// Dropped from 1 m: h = 1 - g t^2/2 until t1 = sqrt(2/g); then it rises at e sqrt(2 g):
// h = v1 (t - t1) - g (t - t1)^2 / 2, v1 = e sqrt(2g), until the second impact at t2 = t1 + 2 v1/g,
// then the same with v2 = e v1 from t2.
// The FMU integrates constant acceleration exactly, so only round-off separates the two.
TEST(FMIWrapper, BouncingBallFollowsFreeFall) {
    Harness h;
    auto& w = h.add("FMIWrapper", "Ball");
    w.setText("path", (kFmus / "BouncingBall.fmu").string());
    const double g = 9.81, e = 0.5;
    w.setValue("e", e);
    h.run(1.0, 1e-3);
    const double t1 = std::sqrt(2.0 / g), v1 = e * std::sqrt(2.0 * g), t2 = t1 + 2.0 * v1 / g,
                 v2 = e * v1;
    const auto& t = h.sim->logTime();
    const auto height = h.series("Ball#h#Value");
    for (std::size_t i = 0; i < t.size(); i += 10) {
        auto arc = [&](double v, double t0) {
            return v * (t[i] - t0) - 0.5 * g * (t[i] - t0) * (t[i] - t0);
        };
        const double exact = t[i] < t1   ? 1.0 - 0.5 * g * t[i] * t[i]
                             : t[i] < t2 ? arc(v1, t1)
                                         : arc(v2, t2);
        EXPECT_NEAR(height[i], exact, 1e-11) << t[i];
    }
}

// An exported koppla model with inputs: a ramp into u comes out of y times the FMU's `gain`
// parameter in the same step; the hydraulic inputs held at constants give the orifice's closed
// form q = -Kc (c - p_t)/(1 + Kc Zc) (laminar.hmf).
TEST(FMIWrapper, InputsOfAnExportedModel) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("koppla wrapper " + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto fmu = dir / "laminar.fmu";
    fmi::exportFmu(kExportData / "laminar.hmf", fmu);
    Harness h;
    auto& ramp = h.add("SignalRamp", "Ramp");
    ramp.setValue("t_start#Value", 0.0);
    ramp.setValue("t_end#Value", 1.0);
    auto& w = h.add("FMIWrapper", "F");
    w.setText("path", fmu.string());
    w.setValue("gain", 4.0);
    w.setValue("Pin_P1_c#Value", 30e5);
    w.setValue("Pin_P1_Zc#Value", 1e9);
    h.system.connect("Ramp", "out", "F", "u");
    h.run(0.5, 1e-3);
    const auto& t = h.sim->logTime();
    const auto y = h.series("F#y#Value"), q = h.series("F#Pin_P1_q#Value");
    for (std::size_t i = 1; i < t.size(); i += 25) {
        EXPECT_REL_NEAR(y[i], 4.0 * t[i], 1e-12) << t[i];
        EXPECT_REL_NEAR(q[i], -1e-10 * (30e5 - 2e5) / (1.0 + 1e-10 * 1e9), 1e-14);
    }
    std::filesystem::remove_all(dir);
}

TEST(FMIWrapper, BadInputNamesComponentAndFile) {
    Harness h;
    auto& w = h.add("FMIWrapper", "W");
    const std::string missing = errorOf([&] { w.setText("path", "/no/such.fmu"); });
    EXPECT_NE(missing.find("component 'W' (FMIWrapper): /no/such.fmu"), std::string::npos)
        << missing;
    // Without a path the simulation cannot start.
    Harness h2;
    h2.add("FMIWrapper", "W");
    EXPECT_NE(errorOf([&] { h2.run(0.01, 1e-3); }).find("parameter 'path' names no FMU"),
              std::string::npos);
}

// In a model file: the loader adds file:line; portspecs need one entry per node variable and
// only FMU inputs for c and Zc.
TEST(FMIWrapperQ, BadPortSpecsInAModelFile) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("koppla wrapperq " + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const auto fmu = dir / "laminar.fmu";
    fmi::exportFmu(kExportData / "laminar.hmf", fmu);
    std::vector<std::string> warnings;
    auto model = [&](const std::string& specs) {
        warnings.clear();
        const auto path = dir / "q.hmf";
        writeTextFile(path, R"(<?xml version="1.0"?>
<hopsanmodelfile>
  <system typename="Subsystem" name="M">
    <objects>
      <component typename="FMIWrapperQ" name="F">
        <parameters>
          <parameter name="path" value=")" +
                                fmu.string() + R"(" type="string"/>
          <parameter name="portspecs" value=")" +
                                specs + R"(" type="string"/>
        </parameters>
      </component>
    </objects>
  </system>
</hopsanmodelfile>
)");
        hmf::LoadOptions o;
        o.registry = &fmi::fmiRegistry();
        o.logger = Logger([&](LogLevel, std::string_view m) { warnings.emplace_back(m); });
        return errorOf([&] { hmf::loadModel(path, o); });
    };
    const std::string count = model("NodeHydraulic,Pin.P1.q,Pin.P1.p,Pin.P1.c,Pin.P1.Zc");
    EXPECT_NE(
        count.find("q.hmf:8: component 'F' (FMIWrapperQ): portspecs: port 'P1' (NodeHydraulic) "
                   "needs 6 variables"),
        std::string::npos)
        << count;
    EXPECT_NE(model("NodeHydraulic,Pin.P1.q,Pin.P1.p,,Pin.P1.q2,Pin.P1.Zc,")
                  .find("has no variable 'Pin.P1.q2'"),
              std::string::npos);
    EXPECT_NE(model("NodeHydraulic,Pin.P1.c,Pin.P1.p,,Pin.P1.q,Pin.P1.Zc,")
                  .find("q must be a Real FMU output ('Pin.P1.c' is a Real input)"),
              std::string::npos);
    EXPECT_NE(model("NodeElectric,a,b").find("unsupported node type 'NodeElectric'"),
              std::string::npos);
    // Every node variable mapped, as Hopsan's FMIWrapperQ needs (the export offers T and Qdot):
    // no warning.
    EXPECT_EQ(model("NodeHydraulic:Port,Pin.P1.q,Pin.P1.p,Pin.P1.T,Pin.P1.c,Pin.P1.Zc,Pin.P1.Qdot"),
              "(no error)");
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    // Empty entries: koppla runs it, but says that Hopsan would not, at the parameter's line.
    EXPECT_EQ(model("NodeHydraulic:Port,Pin.P1.q,Pin.P1.p,,Pin.P1.c,Pin.P1.Zc,"), "(no error)");
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("q.hmf:8: component 'F' (FMIWrapperQ): portspecs: port 'Port' "
                               "leaves T, Qdot unmapped; Hopsan's FMIWrapperQ refuses"),
              std::string::npos)
        << warnings[0];
    std::filesystem::remove_all(dir);
}

// Hopsan resolves a relative FMU path against the model file (a "filepath" parameter); so does
// the loader, whatever the working directory.
TEST(FMIWrapper, RelativePathIsRelativeToTheModelFile) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("koppla relative " + std::to_string(getpid())) / "models";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(kFmus / "VanDerPol.fmu", dir / "vdp model.fmu",
                               std::filesystem::copy_options::overwrite_existing);
    writeTextFile(dir / "m.hmf", R"(<?xml version="1.0"?>
<hopsanmodelfile>
  <system typename="Subsystem" name="M">
    <objects>
      <component typename="FMIWrapper" name="F">
        <parameters>
          <parameter name="path" value="vdp model.fmu" type="string"/>
          <parameter name="mu" value="0.5" type="double"/>
        </parameters>
      </component>
    </objects>
  </system>
</hopsanmodelfile>
)");
    hmf::LoadOptions o;
    o.registry = &fmi::fmiRegistry();
    const auto model = hmf::loadModel(dir / "m.hmf", o);
    const auto* f = model.system->find("F");
    EXPECT_EQ(*f->textValue("path"), (dir / "vdp model.fmu").string());
    EXPECT_EQ(*f->numberValue("mu"), 0.5);
    std::filesystem::remove_all(dir.parent_path());
}
