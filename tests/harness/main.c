/* harness <fmu-dir> <mode> [args]: drives StewartPlatform.so from an unzipped FMU.
 *   table              the §4.2.4 state table, every function in every state
 *   bad                bad arguments
 *   memcheck [parts]   the workload run under valgrind (parts: 1 = run + cycles, 2 = states, 3 = both)
 *   random [seed] [n]  random call sequences checked against a model of the state machine
 *   threads            8 instances in 8 threads vs. the same 8 runs serially
 *   singular           the paper's singular path: force limit, or fmi2Discard
 *   dump <file>        the default 1 s run's outputs to <file> (raw doubles)
 *   compare <file>     the default run against such a dump: prints the relative difference,
 *                      fails above 1e-12 (HARNESS_COMPARE_RTOL)
 *   reload [n] [norss] n (1000) load/instantiate/step/free/unload cycles; RSS growth < 1 MB
 *                      (norss: not checked, for valgrind)
 *   all                table, bad, random, threads, singular
 * Exit status 0 only if every check passed. Results go to stdout as "key: value" lines. */
#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s <unzipped-fmu-dir> table|bad|memcheck|random [seed] [n]|threads|singular|all\n",
                argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    const char *mode = argv[2];
    if (strcmp(mode, "reload") == 0) {
        /* loads and unloads the library itself */
        double t = now();
        int rss = !(argc > 4 && strcmp(argv[4], "norss") == 0);
        int rc = run_reload(argv[1], argc > 3 ? atoi(argv[3]) : 1000, rss);
        printf("reload done (%.1f s)\nfailures: %ld\n", now() - t, g_failures);
        return rc || g_failures ? 1 : 0;
    }
    if (load_fmu(argv[1]) != 0) return 1;
    printf("loaded %s/%s: all %d functions resolved\n", argv[1], LIB_SUBPATH, FMI2_NFUNCS);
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
    if (strcmp(mode, "dump") == 0 || strcmp(mode, "compare") == 0) {
        if (argc < 4) {
            fprintf(stderr, "%s needs a file\n", mode);
            return 2;
        }
        t0 = now();
        rc |= mode[0] == 'd' ? run_dump(argv[3]) : run_compare(argv[3]);
        printf("%s: done (%.1f s)\n", mode, now() - t0);
    }
    if (g_failures) rc = 1;
    printf("failures: %ld\n", g_failures);
    return rc ? 1 : 0;
}
