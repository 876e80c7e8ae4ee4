#pragma once
// Importing an FMI 2.0 co-simulation FMU: the archive unzipped into a private temporary folder,
// modelDescription.xml read and checked, binaries/linux64/<modelIdentifier>.so loaded with all 34
// co-simulation functions, and instances with typed get/set by value reference and doStep.
//
// An Fmu and its instances share the loaded library and the unzipped folder: both stay until the
// Fmu and the last of its instances are gone, and then the folder is removed (also when loading
// fails half-way). Several Fmu objects of the same file load separate copies of the library.

#include "fmi/ModelDescription.hpp"
#include "fmi/ModelDescriptionRules.hpp"
#include "fmi/capi/fmi2FunctionTypes.h"

#include "core/Log.hpp"

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace koppla::fmi {

// The 34 functions a co-simulation FMU must export (FMI 2.0.5 2_3_fmu_distribution.adoc: all
// functions of the interface type, also those of capabilities it does not claim).
inline constexpr std::array<const char*, 34> kCoSimulationFunctions = {
    "fmi2GetTypesPlatform",        "fmi2GetVersion",
    "fmi2SetDebugLogging",         "fmi2Instantiate",
    "fmi2FreeInstance",            "fmi2SetupExperiment",
    "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
    "fmi2Terminate",               "fmi2Reset",
    "fmi2GetReal",                 "fmi2GetInteger",
    "fmi2GetBoolean",              "fmi2GetString",
    "fmi2SetReal",                 "fmi2SetInteger",
    "fmi2SetBoolean",              "fmi2SetString",
    "fmi2GetFMUstate",             "fmi2SetFMUstate",
    "fmi2FreeFMUstate",            "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",       "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep",
    "fmi2CancelStep",              "fmi2GetStatus",
    "fmi2GetRealStatus",           "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",        "fmi2GetStringStatus"};

// The loaded functions, in the order of kCoSimulationFunctions.
struct Fmi2Functions {
    fmi2GetTypesPlatformTYPE* getTypesPlatform = nullptr;
    fmi2GetVersionTYPE* getVersion = nullptr;
    fmi2SetDebugLoggingTYPE* setDebugLogging = nullptr;
    fmi2InstantiateTYPE* instantiate = nullptr;
    fmi2FreeInstanceTYPE* freeInstance = nullptr;
    fmi2SetupExperimentTYPE* setupExperiment = nullptr;
    fmi2EnterInitializationModeTYPE* enterInitializationMode = nullptr;
    fmi2ExitInitializationModeTYPE* exitInitializationMode = nullptr;
    fmi2TerminateTYPE* terminate = nullptr;
    fmi2ResetTYPE* reset = nullptr;
    fmi2GetRealTYPE* getReal = nullptr;
    fmi2GetIntegerTYPE* getInteger = nullptr;
    fmi2GetBooleanTYPE* getBoolean = nullptr;
    fmi2GetStringTYPE* getString = nullptr;
    fmi2SetRealTYPE* setReal = nullptr;
    fmi2SetIntegerTYPE* setInteger = nullptr;
    fmi2SetBooleanTYPE* setBoolean = nullptr;
    fmi2SetStringTYPE* setString = nullptr;
    fmi2GetFMUstateTYPE* getFMUstate = nullptr;
    fmi2SetFMUstateTYPE* setFMUstate = nullptr;
    fmi2FreeFMUstateTYPE* freeFMUstate = nullptr;
    fmi2SerializedFMUstateSizeTYPE* serializedFMUstateSize = nullptr;
    fmi2SerializeFMUstateTYPE* serializeFMUstate = nullptr;
    fmi2DeSerializeFMUstateTYPE* deSerializeFMUstate = nullptr;
    fmi2GetDirectionalDerivativeTYPE* getDirectionalDerivative = nullptr;
    fmi2SetRealInputDerivativesTYPE* setRealInputDerivatives = nullptr;
    fmi2GetRealOutputDerivativesTYPE* getRealOutputDerivatives = nullptr;
    fmi2DoStepTYPE* doStep = nullptr;
    fmi2CancelStepTYPE* cancelStep = nullptr;
    fmi2GetStatusTYPE* getStatus = nullptr;
    fmi2GetRealStatusTYPE* getRealStatus = nullptr;
    fmi2GetIntegerStatusTYPE* getIntegerStatus = nullptr;
    fmi2GetBooleanStatusTYPE* getBooleanStatus = nullptr;
    fmi2GetStringStatusTYPE* getStringStatus = nullptr;
};

struct FmuOptions {
    Logger logger;                        // the FMUs' log messages and the importer's warnings
    std::filesystem::path temporaryRoot;  // where the archive is unzipped; empty: TMPDIR
    bool checkRules = true; // refuse an FMU whose modelDescription.xml breaks a rule
};

// The model description of an FMU without loading its binary (koppla fmu info, the static part of
// koppla fmu check): unzipped into a temporary folder that is gone when this returns. Errors as
// for Fmu (no such file, not a ZIP archive, no modelDescription.xml, malformed XML), naming the
// FMU; the rules are not checked (checkModelDescription does that).
ModelDescription readFmuModelDescription(const std::filesystem::path& fmu,
                                         const std::filesystem::path& temporaryRoot = {});

struct InstanceOptions {
    bool loggingOn = false; // fmi2Instantiate's loggingOn: the FMU's debug messages
    bool visible = false;
};

// What the importer knows of an instance's place in the FMI 2.0 co-simulation state machine
// (4_2_co-simulation_api.adoc, the state table).
enum class InstanceState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed, // a step returned fmi2Discard
    Terminated,
    Error,      // a call returned fmi2Error: only reset or free remain
    Fatal       // fmi2Fatal: no further call to any instance
};

namespace detail {
struct LoadedFmu;
struct InstanceEnvironment;
// Names the call into an FMU's code about to be made (see setCallRecord).
void recordCall(const char* function) noexcept;
} // namespace detail

// Where each call into an FMU's code made through this library names itself just before it is
// made ("fmi2DoStep", "dlopen", ...), as a NUL-terminated string cut to `size`; nullptr (the
// default) records nothing. `koppla fmu check` points it at memory shared with its parent process,
// which reads it when the FMU's code kills the child.
void setCallRecord(char* buffer, std::size_t size) noexcept;

class FmuInstance;

class Fmu {
public:
    // Loads the FMU. Every failure is a koppla::Error whose message starts with the FMU's path:
    // not a ZIP archive, no modelDescription.xml, malformed XML, a rule violation (with its rule
    // and variable), no <CoSimulation>, no binary for this platform, a library that does not
    // load, a missing function (named), a wrong fmi2GetVersion/fmi2GetTypesPlatform.
    explicit Fmu(const std::filesystem::path& file, FmuOptions options = {});
    ~Fmu();
    Fmu(Fmu&&) noexcept;
    Fmu& operator=(Fmu&&) noexcept;

    const std::filesystem::path& file() const;
    const ModelDescription& modelDescription() const;
    const CoSimulation& coSimulation() const;
    // Warnings, and the errors too when FmuOptions::checkRules was off.
    const std::vector<RuleViolation>& ruleViolations() const;
    const std::filesystem::path& directory() const; // the unzipped archive
    std::string resourceUri() const;                // file:// URI of directory()/resources
    const Fmi2Functions& functions() const;

    // The variable named `name`; a koppla::Error naming the FMU if there is none.
    const ScalarVariable& variable(std::string_view name) const;

    // fmi2Instantiate(fmi2CoSimulation) with the XML's guid and the resource URI. A NULL result is
    // a koppla::Error with the FMU's own log messages (e.g. a wrong GUID).
    FmuInstance instantiate(const std::string& instanceName, InstanceOptions options = {}) const;

private:
    std::shared_ptr<detail::LoadedFmu> _loaded;
};

class FmuInstance {
public:
    ~FmuInstance(); // fmi2FreeInstance (unless fmi2Fatal)
    FmuInstance(FmuInstance&&) noexcept;
    FmuInstance& operator=(FmuInstance&&) noexcept;

    const std::string& name() const;
    const ModelDescription& modelDescription() const;
    InstanceState state() const { return _state; }
    fmi2Component component() const { return _component; }
    const Fmi2Functions& functions() const;

    // Each call maps the status: fmi2OK quietly, fmi2Warning to a logged warning, fmi2Error and
    // fmi2Fatal to a koppla::Error naming the FMU, the instance, the function and the FMU's log
    // messages. A call in a state where the standard forbids it is a koppla::Error too.
    void setupExperiment(double startTime, std::optional<double> stopTime = std::nullopt,
                         std::optional<double> tolerance = std::nullopt);
    void enterInitializationMode();
    void exitInitializationMode();
    // true when the step completed; false on fmi2Discard (see lastSuccessfulTime()).
    bool doStep(double currentCommunicationPoint, double communicationStepSize,
                bool noSetFMUStatePriorToCurrentPoint = true);
    void terminate();
    void reset();
    double lastSuccessfulTime();
    // fmi2GetBooleanStatus(fmi2Terminated): after an fmi2Discard, whether the FMU asks to end the
    // simulation (4_2_co-simulation_api.adoc); false when the FMU cannot say.
    bool terminateRequested();

    void getReal(std::span<const fmi2ValueReference> vr, std::span<double> values);
    void setReal(std::span<const fmi2ValueReference> vr, std::span<const double> values);
    void getInteger(std::span<const fmi2ValueReference> vr, std::span<int> values);
    void setInteger(std::span<const fmi2ValueReference> vr, std::span<const int> values);
    double getReal(fmi2ValueReference vr);
    void setReal(fmi2ValueReference vr, double value);
    int getInteger(fmi2ValueReference vr);
    void setInteger(fmi2ValueReference vr, int value);
    bool getBoolean(fmi2ValueReference vr);
    void setBoolean(fmi2ValueReference vr, bool value);
    std::string getString(fmi2ValueReference vr);
    void setString(fmi2ValueReference vr, const std::string& value);

    // By variable, whatever its type: numbers for Real/Integer/Enumeration/Boolean (0 or 1).
    double getNumber(const ScalarVariable& v);
    // Sets a variable from text ("1.5", "3", "true"), parsed for its type; a value that does not
    // parse is a koppla::Error naming the variable.
    void setFromText(const ScalarVariable& v, std::string_view text);

private:
    friend class Fmu;
    FmuInstance(std::shared_ptr<detail::LoadedFmu> loaded, std::string name,
                InstanceOptions options);
    void check(fmi2Status status, const char* function);
    void require(bool allowed, const char* function) const;
    void release() noexcept;

    std::shared_ptr<detail::LoadedFmu> _loaded;
    std::unique_ptr<detail::InstanceEnvironment> _env; // stable address for the logger callback
    fmi2Component _component = nullptr;
    InstanceState _state = InstanceState::Instantiated;
};

} // namespace koppla::fmi
