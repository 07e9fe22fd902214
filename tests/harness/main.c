/* harness <fmu-dir> <mode> [args]: drives StewartPlatform.so from an unzipped FMU.
 *   table              the §4.2.4 state table, every function in every state
 *   bad                bad arguments
 *   memcheck [parts]   the workload run under valgrind (parts: 1 = run + cycles, 2 = states, 3 = both)
 *   random [seed] [n]  random call sequences checked against a model of the state machine
 *   threads            8 instances in 8 threads vs. the same 8 runs serially
 *   singular           the paper's singular path: force limit, or fmi2Discard
 *   all                table, bad, random, threads, singular
 * Exit status 0 only if every check passed. Results go to stdout as "key: value" lines. */
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "harness.h"

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s <unzipped-fmu-dir> table|bad|memcheck|random [seed] [n]|threads|singular|all\n",
                argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (load_fmu(argv[1]) != 0) return 1;
    printf("loaded %s/binaries/linux64/StewartPlatform.so: all %d functions resolved\n", argv[1],
           FMI2_NFUNCS);
    const char *mode = argv[2];
    int all = strcmp(mode, "all") == 0;
    int rc = 0;
    double t0;
    if (all || strcmp(mode, "table") == 0) {
        long cells = 0;
        t0 = now();
        rc |= run_table(&cells);
        printf("table-cells: %ld (%.1f s)\n", cells, now() - t0);
    }
    if (all || strcmp(mode, "bad") == 0) {
        long tried = 0;
        t0 = now();
        rc |= run_bad(&tried);
        printf("bad-inputs: %ld (%.1f s)\n", tried, now() - t0);
    }
    if (strcmp(mode, "memcheck") == 0) {
        t0 = now();
        rc |= run_memcheck(argc > 3 ? atoi(argv[3]) : 3);
        printf("memcheck workload done (%.1f s)\n", now() - t0);
    }
    if (all || strcmp(mode, "random") == 0) {
        uint64_t seed = 0x5eed2026ULL;
        long n = 100000;
        if (!all && argc > 3) seed = strtoull(argv[3], NULL, 0);
        if (!all && argc > 4) n = strtol(argv[4], NULL, 0);
        const char *env_seed = getenv("HARNESS_SEED");
        if (env_seed && *env_seed) seed = strtoull(env_seed, NULL, 0);
        long made = 0;
        t0 = now();
        rc |= run_random(seed, n, &made);
        printf("random-calls: %ld (seed 0x%" PRIx64 ", %.1f s)\n", made, seed, now() - t0);
    }
    if (all || strcmp(mode, "threads") == 0) {
        int identical = 0;
        t0 = now();
        rc |= run_threads(&identical);
        printf("threads-result: %s (%.1f s)\n", identical ? "bit-identical" : "DIFFERENT", now() - t0);
    }
    if (all || strcmp(mode, "singular") == 0) {
        t0 = now();
        rc |= run_singular();
        printf("singular: done (%.1f s)\n", now() - t0);
    }
    if (g_failures) rc = 1;
    printf("failures: %ld\n", g_failures);
    return rc ? 1 : 0;
}
