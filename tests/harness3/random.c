/* Random call sequences on a Co-Simulation and a Model Exchange instance: each call is drawn
 * from the API with arguments that are valid or not; the harness tracks the state it expects.
 * A call is refused for the state exactly when the state table says so, never answers fmi3Fatal,
 * and the instance follows the transitions of the successful calls. */
#include <math.h>
#include <string.h>

#include "h3.h"

#define B(s) (1 << (s))
#define ALL (B(S_INST) | B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT) | B(S_TERM))
#define GET (B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT) | B(S_TERM))
#define SET (B(S_INST) | B(S_INIT) | B(S_STEP) | B(S_EVENT) | B(S_CONT))

static unsigned long long g_rng;
static unsigned long long next(void) { /* xorshift64* */
    g_rng ^= g_rng >> 12;
    g_rng ^= g_rng << 25;
    g_rng ^= g_rng >> 27;
    return g_rng * 0x2545F4914F6CDD1DULL;
}
static int pick(int n) { return (int)(next() % (unsigned long long)n); }

enum { N_ACTIONS = 18 };
static const int MASKS[N_ACTIONS] = {
    B(S_INST), B(S_INIT), B(S_STEP) | B(S_EVENT) | B(S_CONT), ALL, B(S_STEP), GET, SET, B(S_EVENT),
    B(S_EVENT), B(S_EVENT) | B(S_CONT), B(S_CONT), B(S_EVENT) | B(S_CONT),
    B(S_INIT) | B(S_EVENT) | B(S_CONT) | B(S_TERM), ALL, ALL, ALL,
    ALL, GET};

static double value(void) {
    static const double V[] = {0.5, 1.0, 30.0, -1.0, 1e300, 0.0};
    int k = pick(8);
    return k < 6 ? V[k] : (k == 6 ? NAN : INFINITY);
}

static void renew(Inst *in) {
    int me = in->me;
    inst_free(in);
    CHECK(inst_new(in, me) == 0, "re-instantiation failed");
}

/* One random action on `in`. */
static void act(Inst *in) {
    int a = pick(N_ACTIONS);
    fmi3Instance c = in->c;
    in->env.last[0] = '\0';
    fmi3Status s = fmi3OK;
    int to = -1; /* the state after success */
    fmi3Boolean b1, b2, b3, b4, b5;
    double x[64], d = 0;
    size_t nx = 0;
    fmi3ValueReference vr = (fmi3ValueReference)pick(VR_TIME + 6);
    fmi3FMUState st = NULL;
    switch (a) {
    case 0: s = G.EnterInitializationMode(c, false, 0, 0, false, 0); to = S_INIT; break;
    case 1: s = G.ExitInitializationMode(c); to = in->me ? S_EVENT : S_STEP; break;
    case 2: s = G.Terminate(c); to = S_TERM; break;
    case 3: s = G.Reset(c); to = S_INST; in->t = 0; break;
    case 4: s = pick(4) ? step(in, 1e-3) : G.DoStep(c, in->t, -1.0, true, &b1, &b2, &b3, &d); break;
    case 5: s = G.GetFloat64(c, &vr, 1, &d, 1); break;
    case 6: d = value(); s = G.SetFloat64(c, &vr, 1, &d, 1); break;
    case 7: s = G.UpdateDiscreteStates(c, &b1, &b2, &b3, &b4, &b5, &d); break;
    case 8: s = G.EnterContinuousTimeMode(c); to = S_CONT; break;
    case 9: s = G.EnterEventMode(c); to = S_EVENT; break;
    case 10: s = G.CompletedIntegratorStep(c, true, &b1, &b2); break;
    case 11: d = in->me ? in->t + 1e-4 * pick(3) : 0.1; s = G.SetTime(c, d); if (s == fmi3OK) in->t = d; break;
    case 12:
        G.GetNumberOfContinuousStates(c, &nx);
        s = G.GetContinuousStates(c, x, nx > 64 ? 64 : nx);
        if (s == fmi3OK && in->state == S_CONT) s = G.SetContinuousStates(c, x, nx);
        break;
    case 13:
        s = G.GetFMUState(c, &st);
        if (s == fmi3OK) s = G.SetFMUState(c, st);
        if (st) G.FreeFMUState(c, &st);
        break;
    case 14: {
        static fmi3Byte bytes[1 << 16];
        size_t sz = 0;
        fmi3FMUState t = NULL;
        s = G.GetFMUState(c, &st);
        if (s == fmi3OK) s = G.SerializedFMUStateSize(c, st, &sz);
        if (s == fmi3OK) s = sz <= sizeof bytes ? G.SerializeFMUState(c, st, bytes, sz) : fmi3Error;
        if (s == fmi3OK && pick(2)) bytes[pick((int)sz)] ^= (fmi3Byte)(1 + pick(255));
        if (s == fmi3OK) s = G.DeserializeFMUState(c, bytes, sz, &t);
        if (t) G.FreeFMUState(c, &t);
        if (st) G.FreeFMUState(c, &st);
        if (s == fmi3Error && !refused_by_state(&in->env)) s = fmi3OK; /* a corrupted copy */
        break;
    }
    case 15: renew(in); return;
    case 16: s = G.EnterConfigurationMode(c); break;
    default: s = G.GetFloat64(c, NULL, 1, &d, 1); break;
    }
    int allowed = (MASKS[a] & B(in->state)) != 0;
    CHECK(s >= fmi3OK && s <= fmi3Error, "action %d in %s: status %d (%s)", a, STATE_NAMES[in->state], s, in->env.last);
    CHECK(allowed == !(s == fmi3Error && refused_by_state(&in->env)),
          "action %d in %s (%s): status %d, %s", a, STATE_NAMES[in->state], in->me ? "ME" : "CS", s,
          in->env.last);
    if (s == fmi3Discard || (s == fmi3Error && (a == 1 || a == 4 || a == 7) && allowed &&
                             strstr(in->env.last, "communicationStepSize") == NULL)) {
        renew(in); /* a model failure (discarded step, refused parameters): start again */
        return;
    }
    if ((s == fmi3OK || s == fmi3Warning) && to >= 0 && allowed) in->state = to;
    if (in->state == S_INST) in->t = 0;
}

int run_random(unsigned long long seed, long n, long *made) {
    g_rng = seed ? seed : 1;
    Inst in[2];
    if (inst_new(&in[0], 0) || inst_new(&in[1], 1)) {
        CHECK(0, "instantiation failed");
        return 1;
    }
    for (*made = 0; *made < n && g_failures < 30; (*made)++) act(&in[pick(2)]);
    inst_free(&in[0]);
    inst_free(&in[1]);
    return g_failures ? 1 : 0;
}
