/* Whole runs: the default 1 s Co-Simulation run (dumped, or compared with a dump from another
 * platform), the memcheck workload, and load/unload cycles. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "h3.h"

#define STEPS 1000

/* The outputs after each 1 ms step of the default experiment: STEPS x N_OUT doubles. */
static int default_run(double *out) {
    Inst in;
    if (inst_new(&in, 0) || bring(&in, S_STEP)) return -1;
    fmi3ValueReference vr[N_OUT];
    for (int k = 0; k < N_OUT; k++) vr[k] = (fmi3ValueReference)(VR_OUT_FIRST + k);
    for (int i = 0; i < STEPS; i++) {
        fmi3Status s = step(&in, 1e-3);
        if (s != fmi3OK && s != fmi3Warning) {
            fprintf(stderr, "step %d: status %d: %s\n", i, s, in.env.last);
            inst_free(&in);
            return -1;
        }
        if (G.GetFloat64(in.c, vr, N_OUT, out + (size_t)i * N_OUT, N_OUT) != fmi3OK) {
            inst_free(&in);
            return -1;
        }
    }
    inst_free(&in);
    return 0;
}

int run_dump(const char *file) {
    double *out = malloc(sizeof(double) * STEPS * N_OUT);
    int rc = default_run(out);
    FILE *f = rc ? NULL : fopen(file, "wb");
    if (f) {
        rc = fwrite(out, sizeof(double), (size_t)STEPS * N_OUT, f) == (size_t)STEPS * N_OUT ? 0 : -1;
        fclose(f);
    }
    free(out);
    CHECK(rc == 0 && f, "dump to %s failed", file);
    printf("dump: %d steps x %d outputs -> %s\n", STEPS, N_OUT, file);
    return g_failures ? 1 : 0;
}

int run_compare(const char *file) {
    size_t n = (size_t)STEPS * N_OUT;
    double *out = malloc(sizeof(double) * n), *ref = malloc(sizeof(double) * n);
    FILE *f = fopen(file, "rb");
    int rc = f && fread(ref, sizeof(double), n, f) == n ? 0 : -1;
    if (f) fclose(f);
    CHECK(rc == 0, "cannot read %s", file);
    if (rc == 0) rc = default_run(out);
    CHECK(rc == 0, "the run failed");
    double worst = 0;
    size_t identical = 0;
    for (size_t i = 0; rc == 0 && i < n; i++) {
        double a = ref[i], b = out[i];
        if (a == b || (isnan(a) && isnan(b))) {
            identical++;
            continue;
        }
        double r = a == 0 ? INFINITY : fabs(b - a) / fabs(a);
        if (r > worst) worst = r;
    }
    CHECK(worst <= 1e-12, "max relative difference %g > 1e-12", worst);
    printf("compare: max relative difference %.3g over %zu values (%zu bit-identical)\n", worst, n, identical);
    free(out);
    free(ref);
    return g_failures ? 1 : 0;
}

/* A 0.2 s Co-Simulation run, a Model Exchange run of explicit Euler steps with its events,
 * 100 instantiate/free cycles and 100 FMU-state rounds (get, serialize, deserialize, set, free). */
int run_memcheck(void) {
    Inst in;
    CHECK(inst_new(&in, 0) == 0 && bring(&in, S_STEP) == 0, "CS instance");
    for (int i = 0; i < 200; i++) CHECK(step(&in, 1e-3) == fmi3OK, "step %d: %s", i, in.env.last);
    static fmi3Byte bytes[1 << 16];
    for (int i = 0; i < 100; i++) {
        fmi3FMUState s = NULL, t = NULL;
        size_t sz = 0;
        CHECK(G.GetFMUState(in.c, &s) == fmi3OK, "GetFMUState");
        CHECK(G.SerializedFMUStateSize(in.c, s, &sz) == fmi3OK && sz <= sizeof bytes, "size");
        CHECK(G.SerializeFMUState(in.c, s, bytes, sz) == fmi3OK, "serialize");
        CHECK(G.DeserializeFMUState(in.c, bytes, sz, &t) == fmi3OK, "deserialize: %s", in.env.last);
        CHECK(G.SetFMUState(in.c, t) == fmi3OK, "set");
        G.FreeFMUState(in.c, &s);
        if (i % 2) G.FreeFMUState(in.c, &t); /* the others are freed with the instance */
    }
    inst_free(&in);
    Inst me;
    CHECK(inst_new(&me, 1) == 0 && bring(&me, S_CONT) == 0, "ME instance");
    size_t nx = 0;
    G.GetNumberOfContinuousStates(me.c, &nx);
    double x[64], dx[64], t = 0;
    for (int i = 0; i < 200 && nx <= 64; i++) {
        CHECK(G.GetContinuousStates(me.c, x, nx) == fmi3OK, "x");
        CHECK(G.GetContinuousStateDerivatives(me.c, dx, nx) == fmi3OK, "dx: %s", me.env.last);
        for (size_t k = 0; k < nx; k++) x[k] += 1e-4 * dx[k];
        t += 1e-4;
        CHECK(G.SetTime(me.c, t) == fmi3OK && G.SetContinuousStates(me.c, x, nx) == fmi3OK, "set");
    }
    inst_free(&me);
    for (int i = 0; i < 100; i++) {
        Inst k;
        CHECK(inst_new(&k, i % 2) == 0, "instantiate %d", i);
        inst_free(&k);
    }
    printf("memcheck: done\n");
    return g_failures ? 1 : 0;
}

/* n x (load the library, instantiate, initialize, 10 steps, free, unload). */
int run_reload(const char *dir, int n) {
    unload_fmu();
    for (int i = 0; i < n; i++) {
        if (load_fmu(dir)) {
            CHECK(0, "load %d failed", i);
            return 1;
        }
        Inst in;
        CHECK(inst_new(&in, 0) == 0 && bring(&in, S_STEP) == 0, "cycle %d: instance", i);
        for (int k = 0; k < 10; k++) step(&in, 1e-3);
        inst_free(&in);
        CHECK(unload_fmu() == 0, "unload %d failed", i);
    }
    printf("reload: %d cycles\n", n);
    return g_failures ? 1 : 0;
}
