// The FMI 2.0 co-simulation C API of koppla_fmu_runtime.so (docs/theory/fmi-export.md §3). A
// generic adapter in the manner of the Reference FMUs (src/fmi2Functions.c): every function
// checks the call sequence against a mask of allowed states, catches every exception, logs it
// through the importer's callback and returns fmi2Error; the model behind it is a RuntimeModel
// (RuntimeModel.hpp), which each FMU binary provides with createRuntimeModel.

#include "fmi/capi/fmi2Functions.h"

#include "core/Error.hpp"
#include "fmi/FileUri.hpp"
#include "fmi/export/runtime/RuntimeModel.hpp"

#include <fmt/format.h>

#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using koppla::fmi::RuntimeModel;

// The states of the co-simulation state machine (FMI 2.0.5 4_2_co-simulation_api.adoc).
enum State : unsigned {
    Instantiated = 1u << 0,
    InitializationMode = 1u << 1,
    StepComplete = 1u << 2,
    StepFailed = 1u << 3,
    Terminated = 1u << 4,
    Failed = 1u << 5, // after an fmi2Error: only get, reset and free remain
};

// Which states each function may be called in.
constexpr unsigned kAnyLive =
    Instantiated | InitializationMode | StepComplete | StepFailed | Terminated | Failed;
constexpr unsigned kMaskFreeInstance = kAnyLive;
constexpr unsigned kMaskSetDebugLogging = kAnyLive;
constexpr unsigned kMaskSetupExperiment = Instantiated;
constexpr unsigned kMaskEnterInitializationMode = Instantiated;
constexpr unsigned kMaskExitInitializationMode = InitializationMode;
constexpr unsigned kMaskTerminate = StepComplete | StepFailed;
constexpr unsigned kMaskReset = kAnyLive;
constexpr unsigned kMaskGet = InitializationMode | StepComplete | StepFailed | Terminated | Failed;
constexpr unsigned kMaskSet = Instantiated | InitializationMode | StepComplete;
constexpr unsigned kMaskFmuState = kAnyLive;
constexpr unsigned kMaskDirectionalDerivative =
    InitializationMode | StepComplete | StepFailed | Terminated | Failed;
constexpr unsigned kMaskSetRealInputDerivatives = Instantiated | InitializationMode | StepComplete;
constexpr unsigned kMaskGetRealOutputDerivatives = StepComplete | StepFailed | Terminated | Failed;
constexpr unsigned kMaskDoStep = StepComplete;
constexpr unsigned kMaskGetStatus = StepComplete | StepFailed | Terminated;

struct Instance {
    std::string name;
    fmi2CallbackFunctions callbacks{};
    bool loggingOn = false;
    unsigned state = Instantiated;
    std::unique_ptr<RuntimeModel> model;
    std::vector<std::string> strings; // what fmi2GetString hands out, valid until the next call

    void log(fmi2Status status, const char* category, const std::string& message) const {
        if (!callbacks.logger) return;
        if (status == fmi2OK && !loggingOn) return;
        callbacks.logger(callbacks.componentEnvironment, name.c_str(), status, category, "%s",
                         message.c_str());
    }
};

const char* categoryOf(fmi2Status status) {
    return status == fmi2Warning ? "logStatusWarning"
           : status == fmi2OK    ? "logEvents"
                                 : "logStatusError";
}

// Runs `body` for the instance `c` if `function` is allowed in its state; every exception
// becomes fmi2Error with its message logged, and the instance goes to the Failed state.
template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, unsigned mask, Body&& body) {
    if (!c) return fmi2Error;
    auto* inst = static_cast<Instance*>(c);
    if (!(inst->state & mask)) {
        inst->log(fmi2Error, "logStatusError",
                  fmt::format("{}: not allowed in the instance's current state", function));
        return fmi2Error;
    }
    try {
        return body(*inst);
    } catch (const std::exception& e) {
        inst->log(fmi2Error, "logStatusError", fmt::format("{}: {}", function, e.what()));
    } catch (...) {
        inst->log(fmi2Error, "logStatusError", fmt::format("{}: unknown error", function));
    }
    inst->state = Failed;
    return fmi2Error;
}

fmi2Status notSupported(fmi2Component c, const char* function, unsigned mask, const char* why) {
    return guarded(c, function, mask, [&](Instance& inst) {
        inst.log(fmi2Error, "logStatusError", fmt::format("{}: {}", function, why));
        return fmi2Error;
    });
}

constexpr const char* kNoFmuState =
    "not supported (canGetAndSetFMUstate=\"false\" in modelDescription.xml)";

template <class T, class Get>
fmi2Status getValues(fmi2Component c, const char* function, const fmi2ValueReference vr[],
                     size_t nvr, T value[], Get&& get) {
    return guarded(c, function, kMaskGet, [&](Instance& inst) {
        KOPPLA_CHECK(nvr == 0 || (vr && value), "null value reference or value array");
        for (size_t i = 0; i < nvr; ++i) value[i] = get(inst, vr[i]);
        return fmi2OK;
    });
}

template <class T, class Set>
fmi2Status setValues(fmi2Component c, const char* function, const fmi2ValueReference vr[],
                     size_t nvr, const T value[], Set&& set) {
    return guarded(c, function, kMaskSet, [&](Instance& inst) {
        KOPPLA_CHECK(nvr == 0 || (vr && value), "null value reference or value array");
        for (size_t i = 0; i < nvr; ++i) set(inst, vr[i], value[i]);
        return fmi2OK;
    });
}

} // namespace

extern "C" {

FMI2_Export const char* fmi2GetTypesPlatform(void) {
    return fmi2TypesPlatform;
}
FMI2_Export const char* fmi2GetVersion(void) {
    return fmi2Version;
}

FMI2_Export fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t,
                                           const fmi2String[]) {
    return guarded(c, "fmi2SetDebugLogging", kMaskSetDebugLogging, [&](Instance& inst) {
        inst.loggingOn = loggingOn != fmi2False;
        return fmi2OK;
    });
}

FMI2_Export fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions* functions, fmi2Boolean,
                                          fmi2Boolean loggingOn) {
    // Copy the callbacks: the struct itself is only valid during this call (FMI 2.0.5).
    std::unique_ptr<Instance> inst;
    try {
        inst = std::make_unique<Instance>();
        if (functions) inst->callbacks = *functions;
        inst->name = instanceName ? instanceName : "";
        inst->loggingOn = loggingOn != fmi2False;
        KOPPLA_CHECK(instanceName && *instanceName, "instanceName must not be empty");
        KOPPLA_CHECK(fmuType == fmi2CoSimulation,
                     "this FMU supports co-simulation only (fmuType fmi2CoSimulation)");
        KOPPLA_CHECK(fmuResourceLocation && *fmuResourceLocation,
                     "fmuResourceLocation is empty; the model is in the FMU's resources folder");
        const auto resources = koppla::fmi::pathFromFileUri(fmuResourceLocation);
        Instance* raw = inst.get();
        koppla::Logger logger([raw](koppla::LogLevel level, std::string_view message) {
            const fmi2Status s = level == koppla::LogLevel::Warning ? fmi2Warning
                                 : level == koppla::LogLevel::Error ? fmi2Error
                                                                    : fmi2OK;
            raw->log(s, categoryOf(s), std::string(message));
        });
        inst->model = koppla::fmi::createRuntimeModel(resources, fmuGUID ? fmuGUID : "", logger);
        inst->log(fmi2OK, "logEvents",
                  fmt::format("fmi2Instantiate: resources {}", resources.string()));
        return inst.release();
    } catch (const std::exception& e) {
        if (inst)
            inst->log(fmi2Error, "logStatusError", fmt::format("fmi2Instantiate: {}", e.what()));
    } catch (...) {
        if (inst) inst->log(fmi2Error, "logStatusError", "fmi2Instantiate: unknown error");
    }
    return nullptr;
}

FMI2_Export void fmi2FreeInstance(fmi2Component c) {
    if (!c) return;
    auto* inst = static_cast<Instance*>(c);
    if (!(inst->state & kMaskFreeInstance)) return;
    try {
        delete inst;
    } catch (...) {
    }
}

FMI2_Export fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real,
                                           fmi2Real startTime, fmi2Boolean stopTimeDefined,
                                           fmi2Real stopTime) {
    return guarded(c, "fmi2SetupExperiment", kMaskSetupExperiment, [&](Instance& inst) {
        inst.model->setupExperiment(startTime, stopTimeDefined ? std::optional<double>(stopTime)
                                                               : std::nullopt);
        return fmi2OK;
    });
}

FMI2_Export fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2EnterInitializationMode", kMaskEnterInitializationMode,
                   [&](Instance& inst) {
                       inst.model->enterInitialization();
                       inst.state = InitializationMode;
                       return fmi2OK;
                   });
}

FMI2_Export fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    return guarded(c, "fmi2ExitInitializationMode", kMaskExitInitializationMode,
                   [&](Instance& inst) {
                       inst.model->exitInitialization();
                       inst.state = StepComplete;
                       return fmi2OK;
                   });
}

FMI2_Export fmi2Status fmi2Terminate(fmi2Component c) {
    return guarded(c, "fmi2Terminate", kMaskTerminate, [&](Instance& inst) {
        inst.model->terminate();
        inst.state = Terminated;
        return fmi2OK;
    });
}

FMI2_Export fmi2Status fmi2Reset(fmi2Component c) {
    return guarded(c, "fmi2Reset", kMaskReset, [&](Instance& inst) {
        inst.model->reset();
        inst.state = Instantiated;
        return fmi2OK;
    });
}

FMI2_Export fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]) {
    return getValues(c, "fmi2GetReal", vr, nvr, value,
                     [](Instance& i, fmi2ValueReference r) { return i.model->getReal(r); });
}
FMI2_Export fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]) {
    return getValues(c, "fmi2GetInteger", vr, nvr, value,
                     [](Instance& i, fmi2ValueReference r) { return i.model->getInteger(r); });
}
FMI2_Export fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[]) {
    return getValues(c, "fmi2GetBoolean", vr, nvr, value, [](Instance& i, fmi2ValueReference r) {
        return i.model->getBoolean(r) ? fmi2True : fmi2False;
    });
}
FMI2_Export fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[]) {
    return guarded(c, "fmi2GetString", kMaskGet, [&](Instance& inst) {
        KOPPLA_CHECK(nvr == 0 || (vr && value), "null value reference or value array");
        inst.strings.assign(nvr, {});
        for (size_t i = 0; i < nvr; ++i) inst.strings[i] = inst.model->getString(vr[i]);
        for (size_t i = 0; i < nvr; ++i) value[i] = inst.strings[i].c_str();
        return fmi2OK;
    });
}

FMI2_Export fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]) {
    return setValues(c, "fmi2SetReal", vr, nvr, value,
                     [](Instance& i, fmi2ValueReference r, fmi2Real v) { i.model->setReal(r, v); });
}
FMI2_Export fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]) {
    return setValues(
        c, "fmi2SetInteger", vr, nvr, value,
        [](Instance& i, fmi2ValueReference r, fmi2Integer v) { i.model->setInteger(r, v); });
}
FMI2_Export fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[]) {
    return setValues(c, "fmi2SetBoolean", vr, nvr, value,
                     [](Instance& i, fmi2ValueReference r, fmi2Boolean v) {
                         i.model->setBoolean(r, v != fmi2False);
                     });
}
FMI2_Export fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[]) {
    return setValues(c, "fmi2SetString", vr, nvr, value,
                     [](Instance& i, fmi2ValueReference r, fmi2String v) {
                         KOPPLA_CHECK(v, "null string for value reference {}", r);
                         i.model->setString(r, v);
                     });
}

FMI2_Export fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate*) {
    return notSupported(c, "fmi2GetFMUstate", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate) {
    return notSupported(c, "fmi2SetFMUstate", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate*) {
    return notSupported(c, "fmi2FreeFMUstate", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
    return notSupported(c, "fmi2SerializedFMUstateSize", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
    return notSupported(c, "fmi2SerializeFMUstate", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t,
                                               fmi2FMUstate*) {
    return notSupported(c, "fmi2DeSerializeFMUstate", kMaskFmuState, kNoFmuState);
}
FMI2_Export fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[],
                                                    size_t, const fmi2ValueReference[], size_t,
                                                    const fmi2Real[], fmi2Real[]) {
    return notSupported(c, "fmi2GetDirectionalDerivative", kMaskDirectionalDerivative,
                        "not supported (providesDirectionalDerivative=\"false\")");
}

FMI2_Export fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[],
                                                   size_t, const fmi2Integer[], const fmi2Real[]) {
    return notSupported(c, "fmi2SetRealInputDerivatives", kMaskSetRealInputDerivatives,
                        "not supported (canInterpolateInputs=\"false\": inputs are held over a "
                        "communication step)");
}
FMI2_Export fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[],
                                                    size_t, const fmi2Integer[], fmi2Real[]) {
    return notSupported(c, "fmi2GetRealOutputDerivatives", kMaskGetRealOutputDerivatives,
                        "not supported (maxOutputDerivativeOrder=\"0\")");
}

FMI2_Export fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize, fmi2Boolean) {
    return guarded(c, "fmi2DoStep", kMaskDoStep, [&](Instance& inst) {
        inst.model->doStep(currentCommunicationPoint, communicationStepSize);
        return fmi2OK;
    });
}

FMI2_Export fmi2Status fmi2CancelStep(fmi2Component c) {
    return notSupported(
        c, "fmi2CancelStep", kAnyLive,
        "no step is pending (steps are synchronous; canRunAsynchronuously=\"false\")");
}

FMI2_Export fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
    return notSupported(c, "fmi2GetStatus", kMaskGetStatus,
                        "no asynchronous step is pending (fmi2DoStep never returns fmi2Pending)");
}
FMI2_Export fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    return guarded(c, "fmi2GetRealStatus", kMaskGetStatus, [&](Instance& inst) {
        KOPPLA_CHECK(s == fmi2LastSuccessfulTime && value,
                     "only fmi2LastSuccessfulTime is available");
        *value = inst.model->time();
        return fmi2OK;
    });
}
FMI2_Export fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
    return notSupported(c, "fmi2GetIntegerStatus", kMaskGetStatus, "no integer status is defined");
}
FMI2_Export fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s,
                                            fmi2Boolean* value) {
    return guarded(c, "fmi2GetBooleanStatus", kMaskGetStatus, [&](Instance& inst) {
        KOPPLA_CHECK(s == fmi2Terminated && value, "only fmi2Terminated is available");
        *value = inst.state == Terminated ? fmi2True : fmi2False;
        return fmi2OK;
    });
}
FMI2_Export fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
    return notSupported(c, "fmi2GetStringStatus", kMaskGetStatus, "no string status is defined");
}

} // extern "C"
