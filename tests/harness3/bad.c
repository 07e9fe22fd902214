/* Bad input: NULL instances and pointers, unknown value references, wrong counts, values out of
 * range or not finite, a wrong token, options the FMU does not offer, foreign FMU states,
 * garbage serialized states. Each must answer fmi3Error (or NULL) with a message naming what is
 * wrong, never crash, and leave the instance usable. */
#include <math.h>
#include <string.h>

#include "h3.h"

static long g_tried;

/* The call's status must be fmi3Error and the last message must contain `needle`. */
static void expect(Inst *in, fmi3Status s, const char *needle, const char *what) {
    g_tried++;
    CHECK(s == fmi3Error, "%s: status %d, expected fmi3Error", what, s);
    if (needle) CHECK(strstr(in->env.last, needle) != NULL, "%s: message \"%s\" lacks \"%s\"", what, in->env.last, needle);
}

static void instantiation(void) {
    Env env = {0};
    fmi3Instance c;
    c = G.InstantiateCoSimulation("x", "wrong-token", RESOURCES, false, false, false, false, NULL, 0, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "instantiationToken"), "a wrong token: %p (%s)", c, env.last);
    c = G.InstantiateCoSimulation("x", NULL, RESOURCES, false, false, false, false, NULL, 0, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "instantiationToken"), "a NULL token: %p (%s)", c, env.last);
    c = G.InstantiateCoSimulation("", TOKEN, RESOURCES, false, false, false, false, NULL, 0, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "instanceName"), "an empty name: %p (%s)", c, env.last);
    c = G.InstantiateCoSimulation(NULL, TOKEN, RESOURCES, false, false, false, false, NULL, 0, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "instanceName"), "a NULL name: %p (%s)", c, env.last);
    c = G.InstantiateCoSimulation("x", TOKEN, RESOURCES, false, false, true, false, NULL, 0, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "eventModeUsed"), "eventModeUsed: %p (%s)", c, env.last);
    fmi3ValueReference vr = VR_MASS;
    c = G.InstantiateCoSimulation("x", TOKEN, RESOURCES, false, false, false, false, &vr, 1, &env, log_message, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "nRequiredIntermediateVariables"), "intermediate variables: %p (%s)", c, env.last);
    c = G.InstantiateScheduledExecution("x", TOKEN, RESOURCES, false, false, &env, log_message, NULL, NULL, NULL);
    g_tried++;
    CHECK(!c && strstr(env.last, "Scheduled"), "scheduled execution: %p (%s)", c, env.last);
    /* no logger, a NULL resource path: still an instance */
    c = G.InstantiateCoSimulation("x", TOKEN, NULL, false, false, false, false, NULL, 0, NULL, NULL, NULL);
    g_tried++;
    CHECK(c != NULL, "no logger and no resource path: no instance");
    if (c) G.FreeInstance(c);
}

static void null_instance(void) {
    double x = 0;
    fmi3ValueReference vr = VR_TIME;
    fmi3Boolean a, b, d, e, f;
    fmi3FMUState s = NULL;
    size_t n;
    fmi3Status r[] = {
        G.SetDebugLogging(NULL, true, 0, NULL), G.EnterInitializationMode(NULL, false, 0, 0, false, 0),
        G.ExitInitializationMode(NULL), G.Terminate(NULL), G.Reset(NULL), G.GetFloat64(NULL, &vr, 1, &x, 1),
        G.SetFloat64(NULL, &vr, 1, &x, 1), G.GetFMUState(NULL, &s), G.DoStep(NULL, 0, 1e-3, true, &a, &b, &d, &x),
        G.UpdateDiscreteStates(NULL, &a, &b, &d, &e, &f, &x), G.SetTime(NULL, 0), G.GetNumberOfContinuousStates(NULL, &n),
        G.EnterConfigurationMode(NULL), G.GetContinuousStates(NULL, &x, 1)};
    for (size_t i = 0; i < sizeof r / sizeof r[0]; i++) {
        g_tried++;
        CHECK(r[i] == fmi3Error, "NULL instance, call %zu: status %d", i, r[i]);
    }
    G.FreeInstance(NULL);
}

/* `in` is in Step Mode (getters), `fresh` instantiated (every parameter settable). */
static void values(Inst *in, Inst *fresh) {
    fmi3Instance c = in->c, f0 = fresh->c;
    fmi3ValueReference vr = VR_MASS, bogus = 1000000, tvr = VR_TIME, mode = VR_MODE;
    double x = 1.0, two[2];
    fmi3Int32 i = 0;
    expect(in, G.GetFloat64(c, &bogus, 1, &x, 1), "unknown value reference 1000000", "GetFloat64 unknown vr");
    expect(in, G.GetFloat64(c, &vr, 1, two, 2), "nValues = 2", "GetFloat64 nValues");
    expect(in, G.GetFloat64(c, NULL, 1, &x, 1), "valueReferences", "GetFloat64 NULL vr");
    expect(in, G.GetFloat64(c, &vr, 1, NULL, 1), "values", "GetFloat64 NULL values");
    expect(in, G.GetInt32(c, &vr, 1, &i, 1), "no Int32 variable", "GetInt32 of a Float64");
    expect(in, G.GetFloat64(c, &mode, 1, &x, 1), "no Float64 variable", "GetFloat64 of an Enumeration");
    expect(in, G.GetInt32(c, &mode, 1, &i, 1), "fmi3GetInt64", "GetInt32 of an Enumeration");
    expect(fresh, G.SetInt32(f0, &mode, 1, &i, 1), "control.mode", "SetInt32 of an Enumeration");
    {
        fmi3Int64 items[2] = {0, 4};
        expect(fresh, G.SetInt64(f0, &mode, 1, &items[0], 1), "below min = 1", "SetInt64 below the items");
        expect(fresh, G.SetInt64(f0, &mode, 1, &items[1], 1), "above max = 3", "SetInt64 above the items");
    }
    x = NAN;
    expect(fresh, G.SetFloat64(f0, &vr, 1, &x, 1), "platform.mass", "SetFloat64 NaN");
    x = INFINITY;
    expect(fresh, G.SetFloat64(f0, &vr, 1, &x, 1), "not finite", "SetFloat64 inf");
    x = -1.0;
    fmi3ValueReference limit = VR_FORCE_LIMIT;
    expect(fresh, G.SetFloat64(f0, &limit, 1, &x, 1), "below min", "SetFloat64 below min");
    expect(in, G.SetFloat64(c, &tvr, 1, &x, 1), "independent variable", "SetFloat64 time");
    fmi3ValueReference out = VR_FORCE1;
    x = 1.0;
    expect(in, G.SetFloat64(c, &out, 1, &x, 1), "causality output", "SetFloat64 of an output");
    fmi3Float32 f = 0;
    expect(in, G.GetFloat32(c, &vr, 1, &f, 1), "no Float32 variable", "GetFloat32");
    fmi3String str = "x";
    expect(in, G.SetString(c, &vr, 1, &str, 1), "no String variable", "SetString");
    fmi3Clock clock = 0;
    expect(in, G.GetClock(c, &vr, 1, &clock), "no Clock variable", "GetClock");
    expect(in, G.SetDebugLogging(c, true, 1, &str), "unknown log category", "SetDebugLogging category");
}

static void stepping(Inst *in) {
    fmi3Instance c = in->c;
    fmi3Boolean a, b, d;
    double last;
    expect(in, G.DoStep(c, 0.0, 0.0, true, &a, &b, &d, &last), "communicationStepSize", "DoStep h = 0");
    expect(in, G.DoStep(c, 0.0, NAN, true, &a, &b, &d, &last), "communicationStepSize", "DoStep h = NaN");
    expect(in, G.DoStep(c, 0.5, 1e-3, true, &a, &b, &d, &last), "currentCommunicationPoint", "DoStep t off");
    expect(in, G.DoStep(c, 0.0, 1e-3, true, NULL, &b, &d, &last), "eventHandlingNeeded", "DoStep NULL out");
    expect(in, G.DoStep(c, 0.0, 1e-3, true, &a, &b, &d, NULL), "lastSuccessfulTime", "DoStep NULL last");
    expect(in, G.SetTime(c, 0.1), "fmi3SetTime", "SetTime in Co-Simulation");
    expect(in, G.EnterStepMode(c), "fmi3EnterStepMode", "EnterStepMode in Step Mode");
    expect(in, G.EnterConfigurationMode(c), "structural parameters", "EnterConfigurationMode");
    size_t n = 0;
    expect(in, G.GetNumberOfVariableDependencies(c, VR_FORCE1, &n), "providesPerElementDependencies", "dependencies");
    fmi3ValueReference u = VR_FORCE1, k = VR_MASS;
    double seed = 1, out = 0;
    expect(in, G.GetDirectionalDerivative(c, &u, 1, &k, 1, &seed, 2, &out, 1), "nSeed", "directional nSeed");
    expect(in, G.GetDirectionalDerivative(c, &u, 1, &k, 1, &seed, 1, &out, 1), "Co-Simulation", "directional in CS");
    CHECK(step(in, 1e-3) == fmi3OK, "the instance is not usable after the bad calls: %s", in->env.last);
}

static void states(Inst *in, Inst *other) {
    fmi3Instance c = in->c;
    fmi3FMUState s = NULL, foreign = NULL, t = NULL;
    CHECK(G.GetFMUState(c, &s) == fmi3OK, "GetFMUState");
    CHECK(G.GetFMUState(other->c, &foreign) == fmi3OK, "GetFMUState of the other instance");
    expect(in, G.SetFMUState(c, foreign), "not made by this instance", "SetFMUState foreign");
    expect(in, G.SetFMUState(c, NULL), "FMUstate", "SetFMUState NULL");
    size_t sz = 0;
    CHECK(G.SerializedFMUStateSize(c, s, &sz) == fmi3OK && sz > 0 && sz < 100000, "size %zu", sz);
    static fmi3Byte bytes[100000];
    expect(in, G.SerializeFMUState(c, s, bytes, sz - 1), "bytes needed", "SerializeFMUState short");
    CHECK(G.SerializeFMUState(c, s, bytes, sz) == fmi3OK, "SerializeFMUState");
    expect(in, G.DeserializeFMUState(c, bytes, sz - 1, &t), "serialized state", "DeserializeFMUState truncated");
    bytes[sz / 2] ^= 0x40;
    expect(in, G.DeserializeFMUState(c, bytes, sz, &t), "checksum", "DeserializeFMUState corrupted");
    bytes[sz / 2] ^= 0x40;
    expect(in, G.DeserializeFMUState(c, bytes, 3, &t), "too short", "DeserializeFMUState 3 bytes");
    CHECK(t == NULL, "a failed deserialization allocated a state");
    CHECK(G.FreeFMUState(c, &s) == fmi3OK && s == NULL, "FreeFMUState");
    fmi3FMUState again = foreign;
    expect(in, G.FreeFMUState(c, &again), "nothing freed", "FreeFMUState foreign");
    CHECK(G.FreeFMUState(other->c, &foreign) == fmi3OK, "FreeFMUState of its own");
}

static void model_exchange(Inst *me) {
    fmi3Instance c = me->c;
    size_t nx = 0, nz = 0;
    CHECK(G.GetNumberOfContinuousStates(c, &nx) == fmi3OK && nx > 0 && nx < 64, "nx = %zu", nx);
    CHECK(G.GetNumberOfEventIndicators(c, &nz) == fmi3OK, "nz");
    double x[64];
    expect(me, G.GetContinuousStates(c, x, nx + 1), "nx", "GetContinuousStates nx + 1");
    expect(me, G.GetContinuousStates(c, NULL, nx), "x", "GetContinuousStates NULL");
    CHECK(G.GetContinuousStates(c, x, nx) == fmi3OK, "GetContinuousStates");
    x[0] = NAN;
    expect(me, G.SetContinuousStates(c, x, nx), "not finite", "SetContinuousStates NaN");
    expect(me, G.SetTime(c, -1.0), "startTime", "SetTime before the start");
    fmi3Boolean a, b;
    expect(me, G.CompletedIntegratorStep(c, true, NULL, &b), "enterEventMode", "CompletedIntegratorStep NULL");
    (void)a;
    expect(me, G.DoStep(c, 0.0, 1e-3, true, &a, &b, &b, x), "not allowed in state", "DoStep in ME");
}

int run_bad(long *tried) {
    g_tried = 0;
    instantiation();
    null_instance();
    Inst cs, other, me, fresh;
    if (inst_new(&cs, 0) || bring(&cs, S_STEP) || inst_new(&other, 0) || bring(&other, S_STEP) ||
        inst_new(&fresh, 0) ||
        inst_new(&me, 1) || bring(&me, S_CONT)) {
        CHECK(0, "cannot set up the instances");
        return 1;
    }
    values(&cs, &fresh);
    stepping(&cs);
    states(&cs, &other);
    model_exchange(&me);
    inst_free(&cs);
    inst_free(&other);
    inst_free(&me);
    inst_free(&fresh);
    *tried = g_tried;
    return g_failures ? 1 : 0;
}
