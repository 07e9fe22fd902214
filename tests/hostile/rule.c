/* The rule checked after every call of every probe (issue 23): no fmi2OK or fmi2Warning with a
 * non-finite output, derivative or event indicator. Each loaded FMU's function tables are
 * replaced by wrappers (one set per library slot) that call the FMU, check what the call itself
 * returned (fmi2GetReal, fmi2GetRealOutputDerivatives, fmi2GetDirectionalDerivative, the ME
 * getters), then read every Real output of the instance (and in Model Exchange its derivatives
 * and event indicators): each read answered with fmi2OK or fmi2Warning must be finite. The reads
 * of the check are not logged to the probe (its log is kept as it was), and calls nested in a
 * logger are not checked (the instance is busy). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hostile.h"

enum { SLOTS = 8, LIVE = 256 };

typedef struct {
    char guid[64];
    const char *id;
    Fmi2 raw;
    Fmi2Me me;
    int nout, nx, nz;
    fmi2ValueReference out[MAX_VARS];
    char names[MAX_VARS][64];
} Lib;

static Lib g_libs[SLOTS];
static int g_nlibs;
static struct {
    fmi2Component c;
    int me;
} g_live[LIVE];
static int g_depth;
long g_rule_checks;

static int live(fmi2Component c) {
    for (int i = 0; i < LIVE; i++)
        if (c && g_live[i].c == c) return i;
    return -1;
}

static void check_values(const Lib *l, const char *what, fmi2Status s, const double *v, size_t n,
                         const char *call) {
    if (s != fmi2OK && s != fmi2Warning) return;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            fail("%s: rule: %s answered %d with %s %zu = %g (after %s)", l->id, what, s,
                 what, i, v[i], call);
            return;
        }
}

/* The rule's reads after `call` on `c`. */
static void after(const Lib *l, fmi2Component c, const char *call) {
    int k = live(c);
    if (g_depth > 0 || k < 0) return;
    static Log saved;
    saved = g_log;
    void (*hook)(fmi2Component, fmi2Status, const char *) = g_log_hook;
    g_log_hook = NULL;
    g_depth++;
    g_rule_checks++;
    double v[MAX_VARS];
    fmi2Status s = l->raw.GetReal(c, l->out, (size_t)l->nout, v);
    if (s == fmi2OK || s == fmi2Warning)
        for (int i = 0; i < l->nout; i++)
            if (!isfinite(v[i]))
                fail("%s: rule: fmi2GetReal answered %d with %s = %g after %s", l->id, s,
                     l->names[i], v[i], call);
    if (g_live[k].me && l->me.GetDerivatives) {
        double d[64];
        check_values(l, "derivative", l->me.GetDerivatives(c, d, (size_t)l->nx), d, (size_t)l->nx,
                     call);
        check_values(l, "event indicator", l->me.GetEventIndicators(c, d, (size_t)l->nz), d,
                     (size_t)l->nz, call);
    }
    g_depth--;
    g_log_hook = hook;
    g_log = saved;
}

/* Wrappers of the functions with a status and an instance, for library slot K. */
#define ENTER(K, NAME, ARGS)                                                                       \
    const Lib *l = &g_libs[K];                                                                     \
    g_depth++;                                                                                     \
    fmi2Status s = l->NAME ARGS;                                                                   \
    g_depth--;

#define PLAIN(K, NAME, TABLE, PARAMS, ARGS)                                                        \
    static fmi2Status w##K##_##NAME PARAMS {                                                       \
        ENTER(K, TABLE.NAME, ARGS)                                                                 \
        after(l, c, #NAME);                                                                        \
        return s;                                                                                  \
    }

#define READS(K, NAME, TABLE, PARAMS, ARGS, VALUES, N, WHAT)                                       \
    static fmi2Status w##K##_##NAME PARAMS {                                                       \
        ENTER(K, TABLE.NAME, ARGS)                                                                 \
        if (VALUES) check_values(l, WHAT, s, VALUES, N, #NAME);                                    \
        after(l, c, #NAME);                                                                        \
        return s;                                                                                  \
    }

typedef const fmi2ValueReference *Vrs;

#define SLOT(K)                                                                                    \
    static fmi2Component w##K##_Instantiate(fmi2String name, fmi2Type type, fmi2String guid,       \
                                            fmi2String res, const fmi2CallbackFunctions *cb,       \
                                            fmi2Boolean visible, fmi2Boolean logging) {            \
        g_depth++;                                                                                 \
        fmi2Component c = g_libs[K].raw.Instantiate(name, type, guid, res, cb, visible, logging);  \
        g_depth--;                                                                                 \
        for (int i = 0; c && i < LIVE; i++)                                                        \
            if (!g_live[i].c) {                                                                    \
                g_live[i].c = c, g_live[i].me = type == fmi2ModelExchange;                         \
                break;                                                                             \
            }                                                                                      \
        return c;                                                                                  \
    }                                                                                              \
    static void w##K##_FreeInstance(fmi2Component c) {                                             \
        /* nested in a logger the FMU refuses to free: the instance stays */                       \
        int k = g_depth == 0 ? live(c) : -1;                                                       \
        g_depth++;                                                                                 \
        g_libs[K].raw.FreeInstance(c);                                                             \
        g_depth--;                                                                                 \
        if (k >= 0) g_live[k].c = NULL;                                                            \
    }                                                                                              \
    PLAIN(K, SetDebugLogging, raw, (fmi2Component c, fmi2Boolean on, size_t n,                      \
                                    const fmi2String cat[]), (c, on, n, cat))                      \
    PLAIN(K, SetupExperiment, raw, (fmi2Component c, fmi2Boolean a, fmi2Real b, fmi2Real d,         \
                                    fmi2Boolean e, fmi2Real g), (c, a, b, d, e, g))                \
    PLAIN(K, EnterInitializationMode, raw, (fmi2Component c), (c))                                 \
    PLAIN(K, ExitInitializationMode, raw, (fmi2Component c), (c))                                  \
    PLAIN(K, Terminate, raw, (fmi2Component c), (c))                                               \
    PLAIN(K, Reset, raw, (fmi2Component c), (c))                                                   \
    READS(K, GetReal, raw, (fmi2Component c, Vrs vr, size_t n, fmi2Real *v), (c, vr, n, v), v, n,  \
          "value")                                                                                 \
    PLAIN(K, GetInteger, raw, (fmi2Component c, Vrs vr, size_t n, fmi2Integer *v), (c, vr, n, v))  \
    PLAIN(K, GetBoolean, raw, (fmi2Component c, Vrs vr, size_t n, fmi2Boolean *v), (c, vr, n, v))  \
    PLAIN(K, GetString, raw, (fmi2Component c, Vrs vr, size_t n, fmi2String *v), (c, vr, n, v))    \
    PLAIN(K, SetReal, raw, (fmi2Component c, Vrs vr, size_t n, const fmi2Real *v), (c, vr, n, v))  \
    PLAIN(K, SetInteger, raw, (fmi2Component c, Vrs vr, size_t n, const fmi2Integer *v),           \
          (c, vr, n, v))                                                                           \
    PLAIN(K, SetBoolean, raw, (fmi2Component c, Vrs vr, size_t n, const fmi2Boolean *v),           \
          (c, vr, n, v))                                                                           \
    PLAIN(K, SetString, raw, (fmi2Component c, Vrs vr, size_t n, const fmi2String *v),             \
          (c, vr, n, v))                                                                           \
    PLAIN(K, GetFMUstate, raw, (fmi2Component c, fmi2FMUstate * st), (c, st))                      \
    PLAIN(K, SetFMUstate, raw, (fmi2Component c, fmi2FMUstate st), (c, st))                        \
    PLAIN(K, FreeFMUstate, raw, (fmi2Component c, fmi2FMUstate * st), (c, st))                     \
    PLAIN(K, SerializedFMUstateSize, raw, (fmi2Component c, fmi2FMUstate st, size_t * n),          \
          (c, st, n))                                                                              \
    PLAIN(K, SerializeFMUstate, raw, (fmi2Component c, fmi2FMUstate st, fmi2Byte * b, size_t n),   \
          (c, st, b, n))                                                                           \
    PLAIN(K, DeSerializeFMUstate, raw,                                                             \
          (fmi2Component c, const fmi2Byte *b, size_t n, fmi2FMUstate *st), (c, b, n, st))         \
    READS(K, GetDirectionalDerivative, raw,                                                        \
          (fmi2Component c, Vrs u, size_t nu, Vrs z, size_t nz, const fmi2Real *dz, fmi2Real *du), \
          (c, u, nu, z, nz, dz, du), du, nu, "directional derivative")                             \
    PLAIN(K, SetRealInputDerivatives, raw,                                                         \
          (fmi2Component c, Vrs vr, size_t n, const fmi2Integer *o, const fmi2Real *v),            \
          (c, vr, n, o, v))                                                                        \
    READS(K, GetRealOutputDerivatives, raw,                                                        \
          (fmi2Component c, Vrs vr, size_t n, const fmi2Integer *o, fmi2Real *v),                  \
          (c, vr, n, o, v), v, n, "output derivative")                                             \
    PLAIN(K, DoStep, raw, (fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean b), (c, t, h, b))  \
    PLAIN(K, CancelStep, raw, (fmi2Component c), (c))                                              \
    PLAIN(K, GetStatus, raw, (fmi2Component c, fmi2StatusKind k, fmi2Status * v), (c, k, v))      \
    PLAIN(K, GetRealStatus, raw, (fmi2Component c, fmi2StatusKind k, fmi2Real * v), (c, k, v))    \
    PLAIN(K, GetIntegerStatus, raw, (fmi2Component c, fmi2StatusKind k, fmi2Integer * v),         \
          (c, k, v))                                                                               \
    PLAIN(K, GetBooleanStatus, raw, (fmi2Component c, fmi2StatusKind k, fmi2Boolean * v),         \
          (c, k, v))                                                                               \
    PLAIN(K, GetStringStatus, raw, (fmi2Component c, fmi2StatusKind k, fmi2String * v), (c, k, v)) \
    PLAIN(K, EnterEventMode, me, (fmi2Component c), (c))                                           \
    PLAIN(K, NewDiscreteStates, me, (fmi2Component c, fmi2EventInfo * e), (c, e))                  \
    PLAIN(K, EnterContinuousTimeMode, me, (fmi2Component c), (c))                                  \
    PLAIN(K, SetTime, me, (fmi2Component c, fmi2Real t), (c, t))                                   \
    PLAIN(K, SetContinuousStates, me, (fmi2Component c, const fmi2Real *x, size_t n), (c, x, n))   \
    READS(K, GetDerivatives, me, (fmi2Component c, fmi2Real * d, size_t n), (c, d, n), d, n,       \
          "derivative")                                                                            \
    READS(K, GetEventIndicators, me, (fmi2Component c, fmi2Real * z, size_t n), (c, z, n), z, n,   \
          "event indicator")                                                                       \
    READS(K, GetContinuousStates, me, (fmi2Component c, fmi2Real * x, size_t n), (c, x, n), x, n,  \
          "continuous state")                                                                      \
    static void fill##K(Fmi2 *f, Fmi2Me *me) {                                                     \
        *f = g_libs[K].raw;                                                                        \
        f->Instantiate = w##K##_Instantiate;                                                       \
        f->FreeInstance = w##K##_FreeInstance;                                                     \
        f->SetDebugLogging = w##K##_SetDebugLogging;                                               \
        f->SetupExperiment = w##K##_SetupExperiment;                                               \
        f->EnterInitializationMode = w##K##_EnterInitializationMode;                               \
        f->ExitInitializationMode = w##K##_ExitInitializationMode;                                 \
        f->Terminate = w##K##_Terminate;                                                           \
        f->Reset = w##K##_Reset;                                                                   \
        f->GetReal = w##K##_GetReal;                                                               \
        f->GetInteger = w##K##_GetInteger;                                                         \
        f->GetBoolean = w##K##_GetBoolean;                                                         \
        f->GetString = w##K##_GetString;                                                           \
        f->SetReal = w##K##_SetReal;                                                               \
        f->SetInteger = w##K##_SetInteger;                                                         \
        f->SetBoolean = w##K##_SetBoolean;                                                         \
        f->SetString = w##K##_SetString;                                                           \
        f->GetFMUstate = w##K##_GetFMUstate;                                                       \
        f->SetFMUstate = w##K##_SetFMUstate;                                                       \
        f->FreeFMUstate = w##K##_FreeFMUstate;                                                     \
        f->SerializedFMUstateSize = w##K##_SerializedFMUstateSize;                                 \
        f->SerializeFMUstate = w##K##_SerializeFMUstate;                                           \
        f->DeSerializeFMUstate = w##K##_DeSerializeFMUstate;                                       \
        f->GetDirectionalDerivative = w##K##_GetDirectionalDerivative;                             \
        f->SetRealInputDerivatives = w##K##_SetRealInputDerivatives;                               \
        f->GetRealOutputDerivatives = w##K##_GetRealOutputDerivatives;                             \
        f->DoStep = w##K##_DoStep;                                                                 \
        f->CancelStep = w##K##_CancelStep;                                                         \
        f->GetStatus = w##K##_GetStatus;                                                           \
        f->GetRealStatus = w##K##_GetRealStatus;                                                   \
        f->GetIntegerStatus = w##K##_GetIntegerStatus;                                             \
        f->GetBooleanStatus = w##K##_GetBooleanStatus;                                             \
        f->GetStringStatus = w##K##_GetStringStatus;                                               \
        me->EnterEventMode = w##K##_EnterEventMode;                                                \
        me->NewDiscreteStates = w##K##_NewDiscreteStates;                                          \
        me->EnterContinuousTimeMode = w##K##_EnterContinuousTimeMode;                              \
        me->SetTime = w##K##_SetTime;                                                              \
        me->SetContinuousStates = w##K##_SetContinuousStates;                                      \
        me->GetDerivatives = w##K##_GetDerivatives;                                                \
        me->GetEventIndicators = w##K##_GetEventIndicators;                                        \
        me->GetContinuousStates = w##K##_GetContinuousStates;                                      \
    }

SLOT(0)
SLOT(1)
SLOT(2)
SLOT(3)
SLOT(4)
SLOT(5)
SLOT(6)
SLOT(7)

static void (*const FILL[SLOTS])(Fmi2 *, Fmi2Me *) = {fill0, fill1, fill2, fill3,
                                                     fill4, fill5, fill6, fill7};

void rule_wrap(Fmu *fmu, const Fmi2 *raw, const Fmi2Me *raw_me) {
    int k = 0;
    /* A library loaded again (dlopen gives the same handle) keeps its slot. */
    while (k < g_nlibs && g_libs[k].raw.DoStep != raw->DoStep) k++;
    if (k == SLOTS) {
        fail("%s: more than %d libraries loaded", fmu->id, SLOTS);
        return;
    }
    if (k == g_nlibs) g_nlibs++;
    Lib *l = &g_libs[k];
    l->id = fmu->id;
    l->raw = *raw;
    l->me = *raw_me;
    l->nx = fmu->nx;
    l->nz = fmu->nz;
    l->nout = 0;
    for (int i = 0; i < fmu->nvars; i++)
        if (!strcmp(fmu->vars[i].causality, "output") && !strcmp(fmu->vars[i].type, "Real")) {
            l->out[l->nout] = fmu->vars[i].vr;
            snprintf(l->names[l->nout++], sizeof l->names[0], "%s", fmu->vars[i].name);
        }
    FILL[k](&fmu->f, &fmu->me);
}
