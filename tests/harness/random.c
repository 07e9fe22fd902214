/* Random API call sequences (splitmix64, seeded) over three instances, each checked against
 * the harness's own model of the Co-Simulation state machine:
 *   - a call the table forbids in the model's state must answer fmi2Error (+ message) and
 *     leave the state alone;
 *   - a call with a bad argument (NULL, NaN, unknown VR, wrong time, ...) must answer
 *     fmi2Error (+ message) and leave the state alone;
 *   - a good call must answer what the spec gives and moves the model as the spec says;
 *   - never fmi2Fatal, never a crash, never a hang (alarm()).
 * A failure prints the seed and the call index; `harness DIR random SEED N` replays it. */
#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "harness.h"

extern const unsigned SPEC_ALLOWED[FMI2_NFUNCS];

#define NSLOTS 3
#define NSTATES_HELD 4

typedef struct {
    int state;
    double start, t, lst;
    int terminated;
    int mass_bad; /* platform.Izz = 10 (over Ixx + Iyy): ExitInitializationMode must fail */
    int singular; /* the paper's end pose, no force limit: DoStep may Discard */
} Model;

typedef struct {
    fmi2FMUstate h;
    Model snap;
} Held;

typedef struct {
    int live;
    Inst in;
    Model m;
    Held held[NSTATES_HELD];
    int nheld;
} Slot;

static Slot slots[NSLOTS];
static volatile long g_call;
static uint64_t g_seed;
static char g_desc[1024];

static void on_alarm(void) {
    char buf[512];
    int n = snprintf(buf, sizeof buf,
                     "FAIL random: watchdog expired (hang) at call %ld, seed 0x%" PRIx64
                     ", last call: %s\n",
                     (long)g_call, g_seed, g_desc);
    if (write(2, buf, (size_t)n) < 0) _exit(3);
    _exit(3);
}

static void model_fresh(Model *m) {
    memset(m, 0, sizeof *m);
    m->state = ST_INSTANTIATED;
}

static int allowed(int f, int state) { return (SPEC_ALLOWED[f] >> state) & 1; }

static int slot_open(Slot *s, Rng *r) {
    (void)r;
    if (inst_new(&s->in, "random", (int)rng_below(r, 2)) != 0) return -1;
    s->live = 1;
    s->nheld = 0;
    model_fresh(&s->m);
    return 0;
}

static void slot_close(Slot *s) {
    for (int i = 0; i < s->nheld; i++) F.FreeFMUstate(s->in.c, &s->held[i].h);
    s->nheld = 0;
    inst_free(&s->in);
    s->live = 0;
}

enum { WANT_OK, WANT_ERROR, WANT_STEP, WANT_ANY };

/* The functions the generator draws, with weights (DoStep and the getters most often). */
static const struct {
    int f;
    int w;
} DRAW[] = {
    {0, 2},  {1, 2},  {2, 4},  {3, 1},  {4, 2},  {5, 8},  {6, 12}, {7, 6},  {8, 4},
    {9, 3},  {10, 16}, {11, 6}, {12, 4}, {13, 4}, {14, 16}, {15, 6}, {16, 4}, {17, 4},
    {18, 8}, {19, 6}, {20, 6}, {21, 1}, {22, 1}, {23, 1}, {24, 2}, {25, 2}, {26, 2},
    {27, 40}, {28, 2}, {29, 2}, {30, 6}, {31, 2}, {32, 6}, {33, 2},
};

static int draw_function(Rng *r) {
    static int total = 0;
    if (!total)
        for (size_t i = 0; i < sizeof DRAW / sizeof DRAW[0]; i++) total += DRAW[i].w;
    int x = (int)rng_below(r, (uint64_t)total);
    for (size_t i = 0; i < sizeof DRAW / sizeof DRAW[0]; i++) {
        if (x < DRAW[i].w) return DRAW[i].f;
        x -= DRAW[i].w;
    }
    return 27;
}

/* One random call on slot s. Returns 0 if consistent with the model, else 1 (g_desc says). */
static int one_call(Slot *s, Rng *r, int forced) {
    int f = forced >= 0 ? forced : draw_function(r);
    int bad = forced >= 0 ? 0 : rng_below(r, 4) == 0;
    Model *m = &s->m;
    fmi2Component c = s->in.c;
    Env *env = &s->in.env;
    int before_err = env->count_error;
    int want = WANT_OK; /* what the model expects for a good call in an allowed state */
    fmi2Status got = fmi2OK;
    Model next = *m;

    if (!s->live) {
        /* only fmi2Instantiate makes sense on a dead slot */
        snprintf(g_desc, sizeof g_desc, "fmi2Instantiate (slot was freed)");
        if (bad) {
            Env e = {0};
            fmi2CallbackFunctions cb = callbacks_for(&e);
            fmi2Component x = F.Instantiate("r", rng_below(r, 2) ? -1 : 7, FMU_GUID,
                                            RESOURCE_URI, &cb, fmi2False, fmi2False);
            if (x) {
                F.FreeInstance(x);
                snprintf(g_desc, sizeof g_desc, "fmi2Instantiate with a bad fmuType succeeded");
                return 1;
            }
            return 0;
        }
        if (slot_open(s, r)) {
            snprintf(g_desc, sizeof g_desc, "fmi2Instantiate failed");
            return 1;
        }
        return 0;
    }

    /* rarely: the same call with a NULL component */
    if (rng_below(r, 50) == 0 && f >= 2 && f != 3 && f != 4) {
        snprintf(g_desc, sizeof g_desc, "%s(NULL component)", FUNC_NAMES[f]);
        switch (f) {
        case 27: got = F.DoStep(NULL, 0, 1e-3, fmi2True); break;
        case 10: {
            fmi2ValueReference vr = VR_KP;
            double x;
            got = F.GetReal(NULL, &vr, 1, &x);
            break;
        }
        default: got = F.Reset(NULL); break;
        }
        if (got != fmi2Error) {
            snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc), " -> %s",
                     status_name(got));
            return 1;
        }
        return 0;
    }

    int ok_state = allowed(f, m->state);
    snprintf(g_desc, sizeof g_desc, "%s%s in %s (t = %.6g)", FUNC_NAMES[f], bad ? " (bad args)" : "",
             STATE_NAMES[m->state], m->t);
    fmi2ValueReference vr;
    double x;
    int ix;
    fmi2String sv;
    double outv[N_OUT + 2];
    fmi2ValueReference vrs[N_OUT + 2];
    int check_outputs = 0;

    switch (f) {
    case 0:
    case 1: {
        const char *p = f == 0 ? F.GetTypesPlatform() : F.GetVersion();
        if (!p || strcmp(p, f == 0 ? "default" : "2.0")) return 1;
        return 0;
    }
    case 2: {
        fmi2String cats[2] = {"logAll", bad ? "bogus" : "logStatusDiscard"};
        got = F.SetDebugLogging(c, rng_below(r, 2) ? fmi2True : fmi2False, 2, cats);
        if (bad) want = WANT_ERROR;
        break;
    }
    case 3: { /* another instance while this one lives: must work */
        Inst *o = calloc(1, sizeof *o);
        int rc = inst_new(o, "extra", 0);
        inst_free(o);
        free(o);
        return rc != 0;
    }
    case 4: /* FreeInstance: allowed in every reachable state */
        slot_close(s);
        return 0;
    case 5: {
        static const double starts[3] = {0.0, 0.25, 10.0};
        double st = bad ? NAN : starts[rng_below(r, 3)];
        int stop_def = (int)rng_below(r, 2);
        got = F.SetupExperiment(c, fmi2False, 0, st, stop_def, st + 100.0);
        if (bad) want = WANT_ERROR;
        else {
            next.start = st;
            next.t = st;
            next.lst = st;
        }
        break;
    }
    case 6:
        got = F.EnterInitializationMode(c);
        next.state = ST_INIT;
        break;
    case 7:
        got = F.ExitInitializationMode(c);
        if (m->mass_bad) {
            want = WANT_ERROR;
            next.state = ST_ERROR; /* a failed initialization is the error state */
        } else {
            want = WANT_ANY; /* OK or Warning (the planned path report) */
            next.state = ST_STEPCOMPLETE;
            next.t = m->start;
            next.lst = m->start;
            next.terminated = 0;
        }
        break;
    case 8:
        got = F.Terminate(c);
        next.state = ST_TERMINATED;
        break;
    case 9:
        got = F.Reset(c);
        model_fresh(&next);
        break;
    case 10: {
        int n = 0;
        for (int i = 0; i < N_OUT; i++) vrs[n++] = VR_OUT_FIRST + i;
        vrs[n++] = VR_KP;
        vrs[n++] = VR_MASS;
        if (bad) vrs[rng_below(r, (uint64_t)n)] = rng_below(r, 2) ? VR_MODE : 1000 + (unsigned)rng_below(r, 9);
        got = F.GetReal(c, vrs, (size_t)n, (bad && rng_below(r, 3) == 0) ? NULL : outv);
        /* Before a run exists the outputs are those of the values as set: with platform.mass = -1
         * there are none, and the read is refused naming it (issue 23). */
        if (bad || m->mass_bad) want = WANT_ERROR;
        else check_outputs = 1;
        break;
    }
    case 11: {
        fmi2ValueReference iv[2] = {VR_MODE, VR_FORMULATION};
        int vals[2] = {0, 0};
        if (bad) iv[1] = VR_KP;
        got = F.GetInteger(c, iv, 2, vals);
        if (bad) want = WANT_ERROR;
        else if (is_ok(got) && (vals[0] != 1 || vals[1] != 1)) {
            strcat(g_desc, ": wrong Integer values");
            return 1;
        }
        break;
    }
    case 12:
    case 13:
        vr = (fmi2ValueReference)rng_below(r, N_VARS);
#ifdef SP_VR_control_payload_known
        /* The Boolean parameters answer a Boolean: the bad call reads a Real instead. */
        if (f == 12 && (vr == SP_VR_control_payload_known || vr == SP_VR_control_wrench_feedforward))
            vr = VR_MASS;
#endif
        if (f == 12) got = F.GetBoolean(c, &vr, bad ? 1 : 0, &ix);
        else got = F.GetString(c, &vr, bad ? 1 : 0, &sv);
        if (bad) want = WANT_ERROR;
        break;
    case 14: {
        int pick = (int)rng_below(r, 4);
        if (bad) {
            static const double nf[3] = {NAN, INFINITY, -INFINITY};
            int kind = (int)rng_below(r, 3);
            vr = kind == 0 ? REAL_PARAMS[rng_below(r, (uint64_t)N_REAL_PARAMS)]
                 : kind == 1 ? (fmi2ValueReference)(VR_OUT_FIRST + rng_below(r, N_OUT))
                             : (fmi2ValueReference)(N_VARS + rng_below(r, 100));
            x = kind == 0 ? nf[rng_below(r, 3)] : 1.0;
            want = WANT_ERROR;
        } else if (pick == 0) {
            vr = VR_IZZ;
            x = rng_below(r, 3) == 0 ? 10.0 : 3.4494;
            next.mass_bad = x > 5.0;
        } else if (pick == 1) {
            /* the paper's end pose (singular in actuated mode) or the default one */
            int sing = (int)rng_below(r, 2);
            fmi2ValueReference ends[3] = {VR_END_C1, VR_END_C2, VR_END_C3};
            double sv3[3] = {0.4, 0.6, 0.9}, dv3[3] = {0.3028, 0.4704, 0.738};
            got = F.SetReal(c, ends, 3, sing ? sv3 : dv3);
            if (m->state == ST_STEPCOMPLETE) want = WANT_ERROR; /* fixed parameters */
            else next.singular = sing;
            break;
        } else {
            vr = VR_KP;
            x = 1500.0 + 1000.0 * rng_unit(r);
        }
        if (m->state == ST_STEPCOMPLETE) { /* every parameter is fixed, no inputs */
            want = WANT_ERROR;
            next = *m;
        }
        got = F.SetReal(c, &vr, 1, &x);
        break;
    }
    case 15:
        vr = VR_MODE;
        ix = bad ? 4 : 1; /* control.mode is 1..3 */
        got = F.SetInteger(c, &vr, 1, &ix);
        if (bad || m->state == ST_STEPCOMPLETE) want = WANT_ERROR;
        break;
    case 16:
    case 17:
        vr = (fmi2ValueReference)rng_below(r, N_VARS);
#ifdef SP_VR_control_payload_known
        /* The Boolean parameters take a Boolean: the bad call sets a Real instead. */
        if (f == 16 && (vr == SP_VR_control_payload_known || vr == SP_VR_control_wrench_feedforward))
            vr = VR_MASS;
#endif
        sv = "s";
        ix = 1;
        if (f == 16) got = F.SetBoolean(c, &vr, bad ? 1 : 0, &ix);
        else got = F.SetString(c, &vr, bad ? 1 : 0, &sv);
        if (bad) want = WANT_ERROR;
        break;
    case 18: /* GetFMUstate: new, or into a held one */
        if (bad) {
            got = F.GetFMUstate(c, NULL);
            want = WANT_ERROR;
        } else if (s->nheld < NSTATES_HELD) {
            Held *hd = &s->held[s->nheld];
            hd->h = NULL;
            got = F.GetFMUstate(c, &hd->h);
            if (got == fmi2OK) {
                hd->snap = *m;
                s->nheld++;
            }
        } else {
            Held *hd = &s->held[rng_below(r, NSTATES_HELD)];
            got = F.GetFMUstate(c, &hd->h);
            if (got == fmi2OK) hd->snap = *m;
        }
        break;
    case 19:
        if (bad || s->nheld == 0) {
            got = F.SetFMUstate(c, NULL);
            want = WANT_ERROR;
        } else {
            Held *hd = &s->held[rng_below(r, (uint64_t)s->nheld)];
            got = F.SetFMUstate(c, hd->h);
            next = hd->snap;
        }
        break;
    case 20:
        if (bad) {
            got = F.FreeFMUstate(c, NULL);
            want = WANT_ERROR;
        } else if (s->nheld == 0) {
            fmi2FMUstate z = NULL;
            got = F.FreeFMUstate(c, &z); /* NULL *FMUstate: ignored, OK */
        } else {
            int k = (int)rng_below(r, (uint64_t)s->nheld);
            got = F.FreeFMUstate(c, &s->held[k].h);
            if (got == fmi2OK) {
                if (s->held[k].h != NULL) {
                    strcat(g_desc, ": *FMUstate not set to NULL");
                    return 1;
                }
                s->held[k] = s->held[--s->nheld];
            }
        }
        break;
    case 21:
    case 22:
    case 23: { /* serialize a held state (or take one), deserialize it into a new one */
        fmi2FMUstate src = NULL;
        int own = 0;
        Model snap = *m;
        if (s->nheld) {
            Held *hd = &s->held[rng_below(r, (uint64_t)s->nheld)];
            src = hd->h;
            snap = hd->snap;
        } else if (ok_state) {
            if (F.GetFMUstate(c, &src) != fmi2OK) return 1;
            own = 1;
        }
        size_t size = 0;
        got = F.SerializedFMUstateSize(c, src, &size);
        if (got == fmi2OK && ok_state) {
            char *buf = malloc(size + 1);
            got = F.SerializeFMUstate(c, src, buf, size);
            if (got == fmi2OK) {
                fmi2FMUstate dst = NULL;
                size_t use = bad ? (size_t)rng_below(r, size) : size;
                if (bad && rng_below(r, 2)) {
                    buf[rng_below(r, size)] ^= (char)(1 << rng_below(r, 8));
                    use = size;
                }
                got = F.DeSerializeFMUstate(c, buf, use, &dst);
                if (bad) want = WANT_ERROR;
                if (got == fmi2OK) {
                    if (bad || s->nheld >= NSTATES_HELD) F.FreeFMUstate(c, &dst);
                    else {
                        s->held[s->nheld].h = dst;
                        s->held[s->nheld].snap = snap;
                        s->nheld++;
                    }
                }
            }
            free(buf);
        }
        if (own) F.FreeFMUstate(c, &src);
        break;
    }
    case 24: {
        fmi2ValueReference u = VR_OUT_FIRST, k = VR_KP;
        double dk = 1, du;
        got = F.GetDirectionalDerivative(c, &u, 1, &k, 1, &dk, &du);
        want = WANT_ERROR; /* not provided */
        break;
    }
    case 25: {
        int order = 1;
        vr = VR_KP;
        x = 0;
        got = F.SetRealInputDerivatives(c, &vr, 1, &order, &x);
        want = WANT_ERROR;
        break;
    }
    case 26: {
        int order = 1;
        vr = VR_OUT_FIRST;
        got = F.GetRealOutputDerivatives(c, &vr, 1, &order, &x);
        want = WANT_ERROR;
        break;
    }
    case 27: {
        static const double hs[3] = {1e-3, 5e-3, 0.02};
        double h = hs[rng_below(r, 3)];
        double t = m->t;
        if (bad) {
            switch (rng_below(r, 5)) {
            case 0: h = 0; break;
            case 1: h = -h; break;
            case 2: h = NAN; break;
            case 3: t = m->t + 0.5; break;
            default: t = m->t - 1e-3; break;
            }
            want = WANT_ERROR;
        } else {
            want = WANT_STEP;
        }
        got = F.DoStep(c, t, h, rng_below(r, 2) ? fmi2True : fmi2False);
        if (!bad && ok_state) {
            if (got == fmi2Discard) {
                next.state = ST_STEPFAILED;
                next.terminated = 1;
                next.lst = m->t;
            } else {
                next.t = m->t + h;
                next.lst = next.t;
            }
        }
        break;
    }
    case 28:
        got = F.CancelStep(c);
        want = WANT_ERROR; /* stepInProgress only */
        break;
    case 29: {
        fmi2Status v;
        got = F.GetStatus(c, fmi2DoStepStatus, bad ? NULL : &v);
        want = WANT_ERROR;
        break;
    }
    case 30: {
        double v = -1;
        got = F.GetRealStatus(c, bad ? fmi2Terminated : fmi2LastSuccessfulTime, &v);
        if (bad) want = WANT_ERROR;
        else if (ok_state && got == fmi2OK && fabs(v - m->lst) > 1e-9 * fmax(1, fabs(m->lst))) {
            snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc),
                     ": last successful time %.17g, model %.17g", v, m->lst);
            return 1;
        }
        break;
    }
    case 31:
        got = F.GetIntegerStatus(c, fmi2DoStepStatus, &ix);
        want = WANT_ERROR;
        break;
    case 32: {
        int v = -1;
        got = F.GetBooleanStatus(c, bad ? fmi2DoStepStatus : fmi2Terminated, &v);
        if (bad) want = WANT_ERROR;
        else if (ok_state && got == fmi2OK && v != (m->terminated ? fmi2True : fmi2False)) {
            snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc),
                     ": terminated = %d, model %d", v, m->terminated);
            return 1;
        }
        break;
    }
    case 33:
        got = F.GetStringStatus(c, fmi2PendingStatus, &sv);
        want = WANT_ERROR;
        break;
    }

    if (got == fmi2Fatal) {
        snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc), " -> fmi2Fatal: %.200s",
                 env->last);
        return 1;
    }
    int wrong;
    if (!ok_state) {
        wrong = got != fmi2Error; /* forbidden: Error, state unchanged */
        next = *m;
    } else {
        switch (want) {
        case WANT_OK: wrong = got != fmi2OK; break;
        case WANT_ANY: wrong = !is_ok(got); break;
        case WANT_STEP:
            wrong = !(is_ok(got) || (got == fmi2Discard && m->singular));
            break;
        default: wrong = got != fmi2Error; break;
        }
        if (want == WANT_ERROR && f != 7) next = *m; /* refused: no state change */
    }
    if (!wrong && got == fmi2Error && env->count_error <= before_err) {
        strcat(g_desc, ": fmi2Error without a logged message");
        return 1;
    }
    if (!wrong && is_ok(got) && env->count_error != before_err) {
        snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc),
                 ": %s but an error was logged: %.200s", status_name(got), env->last);
        return 1;
    }
    if (!wrong && check_outputs && is_ok(got) && !finite_all(outv, N_OUT)) {
        strcat(g_desc, ": a non-finite output");
        return 1;
    }
    if (wrong) {
        snprintf(g_desc + strlen(g_desc), sizeof g_desc - strlen(g_desc),
                 " -> %s, model expects %s (log: %.200s)", status_name(got),
                 !ok_state ? "Error (not allowed)"
                 : want == WANT_ERROR ? "Error"
                 : want == WANT_STEP  ? (m->singular ? "OK/Warning/Discard" : "OK/Warning")
                                   : "OK",
                 env->count ? env->last : "-");
        return 1;
    }
    *m = next;
    return 0;
}

int run_random(uint64_t seed, long ncalls, long *made) {
    g_seed = seed;
    Rng r = {seed};
    watchdog_arm(120, on_alarm);
    long counts[N_STATES] = {0};
    int rc = 0;
    for (int i = 0; i < NSLOTS; i++) slot_open(&slots[i], &r);
    long k, bursts = 0, discards = 0;
    int burst_left = 0;
    Slot *burst_slot = NULL;
    for (k = 0; k < ncalls; k++) {
        g_call = k;
        Slot *s;
        int forced = -1;
        if (burst_left > 0 && burst_slot->live && burst_slot->m.state == ST_STEPCOMPLETE) {
            /* a run of good DoSteps, so that long runs (and the singular path's
             * fmi2Discard at ~0.77 s) happen */
            s = burst_slot;
            forced = 27;
            burst_left--;
        } else {
            burst_left = 0;
            s = &slots[rng_below(&r, NSLOTS)];
            if (s->live && s->m.state == ST_STEPCOMPLETE && rng_below(&r, 40) == 0) {
                burst_slot = s;
                burst_left = 20 + (int)rng_below(&r, 300);
                bursts++;
            }
        }
        int was = s->live ? s->m.state : -1;
        if (s->live) counts[s->m.state]++;
        int bad_call = one_call(s, &r, forced);
        if (!bad_call && was == ST_STEPCOMPLETE && s->live && s->m.state == ST_STEPFAILED)
            discards++;
        if (bad_call) {
            fprintf(stderr, "FAIL random: seed 0x%" PRIx64 ", call %ld: %s\n", seed, k, g_desc);
            fprintf(stderr, "  replay: harness <fmu-dir> random 0x%" PRIx64 " %ld\n", seed, k + 1);
            g_failures++;
            rc = 1;
            k++;
            break;
        }
    }
    watchdog_arm(0, NULL);
    for (int i = 0; i < NSLOTS; i++)
        if (slots[i].live) slot_close(&slots[i]);
    *made = k;
    printf("random: seed 0x%" PRIx64 ", %ld calls, %ld DoStep bursts, %ld fmi2Discard; calls per model state:", seed, k, bursts, discards);
    for (int s = 0; s < N_STATES; s++) printf(" %s %ld", STATE_NAMES[s], counts[s]);
    printf("\n");
    return rc;
}
