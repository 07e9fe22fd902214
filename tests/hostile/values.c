/* Probes of absurd values: parameters, inputs, tiny steps, re-entry (issue 17, items 1-4, 7-8). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "hostile.h"

static const char *IDS[3] = {"StewartPlatform", "StewartPlatformPlant", "StewartPlatformController"};
static Fmu g_fmu[3];

static const Fmu *fmu(const char *dir, int k) {
    if (!g_fmu[k].id && !load_fmu(&g_fmu[k], dir, IDS[k])) return NULL;
    return &g_fmu[k];
}

/* A parameter set to an absurd value in initialization mode is refused by fmi2SetReal (its
 * [min, max]) or at fmi2ExitInitializationMode, naming the parameter, the value and the range. */
static int tried_params;
static void param_refused(const Fmu *f, const char *name, double v, const char *text) {
    if (!find_var(f, name)) return;
    char what[160];
    snprintf(what, sizeof what, "%s: %s = %s", f->id, name, text);
    fmi2Component c = new_instance(f, 1);
    log_clear();
    fmi2Status s = set_real(f, c, name, v);
    if (s == fmi2OK) {
        log_clear();
        s = f->f.ExitInitializationMode(c);
    }
    tried_params++;
    if (refused(s, what, name, text) && !strstr(g_log.text, "must") &&
        !strstr(g_log.text, "min =") && !strstr(g_log.text, "max ="))
        fail("%s: the refusal states no range: %.1000s", what, g_log.text);
    if (s == fmi2OK || s == fmi2Warning) check_outputs(f, c, what);
    f->f.FreeInstance(c);
}

/* Every Real parameter whose name ends with `pattern` (starts with it if it ends in '.'). */
static void params_matching(const Fmu *f, const char *pattern, double v, const char *text) {
    size_t lp = strlen(pattern);
    for (int i = 0; i < f->nvars; i++) {
        const Var *x = &f->vars[i];
        size_t ln = strlen(x->name);
        int match = pattern[lp - 1] == '.' ? strncmp(x->name, pattern, lp) == 0
                                           : ln >= lp && !strcmp(x->name + ln - lp, pattern);
        if (match && !strcmp(x->causality, "parameter") && !strcmp(x->type, "Real"))
            param_refused(f, x->name, v, text);
    }
}

/* Item 1 (sample period) and item 7 (absurd parameters), in every FMU that has the parameter. */
static void item7_parameters(const char *dir) {
    for (int k = 0; k < 3; k++) {
        const Fmu *f = fmu(dir, k);
        if (!f) continue;
        param_refused(f, "control.sample_period", 1e-9, "1e-9");
        param_refused(f, "control.sample_period", 1e-300, "1e-300");
        param_refused(f, "trajectory.duration", 1e-160, "1e-160");
        param_refused(f, "trajectory.duration", 1e-12, "1e-12");
        params_matching(f, ".mass", 1e300, "1e300");
        params_matching(f, "control.k", 1e300, "1e300");
        param_refused(f, "gravity", 1e300, "1e300");
        param_refused(f, "gravity", 1e307, "1e307");
        params_matching(f, "gamma_b", M_PI / 3, "1.0471975511965976");
        params_matching(f, "gamma_t", M_PI / 3, "1.0471975511965976");
        params_matching(f, ".com", 1e6, "1e6");
        param_refused(f, "platform.Izz", 100, "100");
    }
    printf("  %d absurd parameter values tried\n", tried_params);
}

/* The controller, initialized; the pose and rate at its defaults. */
static fmi2Component controller(const Fmu *f) {
    fmi2Component c = new_instance(f, 1);
    if (f->f.ExitInitializationMode(c) > fmi2Warning) fail("controller: ExitInitializationMode");
    return c;
}

/* Reading the forces for inputs the law cannot answer: fmi2Error naming the input, never a
 * number; fmi2DoStep over them: fmi2Discard naming it. An accepted answer is finite and not
 * the stand-in zero force. */
static int tried_inputs;
static void input_probe(const Fmu *f, const char *name, double v, const char *text) {
    char what[160];
    snprintf(what, sizeof what, "%s: input %s = %s", f->id, name, text);
    fmi2Component c = controller(f);
    if (set_real(f, c, name, v) != fmi2OK) fail("%s: fmi2SetReal refused a finite input", what);
    check_outputs(f, c, what);
    log_clear();
    double force[6];
    fmi2ValueReference vrs[6];
    char n[16];
    for (int i = 0; i < 6; i++) {
        snprintf(n, sizeof n, "force[%d]", i + 1);
        vrs[i] = vr_of(f, n);
    }
    fmi2Status s = f->f.GetReal(c, vrs, 6, force);
    tried_inputs++;
    if (s == fmi2OK || s == fmi2Warning) {
        int zero = 1;
        for (int i = 0; i < 6; i++) zero &= force[i] == 0.0;
        if (zero) fail("%s: zero forces with status %d", what, s);
        check_outputs(f, c, what);
    } else {
        refused(s, what, name, text);
        if (s != fmi2Error) fail("%s: fmi2GetReal answered %d, expected fmi2Error", what, s);
        check_outputs(f, c, what);
        log_clear();
        s = f->f.DoStep(c, 0.0, 1e-3, fmi2True);
        refused(s, what, name, text);
        if (s != fmi2Discard) fail("%s: fmi2DoStep answered %d, expected fmi2Discard", what, s);
    }
    f->f.FreeInstance(c);
}

/* Items 1-3 on the controller's inputs. */
static void items123_inputs(const char *dir) {
    const Fmu *f = fmu(dir, 2);
    if (!f) return;
    input_probe(f, "pose.c2", 1e154, "1e154");
    static const char *big[] = {"pose.c1", "pose.c2", "pose.c3", "pose_rate.x", "pose_rate.y",
                                "pose_rate.z", "pose_rate.c1", "pose_rate.c2", "pose_rate.c3"};
    for (size_t i = 0; i < sizeof big / sizeof *big; i++) {
        input_probe(f, big[i], 1e154, "1e154");
        input_probe(f, big[i], -1e154, "-1e154");
        input_probe(f, big[i], 1e300, "1e300");
    }
    input_probe(f, "pose.z", -1, "-1");
    input_probe(f, "pose.x", 1e6, "1e6");
    input_probe(f, "pose.z", 1e154, "1e154");
    /* Non-finite inputs: refused at fmi2SetReal, naming the input and the value. */
    static const double bad[] = {NAN, INFINITY, -INFINITY};
    static const char *bad_text[] = {"NaN", "inf", "-inf"};
    for (int i = 0; i < 12; i++) {
        const char *name = i < 6 ? (const char *[]){"pose.x", "pose.y", "pose.z", "pose.c1",
                                                    "pose.c2", "pose.c3"}[i]
                                 : (const char *[]){"pose_rate.x", "pose_rate.y", "pose_rate.z",
                                                    "pose_rate.c1", "pose_rate.c2",
                                                    "pose_rate.c3"}[i - 6];
        for (int b = 0; b < 3; b++) {
            fmi2Component c = controller(f);
            log_clear();
            char what[120];
            snprintf(what, sizeof what, "%s: fmi2SetReal %s = %s", f->id, name, bad_text[b]);
            refused(set_real(f, c, name, bad[b]), what, name, bad_text[b]);
            accepted(f, c, fmi2OK, what); /* the outputs stay those of the old inputs */
            f->f.FreeInstance(c);
            tried_inputs++;
        }
    }
    printf("  %d absurd controller inputs tried\n", tried_inputs);
}

/* Items 2-3 on the plant's inputs: a force beyond the rows' range (±1e9 N) is refused by
 * fmi2SetReal naming the force, the value and the range, and the outputs stay finite; 1e9 N
 * gives a step that ends (the watchdog) with finite outputs, or a refusal naming the force. */
static void items23_plant_inputs(const char *dir) {
    const Fmu *f = fmu(dir, 1);
    if (!f) return;
    static const double big[] = {1e154, -1e154, 1e300, -1e300, 1.7e308, 1e9};
    static const char *text[] = {"1e154", "-1e154", "1e300", "-1e300", "1.7e308", "1e9"};
    int tried = 0, refusals = 0;
    for (int i = 1; i <= 6; i++)
        for (int b = 0; b < 6; b++) {
            char name[16], what[96];
            snprintf(name, sizeof name, "force[%d]", i);
            snprintf(what, sizeof what, "%s: input %s = %s", f->id, name, text[b]);
            fmi2Component c = new_instance(f, 1);
            accepted(f, c, f->f.ExitInitializationMode(c), what);
            log_clear();
            fmi2Status s = set_real(f, c, name, big[b]);
            tried++;
            if (fabs(big[b]) > 1e9) {
                refusals++;
                if (refused(s, what, name, text[b]) && !strstr(g_log.text, "max =") &&
                    !strstr(g_log.text, "min ="))
                    fail("%s: the refusal states no range: %.500s", what, g_log.text);
                accepted(f, c, f->f.DoStep(c, 0.0, 1e-3, fmi2True), what);
                f->f.FreeInstance(c);
                continue;
            }
            accepted(f, c, s, what);
            log_clear();
            s = f->f.DoStep(c, 0.0, 1e-3, fmi2True);
            if (s == fmi2OK || s == fmi2Warning) {
                check_outputs(f, c, what);
            } else {
                refusals++;
                refused(s, what, name, text[b]);
                check_outputs(f, c, what);
            }
            f->f.FreeInstance(c);
        }
    printf("  %d absurd plant forces tried, %d refused\n", tried, refusals);
}

/* Issue 23, items 1 and 6: inputs within their rows' ranges that leave no answer (the closed
 * loop's target.z = 5 with trajectory.source = 2, the controller's pose.z = 999) are refused by
 * fmi2GetReal of the outputs (fmi2Error) and by fmi2DoStep (fmi2Discard), naming the input; in
 * Model Exchange by fmi2GetDerivatives and fmi2GetDirectionalDerivative (fmi2Error). The rule
 * checks every call on the way. */
static void unreachable_inputs(const char *dir) {
    for (int k = 0; k < 3; k += 2) {
        const Fmu *f = fmu(dir, k);
        if (!f) continue;
        const char *name = k == 0 ? "target.z" : "pose.z";
        double v = k == 0 ? 5 : 999;
        const char *text = k == 0 ? "5" : "999";
        for (int me = 0; me <= (k == 0); me++) {
            char what[128];
            snprintf(what, sizeof what, "%s%s: %s = %s", f->id, me ? " (ME)" : "", name, text);
            fmi2Component c = f->f.Instantiate(f->id, me ? fmi2ModelExchange : fmi2CoSimulation,
                                               f->guid, f->resources, callbacks(NULL), fmi2False,
                                               fmi2True);
            if (!c) {
                fail("%s: fmi2Instantiate", what);
                continue;
            }
            f->f.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
            f->f.EnterInitializationMode(c);
            fmi2ValueReference src = vr_of(f, "trajectory.source");
            fmi2Integer two = 2;
            if (k == 0 && f->f.SetInteger(c, &src, 1, &two) != fmi2OK) fail("%s: source", what);
            accepted(f, c, f->f.ExitInitializationMode(c), what);
            if (me) {
                fmi2EventInfo info;
                memset(&info, 0, sizeof info);
                f->me.NewDiscreteStates(c, &info);
                f->me.EnterContinuousTimeMode(c);
            }
            log_clear();
            if (set_real(f, c, name, v) != fmi2OK) fail("%s: fmi2SetReal refused", what);
            log_clear();
            fmi2Status s = check_outputs(f, c, what);
            refused(s, what, name, text);
            if (s != fmi2Error) fail("%s: fmi2GetReal of the outputs answered %d", what, s);
            if (me) {
                double d[12], seed = 1;
                fmi2ValueReference unknown = vr_of(f, "pose_acc.z"), known = vr_of(f, "pose.z");
                log_clear();
                refused(f->me.GetDerivatives(c, d, 12), what, name, text);
                log_clear();
                f->me.SetTime(c, 0.1);
                refused(f->me.GetDerivatives(c, d, 12), what, "t = 0.1", "");
                log_clear();
                refused(f->f.GetDirectionalDerivative(c, &unknown, 1, &known, 1, &seed, d), what,
                        name, text);
            } else {
                log_clear();
                s = f->f.DoStep(c, 0.0, 1e-3, fmi2True);
                refused(s, what, name, text);
                if (s != fmi2Discard) fail("%s: fmi2DoStep answered %d", what, s);
            }
            f->f.FreeInstance(c);
        }
    }
    printf("  unreachable inputs refused in the closed loop (CS, ME) and the controller\n");
}

/* Item 3: the controller on the paper's path (trajectory.end.c = 0.4/0.6/0.9), its pose set to
 * its own reference at each step: a warning at initialization (a message, status Warning; the
 * call answers OK, since strict masters stop on a Warning status), then a refusal naming the
 * singularity when the pose crosses it (t = 0.766205 s), never a huge force with OK. */
static void item3_path_singularity(const char *dir) {
    const Fmu *f = fmu(dir, 2);
    if (!f) return;
    fmi2Component c = new_instance(f, 1);
    set_real(f, c, "trajectory.end.c1", 0.4);
    set_real(f, c, "trajectory.end.c2", 0.6);
    set_real(f, c, "trajectory.end.c3", 0.9);
    log_clear();
    fmi2Status s = f->f.ExitInitializationMode(c);
    if (s != fmi2OK || !strstr(g_log.text, "[1] planned path") || !strstr(g_log.text, "singularity"))
        fail("controller on the paper's path: ExitInitializationMode %d without the path warning: %.500s", s,
             g_log.text);
    const char *pose[6] = {"pose.x", "pose.y", "pose.z", "pose.c1", "pose.c2", "pose.c3"};
    const char *ref[6] = {"reference.x", "reference.y", "reference.z", "reference.c1",
                          "reference.c2", "reference.c3"};
    double r[6], prev[6];
    fmi2ValueReference pv[6], rv[6];
    for (int i = 0; i < 6; i++) pv[i] = vr_of(f, pose[i]), rv[i] = vr_of(f, ref[i]);
    double h = 1e-3, refused_at = -1;
    f->f.GetReal(c, rv, 6, prev);
    for (int k = 0; k < 1000; k++) {
        f->f.SetReal(c, pv, 6, prev);
        log_clear();
        s = f->f.GetReal(c, rv, 6, r);
        if (s != fmi2OK) {
            refused_at = k * h;
            refused(s, "controller at the path singularity", "singularity", "t = ");
            refused(s, "controller at the path singularity", "pose.c3", "=");
            break;
        }
        check_outputs(f, c, "controller on the paper's path");
        memcpy(prev, r, sizeof r);
        s = f->f.DoStep(c, k * h, h, fmi2True);
        if (s != fmi2OK) {
            refused_at = k * h;
            refused(s, "controller step at the path singularity", "singularity", "t = ");
            break;
        }
    }
    if (!(refused_at > 0.765 && refused_at < 0.770))
        fail("controller on the paper's path: refused at t = %g, expected just after 0.766205", refused_at);
    else
        printf("  controller refuses the path singularity at t = %.3f s\n", refused_at);
    f->f.FreeInstance(c);
}

/* Item 4: DoStep(0, 1e-14) then DoStep(1e-14, 1e-3), both accepted, in every FMU. */
static void item4_tiny_first_step(const char *dir) {
    for (int k = 0; k < 3; k++) {
        const Fmu *f = fmu(dir, k);
        if (!f) continue;
        fmi2Component c = new_instance(f, 1);
        accepted(f, c, f->f.ExitInitializationMode(c), "ExitInitializationMode");
        log_clear();
        accepted(f, c, f->f.DoStep(c, 0.0, 1e-14, fmi2True), "DoStep(0, 1e-14)");
        log_clear();
        accepted(f, c, f->f.DoStep(c, 1e-14, 1e-3, fmi2True), "DoStep(1e-14, 1e-3)");
        for (int i = 0; i < 5; i++)
            accepted(f, c, f->f.DoStep(c, 1e-14 + 1e-3 * (i + 1), 1e-3, fmi2True), "a later step");
        f->f.FreeInstance(c);
    }
}

/* Item 8: a logger that re-enters the instance: every nested call answers fmi2Error, a nested
 * FreeInstance frees nothing, and the instance goes on after the outer call. */
static const Fmu *g_reenter_fmu;
static int g_nested, g_nested_bad;
static void reenter(fmi2Component env, fmi2Status status, const char *msg) {
    (void)status;
    (void)msg;
    static int inside;
    if (inside || !env) return;
    inside = 1;
    const Fmu *f = g_reenter_fmu;
    double x;
    g_nested += 4; /* FreeInstance answers nothing: the calls after it show it freed nothing */
    if (f->f.DoStep(env, 0.0, 1e-3, fmi2True) != fmi2Error) g_nested_bad++;
    f->f.FreeInstance(env);
    if (get_real(f, env, f->vars[0].name, &x) != fmi2Error) g_nested_bad++;
    fmi2FMUstate st = NULL;
    if (f->f.GetFMUstate(env, &st) != fmi2Error) g_nested_bad++;
    inside = 0;
}

static fmi2Component g_current;
static void reenter_current(fmi2Component env, fmi2Status status, const char *msg) {
    (void)env;
    reenter(g_current, status, msg);
}

static void item8_reentry(const char *dir) {
    for (int k = 0; k < 3; k++) {
        const Fmu *f = fmu(dir, k);
        if (!f) continue;
        g_reenter_fmu = f;
        g_current = new_instance(f, 1);
        if (k != 1) { /* the paper's path: a warning (a message) at ExitInitializationMode */
            set_real(f, g_current, "trajectory.end.c1", 0.4);
            set_real(f, g_current, "trajectory.end.c2", 0.6);
            set_real(f, g_current, "trajectory.end.c3", 0.9);
        }
        g_log_hook = reenter_current;
        log_clear();
        fmi2Status s = f->f.ExitInitializationMode(g_current);
        /* the plant warns of nothing at initialization: a refused call logs an error */
        set_real(f, g_current, f->vars[0].name, NAN);
        double bad = NAN;
        fmi2ValueReference r = 999999;
        f->f.SetReal(g_current, &r, 1, &bad);
        g_log_hook = NULL;
        if (s != fmi2OK) fail("%s: re-entry: ExitInitializationMode %d", f->id, s);
        for (int i = 0; i < 10; i++)
            accepted(f, g_current, f->f.DoStep(g_current, 1e-3 * i, 1e-3, fmi2True),
                     "a step after the re-entering logger");
        f->f.FreeInstance(g_current);
    }
    if (g_nested == 0) fail("re-entry: the logger never re-entered");
    if (g_nested_bad) fail("re-entry: %d nested calls were not answered fmi2Error", g_nested_bad);
    printf("  %d nested calls from a re-entering logger, %d not refused\n", g_nested, g_nested_bad);
}

/* Issue 12, higher-order coupling: fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives
 * on the plant and the controller with bad arguments (NULL arrays with n = 1, an unknown value
 * reference, the wrong causality, order 0 and 3, NaN and Inf, the plant's jerk): each fmi2Error
 * with a message naming the argument or variable; then good calls, a step with finite outputs. */
static void coupling_derivatives(const char *dir) {
    for (int k = 1; k <= 2; k++) {
        const Fmu *f = fmu(dir, k);
        if (!f) return;
        const char *in = k == 1 ? "force[1]" : "pose.x", *out = k == 1 ? "pose.x" : "force[1]";
        fmi2Component c = new_instance(f, 1);
        accepted(f, c, f->f.ExitInitializationMode(c), f->id);
        fmi2ValueReference vin = vr_of(f, in), vout = vr_of(f, out), vbad = 999999;
        fmi2ValueReference vjerk = vr_of(f, "pose_rate.x");
        fmi2Integer one = 1, zero = 0, three = 3, two = 2;
        double x = 1.0, nan = NAN, inf = -INFINITY, d = 0.0;
        const struct {
            const fmi2ValueReference *vr;
            const fmi2Integer *order;
            const double *v;
            const char *name, *value;
        } set[] = {
            {NULL, &one, &x, "vr", "NULL"},      {&vin, NULL, &x, "order", "NULL"},
            {&vin, &one, NULL, "value", "NULL"}, {&vbad, &one, &x, "999999", "unknown"},
            {&vout, &one, &x, out, "causality"}, {&vin, &zero, &x, in, "order 0"},
            {&vin, &three, &x, in, "order 3"},   {&vin, &one, &nan, in, "NaN"},
            {&vin, &one, &inf, in, "-inf"},
        };
        for (size_t i = 0; i < sizeof set / sizeof *set; i++) {
            char what[128];
            snprintf(what, sizeof what, "%s: fmi2SetRealInputDerivatives %s %s", f->id,
                     set[i].name, set[i].value);
            log_clear();
            refused(f->f.SetRealInputDerivatives(c, set[i].vr, 1, set[i].order, set[i].v), what,
                    set[i].name, set[i].value);
        }
        const struct {
            const fmi2ValueReference *vr;
            const fmi2Integer *order;
            double *v;
            const char *name, *value;
        } get[] = {
            {NULL, &one, &d, "vr", "NULL"},      {&vout, NULL, &d, "order", "NULL"},
            {&vout, &one, NULL, "value", "NULL"}, {&vbad, &one, &d, "999999", "unknown"},
            {&vin, &one, &d, in, "causality"},   {&vout, &zero, &d, out, "order 0"},
            {&vout, &three, &d, out, "order 3"},
            {k == 1 ? &vjerk : &vout, &two, &d, k == 1 ? "pose_rate.x" : out, k == 1 ? "jerk" : "order 2"},
        };
        for (size_t i = 0; i < sizeof get / sizeof *get; i++) {
            char what[128];
            snprintf(what, sizeof what, "%s: fmi2GetRealOutputDerivatives %s %s", f->id,
                     get[i].name, get[i].value);
            log_clear();
            refused(f->f.GetRealOutputDerivatives(c, get[i].vr, 1, get[i].order, get[i].v), what,
                    get[i].name, get[i].value);
        }
        if (d != 0.0) fail("%s: a refused fmi2GetRealOutputDerivatives wrote %g", f->id, d);
        double rate = 10.0;
        accepted(f, c, f->f.SetRealInputDerivatives(c, &vin, 1, &one, &rate), f->id);
        accepted(f, c, f->f.DoStep(c, 0.0, 1e-3, fmi2True), f->id);
        accepted(f, c, f->f.GetRealOutputDerivatives(c, &vout, 1, &one, &d), f->id);
        if (!isfinite(d)) fail("%s: d/dt %s = %g", f->id, out, d);
        f->f.FreeInstance(c);
    }
    printf("  bad derivative calls refused in the plant and the controller\n");
}

static const Probe PROBES[] = {
    {"item7-absurd-parameters", item7_parameters, 0},
    {"items1-3-controller-inputs", items123_inputs, 0},
    {"items2-3-plant-inputs", items23_plant_inputs, 0},
    {"issue23-unreachable-inputs", unreachable_inputs, 0},
    {"item3-path-singularity", item3_path_singularity, 0},
    {"item4-tiny-first-step", item4_tiny_first_step, 0},
    {"item8-reentry", item8_reentry, 1},
    {"coupling-derivatives", coupling_derivatives, 0},
};

void probes_values(const Probe **list, int *n) {
    *list = PROBES;
    *n = sizeof PROBES / sizeof *PROBES;
}
