/* The FMI 3 harness: `harness3 <unzipped FMU dir> <mode> [args]`, modes
 *   table | bad | random <seed> <calls> | dump <file> | compare <file> | memcheck | reload <n>
 * Prints one summary line per mode ("<mode>-...: <figure>") and exits non-zero on any failure. */
#include <stdlib.h>
#include <string.h>

#include "h3.h"

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s <fmu dir> table|bad|random S N|dump F|compare F|memcheck|reload N\n", argv[0]);
        return 2;
    }
    const char *dir = argv[1], *mode = argv[2];
    if (load_fmu(dir)) return 2;
    int rc = 2;
    const char *version = G.GetVersion();
    CHECK(version && !strcmp(version, "3.0"), "fmi3GetVersion: %s", version ? version : "NULL");
    if (!strcmp(mode, "table")) {
        long cells = 0;
        rc = run_table(&cells);
        printf("table-cells: %ld\n", cells);
    } else if (!strcmp(mode, "bad")) {
        long tried = 0;
        rc = run_bad(&tried);
        printf("bad-inputs: %ld\n", tried);
    } else if (!strcmp(mode, "random") && argc >= 5) {
        long made = 0;
        unsigned long long seed = strtoull(argv[3], NULL, 0);
        rc = run_random(seed, atol(argv[4]), &made);
        printf("random-calls: %ld\n", made);
    } else if (!strcmp(mode, "dump") && argc >= 4) {
        rc = run_dump(argv[3]);
    } else if (!strcmp(mode, "compare") && argc >= 4) {
        rc = run_compare(argv[3]);
    } else if (!strcmp(mode, "memcheck")) {
        rc = run_memcheck();
    } else if (!strcmp(mode, "reload") && argc >= 4) {
        rc = run_reload(dir, atoi(argv[3]));
    } else {
        fprintf(stderr, "unknown mode %s\n", mode);
    }
    if (strcmp(mode, "reload")) unload_fmu();
    if (g_failures) printf("%s: %ld failures\n", mode, g_failures);
    return rc ? rc : (g_failures ? 1 : 0);
}
