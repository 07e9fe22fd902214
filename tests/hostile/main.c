/* The hostile suite's runner: `hostile DIR [all|memory|PROBE...]`, DIR holding the unzipped FMUs
 * as DIR/<model identifier>/. Every probe runs in a forked child under a watchdog (alarm(); a
 * probe running longer than HOSTILE_TIMEOUT seconds, default 10, fails with its name); with
 * HOSTILE_NOFORK=1 (under valgrind) in this process, with the same alarm. `memory` runs only the
 * probes of memory defects (for valgrind). Exit status: the number of failed probes (max 100). */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "hostile.h"

static const char *g_probe;

static void on_alarm(int sig) {
    (void)sig;
    char msg[256];
    int n = snprintf(msg, sizeof msg, "  FAIL: probe %s hung: no answer within the watchdog\n",
                     g_probe ? g_probe : "?");
    if (write(STDOUT_FILENO, msg, (size_t)n) < 0) _exit(3);
    _exit(3);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Runs one probe under the watchdog; 0 if it passed. */
static int run_probe(const Probe *p, const char *dir, unsigned timeout, int nofork) {
    printf("== %s\n", p->name);
    fflush(stdout);
    double t0 = now();
    int failed;
    g_probe = p->name;
    if (nofork) {
        int before = g_failures;
        alarm(timeout);
        p->run(dir);
        alarm(0);
        failed = g_failures != before;
    } else {
        pid_t pid = fork();
        if (pid == 0) {
            alarm(timeout);
            p->run(dir);
            alarm(0);
            printf("   %ld logged messages checked for long digit runs\n", g_messages);
            printf("   %ld calls checked by the rule (no OK with a non-finite value)\n",
                   g_rule_checks);
            fflush(stdout);
            _exit(g_failures ? 1 : 0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        if (WIFSIGNALED(status)) {
            printf("  FAIL: probe %s died of signal %d (%s)\n", p->name, WTERMSIG(status),
                   strsignal(WTERMSIG(status)));
            failed = 1;
        } else {
            failed = WEXITSTATUS(status) != 0;
        }
    }
    printf("   %s %s in %.2f s\n", p->name, failed ? "FAILED" : "passed", now() - t0);
    fflush(stdout);
    return failed;
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s DIR [all|memory|PROBE...]\n", argv[0]);
        return 100;
    }
    setvbuf(stdout, NULL, _IOLBF, 0);
    signal(SIGALRM, on_alarm);
    const char *t = getenv("HOSTILE_TIMEOUT");
    unsigned timeout = t ? (unsigned)atoi(t) : 10;
    int nofork = getenv("HOSTILE_NOFORK") != NULL;
    const Probe *sets[2];
    int counts[2];
    probes_values(&sets[0], &counts[0]);
    probes_states(&sets[1], &counts[1]);
    int only_memory = argc > 2 && !strcmp(argv[2], "memory");
    int all = argc == 2 || !strcmp(argv[2], "all") || only_memory;
    int failed = 0, ran = 0;
    for (int s = 0; s < 2; s++)
        for (int i = 0; i < counts[s]; i++) {
            const Probe *p = &sets[s][i];
            int chosen = all && (!only_memory || p->memory);
            for (int a = 2; a < argc && !all; a++) chosen |= !strcmp(argv[a], p->name);
            if (!chosen) continue;
            ran++;
            failed += run_probe(p, argv[1], timeout, nofork);
        }
    printf("hostile-probes: %d run, %d failed (watchdog %u s)\n", ran, failed, timeout);
    if (nofork) {
        printf("   %ld logged messages checked for long digit runs\n", g_messages);
        printf("   %ld calls checked by the rule (no OK with a non-finite value)\n", g_rule_checks);
    }
    if (ran == 0) return 100;
    return failed > 100 ? 100 : failed;
}
