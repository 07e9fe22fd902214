/* What differs between the POSIX and the Windows (mingw-w64, run under wine) builds of the
 * harness: loading the library, the resource URI, the watchdog, the clock. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _WIN32
#define WIN32_LEAN_AND_MEAN
#include <windows.h>
#else
#include <dlfcn.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>
#endif

#include "harness.h"

static void *g_lib;

void *lib_open(const char *path) {
#ifdef _WIN32
    g_lib = (void *)LoadLibraryA(path);
    if (!g_lib) fprintf(stderr, "LoadLibrary %s: error %lu\n", path, (unsigned long)GetLastError());
#else
    g_lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!g_lib) fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
#endif
    return g_lib;
}

void *lib_symbol(const char *name) {
#ifdef _WIN32
    FARPROC p = GetProcAddress((HMODULE)g_lib, name);
    void *q;
    memcpy(&q, &p, sizeof q); /* a function pointer as a data pointer, as dlsym gives it */
    return q;
#else
    dlerror();
    return dlsym(g_lib, name);
#endif
}

int lib_close(void) {
    if (!g_lib) return 0;
#ifdef _WIN32
    int rc = FreeLibrary((HMODULE)g_lib) ? 0 : -1;
#else
    int rc = dlclose(g_lib);
#endif
    g_lib = NULL;
    return rc;
}

/* file:///abs/dir/resources (POSIX) or file:///C:/abs/dir/resources (Windows) */
void resource_uri_for(const char *dir, char *out, size_t n) {
#ifdef _WIN32
    char real[MAX_PATH];
    if (!_fullpath(real, dir, sizeof real)) snprintf(real, sizeof real, "%s", dir);
    for (char *p = real; *p; p++)
        if (*p == '\\') *p = '/';
    snprintf(out, n, "file:///%s/resources", real);
#else
    char real[PATH_MAX];
    if (!realpath(dir, real)) snprintf(real, sizeof real, "%s", dir);
    snprintf(out, n, "file://%s/resources", real);
#endif
}

double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* ---- the watchdog: on_expiry runs (and must exit) if not disarmed within `seconds` ---- */

static void (*volatile g_expiry)(void);

#ifdef _WIN32
static volatile LONGLONG g_deadline; /* GetTickCount64 ms; 0 = disarmed */

static DWORD WINAPI watchdog_thread(LPVOID arg) {
    (void)arg;
    for (;;) {
        Sleep(50);
        LONGLONG d = g_deadline;
        if (d && (LONGLONG)GetTickCount64() > d && g_expiry) g_expiry();
    }
    return 0;
}

void watchdog_arm(int seconds, void (*on_expiry)(void)) {
    static int started;
    g_expiry = on_expiry;
    g_deadline = seconds > 0 ? (LONGLONG)GetTickCount64() + 1000LL * seconds : 0;
    if (!started && seconds > 0) {
        started = 1;
        CloseHandle(CreateThread(NULL, 0, watchdog_thread, NULL, 0, NULL));
    }
}
#else
static void on_alarm(int sig) {
    (void)sig;
    if (g_expiry) g_expiry();
    _exit(3);
}

void watchdog_arm(int seconds, void (*on_expiry)(void)) {
    g_expiry = on_expiry;
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    sigaction(SIGALRM, &sa, NULL);
    alarm(seconds > 0 ? (unsigned)seconds : 0);
}
#endif
