/* The Model Exchange harness: dlopens an FMU's binary like an importer and drives its ME
 * functions (FMI 2.0.5 §3.2). Written for this project from the text of the standard.
 *
 *   me DIR table       every ME function in every ME state against the §3.2.3 table
 *   me DIR bad         NULL arguments, nx/ni mismatches, non-finite states and times
 *   me DIR random S N  N random calls (seed S) against a model of the state machine
 *   me DIR run         Euler over 0.2 s with the time events of a sampled law; FMU states
 *   me DIR cs-only     a CS-only FMU (the controller): ME refused, every ME symbol answers Error
 *
 * DIR is an unzipped FMU. The GUID and the model identifier are read from its
 * modelDescription.xml, the number of states from ModelStructure/Derivatives and the event
 * indicators from numberOfEventIndicators: no value reference or count is written here.
 * Exit 0 when every check passed. */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../fmi2.h"

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

typedef struct {
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*CompletedIntegratorStep)(fmi2Component, fmi2Boolean, fmi2Boolean *, fmi2Boolean *);
    fmi2Status (*SetTime)(fmi2Component, fmi2Real);
    fmi2Status (*SetContinuousStates)(fmi2Component, const fmi2Real[], size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi2Component, fmi2Real[], size_t);
} Api;

static Api api;
static char guid[128], model[128];
static size_t nx, ni;
static int failures, checks, errors_logged;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env, (void)name, (void)category, (void)message;
    if (status >= fmi2Error) errors_logged++;
}
static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void check(int ok, const char *fmt, ...) {
    checks++;
    if (ok) return;
    failures++;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL: ");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

/* The value of attribute `key` of the first element `elem` in `xml`, or "" */
static void attribute(const char *xml, const char *elem, const char *key, char *out, size_t n) {
    out[0] = 0;
    const char *e = strstr(xml, elem);
    if (!e) return;
    char pat[64];
    snprintf(pat, sizeof pat, "%s=\"", key);
    const char *a = strstr(e, pat);
    if (!a) return;
    a += strlen(pat);
    size_t k = 0;
    while (a[k] && a[k] != '"' && k + 1 < n) out[k] = a[k], k++;
    out[k] = 0;
}

static char xml[1 << 20];

/* The value reference of the ScalarVariable `name`, or -1. */
static long vr_of(const char *name) {
    char pat[256], value[32];
    snprintf(pat, sizeof pat, "name=\"%s\"", name);
    const char *p = strstr(xml, pat);
    if (!p) return -1;
    attribute(p, pat, "valueReference", value, sizeof value);
    return value[0] ? atol(value) : -1;
}

static void *load(const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) { perror(path); exit(2); }
    size_t len = fread(xml, 1, sizeof xml - 1, f);
    fclose(f);
    xml[len] = 0;
    char count[32];
    attribute(xml, "<fmiModelDescription", "guid", guid, sizeof guid);
    attribute(xml, "<CoSimulation", "modelIdentifier", model, sizeof model);
    attribute(xml, "<fmiModelDescription", "numberOfEventIndicators", count, sizeof count);
    ni = (size_t)atoi(count);
    const char *d = strstr(xml, "<Derivatives>"), *end = d ? strstr(d, "</Derivatives>") : NULL;
    nx = 0;
    for (const char *p = d; p && p < end && (p = strstr(p + 1, "<Unknown")) && p < end;) nx++;
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, model);
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); exit(2); }
#define SYM(name)                                                                   \
    do {                                                                            \
        *(void **)&api.name = dlsym(lib, "fmi2" #name);                             \
        if (!api.name) { fprintf(stderr, "missing symbol fmi2%s\n", #name); exit(1); } \
    } while (0)
    SYM(Instantiate); SYM(FreeInstance); SYM(SetupExperiment); SYM(EnterInitializationMode);
    SYM(ExitInitializationMode); SYM(Terminate); SYM(Reset); SYM(SetReal); SYM(GetFMUstate); SYM(SetFMUstate);
    SYM(FreeFMUstate); SYM(SerializedFMUstateSize); SYM(SerializeFMUstate); SYM(DeSerializeFMUstate);
    SYM(EnterEventMode); SYM(NewDiscreteStates); SYM(EnterContinuousTimeMode);
    SYM(CompletedIntegratorStep); SYM(SetTime); SYM(SetContinuousStates); SYM(GetDerivatives);
    SYM(GetEventIndicators); SYM(GetContinuousStates); SYM(GetNominalsOfContinuousStates);
    return lib;
}

enum { INSTANTIATED, INIT, EVENT, CONTINUOUS, TERMINATED, NSTATES };
static const char *state_names[] = {"instantiated", "initializationMode", "eventMode",
                                    "continuousTimeMode", "terminated"};
#define B(s) (1u << (s))

static fmi2Component make(void) {
    fmi2Component c = api.Instantiate("me", fmi2ModelExchange, guid, NULL, &callbacks, 0, 0);
    if (!c) { fprintf(stderr, "fmi2Instantiate(fmi2ModelExchange) returned NULL\n"); exit(1); }
    return c;
}

/* An instance driven into state s. */
static fmi2Component in_state(int s) {
    fmi2Component c = make();
    if (s >= INIT) { api.SetupExperiment(c, 0, 0, 0, 0, 0); api.EnterInitializationMode(c); }
    if (s >= EVENT) check(api.ExitInitializationMode(c) <= fmi2Warning, "exitInitializationMode");
    if (s == CONTINUOUS) api.EnterContinuousTimeMode(c);
    if (s == TERMINATED) api.Terminate(c);
    return c;
}

static double x0[64], buf[64];

/* One ME call by number, with valid arguments; its allowed states (§3.2.3). */
typedef struct { const char *name; unsigned allowed; } Row;
static const Row rows[] = {
    {"EnterEventMode", B(EVENT) | B(CONTINUOUS)},
    {"NewDiscreteStates", B(EVENT)},
    {"EnterContinuousTimeMode", B(EVENT)},
    {"CompletedIntegratorStep", B(CONTINUOUS)},
    {"SetTime", B(EVENT) | B(CONTINUOUS)},
    {"SetContinuousStates", B(CONTINUOUS)},
    {"GetDerivatives", B(EVENT) | B(CONTINUOUS) | B(TERMINATED)},
    {"GetEventIndicators", B(INIT) | B(EVENT) | B(CONTINUOUS) | B(TERMINATED)},
    {"GetContinuousStates", B(INIT) | B(EVENT) | B(CONTINUOUS) | B(TERMINATED)},
    {"GetNominalsOfContinuousStates", B(INSTANTIATED) | B(EVENT) | B(CONTINUOUS) | B(TERMINATED)},
    {"Terminate", B(EVENT) | B(CONTINUOUS)},
};
enum { NROWS = sizeof rows / sizeof rows[0] };

static fmi2Status call(fmi2Component c, int k, double t) {
    fmi2EventInfo info;
    fmi2Boolean a, b;
    switch (k) {
    case 0: return api.EnterEventMode(c);
    case 1: return api.NewDiscreteStates(c, &info);
    case 2: return api.EnterContinuousTimeMode(c);
    case 3: return api.CompletedIntegratorStep(c, 1, &a, &b);
    case 4: return api.SetTime(c, t);
    case 5: return api.SetContinuousStates(c, x0, nx);
    case 6: return api.GetDerivatives(c, buf, nx);
    case 7: return api.GetEventIndicators(c, buf, ni);
    case 8: return api.GetContinuousStates(c, buf, nx);
    case 9: return api.GetNominalsOfContinuousStates(c, buf, nx);
    default: return api.Terminate(c);
    }
}

/* Where a successful call leaves the machine. */
static int next_state(int s, int k) {
    if (k == 0) return EVENT;
    if (k == 2) return CONTINUOUS;
    if (k == NROWS - 1) return TERMINATED;
    return s;
}

static void table(void) {
    fmi2Component first = in_state(CONTINUOUS);
    check(api.GetContinuousStates(first, x0, nx) == fmi2OK, "GetContinuousStates");
    api.FreeInstance(first);
    for (int k = 0; k < NROWS; k++)
        for (int s = 0; s < NSTATES; s++) {
            fmi2Component c = in_state(s);
            fmi2Status st = call(c, k, 0.001);
            int allowed = (rows[k].allowed >> s) & 1;
            check(allowed ? st <= fmi2Warning : st == fmi2Error, "fmi2%s in %s answered %d", rows[k].name,
                  state_names[s], st);
            api.FreeInstance(c);
        }
    printf("me-table-cells: %d\n", NROWS * NSTATES);
}

static void bad(void) {
    fmi2Component c = in_state(CONTINUOUS);
    fmi2EventInfo info;
    double nan_x[64];
    check(api.GetContinuousStates(c, x0, nx) == fmi2OK, "GetContinuousStates");
    memcpy(nan_x, x0, sizeof x0);
    nan_x[0] = NAN;
    int before = errors_logged;
    struct { fmi2Status st; const char *what; } cases[] = {
        {api.GetDerivatives(c, NULL, nx), "GetDerivatives(NULL)"},
        {api.GetDerivatives(c, buf, nx + 1), "GetDerivatives(nx + 1)"},
        {api.GetDerivatives(c, buf, nx - 1), "GetDerivatives(nx - 1)"},
        {api.GetEventIndicators(c, NULL, ni), "GetEventIndicators(NULL)"},
        {api.GetEventIndicators(c, buf, ni + 1), "GetEventIndicators(ni + 1)"},
        {api.GetContinuousStates(c, NULL, nx), "GetContinuousStates(NULL)"},
        {api.GetNominalsOfContinuousStates(c, buf, 0), "GetNominals(0)"},
        {api.SetContinuousStates(c, NULL, nx), "SetContinuousStates(NULL)"},
        {api.SetContinuousStates(c, x0, nx + 1), "SetContinuousStates(nx + 1)"},
        {api.SetContinuousStates(c, nan_x, nx), "SetContinuousStates(NaN)"},
        {api.SetTime(c, NAN), "SetTime(NaN)"},
        {api.SetTime(c, -1.0), "SetTime(-1)"},
        {api.CompletedIntegratorStep(c, 1, NULL, NULL), "CompletedIntegratorStep(NULL)"},
        {api.NewDiscreteStates(c, &info), "NewDiscreteStates in continuousTimeMode"},
        {api.SetContinuousStates(NULL, x0, nx), "SetContinuousStates(NULL component)"},
    };
    int n = (int)(sizeof cases / sizeof cases[0]);
    for (int i = 0; i < n; i++) check(cases[i].st == fmi2Error, "%s answered %d", cases[i].what, cases[i].st);
    check(errors_logged - before >= n - 1, "every refusal but the NULL component is logged");
    /* nothing was applied */
    check(api.GetContinuousStates(c, buf, nx) == fmi2OK && memcmp(buf, x0, nx * sizeof(double)) == 0,
          "the states are unchanged");
    api.EnterEventMode(c);
    check(api.NewDiscreteStates(c, NULL) == fmi2Error, "NewDiscreteStates(NULL)");
    api.FreeInstance(c);
    printf("me-bad-inputs: %d\n", n + 1);
}

static unsigned long long rng;
static unsigned rnd(unsigned n) {
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return (unsigned)(rng % n);
}

static void random_calls(unsigned long long seed, long n) {
    rng = seed | 1;
    fmi2Component c = in_state(INSTANTIATED);
    int s = INSTANTIATED;
    double t = 0;
    long made = 0;
    for (long i = 0; i < n; i++, made++) {
        unsigned r = rnd(NROWS + 4);
        fmi2Status st;
        if (r == NROWS) { /* lifecycle: forward through initialization */
            if (s == INSTANTIATED) { st = api.SetupExperiment(c, 0, 0, 0, 0, 0); st |= api.EnterInitializationMode(c); s = INIT; }
            else if (s == INIT) { st = api.ExitInitializationMode(c); s = EVENT; t = 0; }
            else { st = api.Reset(c); s = INSTANTIATED; }
            check(st <= fmi2Warning, "lifecycle call %ld answered %d", i, st);
            if (s == EVENT && nx) api.GetContinuousStates(c, x0, nx);
            continue;
        }
        if (r == NROWS + 1) { /* a bad length: always refused, nothing changes */
            st = api.GetDerivatives(c, buf, nx + 1 + rnd(3));
            check(st == fmi2Error, "bad nx at call %ld answered %d", i, st);
            continue;
        }
        if (r == NROWS + 2 && s != INSTANTIATED && s != INIT) { /* FMU state round trip */
            fmi2FMUstate fs = NULL;
            check(api.GetFMUstate(c, &fs) == fmi2OK && api.SetFMUstate(c, fs) == fmi2OK &&
                      api.FreeFMUstate(c, &fs) == fmi2OK, "FMU state round trip in %s", state_names[s]);
            continue;
        }
        int k = (int)(r % NROWS);
        if (k == 4) t += 1e-4 * rnd(10); /* forward in time */
        if (k == 5) for (size_t j = 0; j < nx; j++) x0[j] += 1e-6 * ((double)rnd(201) - 100);
        st = call(c, k, t);
        int allowed = (rows[k].allowed >> s) & 1;
        if (!allowed) {
            check(st == fmi2Error, "fmi2%s in %s at call %ld answered %d", rows[k].name, state_names[s], i, st);
        } else {
            check(st <= fmi2Warning, "fmi2%s in %s at call %ld answered %d", rows[k].name, state_names[s], i, st);
            s = next_state(s, k);
        }
    }
    api.FreeInstance(c);
    printf("me-random-calls: %ld\n", made);
}

/* Explicit Euler over 0.2 s at 1e-4 s with the time events the FMU announces, then FMU states:
 * serialized in continuous-time mode, restored in a second instance, the same derivatives. */
static void run(void) {
    fmi2Component c = make();
    api.SetupExperiment(c, 0, 0, 0, 0, 0);
    long period = vr_of("control.sample_period");
    if (period >= 0) {
        fmi2ValueReference vr = (fmi2ValueReference)period;
        double ts = 1e-3;
        check(api.SetReal(c, &vr, 1, &ts) == fmi2OK, "set control.sample_period");
    }
    api.EnterInitializationMode(c);
    check(api.ExitInitializationMode(c) <= fmi2Warning, "exitInitializationMode");
    fmi2EventInfo info;
    check(api.NewDiscreteStates(c, &info) <= fmi2Warning, "first NewDiscreteStates");
    api.EnterContinuousTimeMode(c);
    double x[64], dx[64], t = 0, h = 1e-4;
    int events = 0;
    api.GetContinuousStates(c, x, nx);
    for (int step = 0; step < 2000 && !info.terminateSimulation; step++) {
        check(api.GetDerivatives(c, dx, nx) == fmi2OK, "GetDerivatives at t = %g", t);
        for (size_t j = 0; j < nx; j++) x[j] += h * dx[j];
        t = (step + 1) * h;
        check(api.SetTime(c, t) == fmi2OK && api.SetContinuousStates(c, x, nx) == fmi2OK, "set at t = %g", t);
        fmi2Boolean enter, stop;
        api.CompletedIntegratorStep(c, 1, &enter, &stop);
        if (info.nextEventTimeDefined && t >= info.nextEventTime - 1e-12) {
            api.EnterEventMode(c);
            check(api.NewDiscreteStates(c, &info) <= fmi2Warning, "NewDiscreteStates at t = %g", t);
            api.EnterContinuousTimeMode(c);
            events++;
        }
    }
    fmi2FMUstate fs = NULL;
    size_t size = 0;
    check(api.GetFMUstate(c, &fs) == fmi2OK && api.SerializedFMUstateSize(c, fs, &size) == fmi2OK, "get state");
    fmi2Byte *bytes = malloc(size);
    check(api.SerializeFMUstate(c, fs, bytes, size) == fmi2OK, "serialize");
    double want[64], got[64];
    api.GetDerivatives(c, want, nx);
    fmi2Component d = in_state(EVENT);
    fmi2FMUstate gs = NULL;
    check(api.DeSerializeFMUstate(d, bytes, size, &gs) == fmi2OK && api.SetFMUstate(d, gs) == fmi2OK, "restore");
    check(api.GetDerivatives(d, got, nx) == fmi2OK && memcmp(want, got, nx * sizeof(double)) == 0,
          "the restored instance has the same derivatives");
    check(api.SetContinuousStates(d, x, nx) == fmi2OK, "the restored instance is in continuousTimeMode");
    api.FreeFMUstate(c, &fs);
    api.FreeFMUstate(d, &gs);
    free(bytes);
    api.FreeInstance(c);
    api.FreeInstance(d);
    check(period < 0 || events == 200, "200 time events of a 1 ms sampled law in 0.2 s, got %d", events);
    printf("me-run: t = %g, time events %d\n", t, events);
}

static void cs_only(void) {
    fmi2Component c = api.Instantiate("me", fmi2ModelExchange, guid, NULL, &callbacks, 0, 0);
    check(c == NULL, "a CS-only FMU refuses fmi2ModelExchange");
    c = api.Instantiate("cs", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    api.SetupExperiment(c, 0, 0, 0, 0, 0);
    api.EnterInitializationMode(c);
    api.ExitInitializationMode(c);
    nx = ni = 1;
    for (int k = 0; k < NROWS - 1; k++) check(call(c, k, 0.0) == fmi2Error, "CS-only fmi2%s", rows[k].name);
    api.FreeInstance(c);
    printf("me-cs-only: %d functions refused\n", NROWS - 1);
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: me DIR table|bad|random SEED N|run|cs-only\n"); return 2; }
    void *lib = load(argv[1]);
    const char *mode = argv[2];
    if (!strcmp(mode, "cs-only")) cs_only();
    else if (!nx || !ni) { fprintf(stderr, "%s declares no states or no event indicators\n", model); return 1; }
    else if (!strcmp(mode, "table")) table();
    else if (!strcmp(mode, "bad")) bad();
    else if (!strcmp(mode, "random") && argc >= 5) random_calls(strtoull(argv[3], NULL, 0), atol(argv[4]));
    else if (!strcmp(mode, "run")) run();
    else { fprintf(stderr, "unknown mode %s\n", mode); return 2; }
    dlclose(lib);
    printf("%s %s: %d checks, %d failures\n", model, mode, checks, failures);
    return failures ? 1 : 0;
}
