#include "fmi/export/FmuExport.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"
#include "fmi/ModelDescriptionRules.hpp"
#include "fmi/Zip.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <pugixml.hpp>

#include <chrono>
#include <cstdlib>
#include <map>
#include <set>

#ifndef KOPPLA_FMU_RUNTIME_BUILD_PATH
#define KOPPLA_FMU_RUNTIME_BUILD_PATH ""
#endif

namespace koppla::fmi {

namespace {

bool isUnit(std::string_view unit) {
    return !unit.empty() && unit != "-";
}

// The shortest text that reads back as the same double.
std::string numberText(double x) {
    return fmt::format("{}", x);
}

// Files the model needs besides itself: external subsystems (`external_path`, relative to the
// file that names them), recursively. Returned relative to the model's folder.
void collectExternalFiles(const std::filesystem::path& file, const std::filesystem::path& root,
                          std::set<std::filesystem::path>& out) {
    pugi::xml_document doc;
    const std::string text = readTextFile(file);
    if (!doc.load_buffer(text.data(), text.size())) return; // the loader has reported it already
    for (const auto& x : doc.select_nodes("//system[@external_path]")) {
        const auto path =
            (file.parent_path() / x.node().attribute("external_path").value()).lexically_normal();
        const auto rel = path.lexically_relative(root);
        KOPPLA_CHECK(!rel.empty() && *rel.begin() != "..",
                     "{}: external subsystem '{}' lies outside the model's folder; an FMU can "
                     "only carry files below it",
                     file.string(), x.node().attribute("external_path").value());
        if (out.insert(rel).second) collectExternalFiles(path, root, out);
    }
}

} // namespace

// SI base-unit exponents of the units koppla's nodes and components use (FMI 2.0.5
// 2_2_common_schema.adoc, BaseUnit). Units not listed are declared by name only.
std::optional<BaseUnit> baseUnitOf(std::string_view unit) {
    auto u = [](int kg, int m, int s, int K = 0) {
        BaseUnit b;
        b.kg = kg;
        b.m = m;
        b.s = s;
        b.K = K;
        return b;
    };
    static const std::map<std::string_view, BaseUnit> known = {
        {"s", u(0, 0, 1)},          {"m", u(0, 1, 0)},      {"kg", u(1, 0, 0)},
        {"K", u(0, 0, 0, 1)},       {"Pa", u(1, -1, -2)},   {"N", u(1, 1, -2)},
        {"W", u(1, 2, -3)},         {"m/s", u(0, 1, -1)},   {"m^2", u(0, 2, 0)},
        {"m^3", u(0, 3, 0)},        {"m^3/s", u(0, 3, -1)}, {"Pa s/m^3", u(1, -4, -1)},
        {"N s/m", u(1, 0, -1)},     {"N/m", u(1, 0, -2)},   {"kg/m^3", u(1, -3, 0)},
        {"m^5/(N s)", u(-1, 4, 1)},
    };
    const auto it = known.find(unit);
    if (it == known.end()) return std::nullopt;
    return it->second;
}

std::filesystem::path defaultRuntimeLibrary() {
    if (const char* env = std::getenv("KOPPLA_FMU_RUNTIME"); env && *env) return env;
    return KOPPLA_FMU_RUNTIME_BUILD_PATH;
}

std::string cIdentifier(std::string_view text) {
    std::string id;
    for (const char ch : text) {
        const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                        (ch >= '0' && ch <= '9') || ch == '_';
        id += ok ? ch : '_';
    }
    if (id.empty() || (id[0] >= '0' && id[0] <= '9')) id = "_" + id;
    return id;
}

ModelDescription kopplaModelDescription(std::string modelName, std::string guid,
                                        std::string description, std::string tool,
                                        const std::string& modelIdentifier, bool variableStep,
                                        const DefaultExperiment& experiment) {
    ModelDescription md;
    md.modelName = std::move(modelName);
    md.guid = std::move(guid);
    md.description = std::move(description);
    md.generationTool = std::move(tool);
    md.generationDateAndTime =
        fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(std::chrono::system_clock::now()));
    md.variableNamingConvention = "flat";
    CoSimulation cs;
    cs.modelIdentifier = modelIdentifier;
    cs.canHandleVariableCommunicationStepSize = variableStep;
    cs.canNotUseMemoryManagementFunctions = true;
    md.coSimulation = cs;
    md.logCategories = {{"logEvents", "Instantiation, connection and other events (with loggingOn)"},
                        {"logStatusWarning", "Warnings"},
                        {"logStatusError", "Errors: what went wrong and why"}};
    md.defaultExperiment = experiment;
    return md;
}

void finishModelDescription(ModelDescription& md) {
    std::set<std::string> units;
    for (const auto& v : md.modelVariables)
        if (!v.unit.empty()) units.insert(v.unit);
    for (const auto& name : units) {
        Unit u;
        u.name = name;
        u.baseUnit = baseUnitOf(name);
        md.unitDefinitions.push_back(std::move(u));
    }
    // Outputs after a step follow from the inputs set before it, never from the inputs of the same
    // instant (the TLM delay): no direct dependencies. Those computed at initialization depend on
    // everything known then (dependencies absent = all knowns).
    for (std::size_t i = 0; i < md.modelVariables.size(); ++i) {
        const ScalarVariable& v = md.modelVariables[i];
        if (v.effectiveCausality() != Causality::Output) continue;
        Unknown out;
        out.index = i + 1;
        out.dependencies = std::vector<std::size_t>{};
        md.modelStructure.outputs.push_back(out);
        if (v.effectiveInitial() == Initial::Exact) continue;
        Unknown init;
        init.index = i + 1;
        md.modelStructure.initialUnknowns.push_back(init);
    }
}

ModelDescription describeFmu(const hmf::ModelFile& model, const ModelInterface& interface,
                             std::string_view modelText, const std::string& modelIdentifier) {
    DefaultExperiment de;
    de.startTime = model.settings.startTime;
    de.stopTime = model.settings.stopTime;
    de.stepSize = model.settings.timestep;
    // Any whole multiple of the model's step is accepted at every step (RuntimeInstance::doStep).
    ModelDescription md = kopplaModelDescription(
        model.system->name(), modelGuid(modelText),
        fmt::format("koppla system model {} (TLM, fixed step {} s)", model.path.filename().string(),
                    model.settings.timestep),
        "koppla 0.1.0 (fmu export)", modelIdentifier, true, de);
    for (const auto& v : interface.variables) {
        ScalarVariable sv;
        sv.name = v.name;
        sv.valueReference = v.valueReference;
        sv.description = v.description;
        sv.type = v.type;
        if (v.type == VariableType::Real && isUnit(v.unit)) sv.unit = v.unit;
        switch (v.role) {
        case FmuVariableRole::Timestep:
        case FmuVariableRole::Parameter:
            sv.causality = Causality::Parameter;
            sv.variability = Variability::Fixed;
            sv.initial = Initial::Exact;
            switch (v.type) {
            case VariableType::String:
                sv.start = v.startText;
                break;
            case VariableType::Boolean:
                sv.start = v.start != 0.0 ? "true" : "false";
                break;
            case VariableType::Integer:
                sv.start = fmt::format("{}", static_cast<long long>(v.start));
                break;
            default:
                sv.start = numberText(v.start);
                break;
            }
            break;
        case FmuVariableRole::Input:
            sv.causality = Causality::Input;
            sv.variability = Variability::Continuous;
            sv.start = numberText(v.start);
            break;
        case FmuVariableRole::Output:
            sv.causality = Causality::Output;
            sv.variability = Variability::Continuous;
            // Computed in fmi2ExitInitializationMode; the start is the model's start value.
            sv.initial = Initial::Approx;
            sv.start = numberText(v.start);
            break;
        }
        md.modelVariables.push_back(std::move(sv));
    }
    finishModelDescription(md);
    return md;
}

FmuExportResult exportFmu(const std::filesystem::path& modelPath, const std::filesystem::path& fmu,
                          const FmuExportOptions& options) {
    const hmf::ModelFile model = hmf::loadModel(modelPath);
    const ModelInterface interface = describeModelInterface(model);
    const std::string text = readTextFile(modelPath);
    const std::string identifier = options.modelIdentifier.empty()
                                       ? cIdentifier(fmu.stem().string())
                                       : options.modelIdentifier;
    KOPPLA_CHECK(identifier == cIdentifier(identifier),
                 "--model-identifier '{}' is not a C identifier", identifier);

    FmuExportResult result;
    result.description = describeFmu(model, interface, text, identifier);
    const auto violations = checkModelDescription(result.description);
    for (const auto& v : violations)
        KOPPLA_CHECK(v.severity != Severity::Error,
                     "{}: the generated model description breaks "
                     "an FMI rule (a bug in koppla): {}",
                     modelPath.string(), v.describe("modelDescription.xml"));

    const std::filesystem::path runtime =
        options.runtimeLibrary.empty() ? defaultRuntimeLibrary() : options.runtimeLibrary;
    KOPPLA_CHECK(!runtime.empty() && std::filesystem::is_regular_file(runtime),
                 "the FMU runtime library '{}' does not exist (build the target "
                 "koppla_fmu_runtime, or point KOPPLA_FMU_RUNTIME at it)",
                 runtime.string());

    const std::filesystem::path root = modelPath.parent_path();
    std::set<std::filesystem::path> external;
    collectExternalFiles(modelPath, root.empty() ? "." : root, external);

    // The output's folder is created if missing (as koppla fe run -o does).
    if (!fmu.parent_path().empty()) {
        std::error_code ec;
        std::filesystem::create_directories(fmu.parent_path(), ec);
        KOPPLA_CHECK(!ec, "{}: cannot create the folder: {}", fmu.parent_path().string(), ec.message());
    }
    // The model description is written to a file next to the output and packed from there.
    const std::filesystem::path xml = fmu.string() + ".modelDescription.xml";
    writeTextFile(xml, writeModelDescription(result.description));
    std::vector<ZipEntry> entries = {
        {"modelDescription.xml", xml},
        {fmt::format("binaries/linux64/{}.so", identifier), runtime},
        {"resources/model.hmf", modelPath},
    };
    for (const auto& rel : external)
        entries.push_back({"resources/" + rel.generic_string(), (root / rel)});
    try {
        writeZip(fmu, entries);
    } catch (...) {
        std::filesystem::remove(xml);
        throw;
    }
    std::filesystem::remove(xml);
    for (const auto& e : entries) result.entries.push_back(e.name);
    return result;
}

} // namespace koppla::fmi
