#include "fmi/Fmu.hpp"

#include "fmi/FileUri.hpp"
#include "fmi/detail/LoadedFmu.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <utility>

namespace koppla::fmi {

namespace {

std::string formatVarargs(const char* format, va_list args) {
    if (!format) return {};
    va_list copy;
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (n < 0) return format; // not a valid format: show it as it is
    std::string out(std::size_t(n) + 1, '\0');
    std::vsnprintf(out.data(), out.size(), format, args);
    out.resize(std::size_t(n));
    return out;
}

std::string_view statusName(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
    }
    return "an unknown status";
}

extern "C" {
// The fmi2CallbackLogger given to every instance. printf-style (FMI 2.0.5 2_1_common_api.adoc);
// it must not let an exception escape into the FMU's C code.
static void fmuLogger(fmi2ComponentEnvironment environment, fmi2String instanceName,
                      fmi2Status status, fmi2String category, fmi2String message, ...) {
    try {
        auto* env = static_cast<detail::InstanceEnvironment*>(environment);
        va_list args;
        va_start(args, message);
        const std::string text = formatVarargs(message, args);
        va_end(args);
        if (!env) return;
        const std::string who = instanceName && *instanceName ? instanceName : env->instanceName;
        const std::string line =
            category && *category ? fmt::format("[{}] {}", category, text) : text;
        if (status == fmi2Error || status == fmi2Fatal) {
            env->pendingErrors.push_back(line);
            return;
        }
        const LogLevel level =
            status == fmi2Warning || status == fmi2Discard ? LogLevel::Warning : LogLevel::Info;
        env->logger.log(level, fmt::format("{}: instance '{}': {}", env->fmuName, who, line));
    } catch (...) {
        // A log message is not worth a crash of the FMU.
    }
}

static void* fmuAllocate(size_t nobj, size_t size) { return std::calloc(nobj, size); }
static void fmuFree(void* obj) { std::free(obj); }
}
char* gCallRecord = nullptr;
std::size_t gCallRecordSize = 0;

} // namespace

void setCallRecord(char* buffer, std::size_t size) noexcept {
    gCallRecord = size > 0 ? buffer : nullptr;
    gCallRecordSize = size;
}

void detail::recordCall(const char* function) noexcept {
    if (!gCallRecord) return;
    std::strncpy(gCallRecord, function, gCallRecordSize - 1);
    gCallRecord[gCallRecordSize - 1] = '\0';
}

FmuInstance::FmuInstance(std::shared_ptr<detail::LoadedFmu> loaded, std::string name,
                         InstanceOptions options)
    : _loaded(std::move(loaded)), _env(std::make_unique<detail::InstanceEnvironment>()) {
    KOPPLA_CHECK(!name.empty(), "{}: an instance name must not be empty", _loaded->name);
    KOPPLA_CHECK(!_loaded->fatal, "{}: an instance returned fmi2Fatal; no new instances",
                 _loaded->name);
    KOPPLA_CHECK(!(_loaded->md.coSimulation->canBeInstantiatedOnlyOncePerProcess &&
                   _loaded->liveInstances > 0),
                 "{}: the FMU declares canBeInstantiatedOnlyOncePerProcess and instance '{}' "
                 "would be its second; load the FMU again (another copy of its library) instead",
                 _loaded->name, name);
    _env->logger = _loaded->logger;
    _env->fmuName = _loaded->name;
    _env->instanceName = std::move(name);
    // The FMU copies the struct (FMI 2.0.5: pointers passed to fmi2Instantiate are valid only
    // during the call); the callbacks themselves live as long as the program.
    const fmi2CallbackFunctions callbacks = {fmuLogger, fmuAllocate, fmuFree, nullptr, _env.get()};
    const std::string uri = fileUri(_loaded->folder.path() / "resources");
    detail::recordCall("fmi2Instantiate");
    _component = _loaded->functions.instantiate(
        _env->instanceName.c_str(), fmi2CoSimulation, _loaded->md.guid.c_str(), uri.c_str(),
        &callbacks, options.visible ? fmi2True : fmi2False,
        options.loggingOn ? fmi2True : fmi2False);
    if (!_component) {
        std::string why = _env->pendingErrors.empty()
                              ? std::string("the FMU logged no reason")
                              : fmt::format("{}", fmt::join(_env->pendingErrors, "; "));
        throw Error(fmt::format("{}: fmi2Instantiate of instance '{}' failed: {}", _loaded->name,
                                _env->instanceName, why));
    }
    ++_loaded->liveInstances;
    for (const auto& m : _env->pendingErrors)
        _env->logger.log(LogLevel::Error, fmt::format("{}: instance '{}': {}", _loaded->name,
                                                      _env->instanceName, m));
    _env->pendingErrors.clear();
}

FmuInstance::~FmuInstance() { release(); }

FmuInstance::FmuInstance(FmuInstance&& other) noexcept
    : _loaded(std::move(other._loaded)), _env(std::move(other._env)),
      _component(std::exchange(other._component, nullptr)), _state(other._state) {}

FmuInstance& FmuInstance::operator=(FmuInstance&& other) noexcept {
    if (this != &other) {
        release();
        _loaded = std::move(other._loaded);
        _env = std::move(other._env);
        _component = std::exchange(other._component, nullptr);
        _state = other._state;
    }
    return *this;
}

void FmuInstance::release() noexcept {
    if (_component && _loaded) {
        if (!_loaded->fatal) {
            detail::recordCall("fmi2FreeInstance");
            _loaded->functions.freeInstance(_component);
        }
        --_loaded->liveInstances;
    }
    _component = nullptr;
}

const std::string& FmuInstance::name() const { return _env->instanceName; }
const ModelDescription& FmuInstance::modelDescription() const { return _loaded->md; }
const Fmi2Functions& FmuInstance::functions() const { return _loaded->functions; }

void FmuInstance::require(bool allowed, const char* function) const {
    detail::recordCall(function);
    KOPPLA_CHECK(_component, "{}: instance was moved from or freed", _loaded ? _loaded->name : "FMU");
    KOPPLA_CHECK(!_loaded->fatal, "{}: instance '{}': {} after fmi2Fatal: no call is allowed",
                 _loaded->name, _env->instanceName, function);
    KOPPLA_CHECK(allowed,
                 "{}: instance '{}': {} is not allowed in this state of the FMI call sequence",
                 _loaded->name, _env->instanceName, function);
}

void FmuInstance::check(fmi2Status status, const char* function) {
    std::vector<std::string> errors;
    errors.swap(_env->pendingErrors);
    if (status == fmi2OK || status == fmi2Warning || status == fmi2Discard) {
        for (const auto& m : errors)
            _env->logger.log(LogLevel::Error, fmt::format("{}: instance '{}': {}", _loaded->name,
                                                          _env->instanceName, m));
        if (status == fmi2Warning)
            _env->logger.warning(fmt::format("{}: instance '{}': {} returned fmi2Warning",
                                             _loaded->name, _env->instanceName, function));
        return;
    }
    if (status == fmi2Fatal) {
        _state = InstanceState::Fatal;
        _loaded->fatal = true;
    } else {
        _state = InstanceState::Error;
    }
    throw Error(fmt::format("{}: instance '{}': {} returned {}{}", _loaded->name,
                            _env->instanceName, function, statusName(status),
                            errors.empty() ? std::string()
                                           : fmt::format(": {}", fmt::join(errors, "; "))));
}

void FmuInstance::setupExperiment(double startTime, std::optional<double> stopTime,
                                  std::optional<double> tolerance) {
    require(_state == InstanceState::Instantiated, "fmi2SetupExperiment");
    check(_loaded->functions.setupExperiment(_component, tolerance ? fmi2True : fmi2False,
                                             tolerance.value_or(0.0), startTime,
                                             stopTime ? fmi2True : fmi2False,
                                             stopTime.value_or(0.0)),
          "fmi2SetupExperiment");
}

void FmuInstance::enterInitializationMode() {
    require(_state == InstanceState::Instantiated, "fmi2EnterInitializationMode");
    check(_loaded->functions.enterInitializationMode(_component), "fmi2EnterInitializationMode");
    _state = InstanceState::InitializationMode;
}

void FmuInstance::exitInitializationMode() {
    require(_state == InstanceState::InitializationMode, "fmi2ExitInitializationMode");
    check(_loaded->functions.exitInitializationMode(_component), "fmi2ExitInitializationMode");
    _state = InstanceState::StepComplete;
}

bool FmuInstance::doStep(double currentCommunicationPoint, double communicationStepSize,
                         bool noSetFMUStatePriorToCurrentPoint) {
    require(_state == InstanceState::StepComplete, "fmi2DoStep");
    const fmi2Status s = _loaded->functions.doStep(
        _component, currentCommunicationPoint, communicationStepSize,
        noSetFMUStatePriorToCurrentPoint ? fmi2True : fmi2False);
    KOPPLA_CHECK(s != fmi2Pending,
                 "{}: instance '{}': fmi2DoStep returned fmi2Pending, but koppla runs steps "
                 "synchronously (canRunAsynchronuously is not supported)",
                 _loaded->name, _env->instanceName);
    check(s, "fmi2DoStep");
    if (s == fmi2Discard) {
        _state = InstanceState::StepFailed;
        return false;
    }
    return true;
}

void FmuInstance::terminate() {
    require(_state == InstanceState::StepComplete || _state == InstanceState::StepFailed,
            "fmi2Terminate");
    check(_loaded->functions.terminate(_component), "fmi2Terminate");
    _state = InstanceState::Terminated;
}

void FmuInstance::reset() {
    require(_state != InstanceState::Fatal, "fmi2Reset");
    check(_loaded->functions.reset(_component), "fmi2Reset");
    _state = InstanceState::Instantiated;
}

double FmuInstance::lastSuccessfulTime() {
    require(true, "fmi2GetRealStatus");
    fmi2Real t = 0.0;
    check(_loaded->functions.getRealStatus(_component, fmi2LastSuccessfulTime, &t),
          "fmi2GetRealStatus(fmi2LastSuccessfulTime)");
    return t;
}

bool FmuInstance::terminateRequested() {
    require(true, "fmi2GetBooleanStatus");
    fmi2Boolean value = fmi2False;
    const fmi2Status s =
        _loaded->functions.getBooleanStatus(_component, fmi2Terminated, &value);
    _env->pendingErrors.clear(); // "not available" is an answer here, not a failure
    return s == fmi2OK && value != fmi2False;
}

void FmuInstance::getReal(std::span<const fmi2ValueReference> vr, std::span<double> values) {
    KOPPLA_ASSERT(vr.size() == values.size());
    require(true, "fmi2GetReal");
    check(_loaded->functions.getReal(_component, vr.data(), vr.size(), values.data()),
          "fmi2GetReal");
}

void FmuInstance::setReal(std::span<const fmi2ValueReference> vr, std::span<const double> values) {
    KOPPLA_ASSERT(vr.size() == values.size());
    require(true, "fmi2SetReal");
    check(_loaded->functions.setReal(_component, vr.data(), vr.size(), values.data()),
          "fmi2SetReal");
}

void FmuInstance::getInteger(std::span<const fmi2ValueReference> vr, std::span<int> values) {
    KOPPLA_ASSERT(vr.size() == values.size());
    require(true, "fmi2GetInteger");
    check(_loaded->functions.getInteger(_component, vr.data(), vr.size(), values.data()),
          "fmi2GetInteger");
}

void FmuInstance::setInteger(std::span<const fmi2ValueReference> vr, std::span<const int> values) {
    KOPPLA_ASSERT(vr.size() == values.size());
    require(true, "fmi2SetInteger");
    check(_loaded->functions.setInteger(_component, vr.data(), vr.size(), values.data()),
          "fmi2SetInteger");
}

double FmuInstance::getReal(fmi2ValueReference vr) {
    double v = 0.0;
    getReal({&vr, 1}, {&v, 1});
    return v;
}

void FmuInstance::setReal(fmi2ValueReference vr, double value) { setReal({&vr, 1}, {&value, 1}); }

int FmuInstance::getInteger(fmi2ValueReference vr) {
    int v = 0;
    getInteger({&vr, 1}, {&v, 1});
    return v;
}

void FmuInstance::setInteger(fmi2ValueReference vr, int value) {
    setInteger({&vr, 1}, {&value, 1});
}

bool FmuInstance::getBoolean(fmi2ValueReference vr) {
    require(true, "fmi2GetBoolean");
    fmi2Boolean v = fmi2False;
    check(_loaded->functions.getBoolean(_component, &vr, 1, &v), "fmi2GetBoolean");
    return v != fmi2False;
}

void FmuInstance::setBoolean(fmi2ValueReference vr, bool value) {
    require(true, "fmi2SetBoolean");
    const fmi2Boolean v = value ? fmi2True : fmi2False;
    check(_loaded->functions.setBoolean(_component, &vr, 1, &v), "fmi2SetBoolean");
}

std::string FmuInstance::getString(fmi2ValueReference vr) {
    require(true, "fmi2GetString");
    fmi2String v = nullptr;
    check(_loaded->functions.getString(_component, &vr, 1, &v), "fmi2GetString");
    return v ? std::string(v) : std::string();
}

void FmuInstance::setString(fmi2ValueReference vr, const std::string& value) {
    require(true, "fmi2SetString");
    const fmi2String v = value.c_str();
    check(_loaded->functions.setString(_component, &vr, 1, &v), "fmi2SetString");
}

double FmuInstance::getNumber(const ScalarVariable& v) {
    switch (v.type) {
    case VariableType::Real: return getReal(v.valueReference);
    case VariableType::Integer:
    case VariableType::Enumeration: return getInteger(v.valueReference);
    case VariableType::Boolean: return getBoolean(v.valueReference) ? 1.0 : 0.0;
    case VariableType::String: break;
    }
    throw Error(fmt::format("{}: variable '{}' is a String, not a number", _loaded->name, v.name));
}

void FmuInstance::setFromText(const ScalarVariable& v, std::string_view text) {
    auto bad = [&](std::string_view expected) {
        return Error(fmt::format("{}: variable '{}' is a {}: '{}' is not {}", _loaded->name,
                                 v.name, toString(v.type), text, expected));
    };
    switch (v.type) {
    case VariableType::Real: {
        double x = 0.0;
        const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        if (ec != std::errc() || p != text.data() + text.size()) throw bad("a number");
        setReal(v.valueReference, x);
        return;
    }
    case VariableType::Integer:
    case VariableType::Enumeration: {
        int x = 0;
        const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
        if (ec != std::errc() || p != text.data() + text.size()) throw bad("an integer");
        setInteger(v.valueReference, x);
        return;
    }
    case VariableType::Boolean:
        if (text == "true" || text == "1") setBoolean(v.valueReference, true);
        else if (text == "false" || text == "0") setBoolean(v.valueReference, false);
        else throw bad("true, false, 1 or 0");
        return;
    case VariableType::String: setString(v.valueReference, std::string(text)); return;
    }
}

} // namespace koppla::fmi
