/* Shared declarations of the C harness for StewartPlatform.fmu. */
#ifndef HARNESS_H
#define HARNESS_H

#include <stdint.h>
#include <stdio.h>

#include "fmi2.h"

/* Names, value references and the GUID, written by package-fmus from the variable table
 * (scripts/build-fmu puts it in target/harness/). */
#include "sp_variables.h"

#define FMU_GUID SP_GUID

enum {
    VR_R_B = SP_VR_geometry_r_b,
    VR_MASS = SP_VR_platform_mass,
    VR_END_C1 = SP_VR_trajectory_end_c1,
    VR_END_C2 = SP_VR_trajectory_end_c2,
    VR_END_C3 = SP_VR_trajectory_end_c3,
    VR_DURATION = SP_VR_trajectory_duration,
    VR_KP = SP_VR_control_kp,
    VR_KV = SP_VR_control_kv,
    VR_IZZ = SP_VR_platform_Izz,
    VR_MODE = SP_VR_control_mode,               /* Enumeration (set as an Integer) */
    VR_FORMULATION = SP_VR_model_formulation,   /* Enumeration (set as an Integer) */
    VR_FORCE_LIMIT = SP_VR_control_force_limit,
    VR_SAMPLE_PERIOD = SP_VR_control_sample_period,
    VR_OUT_FIRST = SP_VR_OUT_FIRST, /* the outputs are one block of value references */
    VR_FORCE1 = SP_VR_leg_1__force, /* leg[1].force .. leg[6].force */
    VR_COND = SP_VR_jacobian_condition,
    VR_OUT_LAST = SP_VR_OUT_LAST,
    N_VARS = SP_N_VARS,
    N_OUT = VR_OUT_LAST - VR_OUT_FIRST + 1
};
_Static_assert(N_OUT == SP_N_OUTPUTS, "the outputs are not one block of value references");
_Static_assert(SP_VR_leg_6__force == VR_FORCE1 + 5, "leg[1..6].force are not consecutive");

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

#ifdef _WIN32
#define LIB_SUBPATH "binaries/win64/" SP_MODEL_IDENTIFIER ".dll"
#else
#define LIB_SUBPATH "binaries/linux64/" SP_MODEL_IDENTIFIER ".so"
#endif

/* platform.c: the library, the resource URI, the clock, a watchdog whose on_expiry exits */
void *lib_open(const char *path);
void *lib_symbol(const char *name);
int lib_close(void);
void resource_uri_for(const char *dir, char *out, size_t n);
double now(void);
void watchdog_arm(int seconds, void (*on_expiry)(void)); /* seconds = 0 disarms */

/* Opens <dir>/LIB_SUBPATH and resolves the 34 functions into F; unload_fmu closes it. */
int load_fmu(const char *dir);
int unload_fmu(void);
int inst_new(Inst *in, const char *name, int logging_on);
void inst_free(Inst *in);
/* Brings a fresh instance into `state` (see bring() in common.c). 0 = ok. */
int bring(Inst *in, int state);

/* Failures */
extern long g_failures;
#ifdef _WIN32 /* mingw's C99 printf (__USE_MINGW_ANSI_STDIO), which knows %zu */
#define HARNESS_PRINTF gnu_printf
#else
#define HARNESS_PRINTF printf
#endif
void failf(const char *file, int line, const char *fmt, ...)
    __attribute__((format(HARNESS_PRINTF, 3, 4)));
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
int run_dump(const char *file);    /* the default 1 s run's outputs, raw doubles */
int run_compare(const char *file); /* the same run against a dump: relative difference */
int run_reload(const char *dir, int cycles, int check_rss); /* load/instantiate/step/free/unload, RSS */

/* splitmix64 */
typedef struct { uint64_t s; } Rng;
uint64_t rng_next(Rng *r);
uint64_t rng_below(Rng *r, uint64_t n);
double rng_unit(Rng *r);

#endif
