/* A C peer of the ArmController FMU for bench/peer_fmu/cycles.c: the same controller sample
 * (controller_math.h: the law of eq. 16 and one forward-Euler ESO step, the core's bits) behind a
 * plain FMI 2.0 co-simulation layer in the manner of modelica/Reference-FMUs: one instance struct,
 * a state mask checked by every call, a switch over the value references in get and set, outputs
 * computed on the first read after an input changed, and a fixed-step doStep. Written for this
 * bench (no code of Reference-FMUs in it); not a shipped FMU: it has no modelDescription.xml and
 * only the functions the bench calls.
 *
 *   gcc -O2 -shared -fPIC -o peer_controller.so bench/peer_fmu/peer.c -lm */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "controller_math.h"
#include "fmi2_abi.h"

#define EXPORT __attribute__((visibility("default")))

#define PEER_GUID "{ftc-bench-peer-controller-1}"

/* Value references. */
enum { VR_Q1 = 1, VR_Q2, VR_TAU1, VR_TAU2, VR_KP, VR_KV, VR_EPSILON, VR_SAMPLE_PERIOD };

/* The FMI 2.0 co-simulation states, one bit each, so that a call checks its allowed set with one mask. */
typedef enum {
    INSTANTIATED = 1 << 0,
    INITIALIZATION_MODE = 1 << 1,
    STEP_COMPLETE = 1 << 2,
    STEP_FAILED = 1 << 3,
    TERMINATED = 1 << 4,
    ERROR = 1 << 5,
    FATAL = 1 << 6,
} State;

#define MASK_SET_INPUT (INSTANTIATED | INITIALIZATION_MODE | STEP_COMPLETE)
#define MASK_SET_PARAMETER (INSTANTIATED | INITIALIZATION_MODE)
#define MASK_GET (INITIALIZATION_MODE | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR)
#define MASK_DO_STEP STEP_COMPLETE

typedef struct {
    char *name;
    fmi2CallbackLogger logger;
    fmi2CallbackFreeMemory free_memory;
    fmi2ComponentEnvironment environment;
    int logging_on;
    State state;
    /* Variables. */
    double q[2], tau[2], kp, kv, epsilon, sample_period;
    /* What the variables make: the law's parameters, set on leaving initialization mode. */
    Params params;
    /* The dynamic state: the clock, the observer, and the command behind tau. */
    double start_time, time;
    unsigned long samples;
    Observer eso;
    Command command;
    int outputs_stale;
} Instance;

static void log_error(Instance *s, const char *format, ...) {
    char message[512];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    if (s->logger) s->logger(s->environment, s->name, fmi2Error, "logStatusError", "%s", message);
}

/* The call is allowed in the instance's state; otherwise it logs why and the instance goes to ERROR. */
static int allowed(Instance *s, const char *function, int mask) {
    if (s->state & mask) return 1;
    log_error(s, "%s must not be called in the current state", function);
    s->state = ERROR;
    return 0;
}

static int nvr_arguments_ok(Instance *s, const char *function, const fmi2ValueReference vr[], size_t nvr, const void *value) {
    if (nvr > 0 && (vr == NULL || value == NULL)) {
        log_error(s, "%s: vr or value is NULL with nvr = %zu", function, nvr);
        s->state = ERROR;
        return 0;
    }
    return 1;
}

/* The law on the q set last, at the instance's time; before the first sample, x̂1 follows q. */
static fmi2Status compute_outputs(Instance *s) {
    if (s->samples == 0) {
        s->eso.position[0] = s->q[0];
        s->eso.position[1] = s->q[1];
    }
    if (!controller_law(&s->params, &s->eso, s->q, s->time, &s->command)) {
        log_error(s, "M(q) is not positive definite at q = (%g, %g)", s->q[0], s->q[1]);
        s->state = ERROR;
        return fmi2Error;
    }
    s->tau[0] = s->command.tau[0];
    s->tau[1] = s->command.tau[1];
    s->outputs_stale = 0;
    return fmi2OK;
}

EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                                     fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                                     fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->logger == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL)
        return NULL;
    Instance tmp = {.name = (char *)"?", .logger = functions->logger, .environment = functions->componentEnvironment};
    if (instanceName == NULL || instanceName[0] == '\0') {
        log_error(&tmp, "fmi2Instantiate: instanceName is empty");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        log_error(&tmp, "fmi2Instantiate: this FMU supports co-simulation only");
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, PEER_GUID) != 0) {
        log_error(&tmp, "fmi2Instantiate: GUID %s is not %s", fmuGUID ? fmuGUID : "(NULL)", PEER_GUID);
        return NULL;
    }
    Instance *s = functions->allocateMemory(1, sizeof(Instance));
    if (s == NULL) return NULL;
    size_t length = strlen(instanceName) + 1;
    s->name = functions->allocateMemory(length, 1);
    if (s->name == NULL) {
        functions->freeMemory(s);
        return NULL;
    }
    memcpy(s->name, instanceName, length);
    s->logger = functions->logger;
    s->free_memory = functions->freeMemory;
    s->environment = functions->componentEnvironment;
    s->logging_on = loggingOn;
    s->state = INSTANTIATED;
    s->kp = 500.0;
    s->kv = 200.0;
    s->epsilon = 0.01;
    s->sample_period = 1e-3;
    return s;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *s = c;
    if (s == NULL) return;
    fmi2CallbackFreeMemory free_memory = s->free_memory;
    free_memory(s->name);
    free_memory(s);
}

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
    (void)nCategories;
    (void)categories;
    Instance *s = c;
    if (s == NULL) return fmi2Error;
    s->logging_on = loggingOn;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                                      fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2SetupExperiment", INSTANTIATED)) return fmi2Error;
    s->start_time = startTime;
    s->time = startTime;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2EnterInitializationMode", INSTANTIATED)) return fmi2Error;
    s->state = INITIALIZATION_MODE;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2ExitInitializationMode", INITIALIZATION_MODE)) return fmi2Error;
    if (!(s->epsilon > 0.0) || !(s->sample_period > 0.0) || !(s->kp > 0.0) || !(s->kv > 0.0)) {
        log_error(s, "epsilon, sample_period, kp and kv must be positive");
        s->state = ERROR;
        return fmi2Error;
    }
    s->params = paper_params(s->epsilon);
    s->params.kp = s->kp;
    s->params.kv = s->kv;
    memset(&s->eso, 0, sizeof s->eso);
    s->samples = 0;
    s->outputs_stale = 1;
    s->state = STEP_COMPLETE;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2Terminate", STEP_COMPLETE | STEP_FAILED)) return fmi2Error;
    s->state = TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2Reset", ~FATAL)) return fmi2Error;
    s->state = INSTANTIATED;
    s->kp = 500.0;
    s->kv = 200.0;
    s->epsilon = 0.01;
    s->sample_period = 1e-3;
    s->q[0] = s->q[1] = s->tau[0] = s->tau[1] = 0.0;
    s->start_time = s->time = 0.0;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2GetReal", MASK_GET) || !nvr_arguments_ok(s, "fmi2GetReal", vr, nvr, value))
        return fmi2Error;
    if (s->outputs_stale && s->state == STEP_COMPLETE && compute_outputs(s) != fmi2OK) return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
        case VR_Q1: value[i] = s->q[0]; break;
        case VR_Q2: value[i] = s->q[1]; break;
        case VR_TAU1: value[i] = s->tau[0]; break;
        case VR_TAU2: value[i] = s->tau[1]; break;
        case VR_KP: value[i] = s->kp; break;
        case VR_KV: value[i] = s->kv; break;
        case VR_EPSILON: value[i] = s->epsilon; break;
        case VR_SAMPLE_PERIOD: value[i] = s->sample_period; break;
        default:
            log_error(s, "fmi2GetReal: unknown value reference %u", vr[i]);
            s->state = ERROR;
            return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2SetReal", MASK_SET_INPUT) || !nvr_arguments_ok(s, "fmi2SetReal", vr, nvr, value))
        return fmi2Error;
    for (size_t i = 0; i < nvr; i++) {
        int parameter = 0;
        switch (vr[i]) {
        case VR_Q1: s->q[0] = value[i]; break;
        case VR_Q2: s->q[1] = value[i]; break;
        case VR_KP: parameter = 1; s->kp = value[i]; break;
        case VR_KV: parameter = 1; s->kv = value[i]; break;
        case VR_EPSILON: parameter = 1; s->epsilon = value[i]; break;
        case VR_SAMPLE_PERIOD: parameter = 1; s->sample_period = value[i]; break;
        case VR_TAU1:
        case VR_TAU2:
            log_error(s, "fmi2SetReal: value reference %u is an output", vr[i]);
            s->state = ERROR;
            return fmi2Error;
        default:
            log_error(s, "fmi2SetReal: unknown value reference %u", vr[i]);
            s->state = ERROR;
            return fmi2Error;
        }
        if (parameter && !(s->state & MASK_SET_PARAMETER)) {
            log_error(s, "fmi2SetReal: value reference %u is a fixed parameter", vr[i]);
            s->state = ERROR;
            return fmi2Error;
        }
    }
    s->outputs_stale = 1;
    return fmi2OK;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                             fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    (void)noSetFMUStatePriorToCurrentPoint;
    Instance *s = c;
    if (s == NULL || !allowed(s, "fmi2DoStep", MASK_DO_STEP)) return fmi2Error;
    const double period = s->sample_period, tolerance = 1e-9 * period;
    if (!(communicationStepSize > 0.0)) {
        log_error(s, "fmi2DoStep: communicationStepSize = %g must be positive", communicationStepSize);
        s->state = ERROR;
        return fmi2Error;
    }
    if (fabs(currentCommunicationPoint - s->time) > tolerance) {
        log_error(s, "fmi2DoStep: currentCommunicationPoint = %.17g is not the FMU's time %.17g", currentCommunicationPoint, s->time);
        s->state = ERROR;
        return fmi2Error;
    }
    double ticks = round(communicationStepSize / period);
    if (ticks < 1.0 || fabs(ticks * period - communicationStepSize) > tolerance) {
        log_error(s, "fmi2DoStep: communicationStepSize = %g is not a multiple of sample_period = %g", communicationStepSize, period);
        s->state = ERROR;
        return fmi2Error;
    }
    for (unsigned long k = 0; k < (unsigned long)ticks; k++) {
        if (s->outputs_stale && compute_outputs(s) != fmi2OK) return fmi2Error;
        observer_step(&s->params, &s->eso, &s->command, period);
        s->samples++;
        s->time = s->start_time + (double)s->samples * period;
        s->outputs_stale = 1;
    }
    /* The next communication point is the host's: its sum of steps, rounding and all. */
    s->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}
