/* Loading the FMU's shared library, the logger, instances and bringing them into a state. */
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

Fmi2 F;
long g_failures;
char RESOURCE_URI[4200];

const char *const STATE_NAMES[N_STATES] = {"instantiated", "initializationMode", "stepComplete",
                                           "stepFailed",   "terminated",         "error"};

const char *const FUNC_NAMES[FMI2_NFUNCS] = {
    "fmi2GetTypesPlatform",      "fmi2GetVersion",
    "fmi2SetDebugLogging",       "fmi2Instantiate",
    "fmi2FreeInstance",          "fmi2SetupExperiment",
    "fmi2EnterInitializationMode", "fmi2ExitInitializationMode",
    "fmi2Terminate",             "fmi2Reset",
    "fmi2GetReal",               "fmi2GetInteger",
    "fmi2GetBoolean",            "fmi2GetString",
    "fmi2SetReal",               "fmi2SetInteger",
    "fmi2SetBoolean",            "fmi2SetString",
    "fmi2GetFMUstate",           "fmi2SetFMUstate",
    "fmi2FreeFMUstate",          "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",     "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives", "fmi2DoStep",
    "fmi2CancelStep",            "fmi2GetStatus",
    "fmi2GetRealStatus",         "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",      "fmi2GetStringStatus",
};

const fmi2ValueReference REAL_PARAMS[] = SP_REAL_PARAMS;
const int N_REAL_PARAMS = (int)(sizeof REAL_PARAMS / sizeof REAL_PARAMS[0]);

const char *const VAR_NAMES[N_VARS] = SP_VAR_NAMES;

void failf(const char *file, int line, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL %s:%d: ", file, line);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    g_failures++;
}

const char *status_name(fmi2Status s) {
    static const char *const names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
    return (s >= 0 && s <= 5) ? names[s] : "?";
}

int is_ok(fmi2Status s) { return s == fmi2OK || s == fmi2Warning; }

int finite_all(const double *x, int n) {
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* ---- logger ---- */

static void logger(fmi2ComponentEnvironment ce, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    Env *env = ce;
    char buf[4096];
    va_list ap;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message ? message : "(null)", ap);
    va_end(ap);
    if (!env) return;
    env->count++;
    if (status == fmi2Error || status == fmi2Fatal) env->count_error++;
    env->last_status = status;
    snprintf(env->last, sizeof env->last, "%s", buf);
    snprintf(env->last_category, sizeof env->last_category, "%s", category ? category : "");
    if (env->echo)
        fprintf(stderr, "  [log %s %s %s] %s\n", name ? name : "(null)", status_name(status),
                category ? category : "", buf);
}

static void *alloc_cb(size_t n, size_t size) { return calloc(n, size); }
static void free_cb(void *p) { free(p); }

fmi2CallbackFunctions callbacks_for(Env *env) {
    fmi2CallbackFunctions cb = {logger, alloc_cb, free_cb, NULL, env};
    return cb;
}

void env_clear(Env *env) {
    int echo = env->echo;
    memset(env, 0, sizeof *env);
    env->echo = echo;
}

/* ---- loading ---- */

int load_fmu(const char *dir) {
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", dir, LIB_SUBPATH);
    if (!lib_open(path)) return -1;
    void **slots = (void **)&F;
    int missing = 0;
    for (int i = 0; i < FMI2_NFUNCS; i++) {
        void *p = lib_symbol(FUNC_NAMES[i]);
        if (!p) {
            fprintf(stderr, "missing symbol %s\n", FUNC_NAMES[i]);
            missing++;
        }
        slots[i] = p;
    }
    if (missing) return -1;
    resource_uri_for(dir, RESOURCE_URI, sizeof RESOURCE_URI);
    return 0;
}

int unload_fmu(void) {
    memset(&F, 0, sizeof F);
    return lib_close();
}

int inst_new(Inst *in, const char *name, int logging_on) {
    int echo = in->env.echo;
    memset(in, 0, sizeof *in);
    in->env.echo = echo;
    fmi2CallbackFunctions cb = callbacks_for(&in->env);
    in->c = F.Instantiate(name, fmi2CoSimulation, FMU_GUID, RESOURCE_URI, &cb, fmi2False,
                          logging_on ? fmi2True : fmi2False);
    in->state = ST_INSTANTIATED;
    in->t = 0.0;
    return in->c ? 0 : -1;
}

void inst_free(Inst *in) {
    if (in->c) F.FreeInstance(in->c);
    in->c = NULL;
}

static int set_real1(Inst *in, fmi2ValueReference vr, double x) {
    return F.SetReal(in->c, &vr, 1, &x);
}

/* Brings the fresh instance `in` into `state`:
 *   initializationMode: SetupExperiment(start 0) + EnterInitializationMode;
 *   stepComplete: + ExitInitializationMode + one DoStep(0, 1 ms);
 *   stepFailed: the paper's end pose (c = 0.4, 0.6, 0.9) in actuated mode, no force limit,
 *               stepped at 1 ms until fmi2Discard;
 *   terminated: stepComplete + Terminate;
 *   error: platform.Izz = 10 (inside its range, more than Ixx + Iyy: no rigid body), then
 *          ExitInitializationMode (which must fail). */
int bring(Inst *in, int state) {
    fmi2Component c = in->c;
    if (state == ST_INSTANTIATED) return 0;
    if (state == ST_STEPFAILED) {
        if (set_real1(in, VR_END_C1, 0.4) || set_real1(in, VR_END_C2, 0.6) ||
            set_real1(in, VR_END_C3, 0.9))
            return -1;
    }
    if (state == ST_ERROR && set_real1(in, VR_IZZ, 10.0)) return -1;
    if (F.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return -1;
    if (F.EnterInitializationMode(c) != fmi2OK) return -1;
    in->state = ST_INIT;
    if (state == ST_INIT) return 0;
    fmi2Status s = F.ExitInitializationMode(c);
    if (state == ST_ERROR) {
        if (s != fmi2Error) return -1;
        in->state = ST_ERROR;
        return 0;
    }
    if (!is_ok(s)) return -1;
    in->state = ST_STEPCOMPLETE;
    in->t = 0.0;
    if (state == ST_STEPFAILED) {
        for (int k = 0; k < 5000; k++) {
            s = F.DoStep(c, in->t, 1e-3, fmi2True);
            if (s == fmi2Discard) {
                in->state = ST_STEPFAILED;
                return 0;
            }
            if (!is_ok(s)) return -1;
            in->t = (k + 1) * 1e-3;
        }
        return -1;
    }
    if (!is_ok(F.DoStep(c, 0.0, 1e-3, fmi2True))) return -1;
    in->t = 1e-3;
    if (state == ST_STEPCOMPLETE) return 0;
    if (F.Terminate(c) != fmi2OK) return -1;
    in->state = ST_TERMINATED;
    return 0;
}

/* ---- splitmix64 ---- */

uint64_t rng_next(Rng *r) {
    uint64_t z = (r->s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

uint64_t rng_below(Rng *r, uint64_t n) { return n ? rng_next(r) % n : 0; }

double rng_unit(Rng *r) { return (double)(rng_next(r) >> 11) * (1.0 / 9007199254740992.0); }
