/* Probes of FMU states: freed pointers (item 5), non-finite records (item 6), mutated records
 * with a recomputed checksum (item 1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hostile.h"

static const char *IDS[3] = {"StewartPlatform", "StewartPlatformPlant", "StewartPlatformController"};

/* An initialized instance stepped `steps` times by 1 ms, and its serialized state. */
static fmi2Component stepped(const Fmu *f, int steps, unsigned char **bytes, size_t *n) {
    fmi2Component c = new_instance(f, 1);
    /* The unforced plant falls: past 0.2 s its legs leave the default stroke, so they get room. */
    if (find_var(f, "leg.stroke.min") && set_real(f, c, "leg.stroke.min", 0.05) != fmi2OK)
        fail("%s: set leg.stroke.min", f->id);
    if (f->f.ExitInitializationMode(c) > fmi2Warning) fail("%s: ExitInitializationMode", f->id);
    for (int k = 0; k < steps; k++)
        if (f->f.DoStep(c, 1e-3 * k, 1e-3, fmi2True) > fmi2Warning) fail("%s: DoStep", f->id);
    fmi2FMUstate s = NULL;
    if (f->f.GetFMUstate(c, &s) != fmi2OK) fail("%s: GetFMUstate", f->id);
    if (f->f.SerializedFMUstateSize(c, s, n) != fmi2OK) fail("%s: SerializedFMUstateSize", f->id);
    *bytes = malloc(*n);
    if (f->f.SerializeFMUstate(c, s, (fmi2Byte *)*bytes, *n) != fmi2OK)
        fail("%s: SerializeFMUstate", f->id);
    f->f.FreeFMUstate(c, &s);
    return c;
}

/* Item 5: a freed state pointer given back: fmi2Error, and nothing read or freed twice (run
 * under valgrind). */
static void item5_freed_states(const char *dir) {
    for (int k = 0; k < 3; k++) {
        Fmu f;
        if (!load_fmu(&f, dir, IDS[k])) continue;
        fmi2Component c = new_instance(&f, 1);
        f.f.ExitInitializationMode(c);
        for (int round = 0; round < 20; round++) {
            fmi2FMUstate s = NULL, freed;
            if (f.f.GetFMUstate(c, &s) != fmi2OK) fail("%s: GetFMUstate", f.id);
            freed = s;
            if (f.f.FreeFMUstate(c, &s) != fmi2OK) fail("%s: FreeFMUstate", f.id);
            log_clear();
            refused(f.f.SetFMUstate(c, freed), "SetFMUstate(freed)", "fmi2SetFMUstate", "");
            fmi2FMUstate again = freed;
            log_clear();
            refused(f.f.FreeFMUstate(c, &again), "FreeFMUstate(freed)", "fmi2FreeFMUstate", "");
            size_t n = 0;
            refused(f.f.SerializedFMUstateSize(c, freed, &n), "SerializedFMUstateSize(freed)",
                    "fmi2SerializedFMUstateSize", "");
            /* a state of another instance is refused the same way */
            fmi2Component other = new_instance(&f, 1);
            f.f.ExitInitializationMode(other);
            fmi2FMUstate theirs = NULL;
            f.f.GetFMUstate(other, &theirs);
            log_clear();
            refused(f.f.SetFMUstate(c, theirs), "SetFMUstate(another instance's)", "fmi2SetFMUstate", "");
            f.f.FreeInstance(other); /* frees `theirs` too */
            accepted(&f, c, f.f.DoStep(c, 1e-3 * round, 1e-3, fmi2True), "a step after the freed states");
        }
        f.f.FreeInstance(c);
    }
}

/* Item 6: NaN, +Inf or -Inf in any record of a serialized state (parameters, inputs, the model's
 * state, the FMU's time): refused at fmi2DeSerializeFMUstate. */
static void item6_non_finite_records(const char *dir) {
    static const double bad[3] = {NAN, INFINITY, -INFINITY};
    for (int k = 0; k < 3; k++) {
        Fmu f;
        if (!load_fmu(&f, dir, IDS[k])) continue;
        unsigned char *b;
        size_t n;
        fmi2Component c = stepped(&f, 20, &b, &n);
        Layout l;
        if (!state_layout(b, n, &l)) {
            fail("%s: the serialized state has not the layout of fmi/src/state.rs", f.id);
            continue;
        }
        unsigned char *m = malloc(n);
        int tries = 0, passed = 0;
        size_t records = l.npayload / 8 + 1; /* the payload and the FMU's time */
        for (size_t r = 0; r < records; r++) {
            size_t at = r == records - 1 ? l.time_at : l.payload + 8 * r;
            for (int v = 0; v < 3; v++) {
                memcpy(m, b, n);
                memcpy(m + at, &bad[v], 8);
                reseal(m, n);
                fmi2FMUstate s = NULL;
                log_clear();
                fmi2Status st = f.f.DeSerializeFMUstate(c, (const fmi2Byte *)m, n, &s);
                tries++;
                if (st != fmi2Error) {
                    passed++;
                    fail("%s: record %zu = %g deserialized with status %d", f.id,
                         r, bad[v], st);
                    if (s) f.f.FreeFMUstate(c, &s);
                } else if (!strstr(g_log.text, "not finite") && !strstr(g_log.text, "NaN") &&
                           !strstr(g_log.text, "inf")) {
                    fail("%s: record %zu = %g refused without naming the value: %.500s", f.id,
                         r, bad[v], g_log.text);
                }
            }
        }
        printf("  %s: %d non-finite records tried, %d accepted\n", f.id, tries, passed);
        free(m);
        free(b);
        f.f.FreeInstance(c);
    }
}

static uint64_t rng(uint64_t *s) {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return *s;
}

/* Item 1: one record of a serialized state changed and the checksum recomputed. Each try is
 * refused at fmi2DeSerializeFMUstate, or runs bounded (the watchdog) with finite outputs. */
static void mutate(const char *dir, int k, int chunk) {
    enum { TRIES = 1000 };
    Fmu f;
    if (!load_fmu(&f, dir, IDS[k])) return;
    unsigned char *b;
    size_t n;
    fmi2Component c = stepped(&f, 100 + 150 * chunk, &b, &n);
    Layout l;
    if (!state_layout(b, n, &l)) {
        fail("%s: the serialized state has not the layout of fmi/src/state.rs", f.id);
        return;
    }
    size_t records = l.npayload / 8 + 1; /* the payload and the FMU's time */
    unsigned char *m = malloc(n);
    uint64_t seed = 0x9e3779b97f4a7c15ULL * (uint64_t)(3 * chunk + k + 1);
    int refused_n = 0, ran = 0, ok_outputs = 0;
    for (int t = 0; t < TRIES; t++) {
        memcpy(m, b, n);
        size_t r = (size_t)(rng(&seed) % records);
        size_t at = r == records - 1 ? l.time_at : l.payload + 8 * r;
        double x;
        memcpy(&x, m + at, 8);
        switch (rng(&seed) % 10) {
        case 0: x = x * (1 + 1e-15); break;
        case 1: x = -x; break;
        case 2: x = x * 1e3; break;
        case 3: x = x * 1e-3; break;
        case 4: x = x + 1; break;
        case 5: x = 0; break;
        case 6: x = (rng(&seed) & 1) ? 1e300 : -1e300; break;
        case 7: x = 1e-300; break;
        case 8: x = x * (1 + 1e-6 * (double)(rng(&seed) % 1000)); break;
        default: {
            uint64_t bits;
            memcpy(&bits, &x, 8);
            bits ^= 1ULL << (rng(&seed) % 64);
            memcpy(&x, &bits, 8);
        }
        }
        memcpy(m + at, &x, 8);
        reseal(m, n);
        fmi2FMUstate s = NULL;
        log_clear();
        fmi2Status st = f.f.DeSerializeFMUstate(c, (const fmi2Byte *)m, n, &s);
        if (st == fmi2Error) {
            refused_n++;
            continue;
        }
        if (st != fmi2OK) {
            fail("%s: DeSerializeFMUstate answered %d", f.id, st);
            continue;
        }
        ran++;
        char what[96];
        snprintf(what, sizeof what, "mutated state, record %zu = %g", r, x);
        if (f.f.SetFMUstate(c, s) != fmi2OK) fail("%s: %s: SetFMUstate", f.id, what);
        check_outputs(&f, c, what);
        double now;
        memcpy(&now, m + l.time_at, 8);
        fmi2Status ds = f.f.DoStep(c, now, 1e-3, fmi2True);
        /* after a discarded step too: the outputs a master may still read are finite or refused */
        fmi2Status gs = check_outputs(&f, c, what);
        if (ds <= fmi2Warning && gs <= fmi2Warning) ok_outputs++;
        f.f.FreeFMUstate(c, &s);
    }
    printf("  %s chunk %d: %d mutated states, %d refused at deserialize, %d ran (%d with a "
           "step and finite outputs)\n",
           f.id, chunk, TRIES, refused_n, ran, ok_outputs);
    free(m);
    free(b);
    f.f.FreeInstance(c);
}

#define MUTATE(k, chunk)                                                                       \
    static void mutate_##k##_##chunk(const char *dir) { mutate(dir, k, chunk); }
MUTATE(0, 0)
MUTATE(0, 1)
MUTATE(0, 2)
MUTATE(1, 0)
MUTATE(1, 1)
MUTATE(1, 2)
MUTATE(2, 0)
MUTATE(2, 1)
MUTATE(2, 2)

static const Probe PROBES[] = {
    {"item5-freed-states", item5_freed_states, 1},
    {"item6-non-finite-records", item6_non_finite_records, 1},
    {"item1-mutated-states-StewartPlatform-1", mutate_0_0, 0},
    {"item1-mutated-states-StewartPlatform-2", mutate_0_1, 0},
    {"item1-mutated-states-StewartPlatform-3", mutate_0_2, 0},
    {"item1-mutated-states-StewartPlatformPlant-1", mutate_1_0, 0},
    {"item1-mutated-states-StewartPlatformPlant-2", mutate_1_1, 0},
    {"item1-mutated-states-StewartPlatformPlant-3", mutate_1_2, 0},
    {"item1-mutated-states-StewartPlatformController-1", mutate_2_0, 0},
    {"item1-mutated-states-StewartPlatformController-2", mutate_2_1, 0},
    {"item1-mutated-states-StewartPlatformController-3", mutate_2_2, 0},
};

void probes_states(const Probe **list, int *n) {
    *list = PROBES;
    *n = sizeof PROBES / sizeof *PROBES;
}
