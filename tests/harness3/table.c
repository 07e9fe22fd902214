/* The state table (FMI 3.0 §2.3, §3.2, §4.2): every function the harness knows, in every state
 * of both machines, on a fresh instance. Outside its states a function must answer fmi3Error
 * with a state refusal and leave the state as it was (a probe that only that state allows must
 * still succeed); inside, it must not be refused for the state, and the functions of the
 * capabilities the FMU offers must succeed. */
#include <string.h>

#include "h3.h"

#define B(s) (1 << (s))
#define ALL (B(S_INST) | B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT) | B(S_TERM))
#define GET (B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT) | B(S_TERM))
#define SET (B(S_INST) | B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT))

enum { MUST_OK, MUST_FAIL, EITHER };

typedef struct {
    const char *name;
    int mask;
    int outcome; /* where allowed */
    int me_only; /* MUST_OK only in a Model Exchange instance (EITHER in Co-Simulation) */
} Row;

static const Row ROWS[] = {
    {"fmi3SetDebugLogging", ALL, MUST_OK, 0},
    {"fmi3EnterInitializationMode", B(S_INST), MUST_OK, 0},
    {"fmi3ExitInitializationMode", B(S_INIT), MUST_OK, 0},
    {"fmi3EnterEventMode", B(S_EVENT) | B(S_CONT), MUST_OK, 0},
    {"fmi3Terminate", B(S_STEP) | B(S_EVENT) | B(S_CONT), MUST_OK, 0},
    {"fmi3Reset", ALL, MUST_OK, 0},
    {"fmi3GetFloat64", GET, MUST_OK, 0},
    {"fmi3SetFloat64", SET, MUST_OK, 0},
    {"fmi3GetInt64", GET, MUST_OK, 0},
    {"fmi3SetInt64", SET, MUST_OK, 0},
    {"fmi3GetBoolean", GET, MUST_OK, 0},
    {"fmi3GetFloat32", GET, MUST_OK, 0},
    {"fmi3SetString", SET, MUST_OK, 0},
    {"fmi3GetBinary", GET, MUST_OK, 0},
    {"fmi3GetClock", GET, MUST_OK, 0},
    {"fmi3GetFMUState", ALL, MUST_OK, 0},
    {"fmi3SerializeFMUState", ALL, MUST_OK, 0},
    {"fmi3GetDirectionalDerivative", GET, EITHER, 0},
    {"fmi3DoStep", B(S_STEP), MUST_OK, 0},
    {"fmi3EnterStepMode", B(S_EVENT), MUST_FAIL, 0},
    {"fmi3GetOutputDerivatives", B(S_STEP) | B(S_TERM), MUST_FAIL, 0},
    {"fmi3UpdateDiscreteStates", B(S_EVENT), MUST_OK, 1},
    {"fmi3EnterContinuousTimeMode", B(S_EVENT), MUST_OK, 1},
    {"fmi3CompletedIntegratorStep", B(S_CONT), MUST_OK, 1},
    {"fmi3SetTime", B(S_EVENT) | B(S_CONT), MUST_OK, 1},
    {"fmi3SetContinuousStates", B(S_CONT), MUST_OK, 1},
    {"fmi3GetContinuousStateDerivatives", B(S_INIT) | B(S_EVENT) | B(S_CONT) | B(S_TERM), EITHER, 0},
    {"fmi3GetEventIndicators", B(S_INIT) | B(S_EVENT) | B(S_CONT) | B(S_TERM), EITHER, 0},
    {"fmi3GetContinuousStates", B(S_INIT) | B(S_EVENT) | B(S_CONT) | B(S_TERM), EITHER, 0},
    {"fmi3GetNominalsOfContinuousStates", B(S_INST) | B(S_EVENT) | B(S_CONT) | B(S_TERM), EITHER, 0},
    {"fmi3GetNumberOfEventIndicators", ALL, MUST_OK, 0},
    {"fmi3GetNumberOfContinuousStates", ALL, MUST_OK, 0},
    {"fmi3EnterConfigurationMode", ALL, MUST_FAIL, 0},
    {"fmi3EvaluateDiscreteStates", ALL, MUST_FAIL, 0},
    {"fmi3GetAdjointDerivative", ALL, MUST_FAIL, 0},
    {"fmi3GetShiftDecimal", ALL, MUST_FAIL, 0},
    {"fmi3GetNumberOfVariableDependencies", ALL, MUST_FAIL, 0},
    {"fmi3ActivateModelPartition", ALL, MUST_FAIL, 0},
};
#define N_ROWS ((int)(sizeof ROWS / sizeof ROWS[0]))

/* Calls row `k` with valid arguments. */
static fmi3Status call(Inst *in, int k) {
    fmi3Instance c = in->c;
    const char *n = ROWS[k].name;
    fmi3ValueReference vr_mass = VR_MASS, vr_mode = VR_MODE, vr_time = VR_TIME;
    double x[64] = {0}, y[64] = {0};
    fmi3Int64 i64 = 0;
    fmi3Boolean b = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0;
    size_t nx = 0, sz = 0;
    fmi3FMUState s = NULL;
    if (!strcmp(n, "fmi3SetDebugLogging")) return G.SetDebugLogging(c, true, 0, NULL);
    if (!strcmp(n, "fmi3EnterInitializationMode"))
        return G.EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0);
    if (!strcmp(n, "fmi3ExitInitializationMode")) return G.ExitInitializationMode(c);
    if (!strcmp(n, "fmi3EnterEventMode")) return G.EnterEventMode(c);
    if (!strcmp(n, "fmi3Terminate")) return G.Terminate(c);
    if (!strcmp(n, "fmi3Reset")) return G.Reset(c);
    if (!strcmp(n, "fmi3GetFloat64")) return G.GetFloat64(c, &vr_time, 1, x, 1);
    if (!strcmp(n, "fmi3SetFloat64")) return G.SetFloat64(c, &vr_mass, 0, x, 0);
    if (!strcmp(n, "fmi3GetInt64")) return G.GetInt64(c, &vr_mode, 1, &i64, 1);
    if (!strcmp(n, "fmi3SetInt64")) return G.SetInt64(c, &vr_mode, 0, &i64, 0);
    if (!strcmp(n, "fmi3GetBoolean")) return G.GetBoolean(c, NULL, 0, &b, 0);
    if (!strcmp(n, "fmi3GetFloat32")) return G.GetFloat32(c, NULL, 0, NULL, 0);
    if (!strcmp(n, "fmi3SetString")) return G.SetString(c, NULL, 0, NULL, 0);
    if (!strcmp(n, "fmi3GetBinary")) return G.GetBinary(c, NULL, 0, NULL, NULL, 0);
    if (!strcmp(n, "fmi3GetClock")) return G.GetClock(c, NULL, 0, NULL);
    if (!strcmp(n, "fmi3GetFMUState")) {
        fmi3Status r = G.GetFMUState(c, &s);
        if (s) G.FreeFMUState(c, &s);
        return r;
    }
    if (!strcmp(n, "fmi3SerializeFMUState")) {
        fmi3Status r = G.GetFMUState(c, &s);
        if (r != fmi3OK) return r;
        static fmi3Byte bytes[1 << 16];
        r = G.SerializedFMUStateSize(c, s, &sz);
        if (r == fmi3OK) r = sz <= sizeof bytes ? G.SerializeFMUState(c, s, bytes, sz) : fmi3Error;
        fmi3FMUState t = NULL;
        if (r == fmi3OK) r = G.DeserializeFMUState(c, bytes, sz, &t);
        if (r == fmi3OK) r = G.SetFMUState(c, t);
        if (t) G.FreeFMUState(c, &t);
        G.FreeFMUState(c, &s);
        return r;
    }
    if (!strcmp(n, "fmi3GetDirectionalDerivative")) return G.GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, 0, NULL, 0);
    if (!strcmp(n, "fmi3DoStep")) return step(in, 1e-3);
    if (!strcmp(n, "fmi3EnterStepMode")) return G.EnterStepMode(c);
    if (!strcmp(n, "fmi3GetOutputDerivatives")) return G.GetOutputDerivatives(c, NULL, 0, NULL, NULL, 0);
    if (!strcmp(n, "fmi3UpdateDiscreteStates")) return G.UpdateDiscreteStates(c, &b, &b2, &b3, &b4, &b5, x);
    if (!strcmp(n, "fmi3EnterContinuousTimeMode")) return G.EnterContinuousTimeMode(c);
    if (!strcmp(n, "fmi3CompletedIntegratorStep")) return G.CompletedIntegratorStep(c, true, &b, &b2);
    if (!strcmp(n, "fmi3SetTime")) return G.SetTime(c, 1e-4);
    G.GetNumberOfContinuousStates(c, &nx);
    if (nx > 64) nx = 64;
    if (!strcmp(n, "fmi3SetContinuousStates")) {
        fmi3Status r = G.GetContinuousStates(c, y, nx);
        return r == fmi3OK ? G.SetContinuousStates(c, y, nx) : r;
    }
    if (!strcmp(n, "fmi3GetContinuousStateDerivatives")) return G.GetContinuousStateDerivatives(c, x, nx);
    if (!strcmp(n, "fmi3GetEventIndicators")) {
        size_t nz = 0;
        G.GetNumberOfEventIndicators(c, &nz);
        return G.GetEventIndicators(c, x, nz > 64 ? 64 : nz);
    }
    if (!strcmp(n, "fmi3GetContinuousStates")) return G.GetContinuousStates(c, x, nx);
    if (!strcmp(n, "fmi3GetNominalsOfContinuousStates")) return G.GetNominalsOfContinuousStates(c, x, nx);
    if (!strcmp(n, "fmi3GetNumberOfEventIndicators")) return G.GetNumberOfEventIndicators(c, &sz);
    if (!strcmp(n, "fmi3GetNumberOfContinuousStates")) return G.GetNumberOfContinuousStates(c, &sz);
    if (!strcmp(n, "fmi3EnterConfigurationMode")) return G.EnterConfigurationMode(c);
    if (!strcmp(n, "fmi3EvaluateDiscreteStates")) return G.EvaluateDiscreteStates(c);
    if (!strcmp(n, "fmi3GetAdjointDerivative")) return G.GetAdjointDerivative(c, NULL, 0, NULL, 0, NULL, 0, NULL, 0);
    if (!strcmp(n, "fmi3GetShiftDecimal")) return G.GetShiftDecimal(c, NULL, 0, NULL);
    if (!strcmp(n, "fmi3GetNumberOfVariableDependencies")) return G.GetNumberOfVariableDependencies(c, 0, &sz);
    if (!strcmp(n, "fmi3ActivateModelPartition")) return G.ActivateModelPartition(c, 0, 0.0);
    return -1;
}

/* A call only `state` allows, which must succeed if the state is still `state`. */
static fmi3Status probe(Inst *in, int state) {
    double x = 0;
    fmi3ValueReference vr = VR_TIME;
    fmi3Boolean a, b;
    switch (state) {
    case S_INST: return G.EnterInitializationMode(in->c, false, 0.0, 0.0, false, 0.0);
    case S_INIT: return G.ExitInitializationMode(in->c);
    case S_STEP: return step(in, 1e-3);
    case S_EVENT: return G.EnterContinuousTimeMode(in->c);
    case S_CONT: return G.CompletedIntegratorStep(in->c, true, &a, &b);
    default: /* Terminated: a getter works, fmi3Terminate does not */
        if (G.GetFloat64(in->c, &vr, 1, &x, 1) != fmi3OK) return fmi3Error;
        return G.Terminate(in->c) == fmi3Error ? fmi3OK : fmi3Fatal;
    }
}

int run_table(long *cells) {
    *cells = 0;
    static const int CS_STATES[] = {S_INST, S_INIT, S_STEP, S_TERM};
    static const int ME_STATES[] = {S_INST, S_INIT, S_EVENT, S_CONT, S_TERM};
    for (int me = 0; me <= 1; me++) {
        const int *states = me ? ME_STATES : CS_STATES;
        int n_states = me ? 5 : 4;
        for (int si = 0; si < n_states; si++) {
            int st = states[si];
            for (int k = 0; k < N_ROWS; k++) {
                Inst in;
                if (inst_new(&in, me) || bring(&in, st)) {
                    CHECK(0, "%s: cannot bring an instance into %s", me ? "ME" : "CS", STATE_NAMES[st]);
                    inst_free(&in);
                    continue;
                }
                in.env.last[0] = '\0';
                fmi3Status s = call(&in, k);
                const Row *r = &ROWS[k];
                const char *who = me ? "ME" : "CS";
                CHECK(s != fmi3Fatal && s >= 0, "%s %s in %s: status %d", who, r->name, STATE_NAMES[st], s);
                if (!(r->mask & B(st))) {
                    CHECK(s == fmi3Error && refused_by_state(&in.env),
                          "%s %s in %s: expected a state refusal, got %d (%s)", who, r->name,
                          STATE_NAMES[st], s, in.env.last);
                    fmi3Status p = probe(&in, st);
                    CHECK(p == fmi3OK || p == fmi3Warning, "%s %s in %s: the state changed (probe %d: %s)",
                          who, r->name, STATE_NAMES[st], p, in.env.last);
                } else {
                    CHECK(!(s == fmi3Error && refused_by_state(&in.env)), "%s %s in %s: refused for the state: %s",
                          who, r->name, STATE_NAMES[st], in.env.last);
                    int outcome = r->me_only && !me ? EITHER : r->outcome;
                    if (outcome == MUST_OK)
                        CHECK(s == fmi3OK || s == fmi3Warning, "%s %s in %s: status %d (%s)", who, r->name,
                              STATE_NAMES[st], s, in.env.last);
                    if (outcome == MUST_FAIL)
                        CHECK(s == fmi3Error, "%s %s in %s: status %d, expected fmi3Error", who, r->name,
                              STATE_NAMES[st], s);
                }
                (*cells)++;
                inst_free(&in);
            }
        }
    }
    return g_failures ? 1 : 0;
}
