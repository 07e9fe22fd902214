/* Loading an unzipped FMU, its variables by name from modelDescription.xml, the checking logger,
 * and the checks every probe shares. */
#include <ctype.h>
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hostile.h"

Log g_log;
int g_failures;
long g_messages;
void (*g_log_hook)(fmi2Component env, fmi2Status status, const char *msg);

void fail(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    printf("  FAIL: ");
    vprintf(fmt, ap);
    printf("\n");
    va_end(ap);
    fflush(stdout);
    g_failures++;
}

static char *slurp(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    if (fread(s, 1, (size_t)n, f) != (size_t)n) n = 0;
    s[n] = 0;
    fclose(f);
    return s;
}

/* The value of attribute `name` in the tag starting at `tag` (up to its '>'). */
static int attr(const char *tag, const char *name, char *out, size_t cap) {
    const char *end = strchr(tag, '>');
    size_t len = strlen(name);
    for (const char *p = tag; p && p < end; p++) {
        if (strncmp(p, name, len) == 0 && p[len] == '=' && p[len + 1] == '"' &&
            isspace((unsigned char)p[-1])) {
            const char *v = p + len + 2, *q = strchr(v, '"');
            size_t n = (size_t)(q - v) < cap - 1 ? (size_t)(q - v) : cap - 1;
            memcpy(out, v, n);
            out[n] = 0;
            return 1;
        }
    }
    return 0;
}

int load_fmu(Fmu *fmu, const char *dir, const char *id) {
    char path[4096];
    memset(fmu, 0, sizeof *fmu);
    fmu->id = id;
    snprintf(path, sizeof path, "%s/%s/modelDescription.xml", dir, id);
    char *xml = slurp(path);
    if (!xml) {
        fail("%s: cannot read %s", id, path);
        return 0;
    }
    if (!attr(strstr(xml, "<fmiModelDescription"), "guid", fmu->guid, sizeof fmu->guid))
        fail("%s: no guid in modelDescription.xml", id);
    char nz[16] = "0";
    attr(strstr(xml, "<fmiModelDescription"), "numberOfEventIndicators", nz, sizeof nz);
    fmu->nz = atoi(nz);
    for (const char *p = strstr(xml, "derivative=\""); p; p = strstr(p + 1, "derivative=\""))
        fmu->nx++;
    for (const char *p = strstr(xml, "<ScalarVariable"); p && fmu->nvars < MAX_VARS;
         p = strstr(p + 1, "<ScalarVariable")) {
        Var *v = &fmu->vars[fmu->nvars++];
        char vr[32] = "";
        attr(p, "name", v->name, sizeof v->name);
        attr(p, "valueReference", vr, sizeof vr);
        if (!attr(p, "causality", v->causality, sizeof v->causality))
            strcpy(v->causality, "local");
        v->vr = (fmi2ValueReference)strtoul(vr, NULL, 10);
        const char *t = strchr(strchr(p, '>') + 1, '<');
        sscanf(t + 1, "%15[A-Za-z]", v->type);
    }
    free(xml);
    snprintf(fmu->resources, sizeof fmu->resources, "file://%s/%s/resources", dir, id);
    snprintf(path, sizeof path, "%s/%s/binaries/linux64/%s.so", dir, id, id);
    void *so = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!so) {
        fail("%s: dlopen: %s", id, dlerror());
        return 0;
    }
    static const char *names[FMI2_NFUNCS] = {
        "GetTypesPlatform", "GetVersion", "SetDebugLogging", "Instantiate", "FreeInstance",
        "SetupExperiment", "EnterInitializationMode", "ExitInitializationMode", "Terminate",
        "Reset", "GetReal", "GetInteger", "GetBoolean", "GetString", "SetReal", "SetInteger",
        "SetBoolean", "SetString", "GetFMUstate", "SetFMUstate", "FreeFMUstate",
        "SerializedFMUstateSize", "SerializeFMUstate", "DeSerializeFMUstate",
        "GetDirectionalDerivative", "SetRealInputDerivatives", "GetRealOutputDerivatives",
        "DoStep", "CancelStep", "GetStatus", "GetRealStatus", "GetIntegerStatus",
        "GetBooleanStatus", "GetStringStatus"};
    Fmi2 raw;
    void **slots = (void **)&raw;
    for (int i = 0; i < FMI2_NFUNCS; i++) {
        char sym[64];
        snprintf(sym, sizeof sym, "fmi2%s", names[i]);
        slots[i] = dlsym(so, sym);
        if (!slots[i]) fail("%s: no symbol %s", id, sym);
    }
    /* Model Exchange, where the FMU offers it (NULL otherwise). */
    static const char *me_names[] = {"EnterEventMode",      "NewDiscreteStates",
                                     "EnterContinuousTimeMode", "SetTime",
                                     "SetContinuousStates", "GetDerivatives",
                                     "GetEventIndicators",  "GetContinuousStates"};
    Fmi2Me raw_me;
    void **me_slots = (void **)&raw_me;
    for (size_t i = 0; i < sizeof me_names / sizeof *me_names; i++) {
        char sym[64];
        snprintf(sym, sizeof sym, "fmi2%s", me_names[i]);
        me_slots[i] = dlsym(so, sym);
    }
    rule_wrap(fmu, &raw, &raw_me);
    return 1;
}

const Var *find_var(const Fmu *fmu, const char *name) {
    for (int i = 0; i < fmu->nvars; i++)
        if (strcmp(fmu->vars[i].name, name) == 0) return &fmu->vars[i];
    return NULL;
}

const Var *var(const Fmu *fmu, const char *name) {
    const Var *v = find_var(fmu, name);
    if (!v) {
        fail("%s: no variable %s in modelDescription.xml", fmu->id, name);
        exit(1);
    }
    return v;
}

fmi2ValueReference vr_of(const Fmu *fmu, const char *name) { return var(fmu, name)->vr; }

/* Item 9: no number printed with more than 20 digits in a row. */
static void check_message(const char *msg) {
    int run = 0;
    for (const char *p = msg; *p; p++) {
        run = isdigit((unsigned char)*p) ? run + 1 : 0;
        if (run > 20) {
            fail("a message prints a number with more than 20 digits: %.300s", msg);
            return;
        }
    }
}

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)instance;
    (void)category;
    char msg[8192];
    va_list ap;
    va_start(ap, message);
    vsnprintf(msg, sizeof msg, message ? message : "(null)", ap);
    va_end(ap);
    g_messages++;
    check_message(msg);
    if (getenv("HOSTILE_VERBOSE")) printf("    [log %d] %s\n", status, msg);
    size_t used = strlen(g_log.text);
    snprintf(g_log.text + used, sizeof g_log.text - used, "[%d] %s\n", status, msg);
    if (status > g_log.worst) g_log.worst = status;
    g_log.count++;
    if (g_log_hook) g_log_hook(env, status, msg);
}

fmi2CallbackFunctions *callbacks(void *env) {
    static fmi2CallbackFunctions cb;
    cb = (fmi2CallbackFunctions){logger, calloc, free, NULL, env};
    return &cb;
}

void log_clear(void) {
    g_log.text[0] = 0;
    g_log.worst = 0;
    g_log.count = 0;
}

/* Instantiated with logging on, experiment set up from 0, and (if asked) in initialization mode. */
fmi2Component new_instance(const Fmu *fmu, int enter_init) {
    fmi2Component c = fmu->f.Instantiate(fmu->id, fmi2CoSimulation, fmu->guid, fmu->resources,
                                         callbacks(NULL), fmi2False, fmi2True);
    if (!c) {
        fail("%s: fmi2Instantiate returned NULL: %s", fmu->id, g_log.text);
        exit(1);
    }
    if (fmu->f.SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) != fmi2OK)
        fail("%s: fmi2SetupExperiment", fmu->id);
    if (enter_init && fmu->f.EnterInitializationMode(c) != fmi2OK)
        fail("%s: fmi2EnterInitializationMode", fmu->id);
    return c;
}

fmi2Status set_real(const Fmu *fmu, fmi2Component c, const char *name, double v) {
    fmi2ValueReference r = vr_of(fmu, name);
    return fmu->f.SetReal(c, &r, 1, &v);
}

fmi2Status get_real(const Fmu *fmu, fmi2Component c, const char *name, double *v) {
    fmi2ValueReference r = vr_of(fmu, name);
    return fmu->f.GetReal(c, &r, 1, v);
}

fmi2Status check_outputs(const Fmu *fmu, fmi2Component c, const char *what) {
    fmi2ValueReference vrs[MAX_VARS];
    const char *names[MAX_VARS];
    double v[MAX_VARS];
    size_t n = 0;
    for (int i = 0; i < fmu->nvars; i++)
        if (!strcmp(fmu->vars[i].causality, "output") && !strcmp(fmu->vars[i].type, "Real")) {
            names[n] = fmu->vars[i].name;
            vrs[n++] = fmu->vars[i].vr;
        }
    for (size_t i = 0; i < n; i++) v[i] = 1234.5;
    fmi2Status s = fmu->f.GetReal(c, vrs, n, v);
    if (s == fmi2OK || s == fmi2Warning) {
        for (size_t i = 0; i < n; i++)
            if (!isfinite(v[i]))
                fail("%s: %s: output %s = %g with status %d", fmu->id, what, names[i], v[i], s);
    } else if (s != fmi2Error) {
        fail("%s: %s: fmi2GetReal of the outputs answered %d", fmu->id, what, s);
    }
    /* one by one too: each output alone must be finite or refused */
    for (size_t i = 0; i < n; i++) {
        double x = 0;
        fmi2Status si = fmu->f.GetReal(c, &vrs[i], 1, &x);
        if ((si == fmi2OK || si == fmi2Warning) && !isfinite(x))
            fail("%s: %s: output %s alone = %g with status %d", fmu->id, what, names[i], x, si);
        if (si != s)
            fail("%s: %s: %s alone answers %d, all outputs %d", fmu->id, what, names[i], si, s);
    }
    return s;
}

int accepted(const Fmu *fmu, fmi2Component c, fmi2Status s, const char *what) {
    if (s != fmi2OK && s != fmi2Warning) {
        fail("%s: %s: status %d, expected OK or Warning; log: %.2000s", fmu->id, what, s,
             g_log.text);
        return 0;
    }
    check_outputs(fmu, c, what);
    return 1;
}

int refused(fmi2Status s, const char *what, const char *name, const char *value) {
    if (s != fmi2Discard && s != fmi2Error) {
        fail("%s: status %d, expected Discard or Error", what, s);
        return 0;
    }
    const char *line = g_log.text;
    while (line && *line) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        char buf[8192];
        snprintf(buf, sizeof buf, "%.*s", (int)len, line);
        if ((buf[1] == '2' || buf[1] == '3') && strstr(buf, name) && strstr(buf, value)) return 1;
        line = end ? end + 1 : NULL;
    }
    fail("%s: refused (%d) but no Discard/Error message names %s and %s; log: %.2000s", what, s,
         name, value, g_log.text);
    return 0;
}

int state_layout(const unsigned char *b, size_t n, Layout *l) {
    if (n < 80 || memcmp(b, "SRFMI2ST", 8) != 0) return 0;
    uint32_t guid;
    memcpy(&guid, b + 12, 4);
    size_t p = 16 + guid + 1 + 8 + 9 + 9; /* state, start, stop?, tolerance? */
    l->time_at = p;
    p += 8 + 1 + 8; /* time, terminated, last successful time */
    uint64_t len;
    memcpy(&len, b + p, 8);
    l->payload = p + 8;
    l->npayload = (size_t)len;
    return l->payload + l->npayload + 8 == n;
}

void reseal(unsigned char *b, size_t n) {
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < n - 8; i++) {
        h ^= b[i];
        h *= 0x100000001b3ULL;
    }
    memcpy(b + n - 8, &h, 8);
}
