/* Whole runs: the valgrind workload, 8 threads vs. serial, the singular path. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#define STEPS 1000
#define H 1e-3

static fmi2ValueReference OUT_VRS[N_OUT];

static void init_out_vrs(void) {
    for (int i = 0; i < N_OUT; i++) OUT_VRS[i] = VR_OUT_FIRST + i;
}

/* Instantiate, set `n` Real parameters, initialize, run `steps` steps of H, storing all
 * outputs after every step in `rec` (steps x N_OUT) if given. 0 = every call OK. */
static int full_run(Inst *in, const fmi2ValueReference *vrs, const double *vals, int n, int steps,
                    double *rec) {
    if (inst_new(in, "run", 0)) return -1;
    fmi2Component c = in->c;
    int rc = 0;
    if (n && F.SetReal(c, vrs, n, vals) != fmi2OK) rc = -1;
    if (!rc && F.SetupExperiment(c, fmi2False, 0, 0, fmi2True, steps * H) != fmi2OK) rc = -1;
    if (!rc && F.EnterInitializationMode(c) != fmi2OK) rc = -1;
    if (!rc && !is_ok(F.ExitInitializationMode(c))) rc = -1;
    for (int k = 0; !rc && k < steps; k++) {
        if (!is_ok(F.DoStep(c, k * H, H, fmi2True))) rc = -1;
        double out[N_OUT];
        if (!rc && F.GetReal(c, OUT_VRS, N_OUT, out) != fmi2OK) rc = -1;
        if (!rc && rec) memcpy(rec + (size_t)k * N_OUT, out, sizeof out);
    }
    if (!rc && F.Terminate(c) != fmi2OK) rc = -1;
    inst_free(in);
    return rc;
}

/* ---- valgrind workload ---- */

int run_memcheck(int parts) {
    init_out_vrs();
    /* HARNESS_MEMCHECK_N scales the two 1000-fold loops (for quick experiments) */
    const char *ns = getenv("HARNESS_MEMCHECK_N");
    int n = ns && *ns ? atoi(ns) : 1000;
    long f0 = g_failures;
    Inst *in = calloc(1, sizeof *in);
    if (parts & 1) {
        /* 1: a full 1 s run at 1 ms */
        CHECK(full_run(in, NULL, NULL, 0, STEPS, NULL) == 0, "full run failed: %s", in->env.last);
        /* 2: 1000 instantiate / free cycles, every 10th one through initialization, every 100th
         * one with a refused call (an error message) */
        for (int k = 0; k < n; k++) {
            if (inst_new(in, "cycle", 0)) {
                CHECK(0, "instantiate %d", k);
                break;
            }
            if (k % 10 == 0) {
                F.SetupExperiment(in->c, fmi2False, 0, 0, fmi2False, 0);
                F.EnterInitializationMode(in->c);
                CHECK(is_ok(F.ExitInitializationMode(in->c)), "exit %d", k);
            }
            if (k % 100 == 0) {
                fmi2ValueReference vr = 12345;
                double x;
                CHECK(F.GetReal(in->c, &vr, 1, &x) == fmi2Error, "bad vr %d", k);
            }
            inst_free(in);
        }
        /* failed instantiations leak nothing either */
        for (int k = 0; k < 100; k++) {
            Env e = {0};
            fmi2CallbackFunctions cb = callbacks_for(&e);
            fmi2Component c = F.Instantiate("x", fmi2CoSimulation, "wrong guid", RESOURCE_URI, &cb,
                                            fmi2False, fmi2False);
            CHECK(c == NULL, "bad GUID accepted");
            if (c) F.FreeInstance(c);
        }
        printf("memcheck part 1: a 1 s run at 1 ms, %d instantiate/free cycles, 100 failed instantiations\n", n);
    }
    if (parts & 2) {
        /* 3: get / set / serialize / deserialize the FMU state 1000 times. Every
         * fmi2DeSerializeFMUstate builds a fresh model (Slave::new, about 2.5 ms natively, and
         * ClosedLoop::restore on top for an initialized state), so 9 of 10 rounds use an
         * instance in `instantiated` and every 10th one an initialized instance that steps. */
        Inst *ia = calloc(1, sizeof *ia);
        CHECK(inst_new(ia, "states-instantiated", 0) == 0, "instantiate");
        CHECK(inst_new(in, "states-stepping", 0) == 0, "instantiate");
        fmi2ValueReference vkp = VR_KP;
        double kp = 2200.0;
        CHECK(F.SetReal(ia->c, &vkp, 1, &kp) == fmi2OK, "set kp");
        F.SetupExperiment(in->c, fmi2False, 0, 0, fmi2False, 0);
        F.EnterInitializationMode(in->c);
        CHECK(is_ok(F.ExitInitializationMode(in->c)), "exit");
        fmi2FMUstate keep = NULL;
        CHECK(F.GetFMUstate(in->c, &keep) == fmi2OK, "get");
        double t = 0;
        for (int k = 0; k < n; k++) {
            int stepping = k % 10 == 0;
            fmi2Component c = stepping ? in->c : ia->c;
            fmi2FMUstate st = NULL, st2 = NULL;
            size_t size = 0;
            CHECK(F.GetFMUstate(c, &st) == fmi2OK, "get %d", k);
            if (stepping) CHECK(F.GetFMUstate(c, &keep) == fmi2OK, "get into an existing state %d", k);
            CHECK(F.SerializedFMUstateSize(c, st, &size) == fmi2OK, "size %d", k);
            char *buf = malloc(size);
            CHECK(F.SerializeFMUstate(c, st, buf, size) == fmi2OK, "serialize %d", k);
            CHECK(F.DeSerializeFMUstate(c, buf, size, &st2) == fmi2OK, "deserialize %d", k);
            CHECK(F.DeSerializeFMUstate(c, buf, size / 2, &st2) == fmi2Error, "truncated %d", k);
            CHECK(F.SetFMUstate(c, st2) == fmi2OK, "set %d", k);
            free(buf);
            CHECK(F.FreeFMUstate(c, &st) == fmi2OK && st == NULL, "free %d", k);
            CHECK(F.FreeFMUstate(c, &st2) == fmi2OK && st2 == NULL, "free %d", k);
            if (stepping) {
                for (int j = 0; j < 10; j++, t += H)
                    CHECK(is_ok(F.DoStep(c, t, H, fmi2True)), "step %d", k);
            }
        }
        /* states outlive a Reset; the last one is freed by the master before FreeInstance */
        CHECK(F.Reset(in->c) == fmi2OK, "reset");
        CHECK(F.SetFMUstate(in->c, keep) == fmi2OK, "set after reset");
        CHECK(F.FreeFMUstate(in->c, &keep) == fmi2OK, "free keep");
        inst_free(in);
        inst_free(ia);
        free(ia);
        printf("memcheck part 2: %d rounds of get/set/size/serialize/deserialize of the FMU state\n", n);
    }
    free(in);
    return g_failures > f0;
}

/* ---- threads ---- */

#define NTHREADS 8

typedef struct {
    fmi2ValueReference vrs[2];
    double vals[2];
    double *rec;
    int rc;
    char last[4096];
} Job;

static void *job_main(void *arg) {
    Job *j = arg;
    Inst *in = calloc(1, sizeof *in);
    j->rc = full_run(in, j->vrs, j->vals, 2, STEPS, j->rec);
    snprintf(j->last, sizeof j->last, "%s", in->env.last);
    free(in);
    return NULL;
}

int run_threads(int *identical) {
    init_out_vrs();
    long f0 = g_failures;
    size_t n = (size_t)STEPS * N_OUT;
    Job serial[NTHREADS], par[NTHREADS];
    for (int i = 0; i < NTHREADS; i++) {
        Job j = {{VR_KP, VR_MASS}, {1500.0 + 150.0 * i, 24.5846 * (1.0 + 0.05 * i)}, NULL, 0, ""};
        serial[i] = j;
        par[i] = j;
        serial[i].rec = calloc(n, sizeof(double));
        par[i].rec = calloc(n, sizeof(double));
    }
    for (int i = 0; i < NTHREADS; i++) {
        job_main(&serial[i]);
        CHECK(serial[i].rc == 0, "serial run %d failed: %s", i, serial[i].last);
    }
    pthread_t th[NTHREADS];
    for (int i = 0; i < NTHREADS; i++)
        CHECK(pthread_create(&th[i], NULL, job_main, &par[i]) == 0, "pthread_create");
    for (int i = 0; i < NTHREADS; i++) pthread_join(th[i], NULL);
    int same = 1;
    for (int i = 0; i < NTHREADS; i++) {
        CHECK(par[i].rc == 0, "threaded run %d failed: %s", i, par[i].last);
        if (memcmp(serial[i].rec, par[i].rec, n * sizeof(double)) != 0) {
            same = 0;
            for (size_t k = 0; k < n; k++)
                if (memcmp(&serial[i].rec[k], &par[i].rec[k], sizeof(double))) {
                    CHECK(0, "run %d: output %s at step %zu differs: %.17g (serial) vs %.17g",
                          i, VAR_NAMES[VR_OUT_FIRST + k % N_OUT], k / N_OUT + 1, serial[i].rec[k],
                          par[i].rec[k]);
                    break;
                }
        }
        CHECK(finite_all(serial[i].rec, (int)n), "run %d has non-finite outputs", i);
    }
    /* the 8 runs really are different runs */
    for (int i = 1; i < NTHREADS; i++)
        CHECK(memcmp(serial[0].rec, serial[i].rec, n * sizeof(double)) != 0,
              "runs 0 and %d are identical: the parameters had no effect", i);
    printf("threads: %d instances x %d steps x %d outputs, %s to the serial runs\n", NTHREADS,
           STEPS, N_OUT, same ? "bit-identical" : "NOT identical");
    for (int i = 0; i < NTHREADS; i++) {
        free(serial[i].rec);
        free(par[i].rec);
    }
    *identical = same && g_failures == f0;
    return g_failures > f0;
}

/* ---- the paper's path in actuated mode ---- */

static int singular_case(double force_limit) {
    long f0 = g_failures;
    Inst *in = calloc(1, sizeof *in);
    CHECK(inst_new(in, "singular", 1) == 0, "instantiate");
    fmi2Component c = in->c;
    /* Saturated near the singularity, the loop strays past the default stroke (2.40 m): the legs
     * get room (this case is about the singularity). */
    fmi2ValueReference vrs[5] = {VR_END_C1, VR_END_C2, VR_END_C3, VR_FORCE_LIMIT,
                                 SP_VR_leg_stroke_max};
    double vals[5] = {0.4, 0.6, 0.9, force_limit, 2.6};
    int mode = 1;
    fmi2ValueReference vmode = VR_MODE;
    CHECK(F.SetReal(c, vrs, 5, vals) == fmi2OK, "set: %s", in->env.last);
    CHECK(F.SetInteger(c, &vmode, 1, &mode) == fmi2OK, "actuated mode");
    CHECK(F.SetupExperiment(c, fmi2False, 0, 0, fmi2True, 1.0) == fmi2OK, "setup");
    CHECK(F.EnterInitializationMode(c) == fmi2OK, "enter");
    fmi2Status s = F.ExitInitializationMode(c);
    CHECK(is_ok(s), "exit: %s", in->env.last);
    double t = 0, maxf = 0, out[N_OUT];
    int discarded = 0, k;
    for (k = 0; k < STEPS; k++) {
        int before = in->env.count;
        s = F.DoStep(c, t, H, fmi2True);
        CHECK(F.GetReal(c, OUT_VRS, N_OUT, out) == fmi2OK, "GetReal at step %d", k);
        CHECK(finite_all(out, N_OUT), "non-finite output at t = %g (status %s)", t + H,
              status_name(s));
        for (int i = 0; i < 6; i++) maxf = fmax(maxf, fabs(out[VR_FORCE1 - VR_OUT_FIRST + i]));
        if (s == fmi2Discard) {
            discarded = 1;
            char msg[4096];
            snprintf(msg, sizeof msg, "%s", in->env.last);
            CHECK(in->env.count > before && in->env.last_status == fmi2Discard,
                  "fmi2Discard without a Discard log message");
            CHECK(strstr(in->env.last, "cond J") != NULL, "Discard message lacks \"cond J\": %s",
                  in->env.last);
            /* the message names the time: "... singularity at t = 0.77xxxx s" */
            const char *p = strstr(in->env.last, "singularity at t = ");
            double named = p ? strtod(p + strlen("singularity at t = "), NULL) : -1;
            CHECK(p && named >= t - 1e-9 && named <= t + H + 1e-6,
                  "Discard message does not name the time %g: %s", t, in->env.last);
            int term = -1;
            double lst = -1;
            CHECK(F.GetBooleanStatus(c, fmi2Terminated, &term) == fmi2OK && term == fmi2True,
                  "after Discard: fmi2Terminated = %d", term);
            CHECK(F.GetRealStatus(c, fmi2LastSuccessfulTime, &lst) == fmi2OK &&
                      fabs(lst - t) < 1e-12,
                  "after Discard: last successful time %.17g, want %.17g", lst, t);
            CHECK(F.DoStep(c, t, H, fmi2True) == fmi2Error, "DoStep in stepFailed not refused");
            CHECK(F.Terminate(c) == fmi2OK, "Terminate after Discard");
            printf("  no force limit: fmi2Discard at the step from t = %.3f s, "
                   "terminated = true, last successful time = %.3f s; message: %.160s\n",
                   t, lst, msg);
            break;
        }
        CHECK(is_ok(s), "step from %g: %s (%s)", t, status_name(s), in->env.last);
        if (!is_ok(s)) break;
        t = (k + 1) * H;
    }
    if (force_limit > 0) {
        CHECK(!discarded && k == STEPS, "with force_limit = %g the run stopped at %g", force_limit,
              t);
        CHECK(maxf <= force_limit * (1 + 1e-12), "|leg force| %g above the limit %g", maxf,
              force_limit);
        printf("  force_limit = %g N: all %d steps OK, max |leg force| = %.1f N\n", force_limit,
               k, maxf);
    } else {
        CHECK(discarded, "no fmi2Discard on the singular path without a force limit");
        CHECK(t > 0.5 && t < 1.0, "Discard at t = %g, expected about 0.77 s", t);
    }
    inst_free(in);
    free(in);
    return g_failures > f0;
}

int run_singular(void) {
    init_out_vrs();
    int rc = singular_case(5000.0);
    rc |= singular_case(0.0);
    return rc;
}

/* ---- the default run across platforms ---- */

/* The default 1 s run (every parameter at its start value), all outputs after every step. */
static double *default_run(void) {
    init_out_vrs();
    double *rec = calloc((size_t)STEPS * N_OUT, sizeof(double));
    Inst *in = calloc(1, sizeof *in);
    if (rec && in && full_run(in, NULL, NULL, 0, STEPS, rec) != 0) {
        CHECK(0, "default run failed: %s", in->env.last);
        free(rec);
        rec = NULL;
    }
    free(in);
    return rec;
}

int run_dump(const char *file) {
    long f0 = g_failures;
    double *rec = default_run();
    FILE *f = rec ? fopen(file, "wb") : NULL;
    CHECK(f != NULL, "cannot write %s", file);
    if (f) {
        CHECK(fwrite(rec, sizeof(double), (size_t)STEPS * N_OUT, f) == (size_t)STEPS * N_OUT,
              "short write to %s", file);
        fclose(f);
        printf("dump: %d steps x %d outputs of the default run to %s\n", STEPS, N_OUT, file);
    }
    free(rec);
    return g_failures > f0;
}

/* Each output's difference relative to the largest |value| of that output over the run (so
 * that an output crossing zero, or one of order 1e-14 such as the tracking error, is measured
 * on its own scale). */
int run_compare(const char *file) {
    long f0 = g_failures;
    const char *tol_env = getenv("HARNESS_COMPARE_RTOL");
    double tol = tol_env && *tol_env ? atof(tol_env) : 1e-12;
    size_t n = (size_t)STEPS * N_OUT;
    double *rec = default_run(), *ref = calloc(n, sizeof(double));
    FILE *f = fopen(file, "rb");
    CHECK(f != NULL, "cannot read %s", file);
    if (!f || !rec || !ref || fread(ref, sizeof(double), n, f) != n) {
        CHECK(0, "%s: not a dump of %zu values", file, n);
        if (f) fclose(f);
        free(rec);
        free(ref);
        return 1;
    }
    fclose(f);
    double worst = 0;
    long identical = 0;
    int worst_k = 0;
    for (int j = 0; j < N_OUT; j++) {
        double scale = 0;
        for (int k = 0; k < STEPS; k++) scale = fmax(scale, fabs(ref[(size_t)k * N_OUT + j]));
        for (int k = 0; k < STEPS; k++) {
            double a = rec[(size_t)k * N_OUT + j], b = ref[(size_t)k * N_OUT + j];
            if (memcmp(&a, &b, sizeof a) == 0) {
                identical++;
                continue;
            }
            double d = scale > 0 ? fabs(a - b) / scale : fabs(a - b);
            if (!(d <= worst)) {
                worst = d;
                worst_k = k * N_OUT + j;
            }
        }
    }
    printf("compare: max relative difference %.3e against %s (%ld of %zu values bit-identical)\n",
           worst, file, identical, n);
    CHECK(worst <= tol, "output %s at step %d differs by %.3e relative (tolerance %.1e)",
          VAR_NAMES[VR_OUT_FIRST + worst_k % N_OUT], worst_k / N_OUT + 1, worst, tol);
    free(rec);
    free(ref);
    return g_failures > f0;
}

/* ---- reload: what fmpy's simulate_fmu does on every call ---- */

/* Resident set size in bytes (Linux /proc; 0 where unknown). */
static double rss_bytes(void) {
    FILE *f = fopen("/proc/self/statm", "r");
    long pages = 0, resident = 0;
    if (!f) return 0;
    if (fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    fclose(f);
    return resident * 4096.0;
}

/* `cycles` times: load the library, instantiate, initialize, step 10 ms, free, unload. RSS is
 * taken after the first 10 cycles (allocator and loader warmed up) and at the end, and must
 * grow by less than 1 MB unless `check_rss` is 0 (under valgrind, whose own RSS grows with every
 * mapping it sees). */
int run_reload(const char *dir, int cycles, int check_rss) {
    long f0 = g_failures;
    init_out_vrs();
    double rss0 = 0, out[N_OUT];
    for (int k = 0; k < cycles && g_failures == f0; k++) {
        if (k == 10 || (cycles <= 10 && k == 0)) rss0 = rss_bytes();
        if (load_fmu(dir) != 0) {
            CHECK(0, "load %d failed", k);
            break;
        }
        Inst in = {0};
        CHECK(inst_new(&in, "reload", 0) == 0, "instantiate %d", k);
        if (in.c) {
            F.SetupExperiment(in.c, fmi2False, 0, 0, fmi2True, 1.0);
            F.EnterInitializationMode(in.c);
            CHECK(is_ok(F.ExitInitializationMode(in.c)), "exit %d: %s", k, in.env.last);
            for (int j = 0; j < 10; j++)
                CHECK(is_ok(F.DoStep(in.c, j * H, H, fmi2True)), "step %d", k);
            CHECK(F.GetReal(in.c, OUT_VRS, N_OUT, out) == fmi2OK && finite_all(out, N_OUT),
                  "outputs %d", k);
            F.Terminate(in.c);
            inst_free(&in);
        }
        CHECK(unload_fmu() == 0, "unload %d", k);
    }
    double grown = rss_bytes() - rss0;
    printf("reload: %d load/instantiate/step/free/unload cycles, RSS grew by %.0f kB\n", cycles,
           grown / 1024);
    CHECK(!check_rss || grown < 1024.0 * 1024.0, "RSS grew by %.0f kB over %d reload cycles (limit 1 MB)",
          grown / 1024, cycles);
    return g_failures > f0;
}
