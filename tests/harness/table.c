/* The state table of FMI 2.0.5 §4.2.4 (Co-Simulation): every one of the 34 functions in
 * each of the six states a synchronous FMU reaches, each cell on a fresh instance. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define B(s) (1u << (s))
#define ALL6 (B(ST_INSTANTIATED) | B(ST_INIT) | B(ST_STEPCOMPLETE) | B(ST_STEPFAILED) | \
              B(ST_TERMINATED) | B(ST_ERROR))
#define GETS (B(ST_INIT) | B(ST_STEPCOMPLETE) | B(ST_STEPFAILED) | B(ST_TERMINATED) | B(ST_ERROR))
#define SETS (B(ST_INSTANTIATED) | B(ST_INIT) | B(ST_STEPCOMPLETE))
#define STATUS (B(ST_STEPCOMPLETE) | B(ST_STEPFAILED) | B(ST_TERMINATED))

/* Which of the six states the standard's table allows each function in (the columns
 * stepInProgress, stepCanceled and fatal are unreachable here). Written from the spec,
 * independently of fmi/src/state.rs. */
const unsigned SPEC_ALLOWED[FMI2_NFUNCS] = {
    ALL6,                                             /* GetTypesPlatform (no instance) */
    ALL6,                                             /* GetVersion (no instance) */
    ALL6,                                             /* SetDebugLogging */
    ALL6,                                             /* Instantiate: another instance */
    ALL6,                                             /* FreeInstance */
    B(ST_INSTANTIATED),                               /* SetupExperiment */
    B(ST_INSTANTIATED),                               /* EnterInitializationMode */
    B(ST_INIT),                                       /* ExitInitializationMode */
    B(ST_STEPCOMPLETE) | B(ST_STEPFAILED),            /* Terminate */
    ALL6,                                             /* Reset */
    GETS, GETS, GETS, GETS,                           /* GetReal/Integer/Boolean/String */
    SETS, SETS, SETS, SETS,                           /* SetReal/Integer/Boolean/String */
    ALL6, ALL6, ALL6, ALL6, ALL6, ALL6,               /* FMU state, (de)serialization */
    GETS,                                             /* GetDirectionalDerivative */
    SETS,                                             /* SetRealInputDerivatives */
    B(ST_STEPCOMPLETE) | B(ST_STEPFAILED) | B(ST_TERMINATED) | B(ST_ERROR), /* GetRealOutputDerivatives */
    B(ST_STEPCOMPLETE),                               /* DoStep */
    0,                                                /* CancelStep: stepInProgress only */
    STATUS, STATUS, STATUS, STATUS, STATUS,           /* GetStatus and the typed variants */
};

enum {
    F_TYPES, F_VERSION, F_DEBUG, F_INST, F_FREE, F_SETUP, F_ENTER, F_EXIT, F_TERM, F_RESET,
    F_GETR, F_GETI, F_GETB, F_GETS, F_SETR, F_SETI, F_SETB, F_SETS, F_GETST, F_SETST, F_FREEST,
    F_SIZE, F_SER, F_DESER, F_DIRDER, F_SETDER, F_GETDER, F_STEP, F_CANCEL, F_STATUS, F_RSTATUS,
    F_ISTATUS, F_BSTATUS, F_SSTATUS
};

/* What an allowed call must answer with valid arguments. */
enum { EXP_WORKS, EXP_REFUSED /* fmi2Error + a log message, allowed by the spec */ };

static int expectation(int f, int s) {
    switch (f) {
    case F_DIRDER:  /* providesDirectionalDerivative="false" */
    case F_SETDER:  /* canInterpolateInputs="false" */
    case F_GETDER:  /* maxOutputDerivativeOrder="0" */
    case F_STATUS:  /* fmi2DoStepStatus: only after fmi2Pending */
    case F_ISTATUS: /* FMI 2.0 defines no Integer status */
    case F_SSTATUS: /* fmi2PendingStatus: only after fmi2Pending */
        return EXP_REFUSED;
    case F_GETR:
        /* the error state is a failed initialization (platform.mass = -1): with no run the
         * outputs are those of the values as set, so the read is refused naming the mass */
        return s == ST_ERROR ? EXP_REFUSED : EXP_WORKS;
    case F_SETR:
    case F_SETI:
        /* every parameter is fixed and there are no inputs: nothing is settable after
         * initialization (footnote: only inputs and tunable parameters in stepComplete) */
        return s == ST_STEPCOMPLETE ? EXP_REFUSED : EXP_WORKS;
    default:
        return EXP_WORKS;
    }
}

typedef struct {
    char code[8];
    int bad;
} Cell;

/* Performs function f with valid arguments on `in`. Returns the status; *code describes. */
static fmi2Status call(int f, Inst *in, char *code, int *extra_bad) {
    fmi2Component c = in->c;
    fmi2ValueReference vr_r = VR_KP, vr_i = VR_MODE, vr_out = VR_OUT_FIRST;
    double x = 2000.0;
    int ix = 1;
    fmi2FMUstate st = NULL;
    size_t size = 0;
    fmi2Status s = -1;
    *extra_bad = 0;
    switch (f) {
    case F_TYPES: {
        const char *p = F.GetTypesPlatform();
        strcpy(code, "str");
        *extra_bad = !(p && strcmp(p, "default") == 0);
        return fmi2OK;
    }
    case F_VERSION: {
        const char *p = F.GetVersion();
        strcpy(code, "str");
        *extra_bad = !(p && strcmp(p, "2.0") == 0);
        return fmi2OK;
    }
    case F_DEBUG: {
        fmi2String cats[] = {"logStatusWarning", "logStatusDiscard"};
        return F.SetDebugLogging(c, fmi2True, 2, cats);
    }
    case F_INST: {
        Inst *other = calloc(1, sizeof *other);
        int r = inst_new(other, "other", 0);
        strcpy(code, r == 0 ? "new" : "NULL");
        *extra_bad = r != 0;
        inst_free(other);
        free(other);
        return fmi2OK;
    }
    case F_FREE:
        F.FreeInstance(c);
        in->c = NULL;
        strcpy(code, "void");
        return fmi2OK;
    case F_SETUP: return F.SetupExperiment(c, fmi2True, 1e-6, 0.0, fmi2True, 1.0);
    case F_ENTER: return F.EnterInitializationMode(c);
    case F_EXIT: return F.ExitInitializationMode(c);
    case F_TERM: return F.Terminate(c);
    case F_RESET: return F.Reset(c);
    case F_GETR: {
        double v[N_OUT];
        fmi2ValueReference vrs[N_OUT];
        for (int i = 0; i < N_OUT; i++) vrs[i] = VR_OUT_FIRST + i;
        s = F.GetReal(c, vrs, N_OUT, v);
        if (is_ok(s)) *extra_bad = !finite_all(v, N_OUT);
        return s;
    }
    case F_GETI: {
        fmi2ValueReference vrs[2] = {VR_MODE, VR_FORMULATION};
        int v[2] = {0, 0};
        s = F.GetInteger(c, vrs, 2, v);
        if (is_ok(s)) *extra_bad = !(v[0] == 1 && v[1] == 1);
        return s;
    }
    case F_GETB: return F.GetBoolean(c, NULL, 0, NULL); /* no Boolean variables: nvr = 0 */
    case F_GETS: return F.GetString(c, NULL, 0, NULL);  /* no String variables: nvr = 0 */
    case F_SETR: return F.SetReal(c, &vr_r, 1, &x);
    case F_SETI: return F.SetInteger(c, &vr_i, 1, &ix);
    case F_SETB: return F.SetBoolean(c, NULL, 0, NULL);
    case F_SETS: return F.SetString(c, NULL, 0, NULL);
    case F_GETST:
        s = F.GetFMUstate(c, &st);
        if (is_ok(s)) F.FreeFMUstate(c, &st);
        return s;
    case F_SETST:
    case F_FREEST:
    case F_SIZE:
    case F_SER:
    case F_DESER: {
        /* all six states allow fmi2GetFMUstate: take the state there, then the call */
        if (!is_ok(F.GetFMUstate(c, &st))) {
            strcpy(code, "getst!");
            *extra_bad = 1;
            return -1;
        }
        if (f == F_SETST) {
            s = F.SetFMUstate(c, st);
        } else if (f == F_FREEST) {
            s = F.FreeFMUstate(c, &st);
            if (is_ok(s)) *extra_bad = st != NULL;
            return s;
        } else if (f == F_SIZE) {
            s = F.SerializedFMUstateSize(c, st, &size);
            if (is_ok(s)) *extra_bad = size == 0;
        } else {
            if (!is_ok(F.SerializedFMUstateSize(c, st, &size)) || size == 0) {
                *extra_bad = 1;
                return -1;
            }
            char *buf = malloc(size);
            s = F.SerializeFMUstate(c, st, buf, size);
            if (f == F_DESER) {
                if (!is_ok(s)) *extra_bad = 1;
                fmi2FMUstate st2 = NULL;
                s = F.DeSerializeFMUstate(c, buf, size, &st2);
                if (is_ok(s)) {
                    *extra_bad = st2 == NULL || !is_ok(F.SetFMUstate(c, st2));
                    F.FreeFMUstate(c, &st2);
                }
            }
            free(buf);
        }
        F.FreeFMUstate(c, &st);
        return s;
    }
    case F_DIRDER: {
        fmi2ValueReference u = VR_OUT_FIRST, k = VR_KP;
        double dk = 1.0, du = 0.0;
        return F.GetDirectionalDerivative(c, &u, 1, &k, 1, &dk, &du);
    }
    case F_SETDER: {
        int order = 1;
        return F.SetRealInputDerivatives(c, &vr_r, 1, &order, &x);
    }
    case F_GETDER: {
        int order = 1;
        double v = 0.0;
        return F.GetRealOutputDerivatives(c, &vr_out, 1, &order, &v);
    }
    case F_STEP: {
        s = F.DoStep(c, in->t, 1e-3, fmi2True);
        return s;
    }
    case F_CANCEL: return F.CancelStep(c);
    case F_STATUS: {
        fmi2Status v = -1;
        return F.GetStatus(c, fmi2DoStepStatus, &v);
    }
    case F_RSTATUS: {
        double v = -1.0;
        s = F.GetRealStatus(c, fmi2LastSuccessfulTime, &v);
        if (is_ok(s)) *extra_bad = fabs(v - in->t) > 1e-12;
        return s;
    }
    case F_ISTATUS: {
        int v = -1;
        return F.GetIntegerStatus(c, fmi2DoStepStatus, &v);
    }
    case F_BSTATUS: {
        int v = -1;
        s = F.GetBooleanStatus(c, fmi2Terminated, &v);
        if (is_ok(s)) *extra_bad = v != (in->state == ST_STEPFAILED ? fmi2True : fmi2False);
        return s;
    }
    case F_SSTATUS: {
        fmi2String v = NULL;
        return F.GetStringStatus(c, fmi2PendingStatus, &v);
    }
    }
    return -1;
}

static const char *short_status(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "OK";
    case fmi2Warning: return "Warn";
    case fmi2Discard: return "Disc";
    case fmi2Error: return "Err";
    case fmi2Fatal: return "FATAL";
    default: return "??";
    }
}

int run_table(long *cells) {
    static Cell table[FMI2_NFUNCS][N_STATES];
    long checked = 0, bad = 0;
    for (int f = 0; f < FMI2_NFUNCS; f++) {
        for (int s = 0; s < N_STATES; s++) {
            Cell *cell = &table[f][s];
            Inst *in = calloc(1, sizeof *in);
            if (inst_new(in, "table", 0) != 0 || bring(in, s) != 0) {
                CHECK(0, "could not bring a fresh instance into %s", STATE_NAMES[s]);
                strcpy(cell->code, "setup!");
                cell->bad = 1;
                bad++;
                inst_free(in);
                free(in);
                continue;
            }
            int before = in->env.count, before_err = in->env.count_error;
            char code[8] = "";
            int extra_bad = 0;
            fmi2Status st = call(f, in, code, &extra_bad);
            int logged = in->env.count_error > before_err;
            int allowed = (SPEC_ALLOWED[f] >> s) & 1;
            int ok;
            if (code[0]) { /* functions without a status (str / new / void) */
                ok = !extra_bad;
            } else if (!allowed) {
                ok = st == fmi2Error && logged && strstr(in->env.last, FUNC_NAMES[f]) != NULL;
                strcpy(code, short_status(st));
            } else if (expectation(f, s) == EXP_REFUSED) {
                ok = st == fmi2Error && logged && strstr(in->env.last, FUNC_NAMES[f]) != NULL;
                strcpy(code, short_status(st));
                if (ok) strcpy(code, "err*");
            } else {
                ok = is_ok(st) && !extra_bad;
                strcpy(code, short_status(st));
            }
            (void)before;
            if (!ok) {
                CHECK(0, "%s in %s: got %s (allowed by the spec: %s; extra check %s; log: %s)",
                      FUNC_NAMES[f], STATE_NAMES[s], status_name(st), allowed ? "yes" : "no",
                      extra_bad ? "failed" : "ok", logged ? in->env.last : "(no error message)");
                bad++;
            }
            snprintf(cell->code, sizeof cell->code, "%s", code);
            cell->bad = !ok;
            checked++;
            inst_free(in);
            free(in);
        }
    }
    printf("State table (FMI 2.0.5 §4.2.4), one fresh instance per cell.\n");
    printf("  Err  = refused with fmi2Error + logged message naming the function (not allowed in the state)\n");
    printf("  err* = allowed in the state, answered fmi2Error + message: capability not provided / fixed parameter\n");
    printf("  str/new/void = function without status: checked return value (\"default\", \"2.0\", non-NULL)\n");
    printf("  a trailing ! marks a cell that disagrees with the spec\n\n");
    printf("%-30s", "");
    static const char *const cols[N_STATES] = {"instant.", "initMode", "stepCompl", "stepFailed",
                                               "terminated", "error"};
    for (int s = 0; s < N_STATES; s++) printf(" %-10s", cols[s]);
    printf("\n");
    for (int f = 0; f < FMI2_NFUNCS; f++) {
        printf("%-30s", FUNC_NAMES[f]);
        for (int s = 0; s < N_STATES; s++) {
            char buf[16];
            snprintf(buf, sizeof buf, "%s%s", table[f][s].code, table[f][s].bad ? "!" : "");
            printf(" %-10s", buf);
        }
        printf("\n");
    }
    printf("\nstate table: %ld cells checked, %ld disagree\n", checked, bad);
    *cells = checked;
    return bad ? 1 : 0;
}
