/* Loading the library, instances, the logger, bringing an instance into a state. */
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "h3.h"

Fmi3 G;
char TOKEN[64];
char RESOURCES[4200];
long g_failures;

const char *const STATE_NAMES[N_STATES] = {"Instantiated", "Initialization Mode", "Step Mode",
                                           "Event Mode", "Continuous-Time Mode", "Terminated"};

const char *const FUNCTION_NAMES[N_FUNCTIONS] = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode",
    "fmi3Terminate", "fmi3Reset", "fmi3GetFloat32", "fmi3GetFloat64", "fmi3GetInt8",
    "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16", "fmi3GetInt32", "fmi3GetUInt32",
    "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString", "fmi3GetBinary",
    "fmi3GetClock", "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8",
    "fmi3SetInt16", "fmi3SetUInt16", "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64",
    "fmi3SetUInt64", "fmi3SetBoolean", "fmi3SetString", "fmi3SetBinary", "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies", "fmi3GetFMUState",
    "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal", "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep",
    "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators", "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates", "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition"};

void failf(const char *file, int line, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    if (g_failures < 30) {
        fprintf(stderr, "FAIL %s:%d: ", file, line);
        vfprintf(stderr, fmt, ap);
        fputc('\n', stderr);
    }
    va_end(ap);
    g_failures++;
}

void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                 fmi3String message) {
    Env *e = env;
    (void)category;
    if (!e) return;
    e->count++;
    if (status >= fmi3Error) e->errors++;
    snprintf(e->last, sizeof e->last, "%s", message ? message : "(null)");
}

int refused_by_state(const Env *env) { return strstr(env->last, "not allowed in state") != NULL; }

#define RESOLVE(field, name)                                                                       \
    do {                                                                                           \
        void *p_ = lib_symbol(name);                                                               \
        memcpy(&G.field, &p_, sizeof p_);                                                          \
    } while (0)

int load_fmu(const char *dir) {
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, LIB_SUBPATH);
    if (!lib_open(path)) return -1;
    for (int i = 0; i < N_FUNCTIONS; i++) {
        if (!lib_symbol(FUNCTION_NAMES[i])) {
            fprintf(stderr, "symbol %s missing\n", FUNCTION_NAMES[i]);
            return -1;
        }
    }
    RESOLVE(GetVersion, "fmi3GetVersion");
    RESOLVE(SetDebugLogging, "fmi3SetDebugLogging");
    RESOLVE(InstantiateModelExchange, "fmi3InstantiateModelExchange");
    RESOLVE(InstantiateCoSimulation, "fmi3InstantiateCoSimulation");
    RESOLVE(InstantiateScheduledExecution, "fmi3InstantiateScheduledExecution");
    RESOLVE(FreeInstance, "fmi3FreeInstance");
    RESOLVE(EnterInitializationMode, "fmi3EnterInitializationMode");
    RESOLVE(ExitInitializationMode, "fmi3ExitInitializationMode");
    RESOLVE(EnterEventMode, "fmi3EnterEventMode");
    RESOLVE(Terminate, "fmi3Terminate");
    RESOLVE(Reset, "fmi3Reset");
    RESOLVE(EnterStepMode, "fmi3EnterStepMode");
    RESOLVE(EnterContinuousTimeMode, "fmi3EnterContinuousTimeMode");
    RESOLVE(EnterConfigurationMode, "fmi3EnterConfigurationMode");
    RESOLVE(EvaluateDiscreteStates, "fmi3EvaluateDiscreteStates");
    RESOLVE(GetFloat64, "fmi3GetFloat64");
    RESOLVE(SetFloat64, "fmi3SetFloat64");
    RESOLVE(GetInt32, "fmi3GetInt32");
    RESOLVE(SetInt32, "fmi3SetInt32");
    RESOLVE(GetInt64, "fmi3GetInt64");
    RESOLVE(SetInt64, "fmi3SetInt64");
    RESOLVE(GetBoolean, "fmi3GetBoolean");
    RESOLVE(GetFloat32, "fmi3GetFloat32");
    RESOLVE(SetString, "fmi3SetString");
    RESOLVE(GetBinary, "fmi3GetBinary");
    RESOLVE(GetClock, "fmi3GetClock");
    RESOLVE(GetFMUState, "fmi3GetFMUState");
    RESOLVE(FreeFMUState, "fmi3FreeFMUState");
    RESOLVE(SetFMUState, "fmi3SetFMUState");
    RESOLVE(SerializedFMUStateSize, "fmi3SerializedFMUStateSize");
    RESOLVE(SerializeFMUState, "fmi3SerializeFMUState");
    RESOLVE(DeserializeFMUState, "fmi3DeserializeFMUState");
    RESOLVE(GetDirectionalDerivative, "fmi3GetDirectionalDerivative");
    RESOLVE(GetAdjointDerivative, "fmi3GetAdjointDerivative");
    RESOLVE(GetShiftDecimal, "fmi3GetShiftDecimal");
    RESOLVE(GetNumberOfVariableDependencies, "fmi3GetNumberOfVariableDependencies");
    RESOLVE(UpdateDiscreteStates, "fmi3UpdateDiscreteStates");
    RESOLVE(CompletedIntegratorStep, "fmi3CompletedIntegratorStep");
    RESOLVE(SetTime, "fmi3SetTime");
    RESOLVE(SetContinuousStates, "fmi3SetContinuousStates");
    RESOLVE(GetContinuousStateDerivatives, "fmi3GetContinuousStateDerivatives");
    RESOLVE(GetEventIndicators, "fmi3GetEventIndicators");
    RESOLVE(GetContinuousStates, "fmi3GetContinuousStates");
    RESOLVE(GetNominalsOfContinuousStates, "fmi3GetNominalsOfContinuousStates");
    RESOLVE(GetNumberOfEventIndicators, "fmi3GetNumberOfEventIndicators");
    RESOLVE(GetNumberOfContinuousStates, "fmi3GetNumberOfContinuousStates");
    RESOLVE(GetOutputDerivatives, "fmi3GetOutputDerivatives");
    RESOLVE(DoStep, "fmi3DoStep");
    RESOLVE(ActivateModelPartition, "fmi3ActivateModelPartition");
    /* the token: the FMI 2.0 GUID without braces */
    snprintf(TOKEN, sizeof TOKEN, "%s", &SP_GUID[1]);
    TOKEN[strlen(TOKEN) - 1] = '\0';
    snprintf(RESOURCES, sizeof RESOURCES, "%s/resources/", dir);
    return 0;
}

int unload_fmu(void) { return lib_close(); }

int inst_new(Inst *in, int me) {
    memset(in, 0, sizeof *in);
    in->me = me;
    if (me)
        in->c = G.InstantiateModelExchange("h3", TOKEN, RESOURCES, false, false, &in->env, log_message);
    else
        in->c = G.InstantiateCoSimulation("h3", TOKEN, RESOURCES, false, false, false, false, NULL, 0,
                                          &in->env, log_message, NULL);
    in->state = S_INST;
    return in->c ? 0 : -1;
}

void inst_free(Inst *in) {
    if (in->c) G.FreeInstance(in->c);
    in->c = NULL;
}

static int ok(fmi3Status s) { return s == fmi3OK || s == fmi3Warning; }

int step(Inst *in, double h) {
    fmi3Boolean event, stop, early;
    double last;
    fmi3Status s = G.DoStep(in->c, in->t, h, true, &event, &stop, &early, &last);
    if (ok(s) && stop) {
        /* the model could not go on (FMI 3.0 §4.2.1): the FMU stays at the step's start, and the
           run ends there, as after a discard */
        CHECK(last == in->t && !early, "terminateSimulation with lastSuccessfulTime %g at t = %g", last, in->t);
        return fmi3Discard;
    }
    if (ok(s)) in->t += h;
    return s;
}

int bring(Inst *in, int state) {
    if (state == S_INST) return 0;
    if (!ok(G.EnterInitializationMode(in->c, false, 0.0, 0.0, false, 0.0))) return -1;
    in->state = S_INIT;
    if (state == S_INIT) return 0;
    if (!ok(G.ExitInitializationMode(in->c))) return -1;
    in->state = in->me ? S_EVENT : S_STEP;
    if (state == in->state) return 0;
    if (in->me && (state == S_CONT || state == S_TERM)) {
        fmi3Boolean a, b, c, d, e;
        double next;
        if (!ok(G.UpdateDiscreteStates(in->c, &a, &b, &c, &d, &e, &next))) return -1;
        if (!ok(G.EnterContinuousTimeMode(in->c))) return -1;
        in->state = S_CONT;
        if (state == S_CONT) return 0;
    }
    if (state == S_TERM) {
        if (!ok(G.Terminate(in->c))) return -1;
        in->state = S_TERM;
        return 0;
    }
    return -1; /* a state of the other machine */
}
