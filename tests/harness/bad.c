/* Bad arguments: each must be refused (fmi2Error, or the status the spec gives) with a log
 * message naming the argument / variable / value reference, never crash, and leave the
 * instance usable where the spec says so. */
#include <math.h>
#ifndef _WIN32
#include <sys/wait.h>
#include <unistd.h>
#endif
#include <stdlib.h>
#include <string.h>

#include "harness.h"

static long tried;

/* One bad input: `got` must equal `want`; for fmi2Error with an environment, a new error
 * message must have been logged containing `sub1` and `sub2` (if not NULL). */
static void check_one(const char *file, int line, const char *what, Env *env, int before,
                      fmi2Status got, fmi2Status want, const char *sub1, const char *sub2) {
    tried++;
    if (got != want) {
        failf(file, line, "%s: got %s, want %s (last log: %s)", what, status_name(got),
              status_name(want), env ? env->last : "-");
        return;
    }
    if (want == fmi2Error && env) {
        if (env->count_error <= before) {
            failf(file, line, "%s: fmi2Error without a logged message", what);
            return;
        }
        if ((sub1 && !strstr(env->last, sub1)) || (sub2 && !strstr(env->last, sub2)))
            failf(file, line, "%s: message \"%s\" does not name \"%s\"%s%s", what, env->last,
                  sub1 ? sub1 : "", sub2 ? " / " : "", sub2 ? sub2 : "");
    }
}

#define BAD(in, want, s1, s2, expr)                                                               \
    do {                                                                                          \
        int before_ = (in)->env.count_error;                                                      \
        fmi2Status got_ = (expr);                                                                 \
        check_one(__FILE__, __LINE__, #expr, &(in)->env, before_, got_, want, s1, s2);            \
    } while (0)

/* A call on a NULL / foreign component: fmi2Error, no one to log to. */
#define BAD_NOLOG(want, expr)                                                                     \
    check_one(__FILE__, __LINE__, #expr, NULL, 0, (expr), want, NULL, NULL)

static uint64_t fnv1a64(const unsigned char *p, size_t n) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 0x00000100000001b3ULL;
    }
    return h;
}

static void reseal(unsigned char *buf, size_t n) {
    uint64_t h = fnv1a64(buf, n - 8);
    for (int i = 0; i < 8; i++) buf[n - 8 + i] = (unsigned char)(h >> (8 * i));
}

static void bad_instantiate(void) {
    Env env = {0};
    fmi2CallbackFunctions cb = callbacks_for(&env);
    struct {
        const char *name;
        int type;
        const char *guid;
        const char *uri;
        const char *needle;
    } cases[] = {
        {NULL, fmi2CoSimulation, FMU_GUID, RESOURCE_URI, "instanceName"},
        {"", fmi2CoSimulation, FMU_GUID, RESOURCE_URI, "instanceName"},
        {"x", -1, FMU_GUID, RESOURCE_URI, "fmuType"},
        {"x", 7, FMU_GUID, RESOURCE_URI, "fmuType"},
        {"x", fmi2CoSimulation, "{00000000-0000-0000-0000-000000000000}", RESOURCE_URI, "fmuGUID"},
        {"x", fmi2CoSimulation, "", RESOURCE_URI, "fmuGUID"},
        {"x", fmi2CoSimulation, NULL, RESOURCE_URI, "fmuGUID"},
        /* the logger's message is a printf format: '%' in echoed input must arrive escaped,
         * so the formatted text holds it literally (and nothing reads missing varargs) */
        {"x", fmi2CoSimulation, "{%s%s%s%s%n%n}", RESOURCE_URI, "{%s%s%s%s%n%n}"},
    };
    /* An unusable fmuResourceLocation is a warning naming it, not a failure: the model needs
     * no resources. */
    const char *unusable[][2] = {
        {"http://example.com/resources", "fmuResourceLocation"},
#ifndef _WIN32 /* on Windows a UNC share, checked below */
        {"file://otherhost/tmp/resources", "fmuResourceLocation"},
#endif
        {"file:relative/resources", "fmuResourceLocation"},
        {"/tmp/plain/path", "fmuResourceLocation"},
        {"file:///tmp/bad%zzescape", "fmuResourceLocation"},
        {"", "fmuResourceLocation"},
        {"http://%s%n%d/", "http://%s%n%d/"},
    };
    for (size_t i = 0; i < sizeof unusable / sizeof unusable[0]; i++) {
        env_clear(&env);
        fmi2Component c = F.Instantiate("x", fmi2CoSimulation, FMU_GUID, unusable[i][0], &cb,
                                        fmi2False, fmi2True);
        tried++;
        if (!c) {
            failf(__FILE__, __LINE__, "fmi2Instantiate with fmuResourceLocation \"%s\" failed: %s",
                  unusable[i][0], env.last);
            continue;
        }
        if (env.last_status != fmi2Warning || !strstr(env.last, unusable[i][1]))
            failf(__FILE__, __LINE__, "fmuResourceLocation \"%s\": warning \"%s\" does not name %s",
                  unusable[i][0], env.last, unusable[i][1]);
        F.FreeInstance(c);
    }
#ifdef _WIN32
    /* Windows forms of a file URI (issue 9): drive letters, escapes, localhost, a UNC share;
     * each is taken as it is, without a warning. */
    const char *usable[] = {"file:///C:/a%20b/resources", "file:/C:/a/resources",
                            "file://localhost/C:/a/resources", "file://server/share/resources"};
    for (size_t i = 0; i < sizeof usable / sizeof usable[0]; i++) {
        env_clear(&env);
        fmi2Component c =
            F.Instantiate("x", fmi2CoSimulation, FMU_GUID, usable[i], &cb, fmi2False, fmi2True);
        tried++;
        CHECK(c && env.last_status != fmi2Warning && env.count_error == 0,
              "fmuResourceLocation \"%s\" not taken as it is: %s", usable[i], env.last);
        if (c) F.FreeInstance(c);
    }
#endif
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        env_clear(&env);
        fmi2Component c = F.Instantiate(cases[i].name, cases[i].type, cases[i].guid, cases[i].uri,
                                        &cb, fmi2False, fmi2False);
        tried++;
        if (c) {
            failf(__FILE__, __LINE__, "fmi2Instantiate case %zu (%s) was accepted", i,
                  cases[i].needle);
            F.FreeInstance(c);
        } else if (env.count_error == 0 || !strstr(env.last, cases[i].needle)) {
            failf(__FILE__, __LINE__, "fmi2Instantiate case %zu: message \"%s\" does not name %s",
                  i, env.last, cases[i].needle);
        }
    }
    /* functions = NULL: nothing to report to, must answer NULL */
    tried++;
    fmi2Component c = F.Instantiate("x", fmi2CoSimulation, FMU_GUID, RESOURCE_URI, NULL, fmi2False,
                                    fmi2False);
    CHECK(c == NULL, "fmi2Instantiate(functions = NULL) returned an instance");
    if (c) F.FreeInstance(c);
    /* logger = NULL with a bad GUID: no crash */
    fmi2CallbackFunctions nolog = {NULL, NULL, NULL, NULL, NULL};
    tried++;
    c = F.Instantiate("x", fmi2CoSimulation, "wrong", RESOURCE_URI, &nolog, fmi2False, fmi2True);
    CHECK(c == NULL, "fmi2Instantiate(bad GUID, logger NULL) returned an instance");
    if (c) F.FreeInstance(c);
    /* logger = NULL, valid: an instance whose errors go nowhere, without crashing */
    tried++;
    c = F.Instantiate("x", fmi2CoSimulation, FMU_GUID, RESOURCE_URI, &nolog, fmi2False, fmi2True);
    CHECK(c != NULL, "fmi2Instantiate(logger NULL) failed");
    if (c) {
        fmi2ValueReference vr = 9999;
        double x = 0;
        tried++;
        CHECK(F.GetReal(c, &vr, 1, &x) == fmi2Error, "GetReal in instantiated, no logger");
        F.FreeInstance(c);
    }
    /* fmuResourceLocation = NULL: the spec does not allow it; the layer accepts it (no
     * resources are needed). Either answer is fine, no crash. */
    tried++;
    env_clear(&env);
    c = F.Instantiate("x", fmi2CoSimulation, FMU_GUID, NULL, &cb, fmi2False, fmi2False);
    printf("  note: fmi2Instantiate(fmuResourceLocation = NULL) -> %s\n",
           c ? "accepted" : "refused");
    if (c) F.FreeInstance(c);
}

/* Every function that takes a component, with NULL and with a zeroed foreign block. */
static void bad_component(void) {
    static _Alignas(16) unsigned char foreign[1 << 16];
    void *cs[2] = {NULL, foreign};
    for (int k = 0; k < 2; k++) {
        fmi2Component c = cs[k];
        fmi2ValueReference vr = VR_KP;
        double x = 1.0;
        int i = 1;
        fmi2String sv = NULL;
        fmi2FMUstate st = NULL;
        size_t sz = 0;
        char byte = 0;
        fmi2Status stv;
        BAD_NOLOG(fmi2Error, F.SetDebugLogging(c, fmi2True, 0, NULL));
        F.FreeInstance(c);
        tried++;
        BAD_NOLOG(fmi2Error, F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0));
        BAD_NOLOG(fmi2Error, F.EnterInitializationMode(c));
        BAD_NOLOG(fmi2Error, F.ExitInitializationMode(c));
        BAD_NOLOG(fmi2Error, F.Terminate(c));
        BAD_NOLOG(fmi2Error, F.Reset(c));
        BAD_NOLOG(fmi2Error, F.GetReal(c, &vr, 1, &x));
        BAD_NOLOG(fmi2Error, F.GetInteger(c, &vr, 1, &i));
        BAD_NOLOG(fmi2Error, F.GetBoolean(c, &vr, 1, &i));
        BAD_NOLOG(fmi2Error, F.GetString(c, &vr, 1, &sv));
        BAD_NOLOG(fmi2Error, F.SetReal(c, &vr, 1, &x));
        BAD_NOLOG(fmi2Error, F.SetInteger(c, &vr, 1, &i));
        BAD_NOLOG(fmi2Error, F.SetBoolean(c, &vr, 1, &i));
        BAD_NOLOG(fmi2Error, F.SetString(c, &vr, 1, &sv));
        BAD_NOLOG(fmi2Error, F.GetFMUstate(c, &st));
        BAD_NOLOG(fmi2Error, F.SetFMUstate(c, st));
        BAD_NOLOG(fmi2Error, F.FreeFMUstate(c, &st));
        BAD_NOLOG(fmi2Error, F.SerializedFMUstateSize(c, st, &sz));
        BAD_NOLOG(fmi2Error, F.SerializeFMUstate(c, st, &byte, 1));
        BAD_NOLOG(fmi2Error, F.DeSerializeFMUstate(c, &byte, 1, &st));
        BAD_NOLOG(fmi2Error, F.GetDirectionalDerivative(c, &vr, 1, &vr, 1, &x, &x));
        BAD_NOLOG(fmi2Error, F.SetRealInputDerivatives(c, &vr, 1, &i, &x));
        BAD_NOLOG(fmi2Error, F.GetRealOutputDerivatives(c, &vr, 1, &i, &x));
        BAD_NOLOG(fmi2Error, F.DoStep(c, 0.0, 1e-3, fmi2True));
        BAD_NOLOG(fmi2Error, F.CancelStep(c));
        BAD_NOLOG(fmi2Error, F.GetStatus(c, fmi2DoStepStatus, &stv));
        BAD_NOLOG(fmi2Error, F.GetRealStatus(c, fmi2LastSuccessfulTime, &x));
        BAD_NOLOG(fmi2Error, F.GetIntegerStatus(c, fmi2DoStepStatus, &i));
        BAD_NOLOG(fmi2Error, F.GetBooleanStatus(c, fmi2Terminated, &i));
        BAD_NOLOG(fmi2Error, F.GetStringStatus(c, fmi2PendingStatus, &sv));
    }
}

static double get1(Inst *in, fmi2ValueReference vr) {
    double x = NAN;
    CHECK(F.GetReal(in->c, &vr, 1, &x) == fmi2OK, "GetReal(%u) failed: %s", vr, in->env.last);
    return x;
}

static void bad_values(void) {
    Inst *in = calloc(1, sizeof *in);
    char vrtext[64];
    CHECK(inst_new(in, "bad", 0) == 0, "instantiate");
    fmi2Component c = in->c;

    /* --- instantiated: logging categories, experiment setup --- */
    fmi2String nullcat[1] = {NULL};
    fmi2String unknowncat[2] = {"logAll", "noSuchCategory"};
    fmi2String formatcat[1] = {"%s%n%s%n"};
    BAD(in, fmi2Error, "categories", NULL, F.SetDebugLogging(c, fmi2True, 1, NULL));
    BAD(in, fmi2Error, "categories[0]", NULL, F.SetDebugLogging(c, fmi2True, 1, nullcat));
    BAD(in, fmi2Error, "noSuchCategory", NULL, F.SetDebugLogging(c, fmi2True, 2, unknowncat));
    BAD(in, fmi2Error, "%s%n%s%n", NULL, F.SetDebugLogging(c, fmi2True, 1, formatcat));
    BAD(in, fmi2OK, NULL, NULL, F.SetDebugLogging(c, fmi2False, 0, NULL));
    BAD(in, fmi2Error, "startTime", NULL, F.SetupExperiment(c, fmi2False, 0, NAN, fmi2False, 0));
    BAD(in, fmi2Error, "startTime", NULL,
        F.SetupExperiment(c, fmi2False, 0, INFINITY, fmi2False, 0));
    BAD(in, fmi2Error, "tolerance", NULL, F.SetupExperiment(c, fmi2True, -1e-6, 0, fmi2False, 0));
    BAD(in, fmi2Error, "tolerance", NULL, F.SetupExperiment(c, fmi2True, NAN, 0, fmi2False, 0));
    BAD(in, fmi2Error, "tolerance", NULL, F.SetupExperiment(c, fmi2True, 0.0, 0, fmi2False, 0));
    BAD(in, fmi2Error, "stopTime", NULL, F.SetupExperiment(c, fmi2False, 0, 1.0, fmi2True, 0.5));
    BAD(in, fmi2Error, "stopTime", NULL,
        F.SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, INFINITY));
    BAD(in, fmi2Error, "stopTime", NULL, F.SetupExperiment(c, fmi2False, 0, 0.0, fmi2True, NAN));

    /* --- NULL arrays with nvr > 0, nvr = 0 with NULL arrays (OK) --- */
    fmi2ValueReference vr1 = VR_KP;
    double x1 = 2000.0;
    int i1 = 1;
    fmi2String s1 = "x";
    BAD(in, fmi2Error, "vr", "NULL", F.SetReal(c, NULL, 1, &x1));
    /* StewartPlatform.fmu claims no input or output derivatives: bad arguments (NULL arrays,
     * order 0, an unknown reference, NaN) are refused as unsupported, no pointer read (the
     * plant and the controller check them: tests/hostile, probe coupling-derivatives). */
    fmi2Integer order0 = 0;
    fmi2ValueReference vr_unknown = 999999;
    double nan1 = NAN;
    BAD(in, fmi2Error, "fmi2SetRealInputDerivatives", "not supported",
        F.SetRealInputDerivatives(c, NULL, 1, NULL, NULL));
    BAD(in, fmi2Error, "fmi2SetRealInputDerivatives", "canInterpolateInputs",
        F.SetRealInputDerivatives(c, &vr_unknown, 1, &order0, &nan1));
    BAD(in, fmi2Error, "fmi2GetRealOutputDerivatives", "not allowed in state instantiated",
        F.GetRealOutputDerivatives(c, NULL, 1, NULL, NULL));
    BAD(in, fmi2Error, "value", "NULL", F.SetReal(c, &vr1, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.SetInteger(c, NULL, 1, &i1));
    BAD(in, fmi2Error, "value", "NULL", F.SetInteger(c, &vr1, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.SetBoolean(c, NULL, 1, &i1));
    BAD(in, fmi2Error, "value", "NULL", F.SetBoolean(c, &vr1, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.SetString(c, NULL, 1, &s1));
    BAD(in, fmi2Error, "value", "NULL", F.SetString(c, &vr1, 1, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.SetReal(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.SetInteger(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.SetBoolean(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.SetString(c, NULL, 0, NULL));

    /* --- unknown value references and wrong types --- */
    fmi2ValueReference unknown[] = {N_VARS, 1000, 0x7fffffffu, 0xffffffffu};
    for (size_t k = 0; k < sizeof unknown / sizeof unknown[0]; k++) {
        snprintf(vrtext, sizeof vrtext, "%u", unknown[k]);
        BAD(in, fmi2Error, "unknown value reference", vrtext, F.SetReal(c, &unknown[k], 1, &x1));
        BAD(in, fmi2Error, "unknown value reference", vrtext,
            F.SetInteger(c, &unknown[k], 1, &i1));
        BAD(in, fmi2Error, "unknown value reference", vrtext,
            F.SetBoolean(c, &unknown[k], 1, &i1));
        BAD(in, fmi2Error, "unknown value reference", vrtext, F.SetString(c, &unknown[k], 1, &s1));
    }
    fmi2ValueReference vr_int = VR_MODE, vr_real = VR_MASS, vr_out = VR_OUT_FIRST;
    /* The value references as the messages print them (from the generated header). */
    char t_mode[16], t_mass[16], t_out[16], t_form[16], t_fl[16], t_sp[16];
    snprintf(t_mode, sizeof t_mode, "%u", (unsigned)VR_MODE);
    snprintf(t_mass, sizeof t_mass, "%u", (unsigned)VR_MASS);
    snprintf(t_out, sizeof t_out, "%u", (unsigned)VR_OUT_FIRST);
    snprintf(t_form, sizeof t_form, "%u", (unsigned)VR_FORMULATION);
    snprintf(t_fl, sizeof t_fl, "%u", (unsigned)VR_FORCE_LIMIT);
    snprintf(t_sp, sizeof t_sp, "%u", (unsigned)VR_SAMPLE_PERIOD);
    BAD(in, fmi2Error, "unknown value reference", t_mode, F.SetReal(c, &vr_int, 1, &x1));
    BAD(in, fmi2Error, "unknown value reference", t_mass, F.SetInteger(c, &vr_real, 1, &i1));
    BAD(in, fmi2Error, "unknown value reference", t_mass, F.SetBoolean(c, &vr_real, 1, &i1));
    BAD(in, fmi2Error, "pose.x", t_out, F.SetReal(c, &vr_out, 1, &x1));
    /* Integer range: control.mode is 1..3, model.formulation 1..2 */
    int badmode[] = {0, 4, -1, 2147483647}, badform[] = {0, 3, -1, 2147483647};
    for (size_t k = 0; k < 4; k++) {
        fmi2ValueReference m = VR_MODE, f = VR_FORMULATION;
        BAD(in, fmi2Error, "control.mode", t_mode, F.SetInteger(c, &m, 1, &badmode[k]));
        BAD(in, fmi2Error, "model.formulation", t_form, F.SetInteger(c, &f, 1, &badform[k]));
    }
    /* min = 0 */
    fmi2ValueReference vr_fl = VR_FORCE_LIMIT, vr_sp = VR_SAMPLE_PERIOD;
    double neg = -1.0;
    BAD(in, fmi2Error, "control.force_limit", t_fl, F.SetReal(c, &vr_fl, 1, &neg));
    BAD(in, fmi2Error, "control.sample_period", t_sp, F.SetReal(c, &vr_sp, 1, &neg));

    /* --- initializationMode: getters, NaN / Inf for every Real parameter --- */
    CHECK(F.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK, "setup");
    CHECK(F.EnterInitializationMode(c) == fmi2OK, "enter");
    double xv = 0;
    fmi2String sv = NULL;
    fmi2ValueReference vb = 5;
    BAD(in, fmi2Error, "vr", "NULL", F.GetReal(c, NULL, 1, &xv));
    BAD(in, fmi2Error, "value", "NULL", F.GetReal(c, &vr1, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.GetInteger(c, NULL, 1, &i1));
    BAD(in, fmi2Error, "value", "NULL", F.GetInteger(c, &vr_int, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.GetBoolean(c, NULL, 1, &i1));
    BAD(in, fmi2Error, "value", "NULL", F.GetBoolean(c, &vb, 1, NULL));
    BAD(in, fmi2Error, "vr", "NULL", F.GetString(c, NULL, 1, &sv));
    BAD(in, fmi2Error, "value", "NULL", F.GetString(c, &vb, 1, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.GetReal(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.GetInteger(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.GetBoolean(c, NULL, 0, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.GetString(c, NULL, 0, NULL));
    for (size_t k = 0; k < sizeof unknown / sizeof unknown[0]; k++) {
        snprintf(vrtext, sizeof vrtext, "%u", unknown[k]);
        BAD(in, fmi2Error, "unknown value reference", vrtext, F.GetReal(c, &unknown[k], 1, &xv));
        BAD(in, fmi2Error, "unknown value reference", vrtext,
            F.GetInteger(c, &unknown[k], 1, &i1));
    }
    BAD(in, fmi2Error, "unknown value reference", t_mode, F.GetReal(c, &vr_int, 1, &xv));
    BAD(in, fmi2Error, "unknown value reference", t_mass, F.GetInteger(c, &vr_real, 1, &i1));
    BAD(in, fmi2Error, "unknown value reference", "5", F.GetBoolean(c, &vb, 1, &i1));
    BAD(in, fmi2Error, "unknown value reference", "5", F.GetString(c, &vb, 1, &sv));
    /* a good VR next to an unknown one: the whole call is refused */
    fmi2ValueReference mixed[2] = {VR_KP, 500};
    double mixedv[2] = {-7.0, -7.0};
    BAD(in, fmi2Error, "500", NULL, F.GetReal(c, mixed, 2, mixedv));

    double nonfinite[3] = {NAN, INFINITY, -INFINITY};
    for (int p = 0; p < N_REAL_PARAMS; p++) {
        fmi2ValueReference vr = REAL_PARAMS[p];
        double before = get1(in, vr);
        snprintf(vrtext, sizeof vrtext, "value reference %u", vr);
        for (int k = 0; k < 3; k++) {
            char what[128];
            snprintf(what, sizeof what, "SetReal(%s = %g)", VAR_NAMES[vr], nonfinite[k]);
            int b = in->env.count_error;
            fmi2Status got = F.SetReal(c, &vr, 1, &nonfinite[k]);
            check_one(__FILE__, __LINE__, what, &in->env, b, got, fmi2Error, VAR_NAMES[vr],
                      vrtext);
        }
        double after = get1(in, vr);
        CHECK(memcmp(&before, &after, sizeof before) == 0,
              "%s changed by a refused SetReal: %g -> %g", VAR_NAMES[vr], before, after);
    }
    /* a batch whose second value is bad: nothing of it is applied */
    fmi2ValueReference batch[2] = {VR_KP, VR_KV};
    double batchv[2] = {2500.0, NAN};
    double kp_before = get1(in, VR_KP);
    BAD(in, fmi2Error, "control.kv", NULL, F.SetReal(c, batch, 2, batchv));
    CHECK(get1(in, VR_KP) == kp_before, "a refused SetReal batch applied its first value");
    /* and the instance is still usable: a good SetReal, initialization and a run */
    double kp = 2100.0;
    CHECK(F.SetReal(c, &vr1, 1, &kp) == fmi2OK, "good SetReal after bad ones: %s", in->env.last);
    CHECK(get1(in, VR_KP) == 2100.0, "good SetReal not applied");
    CHECK(is_ok(F.ExitInitializationMode(c)), "exit after bad inputs: %s", in->env.last);

    /* --- stepComplete: step size, communication point, fixed parameters --- */
    double t = 0.0, h = 1e-3;
    for (int k = 0; k < 10; k++, t = (k)*h)
        CHECK(is_ok(F.DoStep(c, t, h, fmi2True)), "step %d: %s", k, in->env.last);
    double badh[] = {0.0, -1e-3, -0.0, NAN, INFINITY, -INFINITY};
    for (size_t k = 0; k < sizeof badh / sizeof badh[0]; k++)
        BAD(in, fmi2Error, "communicationStepSize", NULL, F.DoStep(c, t, badh[k], fmi2True));
    double badt[] = {t + 0.5, t - h, t + h, -1.0, NAN, INFINITY, 1e300};
    for (size_t k = 0; k < sizeof badt / sizeof badt[0]; k++)
        BAD(in, fmi2Error, "currentCommunicationPoint", NULL, F.DoStep(c, badt[k], h, fmi2True));
    CHECK(is_ok(F.DoStep(c, t, h, fmi2True)), "good DoStep after bad ones: %s", in->env.last);
    t += h;
    double lst = -1;
    CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, &lst) == fmi2OK &&
              fabs(lst - t) < 1e-12,
          "last successful time %g, want %g", lst, t);
    for (int p = 0; p < N_REAL_PARAMS; p += 7) {
        fmi2ValueReference vr = REAL_PARAMS[p];
        double v = get1(in, vr);
        BAD(in, fmi2Error, VAR_NAMES[vr], "fixed", F.SetReal(c, &vr, 1, &v));
    }
    fmi2ValueReference m = VR_MODE;
    int two = 2;
    BAD(in, fmi2Error, "control.mode", "fixed", F.SetInteger(c, &m, 1, &two));
    BAD(in, fmi2Error, "pose.x", "cannot be set", F.SetReal(c, &vr_out, 1, &x1));

    /* status queries */
    double rv;
    int iv;
    fmi2Status stv;
    BAD(in, fmi2Error, "value", "NULL", F.GetRealStatus(c, fmi2LastSuccessfulTime, NULL));
    BAD(in, fmi2Error, "value", "NULL", F.GetBooleanStatus(c, fmi2Terminated, NULL));
    BAD(in, fmi2Error, "value", "NULL", F.GetStatus(c, fmi2DoStepStatus, NULL));
    BAD(in, fmi2Error, "value", "NULL", F.GetIntegerStatus(c, fmi2DoStepStatus, NULL));
    BAD(in, fmi2Error, "value", "NULL", F.GetStringStatus(c, fmi2PendingStatus, NULL));
    BAD(in, fmi2Error, "fmi2DoStepStatus", NULL, F.GetRealStatus(c, fmi2DoStepStatus, &rv));
    BAD(in, fmi2Error, "99", NULL, F.GetRealStatus(c, 99, &rv));
    BAD(in, fmi2Error, "-1", NULL, F.GetBooleanStatus(c, -1, &iv));
    BAD(in, fmi2Error, "fmi2LastSuccessfulTime", NULL,
        F.GetBooleanStatus(c, fmi2LastSuccessfulTime, &iv));
    BAD(in, fmi2Error, "fmi2GetStatus", NULL, F.GetStatus(c, fmi2PendingStatus, &stv));

    /* --- FMU states --- */
    static _Alignas(16) unsigned char foreign[1 << 12];
    fmi2FMUstate st = NULL, fst = (fmi2FMUstate)foreign, nullst = NULL;
    size_t size = 0;
    BAD(in, fmi2Error, "FMUstate", "NULL", F.GetFMUstate(c, NULL));
    BAD(in, fmi2Error, "FMUstate", "NULL", F.SetFMUstate(c, NULL));
    BAD(in, fmi2Error, "FMUstate", "NULL", F.FreeFMUstate(c, NULL));
    BAD(in, fmi2OK, NULL, NULL, F.FreeFMUstate(c, &nullst)); /* *FMUstate NULL: ignored */
    BAD(in, fmi2Error, "FMUstate", "not made by this instance", F.SetFMUstate(c, fst));
    BAD(in, fmi2Error, "FMUstate", "not made by this instance", F.FreeFMUstate(c, &fst));
    BAD(in, fmi2Error, "FMUstate", "not made by this instance", F.GetFMUstate(c, &fst));
    BAD(in, fmi2Error, "FMUstate", NULL, F.SerializedFMUstateSize(c, fst, &size));
    CHECK(F.GetFMUstate(c, &st) == fmi2OK && st, "GetFMUstate: %s", in->env.last);
    BAD(in, fmi2Error, "FMUstate", "NULL", F.SerializedFMUstateSize(c, NULL, &size));
    BAD(in, fmi2Error, "size", "NULL", F.SerializedFMUstateSize(c, st, NULL));
    CHECK(F.SerializedFMUstateSize(c, st, &size) == fmi2OK && size > 130, "size %zu", size);
    unsigned char *buf = malloc(size + 16), *work = malloc(size + 16);
    BAD(in, fmi2Error, "serializedState", "NULL", F.SerializeFMUstate(c, st, NULL, size));
    BAD(in, fmi2Error, "FMUstate", "NULL", F.SerializeFMUstate(c, NULL, (char *)buf, size));
    BAD(in, fmi2Error, "size", NULL, F.SerializeFMUstate(c, st, (char *)buf, size - 1));
    BAD(in, fmi2Error, "size", NULL, F.SerializeFMUstate(c, st, (char *)buf, 0));
    CHECK(F.SerializeFMUstate(c, st, (char *)buf, size) == fmi2OK, "serialize");
    fmi2FMUstate st2 = NULL;
    BAD(in, fmi2Error, "serializedState", "NULL", F.DeSerializeFMUstate(c, NULL, size, &st2));
    BAD(in, fmi2Error, "FMUstate", "NULL", F.DeSerializeFMUstate(c, (char *)buf, size, NULL));
    BAD(in, fmi2Error, "FMUstate", "not made", F.DeSerializeFMUstate(c, (char *)buf, size, &fst));
    /* truncated */
    size_t cuts[] = {0, 1, 7, 8, 12, 15, 16, 20, 54, 55, 122, 130, size / 2, size - 9, size - 8,
                     size - 1};
    for (size_t k = 0; k < sizeof cuts / sizeof cuts[0]; k++) {
        memcpy(work, buf, size);
        char what[96];
        snprintf(what, sizeof what, "DeSerialize(truncated to %zu of %zu bytes)", cuts[k], size);
        int b = in->env.count_error;
        fmi2Status got = F.DeSerializeFMUstate(c, (char *)work, cuts[k], &st2);
        check_one(__FILE__, __LINE__, what, &in->env, b, got, fmi2Error,
                  "fmi2DeSerializeFMUstate", "serialized state");
        CHECK(st2 == NULL, "a refused DeSerialize changed *FMUstate");
    }
    /* one byte too many */
    memcpy(work, buf, size);
    work[size] = 0;
    BAD(in, fmi2Error, "serialized state", NULL,
        F.DeSerializeFMUstate(c, (char *)work, size + 1, &st2));
    /* a bit flipped: at every position of the header and spread over the payload */
    long flips = 0;
    for (size_t pos = 0; pos < size; pos += (pos < 160 ? 1 : (size / 64 + 1))) {
        for (int bit = 0; bit < 8; bit += 3) {
            memcpy(work, buf, size);
            work[pos] ^= (unsigned char)(1u << bit);
            int b = in->env.count_error;
            fmi2Status got = F.DeSerializeFMUstate(c, (char *)work, size, &st2);
            char what[96];
            snprintf(what, sizeof what, "DeSerialize(bit %d of byte %zu flipped)", bit, pos);
            check_one(__FILE__, __LINE__, what, &in->env, b, got, fmi2Error,
                      "fmi2DeSerializeFMUstate", "serialized state");
            CHECK(st2 == NULL, "a refused DeSerialize changed *FMUstate");
            if (st2) F.FreeFMUstate(c, &st2);
            flips++;
        }
    }
    /* Content errors behind a valid checksum (resealed). Offsets from the byte format
     * documented in fmi/src/state.rs: magic 8 | version 4 | GUID len 4 + 38 | state u8 @54
     * | ... | payload length u64 @98 | payload | FNV-1a 64 (format version 2). */
    struct {
        size_t off;
        unsigned char val;
        const char *needle;
    } sealed[] = {
        {8, 3, "version"},             /* version 3 */
        {12, 37, "GUID"},              /* GUID length */
        {12 + 4 + 5, 'X', "GUID"},     /* a GUID character */
        {54, 9, "state"},              /* state byte out of range */
        {54 + 1 + 8, 2, "flag"},       /* stop-time flag = 2 */
        {98 + 7, 0x40, "truncated"},   /* huge payload length */
        {98, 1, "serialized state"},   /* payload length off by one */
    };
    for (size_t k = 0; k < sizeof sealed / sizeof sealed[0]; k++) {
        memcpy(work, buf, size);
        work[sealed[k].off] = sealed[k].val;
        reseal(work, size);
        char what[96];
        snprintf(what, sizeof what, "DeSerialize(resealed, byte %zu = %u)", sealed[k].off,
                 sealed[k].val);
        int b = in->env.count_error;
        fmi2Status got = F.DeSerializeFMUstate(c, (char *)work, size, &st2);
        check_one(__FILE__, __LINE__, what, &in->env, b, got, fmi2Error, "serialized state",
                  sealed[k].needle);
        if (st2) F.FreeFMUstate(c, &st2);
    }
    /* a resealed snapshot in a state no snapshot can be taken in (stepInProgress = 3, fatal = 8)
     * would leave an instance that can never be freed: it must be refused */
    for (int sv2 = 3; sv2 <= 8; sv2 += 5) {
        memcpy(work, buf, size);
        work[54] = (unsigned char)sv2;
        reseal(work, size);
        fmi2Status got = F.DeSerializeFMUstate(c, (char *)work, size, &st2);
        tried++;
        CHECK(got == fmi2Error, "DeSerialize accepted a resealed state in machine state %d (%s)", sv2,
              status_name(got));
        if (got == fmi2OK && st2) F.FreeFMUstate(c, &st2);
    }
    /* the valid bytes still work: deserialize, set, step */
    CHECK(F.DeSerializeFMUstate(c, (char *)buf, size, &st2) == fmi2OK && st2, "deserialize: %s",
          in->env.last);
    CHECK(F.SetFMUstate(c, st2) == fmi2OK, "SetFMUstate(deserialized): %s", in->env.last);
    CHECK(is_ok(F.DoStep(c, t, h, fmi2True)), "DoStep after SetFMUstate: %s", in->env.last);
    F.FreeFMUstate(c, &st2);
    F.FreeFMUstate(c, &st);

    /* --- terminated: setters refused --- */
    CHECK(F.Terminate(c) == fmi2OK, "terminate");
    BAD(in, fmi2Error, "fmi2SetReal", "terminated", F.SetReal(c, &vr1, 1, &kp));
    BAD(in, fmi2Error, "fmi2DoStep", "terminated", F.DoStep(c, t + h, h, fmi2True));
    printf("  %ld single-bit corruptions of a %zu-byte serialized state refused\n", flips, size);
    free(buf);
    free(work);
    inst_free(in);
    free(in);
}

/* A payload holding a NaN parameter behind a valid checksum: refused like fmi2SetReal would,
 * with a message naming the parameter. */
static void nan_payload(void) {
    Inst *in = calloc(1, sizeof *in);
    inst_new(in, "payload", 0);
    fmi2FMUstate st = NULL, st2 = NULL;
    size_t size = 0;
    F.GetFMUstate(in->c, &st);
    F.SerializedFMUstateSize(in->c, st, &size);
    unsigned char *buf = malloc(size);
    F.SerializeFMUstate(in->c, st, (char *)buf, size);
    /* the payload starts at 106: the Real parameters in VR order; platform.mass is VR 4 */
    double nan = NAN;
    memcpy(buf + 106 + 8 * VR_MASS, &nan, 8);
    reseal(buf, size);
    fmi2Status got = F.DeSerializeFMUstate(in->c, (char *)buf, size, &st2);
    tried++;
    CHECK(got == fmi2Error && strstr(in->env.last, "platform.mass"),
          "DeSerialize of a state with platform.mass = NaN: %s (%s)", status_name(got),
          in->env.last);
    if (got == fmi2OK && st2) F.FreeFMUstate(in->c, &st2);
    F.FreeFMUstate(in->c, &st);
    free(buf);
    inst_free(in);
    free(in);
}

/* A huge but finite step size past stopTime must be refused, and come back at once (with a
 * 2 s limit, so that a hang fails instead of stalling the harness: in a child process on POSIX,
 * under the watchdog on Windows). */
static int huge_case(double h) {
    Inst in = {0};
    if (inst_new(&in, "huge", 0)) return 2;
    F.SetupExperiment(in.c, fmi2False, 0, 0, fmi2True, 1.0);
    F.EnterInitializationMode(in.c);
    F.ExitInitializationMode(in.c);
    fmi2Status s = F.DoStep(in.c, 0.0, h, fmi2True);
    int rc = s == fmi2Error && strstr(in.env.last, "stopTime") ? 0 : 1;
    inst_free(&in);
    return rc;
}

#ifdef _WIN32
static void huge_hang(void) {
    fprintf(stderr, "FAIL bad: fmi2DoStep with a huge step size hangs\n");
    _exit(3);
}
#endif

static void huge_step(void) {
    static const double hs[2] = {1e6, 1e300};
    for (int k = 0; k < 2; k++) {
        fflush(stdout);
#ifdef _WIN32
        watchdog_arm(2, huge_hang);
        int rc = huge_case(hs[k]);
        watchdog_arm(0, NULL);
        tried++;
        CHECK(rc == 0,
              "fmi2DoStep(0, h = %g) with stopTime = 1: not refused with a message naming stopTime",
              hs[k]);
#else
        pid_t pid = fork();
        if (pid == 0) {
            alarm(2);
            _exit(huge_case(hs[k]));
        }
        int status = 0;
        waitpid(pid, &status, 0);
        tried++;
        CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0,
              "fmi2DoStep(0, h = %g) with stopTime = 1: not refused with a message naming stopTime "
              "(%s %d)",
              hs[k], WIFSIGNALED(status) ? "signal" : "exit",
              WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
#endif
    }
}

int run_bad(long *out) {
    long f0 = g_failures;
    tried = 0;
    bad_instantiate();
    bad_component();
    bad_values();
    nan_payload();
    huge_step();
    *out = tried;
    printf("bad inputs: %ld tried, %ld refused wrongly or without a proper message\n", tried,
           g_failures - f0);
    return g_failures > f0;
}
