/* Shared declarations of the FMI 3 harness (StewartPlatform.fmu of target/fmu/fmi3/: the closed
 * loop, Co-Simulation and Model Exchange). Value references come from the same generated header
 * as the FMI 2 harness's (target/harness/sp_variables.h): FMI 3.0 keeps the table's references,
 * and adds time (value reference = number of rows) and the event indicators after it. */
#ifndef HARNESS3_H
#define HARNESS3_H

#include <stdio.h>

#include "fmi3.h"
#include "sp_variables.h"

enum {
    VR_MASS = SP_VR_platform_mass,
    VR_MODE = SP_VR_control_mode,
    VR_FORCE_LIMIT = SP_VR_control_force_limit, /* min = 0 */
    VR_OUT_FIRST = SP_VR_OUT_FIRST,
    VR_OUT_LAST = SP_VR_OUT_LAST,
    VR_FORCE1 = SP_VR_leg_1__force,
    VR_TIME = SP_N_VARS,
    N_OUT = VR_OUT_LAST - VR_OUT_FIRST + 1
};

/* The 75 functions of fmi3Functions.h, every one resolved at load (importers resolve them all). */
#define N_FUNCTIONS 75
extern const char *const FUNCTION_NAMES[N_FUNCTIONS];

/* The functions the harness calls. */
typedef struct {
    fmi3GetVersionF GetVersion;
    fmi3SetDebugLoggingF SetDebugLogging;
    fmi3InstantiateModelExchangeF InstantiateModelExchange;
    fmi3InstantiateCoSimulationF InstantiateCoSimulation;
    fmi3InstantiateScheduledExecutionF InstantiateScheduledExecution;
    fmi3FreeInstanceF FreeInstance;
    fmi3EnterInitializationModeF EnterInitializationMode;
    fmi3InstanceF ExitInitializationMode, EnterEventMode, Terminate, Reset, EnterStepMode,
        EnterContinuousTimeMode, EnterConfigurationMode, EvaluateDiscreteStates;
    fmi3GetFloat64F GetFloat64;
    fmi3SetFloat64F SetFloat64;
    fmi3GetInt32F GetInt32;
    fmi3SetInt32F SetInt32;
    fmi3GetInt64F GetInt64; /* the enumerations (control.mode, ...) */
    fmi3SetInt64F SetInt64;
    fmi3GetBooleanF GetBoolean;
    fmi3GetFloat32F GetFloat32;
    fmi3SetStringF SetString;
    fmi3GetBinaryF GetBinary;
    fmi3GetClockF GetClock;
    fmi3FMUStatePtrF GetFMUState, FreeFMUState;
    fmi3SetFMUStateF SetFMUState;
    fmi3SerializedFMUStateSizeF SerializedFMUStateSize;
    fmi3SerializeFMUStateF SerializeFMUState;
    fmi3DeserializeFMUStateF DeserializeFMUState;
    fmi3GetDirectionalDerivativeF GetDirectionalDerivative, GetAdjointDerivative;
    fmi3GetShiftDecimalF GetShiftDecimal;
    fmi3GetNumberOfVariableDependenciesF GetNumberOfVariableDependencies;
    fmi3UpdateDiscreteStatesF UpdateDiscreteStates;
    fmi3CompletedIntegratorStepF CompletedIntegratorStep;
    fmi3SetTimeF SetTime;
    fmi3ArrayInF SetContinuousStates;
    fmi3ArrayOutF GetContinuousStateDerivatives, GetEventIndicators, GetContinuousStates,
        GetNominalsOfContinuousStates;
    fmi3GetCountF GetNumberOfEventIndicators, GetNumberOfContinuousStates;
    fmi3GetOutputDerivativesF GetOutputDerivatives;
    fmi3DoStepF DoStep;
    fmi3ActivateModelPartitionF ActivateModelPartition;
} Fmi3;
extern Fmi3 G;

/* The states of FMI 3.0's machines (§2.3) the harness drives an instance into. */
enum { S_INST, S_INIT, S_STEP, S_EVENT, S_CONT, S_TERM, N_STATES };
extern const char *const STATE_NAMES[N_STATES];

/* The logger's environment: counts messages, keeps the last. */
typedef struct {
    int count;
    int errors;
    char last[4096];
} Env;
void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message);

typedef struct {
    fmi3Instance c;
    Env env;
    int me;    /* Model Exchange instance */
    int state; /* S_* as the harness believes it */
    double t;
} Inst;

#ifdef _WIN32
#define LIB_SUBPATH "binaries/x86_64-windows/" SP_MODEL_IDENTIFIER ".dll"
#elif defined(__aarch64__)
#define LIB_SUBPATH "binaries/aarch64-linux/" SP_MODEL_IDENTIFIER ".so"
#else
#define LIB_SUBPATH "binaries/x86_64-linux/" SP_MODEL_IDENTIFIER ".so"
#endif

/* tests/harness/platform.c */
void *lib_open(const char *path);
void *lib_symbol(const char *name);
int lib_close(void);
double now(void);

extern char TOKEN[64];  /* SP_GUID without its braces */
extern char RESOURCES[4200];
int load_fmu(const char *dir);
int unload_fmu(void);
int inst_new(Inst *in, int me);
void inst_free(Inst *in);
int bring(Inst *in, int state); /* a fresh instance into `state`; 0 = ok */
int step(Inst *in, double h);   /* one fmi3DoStep from in->t; the status */

extern long g_failures;
#ifdef _WIN32 /* mingw's C99 printf (__USE_MINGW_ANSI_STDIO), which knows %zu */
#define HARNESS3_PRINTF gnu_printf
#else
#define HARNESS3_PRINTF printf
#endif
void failf(const char *file, int line, const char *fmt, ...)
    __attribute__((format(HARNESS3_PRINTF, 3, 4)));
#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        if (!(cond)) failf(__FILE__, __LINE__, __VA_ARGS__);                                       \
    } while (0)
int refused_by_state(const Env *env); /* the last message is a state refusal */

int run_table(long *cells);
int run_bad(long *tried);
int run_random(unsigned long long seed, long n, long *made);
int run_dump(const char *file);
int run_compare(const char *file);
int run_memcheck(void);
int run_reload(const char *dir, int n);
#endif
