/* Shared declarations of the C harness for StewartPlatform.fmu. */
#ifndef HARNESS_H
#define HARNESS_H

#include <stdint.h>
#include <stdio.h>

#include "fmi2.h"

#define GUID "{15b93d31-aaa0-8cfb-a3fb-60092910b181}"

/* Value references from modelDescription/StewartPlatform.xml. */
enum {
    VR_R_B = 0,
    VR_MASS = 4,
    VR_END_C1 = 28,
    VR_END_C2 = 29,
    VR_END_C3 = 30,
    VR_DURATION = 31,
    VR_KP = 38,
    VR_KV = 39,
    VR_MODE = 40,      /* Integer */
    VR_FORMULATION = 41, /* Integer */
    VR_FORCE_LIMIT = 42,
    VR_SAMPLE_PERIOD = 43,
    VR_OUT_FIRST = 44, /* pose.x */
    VR_FORCE1 = 62,    /* leg[1].force .. leg[6].force = 62..67 */
    VR_COND = 72,      /* jacobian.condition */
    VR_OUT_LAST = 73,
    N_VARS = 74,
    N_OUT = VR_OUT_LAST - VR_OUT_FIRST + 1
};

/* The Real parameters: VRs 0..39, 42, 43. */
extern const fmi2ValueReference REAL_PARAMS[];
extern const int N_REAL_PARAMS;
extern const char *const VAR_NAMES[N_VARS];

/* The states of the CS state machine (§4.2.4) that a synchronous FMU can reach. */
enum { ST_INSTANTIATED, ST_INIT, ST_STEPCOMPLETE, ST_STEPFAILED, ST_TERMINATED, ST_ERROR, N_STATES };
extern const char *const STATE_NAMES[N_STATES];

extern Fmi2 F;
extern const char *const FUNC_NAMES[FMI2_NFUNCS];
extern char RESOURCE_URI[4200];

/* Per-instance logger environment (the componentEnvironment): counts messages. */
typedef struct {
    int count;
    int count_error;
    fmi2Status last_status;
    char last[4096];
    char last_category[64];
    int echo; /* print every message to stderr */
} Env;

fmi2CallbackFunctions callbacks_for(Env *env);
void env_clear(Env *env);

/* An instance and what the harness knows about it. */
typedef struct {
    fmi2Component c;
    Env env;
    double t;  /* current communication point */
    int state; /* ST_* as the harness believes it */
} Inst;

int load_fmu(const char *dir);
int inst_new(Inst *in, const char *name, int logging_on);
void inst_free(Inst *in);
/* Brings a fresh instance into `state` (see bring() in common.c). 0 = ok. */
int bring(Inst *in, int state);

/* Failures */
extern long g_failures;
void failf(const char *file, int line, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
#define CHECK(cond, ...)                                                                          \
    do {                                                                                          \
        if (!(cond)) failf(__FILE__, __LINE__, __VA_ARGS__);                                      \
    } while (0)

const char *status_name(fmi2Status s);
int is_ok(fmi2Status s); /* OK or Warning */
int finite_all(const double *x, int n);

/* The modes */
int run_table(long *cells);
int run_bad(long *tried);
int run_memcheck(int parts); /* 1: run + instantiate/free cycles, 2: FMU states */
int run_random(uint64_t seed, long ncalls, long *made);
int run_threads(int *identical);
int run_singular(void);

/* splitmix64 */
typedef struct { uint64_t s; } Rng;
uint64_t rng_next(Rng *r);
uint64_t rng_below(Rng *r, uint64_t n);
double rng_unit(Rng *r);

#endif
