/* A generic FMI 2.0 co-simulation adapter for the test models of model.h, written for koppla's
   importer tests. It exports exactly the 34 co-simulation functions (built with
   -fvisibility=hidden; FMI2_Export makes these visible), keeps all state in the instance, and
   checks the call sequence with one mask of allowed states per function, as the standard's state
   table does (FMI 2.0.5 4_2_co-simulation_api.adoc). Define OMIT_fmi2GetStringStatus to build the
   broken variant that lacks one function, CRASH_IN_DO_STEP for one whose fmi2DoStep writes
   through a null pointer (a crashing FMU: SIGSEGV), HANG_IN_DO_STEP for one whose fmi2DoStep
   never returns. */

#include "fmi/capi/fmi2Functions.h"
#include "model.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#if defined(HANG_IN_DO_STEP)
#include <unistd.h>
#endif

typedef enum {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    ErrorState = 1 << 5,
    FatalState = 1 << 6
} State;

#define ANY_BUT_FATAL (Instantiated | InitializationMode | StepComplete | StepFailed | Terminated | ErrorState)
#define AFTER_INIT (InitializationMode | StepComplete | StepFailed | Terminated | ErrorState)

typedef struct {
    char* name;
    fmi2CallbackFunctions cb; /* a copy: the importer's struct is valid only during the call */
    int loggingOn;
    State state;
    double time;
    double startTime;
    int stopTimeDefined;
    double stopTime;
    double terminateAt; /* > 0: the FMU ends the simulation there (resources/solver.txt) */
    int terminated;     /* it has: fmi2Discard, and fmi2Terminated reads true */
    ModelData data;
} Instance;

static void logError(Instance* inst, const char* format, const char* detail) {
    inst->cb.logger(inst->cb.componentEnvironment, inst->name, fmi2Error, "logStatusError",
                    format, detail);
}

/* The state check of every function: an error (logged) when `function` is not allowed now. */
static int notAllowed(fmi2Component c, const char* function, int mask) {
    Instance* inst = (Instance*)c;
    if (!inst) return 1;
    if (inst->state & mask) return 0;
    logError(inst, "%s is not allowed in the current state", function);
    inst->state = ErrorState;
    return 1;
}

/* file:///a/b%20c or file:/a/b -> /a/b c (RFC 3986 percent-decoding). NULL if not a file URI. */
static char* pathFromUri(const char* uri) {
    const char* p;
    char* out;
    size_t n = 0;
    if (!uri || strncmp(uri, "file:", 5) != 0) return NULL;
    p = uri + 5;
    if (strncmp(p, "//", 2) == 0) {
        p += 2;
        if (strncmp(p, "localhost", 9) == 0) p += 9;
        if (*p != '/') return NULL; /* a remote host */
    }
    out = (char*)malloc(strlen(p) + 1);
    if (!out) return NULL;
    while (*p) {
        if (p[0] == '%' && p[1] && p[2]) {
            char hex[3] = {p[1], p[2], 0};
            char* end;
            long v = strtol(hex, &end, 16);
            if (*end != 0) {
                free(out);
                return NULL;
            }
            out[n++] = (char)v;
            p += 3;
        } else {
            out[n++] = *p++;
        }
    }
    out[n] = 0;
    return out;
}

/* The internal fixed step lives in resources/solver.txt, so that every test run proves the
   resource URI reached the FMU intact (spaces included). */
static int readSolverSettings(Instance* inst, const char* resourceUri) {
    char* dir = pathFromUri(resourceUri);
    char* file;
    FILE* f;
    int ok;
    if (!dir) {
        logError(inst, "fmuResourceLocation '%s' is not a file URI", resourceUri ? resourceUri : "(null)");
        return 0;
    }
    file = (char*)malloc(strlen(dir) + 32);
    if (!file) {
        free(dir);
        return 0;
    }
    sprintf(file, "%s/solver.txt", dir);
    free(dir);
    f = fopen(file, "r");
    if (!f) {
        logError(inst, "cannot open %s", file);
        free(file);
        return 0;
    }
    ok = fscanf(f, " internalStep %lf", &inst->data.internalStep) == 1 && inst->data.internalStep > 0;
    if (ok && fscanf(f, " terminateAt %lf", &inst->terminateAt) != 1) inst->terminateAt = 0.0;
    fclose(f);
    if (!ok) logError(inst, "%s: expected 'internalStep <seconds>'", file);
    free(file);
    return ok;
}

/* ---- Common functions ---- */

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    (void)nCategories;
    (void)categories;
    if (notAllowed(c, "fmi2SetDebugLogging", ANY_BUT_FATAL)) return fmi2Error;
    ((Instance*)c)->loggingOn = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                              fmi2Boolean loggingOn) {
    Instance* inst;
    (void)visible;
    if (!functions || !functions->logger) return NULL;
    if (!instanceName || !*instanceName) {
        functions->logger(functions->componentEnvironment, "?", fmi2Error, "logStatusError",
                          "fmi2Instantiate: the instance name is empty");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                          "logStatusError", "fmi2Instantiate: this FMU supports co-simulation only");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, modelInfo.guid) != 0) {
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error,
                          "logStatusError",
                          "fmi2Instantiate: wrong GUID %s; this binary's GUID is %s",
                          fmuGUID ? fmuGUID : "(null)", modelInfo.guid);
        return NULL;
    }
    inst = (Instance*)calloc(1, sizeof(Instance));
    if (!inst) return NULL;
    inst->name = (char*)malloc(strlen(instanceName) + 1);
    if (!inst->name) {
        free(inst);
        return NULL;
    }
    strcpy(inst->name, instanceName);
    inst->cb = *functions;
    inst->loggingOn = loggingOn;
    inst->state = Instantiated;
    modelInfo.setStartValues(&inst->data);
    if (!readSolverSettings(inst, fmuResourceLocation)) {
        free(inst->name);
        free(inst);
        return NULL;
    }
    if (inst->loggingOn)
        inst->cb.logger(inst->cb.componentEnvironment, inst->name, fmi2OK, "logEvents",
                        "instantiated with internal step %g s", inst->data.internalStep);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance* inst = (Instance*)c;
    if (!inst) return;
    free(inst->name);
    free(inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined,
                               fmi2Real stopTime) {
    Instance* inst = (Instance*)c;
    (void)toleranceDefined;
    (void)tolerance;
    if (notAllowed(c, "fmi2SetupExperiment", Instantiated)) return fmi2Error;
    inst->startTime = startTime;
    inst->stopTimeDefined = stopTimeDefined;
    inst->stopTime = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance* inst = (Instance*)c;
    if (notAllowed(c, "fmi2EnterInitializationMode", Instantiated)) return fmi2Error;
    inst->time = inst->startTime;
    inst->data.r[0] = inst->time;
    inst->state = InitializationMode;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance* inst = (Instance*)c;
    if (notAllowed(c, "fmi2ExitInitializationMode", InitializationMode)) return fmi2Error;
    modelInfo.calculate(&inst->data);
    inst->state = StepComplete;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    if (notAllowed(c, "fmi2Terminate", StepComplete | StepFailed)) return fmi2Error;
    ((Instance*)c)->state = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    Instance* inst = (Instance*)c;
    double internalStep;
    if (notAllowed(c, "fmi2Reset", ANY_BUT_FATAL)) return fmi2Error;
    internalStep = inst->data.internalStep;
    memset(&inst->data, 0, sizeof inst->data);
    inst->data.internalStep = internalStep;
    modelInfo.setStartValues(&inst->data);
    inst->time = 0.0;
    inst->terminated = 0;
    inst->state = Instantiated;
    return fmi2OK;
}

static int badReference(Instance* inst, const char* function, fmi2ValueReference vr) {
    char text[64];
    if ((int)vr < modelInfo.nReals) return 0;
    sprintf(text, "%u", vr);
    logError(inst, function, text);
    return 1;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
    Instance* inst = (Instance*)c;
    size_t i;
    if (notAllowed(c, "fmi2GetReal", AFTER_INIT)) return fmi2Error;
    if (inst->state == InitializationMode) modelInfo.calculate(&inst->data);
    for (i = 0; i < nvr; ++i) {
        if (badReference(inst, "fmi2GetReal: no Real variable has value reference %s", vr[i]))
            return fmi2Error;
        value[i] = inst->data.r[vr[i]];
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
    Instance* inst = (Instance*)c;
    size_t i;
    if (notAllowed(c, "fmi2SetReal", Instantiated | InitializationMode | StepComplete))
        return fmi2Error;
    for (i = 0; i < nvr; ++i) {
        SetRule rule;
        int ok;
        if (badReference(inst, "fmi2SetReal: no Real variable has value reference %s", vr[i]))
            return fmi2Error;
        rule = modelInfo.setRules[vr[i]];
        ok = (rule == SET_BEFORE_INIT && (inst->state & (Instantiated | InitializationMode))) ||
             (rule == SET_TUNABLE) ||
             (rule == SET_INPUT && (inst->state & (InitializationMode | StepComplete)));
        if (!ok) {
            char text[64];
            sprintf(text, "%u", vr[i]);
            logError(inst, "fmi2SetReal: the variable with value reference %s cannot be set now",
                     text);
            return fmi2Error;
        }
        inst->data.r[vr[i]] = value[i];
    }
    return fmi2OK;
}

/* The test models have Real variables only: any other value reference is an error. */
#define NO_VARIABLES_OF_TYPE(function, mask)                                                   \
    if (notAllowed(c, #function, mask)) return fmi2Error;                                      \
    (void)vr;                                                                                  \
    (void)value;                                                                               \
    if (nvr > 0) {                                                                             \
        logError((Instance*)c, "%s: this FMU has no variables of that type", #function);        \
        return fmi2Error;                                                                      \
    }                                                                                          \
    return fmi2OK;

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
    NO_VARIABLES_OF_TYPE(fmi2GetInteger, AFTER_INIT)
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
    NO_VARIABLES_OF_TYPE(fmi2GetBoolean, AFTER_INIT)
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
    NO_VARIABLES_OF_TYPE(fmi2GetString, AFTER_INIT)
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    NO_VARIABLES_OF_TYPE(fmi2SetInteger, Instantiated | InitializationMode | StepComplete)
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    NO_VARIABLES_OF_TYPE(fmi2SetBoolean, Instantiated | InitializationMode | StepComplete)
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
    NO_VARIABLES_OF_TYPE(fmi2SetString, Instantiated | InitializationMode | StepComplete)
}

/* Capabilities the model description does not claim: present (the standard requires all 34),
   and an error when called. */
static fmi2Status unsupported(fmi2Component c, const char* function) {
    if (notAllowed(c, function, ANY_BUT_FATAL)) return fmi2Error;
    logError((Instance*)c, "%s is not supported by this FMU", function);
    return fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2GetFMUstate");
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2SetFMUstate");
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2FreeFMUstate");
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t* size) {
    (void)FMUstate;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate,
                                 fmi2Byte serializedState[], size_t size) {
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[],
                                   size_t size, fmi2FMUstate* FMUstate) {
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return unsupported(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

/* ---- Co-simulation functions ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                       size_t nvr, const fmi2Integer order[],
                                       const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[],
                                        size_t nvr, const fmi2Integer order[],
                                        fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance* inst = (Instance*)c;
    char message[256];
    char text[128];
    int rc;
    (void)noSetFMUStatePriorToCurrentPoint;
#if defined(CRASH_IN_DO_STEP)
    {
        int* volatile nowhere = NULL;
        *nowhere = 1;
    }
#elif defined(HANG_IN_DO_STEP)
    for (;;) pause();
#endif
    if (notAllowed(c, "fmi2DoStep", StepComplete)) return fmi2Error;
    if (!(communicationStepSize > 0.0)) {
        sprintf(text, "%g", communicationStepSize);
        logError(inst, "fmi2DoStep: communicationStepSize %s is not positive", text);
        inst->state = ErrorState;
        return fmi2Error;
    }
    /* The master must continue where the last step ended (4_2_co-simulation_api.adoc);
       compared with a tolerance, as accumulated sums of steps drift. */
    if (fabs(currentCommunicationPoint - inst->time) > 1e-9 * (1.0 + fabs(inst->time))) {
        sprintf(text, "%.17g (expected %.17g)", currentCommunicationPoint, inst->time);
        logError(inst, "fmi2DoStep: currentCommunicationPoint %s", text);
        inst->state = ErrorState;
        return fmi2Error;
    }
    if (inst->stopTimeDefined &&
        currentCommunicationPoint + communicationStepSize >
            inst->stopTime + 1e-9 * (1.0 + fabs(inst->stopTime))) {
        sprintf(text, "%.17g", inst->stopTime);
        logError(inst, "fmi2DoStep: the step ends after the stop time %s", text);
        inst->state = ErrorState;
        return fmi2Error;
    }
    message[0] = 0;
    rc = modelInfo.doStep(&inst->data, currentCommunicationPoint, communicationStepSize, message,
                          sizeof message);
    if (rc != 0) {
        inst->cb.logger(inst->cb.componentEnvironment, inst->name, rc == 2 ? fmi2Fatal : fmi2Error,
                        "logStatusError", "fmi2DoStep: %s", message);
        inst->state = rc == 2 ? FatalState : ErrorState;
        return rc == 2 ? fmi2Fatal : fmi2Error;
    }
    inst->time = currentCommunicationPoint + communicationStepSize;
    inst->data.r[0] = inst->time;
    modelInfo.calculate(&inst->data);
    /* An FMU that ends the simulation itself: the step is done, but the master must stop
       (fmi2Discard, then fmi2GetBooleanStatus(fmi2Terminated) is true; 4_2_co-simulation_api). */
    if (inst->terminateAt > 0.0 && inst->time >= inst->terminateAt - 1e-12) {
        inst->terminated = 1;
        inst->state = StepFailed;
        return fmi2Discard;
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    return unsupported(c, "fmi2CancelStep"); /* steps are never asynchronous */
}

/* Status queries: only what a synchronous FMU can answer; the rest is fmi2Discard ("not
   available"). */
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
    (void)s;
    (void)value;
    if (notAllowed(c, "fmi2GetStatus", AFTER_INIT)) return fmi2Error;
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    if (notAllowed(c, "fmi2GetRealStatus", AFTER_INIT)) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = ((Instance*)c)->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
    (void)s;
    (void)value;
    if (notAllowed(c, "fmi2GetIntegerStatus", AFTER_INIT)) return fmi2Error;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    if (notAllowed(c, "fmi2GetBooleanStatus", AFTER_INIT)) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = ((Instance*)c)->terminated ? fmi2True : fmi2False;
    return fmi2OK;
}

#ifndef OMIT_fmi2GetStringStatus
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
    (void)s;
    (void)value;
    if (notAllowed(c, "fmi2GetStringStatus", AFTER_INIT)) return fmi2Error;
    return fmi2Discard;
}
#endif

/* ---- Model Exchange functions: declared by fmi2Functions.h but not part of a CS-only FMU;
   not defined, so that the library exports exactly the 34 co-simulation functions. ---- */
