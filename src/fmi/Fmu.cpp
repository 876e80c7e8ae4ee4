#include "fmi/Fmu.hpp"

#include "fmi/FileUri.hpp"
#include "fmi/Zip.hpp"
#include "fmi/detail/LoadedFmu.hpp"

#include "core/Error.hpp"
#include "core/TextFile.hpp"

#include <fmt/format.h>

#include <cstring>
#include <set>

namespace koppla::fmi {

namespace {

std::filesystem::path checkedFile(const std::filesystem::path& fmuFile) {
    if (!std::filesystem::is_regular_file(fmuFile))
        throw Error(fmt::format("{}: no such file", fmuFile.string()));
    return fmuFile;
}

// The unzip folder of an FMU that exists (a prvalue: TemporaryDirectory does not move).
TemporaryDirectory folderFor(const std::filesystem::path& fmuFile,
                             const std::filesystem::path& root) {
    checkedFile(fmuFile);
    return TemporaryDirectory("koppla-fmu-", root);
}

// modelDescription.xml of an unzipped FMU; errors name the FMU and the archive entry.
ModelDescription readDescriptionIn(const std::filesystem::path& folder, const std::string& fmuName) {
    const auto path = folder / "modelDescription.xml";
    if (!std::filesystem::is_regular_file(path))
        throw Error(fmt::format(
            "{}: no modelDescription.xml at the top of the archive (every FMU has one)", fmuName));
    try {
        ModelDescription md = parseModelDescription(readTextFile(path), "modelDescription.xml");
        return md;
    } catch (const Error& e) {
        throw Error(fmt::format("{}: {}", fmuName, e.what()));
    }
}

} // namespace

ModelDescription readFmuModelDescription(const std::filesystem::path& fmu,
                                         const std::filesystem::path& temporaryRoot) {
    const TemporaryDirectory folder = folderFor(fmu, temporaryRoot);
    extractZip(fmu, folder.path());
    return readDescriptionIn(folder.path(), fmu.string());
}

detail::LoadedFmu::LoadedFmu(const std::filesystem::path& fmuFile, FmuOptions options)
    : file(fmuFile), name(fmuFile.string()), logger(std::move(options.logger)),
      folder(folderFor(fmuFile, options.temporaryRoot)) {
    extractZip(file, folder.path());
    readDescription();
    if (options.checkRules) {
        std::vector<const RuleViolation*> errors;
        for (const auto& v : violations)
            if (v.severity == Severity::Error) errors.push_back(&v);
        if (!errors.empty())
            fail(fmt::format("{}{}", errors.front()->describe("modelDescription.xml"),
                             errors.size() > 1
                                 ? fmt::format(" (and {} more; koppla fmu check lists them)",
                                               errors.size() - 1)
                                 : ""));
    }
    for (const auto& v : violations)
        if (v.severity == Severity::Warning)
            logger.warning(fmt::format("{}: {}", name, v.describe("modelDescription.xml")));
    if (!md.coSimulation)
        fail("the FMU does not implement co-simulation (modelDescription.xml has no "
             "<CoSimulation> element)");
    loadBinary();
}

void detail::LoadedFmu::readDescription() {
    md = readDescriptionIn(folder.path(), name);
    violations = checkModelDescription(md);
}

void detail::LoadedFmu::loadBinary() {
    if (!kPlatform) fail("importing FMU binaries is not supported on this platform");
    const std::string id = md.coSimulation->modelIdentifier;
    const std::string entry = fmt::format("binaries/{}/{}.so", kPlatform, id);
    const auto so = folder.path() / entry;
    if (!std::filesystem::is_regular_file(so)) {
        std::set<std::string> platforms;
        std::error_code ec;
        for (const auto& d : std::filesystem::directory_iterator(folder.path() / "binaries", ec))
            if (d.is_directory()) platforms.insert(d.path().filename().string());
        fail(fmt::format("no binary {} for modelIdentifier '{}' in the archive ({})", entry, id,
                         platforms.empty()
                             ? std::string("it has no binaries/ at all")
                             : fmt::format("binaries for: {}", fmt::join(platforms, ", "))));
    }
    try {
        detail::recordCall("dlopen (the library's initialisers)");
        library = std::make_unique<SharedLibrary>(so);
    } catch (const Error& e) {
        fail(fmt::format("{}: {}", entry, e.what()));
    }
    void** slots = reinterpret_cast<void**>(&functions);
    static_assert(sizeof(Fmi2Functions) == kCoSimulationFunctions.size() * sizeof(void*));
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < kCoSimulationFunctions.size(); ++i) {
        slots[i] = library->symbol(kCoSimulationFunctions[i]);
        if (!slots[i]) missing.push_back(kCoSimulationFunctions[i]);
    }
    if (!missing.empty())
        fail(fmt::format("{} does not export {} (a co-simulation FMU must export all 34 fmi2 "
                         "co-simulation functions)",
                         entry, fmt::join(missing, ", ")));
    detail::recordCall("fmi2GetVersion");
    const char* version = functions.getVersion();
    if (!version || std::strcmp(version, "2.0") != 0)
        fail(fmt::format("{}: fmi2GetVersion() returns \"{}\", expected \"2.0\"", entry,
                         version ? version : "(null)"));
    detail::recordCall("fmi2GetTypesPlatform");
    const char* platform = functions.getTypesPlatform();
    if (!platform || std::strcmp(platform, "default") != 0)
        fail(fmt::format("{}: fmi2GetTypesPlatform() returns \"{}\", expected \"default\"", entry,
                         platform ? platform : "(null)"));
}

// ---------------------------------------------------------------------------------------------

Fmu::Fmu(const std::filesystem::path& file, FmuOptions options)
    : _loaded(std::make_shared<detail::LoadedFmu>(file, std::move(options))) {}
Fmu::~Fmu() = default;
Fmu::Fmu(Fmu&&) noexcept = default;
Fmu& Fmu::operator=(Fmu&&) noexcept = default;

const std::filesystem::path& Fmu::file() const { return _loaded->file; }
const ModelDescription& Fmu::modelDescription() const { return _loaded->md; }
const CoSimulation& Fmu::coSimulation() const { return *_loaded->md.coSimulation; }
const std::vector<RuleViolation>& Fmu::ruleViolations() const { return _loaded->violations; }
const std::filesystem::path& Fmu::directory() const { return _loaded->folder.path(); }
std::string Fmu::resourceUri() const { return fileUri(_loaded->folder.path() / "resources"); }
const Fmi2Functions& Fmu::functions() const { return _loaded->functions; }

const ScalarVariable& Fmu::variable(std::string_view name) const {
    const auto* v = _loaded->md.find(name);
    if (!v) _loaded->fail(fmt::format("the FMU has no variable '{}'", name));
    return *v;
}

FmuInstance Fmu::instantiate(const std::string& instanceName, InstanceOptions options) const {
    return FmuInstance(_loaded, instanceName, options);
}
} // namespace koppla::fmi
