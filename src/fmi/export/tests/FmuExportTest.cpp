#include "ExportTestSupport.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "fmi/ModelDescriptionRules.hpp"
#include "fmi/Zip.hpp"

#include <algorithm>

using namespace koppla;
using koppla::testing::kExamples;
using koppla::testing::kExportData;

namespace {
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}
} // namespace

// The example's variables with Hopsan's names (GeneratorTypes.cpp: component.port.variable, a
// top-level signal interface by its name), causalities, units and value references, written in
// the schema's order and passing every rule of the checker.
TEST(FmuExport, ModelDescriptionOfTheExample) {
    koppla::testing::SpacedTempDir dir("md");
    const auto fmu = dir.path() / "orifice volume.fmu";
    const auto result = fmi::exportFmu(kExamples / "orifice_volume.hmf", fmu);
    const auto& md = result.description;
    EXPECT_EQ(md.coSimulation->modelIdentifier, "orifice_volume"); // the file name, made a C name
    EXPECT_EQ(md.modelName, "OrificeVolume");
    EXPECT_TRUE(md.coSimulation->canHandleVariableCommunicationStepSize);
    EXPECT_FALSE(md.coSimulation->canGetAndSetFMUstate);
    EXPECT_EQ(*md.defaultExperiment->stepSize, 1e-5);

    struct Expected {
        const char* name;
        fmi::Causality causality;
        const char* unit;
    };
    const Expected expected[] = {
        {"timestep", fmi::Causality::Parameter, "s"},
        {"Pin.P1.q", fmi::Causality::Output, "m^3/s"},
        {"Pin.P1.p", fmi::Causality::Output, "Pa"},
        {"Pin.P1.T", fmi::Causality::Output, "K"}, // not modelled: Hopsan's FMIWrapperQ maps it
        {"Pin.P1.c", fmi::Causality::Input, "Pa"},
        {"Pin.P1.Zc", fmi::Causality::Input, "Pa s/m^3"},
        {"Pin.P1.Qdot", fmi::Causality::Output, "W"},
        {"p_volume", fmi::Causality::Output, ""},
        {"A_in", fmi::Causality::Parameter, "m^2"},
        {"A_out", fmi::Causality::Parameter, "m^2"},
        {"V_chamber", fmi::Causality::Parameter, "m^3"},
        {"p_tank", fmi::Causality::Parameter, "Pa"},
    };
    ASSERT_EQ(md.modelVariables.size(), std::size(expected));
    for (std::size_t i = 0; i < std::size(expected); ++i) {
        const auto& v = md.modelVariables[i];
        EXPECT_EQ(v.name, expected[i].name);
        EXPECT_EQ(v.valueReference, i);
        EXPECT_EQ(v.effectiveCausality(), expected[i].causality) << v.name;
        EXPECT_EQ(v.unit, expected[i].unit) << v.name;
    }
    EXPECT_EQ(*md.modelVariables[4].start, "100000"); // c starts at the node default 1e5 Pa
    EXPECT_EQ(*md.modelVariables[8].start, "1e-06");  // A_in as the model file has it
    // Every output has a start (initial="approx": fmi4c reads outputs before the first step),
    // Hopsan's node defaults here: q 0, p 1e5 Pa, T 293 K, Qdot 0, the signal 0.
    const std::pair<std::size_t, const char*> starts[] = {
        {1, "0"}, {2, "100000"}, {3, "293"}, {6, "0"}, {7, "0"}};
    for (const auto& [index, start] : starts) {
        const auto& v = md.modelVariables[index];
        EXPECT_EQ(v.effectiveInitial(), fmi::Initial::Approx) << v.name;
        ASSERT_TRUE(v.start.has_value()) << v.name;
        EXPECT_EQ(*v.start, start) << v.name;
    }

    // Outputs and InitialUnknowns: the five outputs, 1-based.
    std::vector<std::size_t> outputs, initial;
    for (const auto& u : md.modelStructure.outputs) {
        outputs.push_back(u.index);
        ASSERT_TRUE(u.dependencies.has_value());
        EXPECT_TRUE(u.dependencies->empty()); // no direct feedthrough across the TLM delay
    }
    for (const auto& u : md.modelStructure.initialUnknowns) initial.push_back(u.index);
    EXPECT_EQ(outputs, (std::vector<std::size_t>{2, 3, 4, 7, 8}));
    EXPECT_EQ(initial, outputs);

    // Units with their SI exponents: Pa = kg m^-1 s^-2.
    const auto pa = std::find_if(md.unitDefinitions.begin(), md.unitDefinitions.end(),
                                 [](const fmi::Unit& u) { return u.name == "Pa"; });
    ASSERT_NE(pa, md.unitDefinitions.end());
    EXPECT_EQ(pa->baseUnit->kg, 1);
    EXPECT_EQ(pa->baseUnit->m, -1);
    EXPECT_EQ(pa->baseUnit->s, -2);

    // The archive, and its model description as read back by the importer's reader.
    const auto unpacked = dir.path() / "unpacked";
    std::filesystem::create_directories(unpacked);
    auto entries = fmi::extractZip(fmu, unpacked);
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"binaries/linux64/orifice_volume.so",
                                                 "modelDescription.xml", "resources/model.hmf"}));
    const auto reread = fmi::readModelDescription(unpacked / "modelDescription.xml");
    EXPECT_EQ(fmi::errorCount(fmi::checkModelDescription(reread)), 0u);
    EXPECT_EQ(reread.guid, md.guid);
    EXPECT_EQ(reread.guid, fmi::modelGuid(readTextFile(kExamples / "orifice_volume.hmf")));
    EXPECT_EQ(reread.modelVariables.size(), md.modelVariables.size());
}

TEST(FmuExport, ExternalSubsystemFilesTravelInResources) {
    koppla::testing::SpacedTempDir dir("ext");
    std::filesystem::create_directories(dir.path() / "parts");
    writeTextFile(dir.path() / "parts/inner.hmf", readTextFile(kExportData / "laminar.hmf"));
    const std::string outer = R"(<?xml version="1.0" encoding="UTF-8"?>
<hopsanmodelfile hmfversion="0.4">
  <system typename="Subsystem" name="Outer">
    <simulationtime start="0" stop="1" timestep="1e-3"/>
    <objects><system typename="Subsystem" name="Inner" external_path="parts/inner.hmf"/></objects>
  </system>
</hopsanmodelfile>
)";
    writeTextFile(dir.path() / "outer.hmf", outer);
    const auto result = fmi::exportFmu(dir.path() / "outer.hmf", dir.path() / "outer.fmu");
    EXPECT_NE(std::find(result.entries.begin(), result.entries.end(), "resources/parts/inner.hmf"),
              result.entries.end());
    // Interface components inside a subsystem carry its name (Hopsan: hierarchy joined by '.').
    EXPECT_EQ(result.description.modelVariables[1].name, "Inner.Pin.P1.q");
    EXPECT_EQ(result.description.modelVariables[7].name, "Inner.u.out.y"); // after q p T c Zc Qdot
}

TEST(FmuExport, BadInputNamesTheProblem) {
    koppla::testing::SpacedTempDir dir("bad");
    EXPECT_NE(errorOf([&] {
                  fmi::exportFmu(kExportData / "no_interface.hmf", dir.path() / "x.fmu");
              }).find("no_interface.hmf: the model has no interface component"),
              std::string::npos);
    // A system parameter named like the FMU's time step parameter.
    auto text = readTextFile(kExportData / "laminar.hmf");
    for (const std::string from : {R"(name="gain")", R"(value="gain")"}) {
        const std::string to = from.substr(0, from.find('"')) + R"("timestep")";
        text.replace(text.find(from), from.size(), to);
    }
    writeTextFile(dir.path() / "clash.hmf", text);
    EXPECT_NE(errorOf([&] {
                  fmi::exportFmu(dir.path() / "clash.hmf", dir.path() / "x.fmu");
              }).find("system parameter 'timestep' clashes"),
              std::string::npos);
    fmi::FmuExportOptions noRuntime;
    noRuntime.runtimeLibrary = dir.path() / "missing.so";
    EXPECT_NE(errorOf([&] {
                  fmi::exportFmu(kExportData / "laminar.hmf", dir.path() / "x.fmu", noRuntime);
              }).find("missing.so' does not exist"),
              std::string::npos);
    EXPECT_EQ(fmi::cIdentifier("my model-2"), "my_model_2");
    EXPECT_EQ(fmi::cIdentifier("2x"), "_2x");
}
