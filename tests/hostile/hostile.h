/* The hostile suite: well-formed calls with absurd values, and calls in orders real importers
 * make, against the three packaged FMUs (issue 17). See README.md beside this file. */
#ifndef HOSTILE_H
#define HOSTILE_H

#include <stddef.h>
#include <stdint.h>

#include "../harness/fmi2.h"

enum { MAX_VARS = 256 };

/* One ScalarVariable of modelDescription.xml, looked up by name at run time. */
typedef struct {
    char name[64];
    fmi2ValueReference vr;
    char causality[16];
    char type[16]; /* Real, Integer, Boolean */
} Var;

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

/* The Model Exchange functions the suite calls. */
typedef struct {
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*SetTime)(fmi2Component, fmi2Real);
    fmi2Status (*SetContinuousStates)(fmi2Component, const fmi2Real[], size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, fmi2Real[], size_t);
} Fmi2Me;

/* One unzipped, dlopened FMU. Its function tables `f` and `me` call the FMU through the suite's
 * rule (rule.c): after every call, no fmi2OK or fmi2Warning with a non-finite output,
 * derivative or event indicator. */
typedef struct {
    const char *id; /* model identifier */
    char guid[64];
    char resources[4200];
    Fmi2 f;
    Fmi2Me me;
    Var vars[MAX_VARS];
    int nvars;
    int nx, nz; /* continuous states and event indicators (Model Exchange) */
} Fmu;

/* rule.c: `f` and `me` of `fmu` replaced by the checking wrappers over `raw` and `raw_me`. */
void rule_wrap(Fmu *fmu, const Fmi2 *raw, const Fmi2Me *raw_me);
extern long g_rule_checks; /* calls after which the rule was checked */

/* What the logger saw during the current call. */
typedef struct {
    char text[16384];
    int worst; /* highest status logged */
    int count;
} Log;

extern Log g_log;
extern int g_failures;
extern long g_messages; /* every message logged so far, checked for long digit runs */

int load_fmu(Fmu *fmu, const char *dir, const char *id);
const Var *var(const Fmu *fmu, const char *name);    /* aborts the probe if missing */
const Var *find_var(const Fmu *fmu, const char *name); /* NULL if missing */
fmi2ValueReference vr_of(const Fmu *fmu, const char *name);

/* The logger: records every message in g_log and checks it (item 9). A probe may set a hook
 * the logger calls for each message (the re-entry probes). */
extern void (*g_log_hook)(fmi2Component env, fmi2Status status, const char *msg);
fmi2CallbackFunctions *callbacks(void *env);
void log_clear(void);

fmi2Component new_instance(const Fmu *fmu, int enter_init);
fmi2Status set_real(const Fmu *fmu, fmi2Component c, const char *name, double v);
fmi2Status get_real(const Fmu *fmu, fmi2Component c, const char *name, double *v);

/* Every Real output read at once; an accepted read must give finite values. Returns the status
 * of fmi2GetReal. */
fmi2Status check_outputs(const Fmu *fmu, fmi2Component c, const char *what);
/* fmi2OK or fmi2Warning, then every output finite (or refused as a whole with fmi2Error). */
int accepted(const Fmu *fmu, fmi2Component c, fmi2Status s, const char *what);
/* fmi2Discard or fmi2Error, and a message of that call names `name` and `value`. */
int refused(fmi2Status s, const char *what, const char *name, const char *value);

void fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* The serialized state format of fmi/src/state.rs: header, payload of f64 records, FNV-1a 64. */
typedef struct {
    size_t payload;   /* offset of the slave payload */
    size_t npayload;  /* its length in bytes */
    size_t time_at;   /* offset of the FMU's time (f64) */
} Layout;
int state_layout(const unsigned char *b, size_t n, Layout *l);
void reseal(unsigned char *b, size_t n); /* recompute the checksum */

/* A probe: name, function, and whether it runs in the memory (valgrind) set. */
typedef struct {
    const char *name;
    void (*run)(const char *dir);
    int memory;
} Probe;

void probes_values(const Probe **list, int *n);
void probes_states(const Probe **list, int *n);

#endif
