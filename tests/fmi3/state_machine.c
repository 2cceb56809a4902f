/* The FMI 3.0 co-simulation state machine of TrackedStation, through its C ABI: every function
 * of fmi3Functions.h called in every state an instance can reach, against the states in which
 * FMI 3.0 (§4.2, co-simulation without event mode) allows it, typed here from the standard.
 *
 * Compiled against fmpy's copy of the standard's headers and linked to the FMU's binary, so
 * that every declaration of the header must be exported by the library with the header's
 * name. Run by tests/test_fmi3.py:
 *   state_machine <instantiationToken> <vr road.zIn> <vr road.profile> <vr hull.mass>
 *                 <vr road.seed> <vr track.inContact>
 * Prints one line per failed check and exits with their number.
 *
 * States: I instantiated, N initialization mode, S step mode, D step discarded (fmi3DoStep
 * returned fmi3Discard), T terminated, E error. "*" marks a function of a feature this FMU
 * does not offer: fmi3Error with "not offered" in every state (the event-mode functions,
 * common to both interfaces in FMI 3.0, among them: co-simulation has no event mode here,
 * hasEventMode = false). "-" marks a model-exchange function: refused on a co-simulation
 * instance in every state, with a message. */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3Functions.h"

static char last_message[4096];
static int messages;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env; (void)status; (void)category;
    snprintf(last_message, sizeof last_message, "%s", message);
    messages++;
}

static const char *token;
static fmi3ValueReference vr_zin, vr_profile, vr_mass, vr_seed, vr_contact;

static fmi3Instance instantiate(void) {
    return fmi3InstantiateCoSimulation("state machine", token, NULL, fmi3False, fmi3True, fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
}

static fmi3Status step(fmi3Instance c, double t, double h) {
    fmi3Boolean event, terminate, early;
    fmi3Float64 last;
    return fmi3DoStep(c, t, h, fmi3False, &event, &terminate, &early, &last);
}

static int failures;

static void check(int ok, const char *what, char state, const char *detail) {
    if (!ok) {
        printf("%s in state %c: %s (last message: %s)\n", what, state, detail, last_message);
        failures++;
    }
}

/* A fresh instance in the given state. */
static fmi3Instance in_state(char state) {
    fmi3Instance c = instantiate();
    if (!c) {
        printf("fmi3InstantiateCoSimulation returned NULL\n");
        exit(100);
    }
    if (state == 'I') return c;
    /* the road as input, so that a height beyond the stop makes fmi3DoStep discard */
    fmi3Int64 input_profile = 0;
    if (fmi3SetInt64(c, &vr_profile, 1, &input_profile, 1) != fmi3OK) exit(101);
    if (fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) != fmi3OK) exit(102);
    if (state == 'N') return c;
    if (fmi3ExitInitializationMode(c) != fmi3OK) exit(103);
    if (state == 'S') return c;
    if (state == 'T') {
        if (fmi3Terminate(c) != fmi3OK) exit(104);
    } else if (state == 'D') {
        fmi3Float64 far = 1e3;
        if (fmi3SetFloat64(c, &vr_zin, 1, &far, 1) != fmi3OK) exit(105);
        if (step(c, 0.0, 0.01) != fmi3Discard) exit(106);
    } else if (state == 'E') {
        if (step(c, 5.0, 0.01) != fmi3Error) exit(107); /* not the communication point */
    }
    return c;
}

typedef fmi3Status (*Call)(fmi3Instance);

/* ---- each function with valid arguments ---- */
#define NOARGS NULL, 0
static fmi3Status c_SetDebugLogging(fmi3Instance c) { return fmi3SetDebugLogging(c, fmi3True, 0, NULL); }
static fmi3Status c_EnterInitializationMode(fmi3Instance c) { return fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0); }
static fmi3Status c_ExitInitializationMode(fmi3Instance c) { return fmi3ExitInitializationMode(c); }
static fmi3Status c_EnterEventMode(fmi3Instance c) { return fmi3EnterEventMode(c); }
static fmi3Status c_Terminate(fmi3Instance c) { return fmi3Terminate(c); }
static fmi3Status c_Reset(fmi3Instance c) { return fmi3Reset(c); }
static fmi3Status c_GetFloat32(fmi3Instance c) { fmi3Float32 v; return fmi3GetFloat32(c, NOARGS, &v, 0); }
static fmi3Status c_GetFloat64(fmi3Instance c) { fmi3Float64 v; return fmi3GetFloat64(c, &vr_mass, 1, &v, 1); }
static fmi3Status c_GetInt8(fmi3Instance c) { fmi3Int8 v; return fmi3GetInt8(c, NOARGS, &v, 0); }
static fmi3Status c_GetUInt8(fmi3Instance c) { fmi3UInt8 v; return fmi3GetUInt8(c, NOARGS, &v, 0); }
static fmi3Status c_GetInt16(fmi3Instance c) { fmi3Int16 v; return fmi3GetInt16(c, NOARGS, &v, 0); }
static fmi3Status c_GetUInt16(fmi3Instance c) { fmi3UInt16 v; return fmi3GetUInt16(c, NOARGS, &v, 0); }
static fmi3Status c_GetInt32(fmi3Instance c) { fmi3Int32 v; return fmi3GetInt32(c, &vr_seed, 1, &v, 1); }
static fmi3Status c_GetUInt32(fmi3Instance c) { fmi3UInt32 v; return fmi3GetUInt32(c, NOARGS, &v, 0); }
static fmi3Status c_GetInt64(fmi3Instance c) { fmi3Int64 v; return fmi3GetInt64(c, &vr_profile, 1, &v, 1); }
static fmi3Status c_GetUInt64(fmi3Instance c) { fmi3UInt64 v; return fmi3GetUInt64(c, NOARGS, &v, 0); }
static fmi3Status c_GetBoolean(fmi3Instance c) { fmi3Boolean v; return fmi3GetBoolean(c, &vr_contact, 1, &v, 1); }
static fmi3Status c_GetString(fmi3Instance c) { fmi3String v; return fmi3GetString(c, NOARGS, &v, 0); }
static fmi3Status c_GetBinary(fmi3Instance c) { size_t n; fmi3Binary v; return fmi3GetBinary(c, NOARGS, &n, &v, 0); }
static fmi3Status c_GetClock(fmi3Instance c) { fmi3Clock v; return fmi3GetClock(c, NOARGS, &v); }
static fmi3Status c_SetFloat32(fmi3Instance c) { fmi3Float32 v = 0; return fmi3SetFloat32(c, NOARGS, &v, 0); }
static fmi3Status c_SetFloat64(fmi3Instance c) { fmi3Float64 v = 0; return fmi3SetFloat64(c, &vr_zin, 1, &v, 1); }
static fmi3Status c_SetInt8(fmi3Instance c) { fmi3Int8 v = 0; return fmi3SetInt8(c, NOARGS, &v, 0); }
static fmi3Status c_SetUInt8(fmi3Instance c) { fmi3UInt8 v = 0; return fmi3SetUInt8(c, NOARGS, &v, 0); }
static fmi3Status c_SetInt16(fmi3Instance c) { fmi3Int16 v = 0; return fmi3SetInt16(c, NOARGS, &v, 0); }
static fmi3Status c_SetUInt16(fmi3Instance c) { fmi3UInt16 v = 0; return fmi3SetUInt16(c, NOARGS, &v, 0); }
static fmi3Status c_SetInt32(fmi3Instance c) { fmi3Int32 v = 0; return fmi3SetInt32(c, NOARGS, &v, 0); }
static fmi3Status c_SetUInt32(fmi3Instance c) { fmi3UInt32 v = 0; return fmi3SetUInt32(c, NOARGS, &v, 0); }
static fmi3Status c_SetInt64(fmi3Instance c) { fmi3Int64 v = 0; return fmi3SetInt64(c, NOARGS, &v, 0); }
static fmi3Status c_SetUInt64(fmi3Instance c) { fmi3UInt64 v = 0; return fmi3SetUInt64(c, NOARGS, &v, 0); }
static fmi3Status c_SetBoolean(fmi3Instance c) { fmi3Boolean v = 0; return fmi3SetBoolean(c, NOARGS, &v, 0); }
static fmi3Status c_SetString(fmi3Instance c) { fmi3String v = ""; return fmi3SetString(c, NOARGS, &v, 0); }
static fmi3Status c_SetBinary(fmi3Instance c) { size_t n = 0; fmi3Binary v = NULL; return fmi3SetBinary(c, NOARGS, &n, &v, 0); }
static fmi3Status c_SetClock(fmi3Instance c) { fmi3Clock v = 0; return fmi3SetClock(c, NOARGS, &v); }
static fmi3Status c_GetNumberOfVariableDependencies(fmi3Instance c) { size_t n; return fmi3GetNumberOfVariableDependencies(c, vr_mass, &n); }
static fmi3Status c_GetVariableDependencies(fmi3Instance c) { return fmi3GetVariableDependencies(c, vr_mass, NULL, NULL, NULL, NULL, 0); }
static fmi3Status c_GetFMUState(fmi3Instance c) {
    fmi3FMUState s = NULL;
    fmi3Status r = fmi3GetFMUState(c, &s);
    if (s) fmi3FreeFMUState(c, &s);
    return r;
}
static fmi3Status c_SetFMUState(fmi3Instance c) {
    /* a state saved by a second instance in step mode */
    fmi3Instance other = in_state('S');
    fmi3FMUState s = NULL;
    if (fmi3GetFMUState(other, &s) != fmi3OK) exit(108);
    fmi3Status r = fmi3SetFMUState(c, s);
    fmi3FreeFMUState(other, &s);
    fmi3FreeInstance(other);
    return r;
}
static fmi3Status c_FreeFMUState(fmi3Instance c) { fmi3FMUState s = NULL; return fmi3FreeFMUState(c, &s); }
static fmi3Status c_SerializedFMUStateSize(fmi3Instance c) {
    fmi3Instance other = in_state('S');
    fmi3FMUState s = NULL;
    size_t n;
    if (fmi3GetFMUState(other, &s) != fmi3OK) exit(109);
    fmi3Status r = fmi3SerializedFMUStateSize(c, s, &n);
    fmi3FreeFMUState(other, &s);
    fmi3FreeInstance(other);
    return r;
}
static fmi3Status c_SerializeFMUState(fmi3Instance c) {
    fmi3Instance other = in_state('S');
    fmi3FMUState s = NULL;
    size_t n = 0;
    if (fmi3GetFMUState(other, &s) != fmi3OK || fmi3SerializedFMUStateSize(other, s, &n) != fmi3OK) exit(110);
    fmi3Byte *bytes = malloc(n);
    fmi3Status r = fmi3SerializeFMUState(c, s, bytes, n);
    free(bytes);
    fmi3FreeFMUState(other, &s);
    fmi3FreeInstance(other);
    return r;
}
static fmi3Status c_DeserializeFMUState(fmi3Instance c) {
    fmi3Instance other = in_state('S');
    fmi3FMUState s = NULL, back = NULL;
    size_t n = 0;
    if (fmi3GetFMUState(other, &s) != fmi3OK || fmi3SerializedFMUStateSize(other, s, &n) != fmi3OK) exit(111);
    fmi3Byte *bytes = malloc(n);
    if (fmi3SerializeFMUState(other, s, bytes, n) != fmi3OK) exit(112);
    fmi3Status r = fmi3DeserializeFMUState(c, bytes, n, &back);
    if (back) fmi3FreeFMUState(c, &back);
    free(bytes);
    fmi3FreeFMUState(other, &s);
    fmi3FreeInstance(other);
    return r;
}
static fmi3Status c_GetDirectionalDerivative(fmi3Instance c) { return fmi3GetDirectionalDerivative(c, NULL, 0, NULL, 0, NULL, 0, NULL, 0); }
static fmi3Status c_GetAdjointDerivative(fmi3Instance c) { return fmi3GetAdjointDerivative(c, NULL, 0, NULL, 0, NULL, 0, NULL, 0); }
static fmi3Status c_EnterConfigurationMode(fmi3Instance c) { return fmi3EnterConfigurationMode(c); }
static fmi3Status c_ExitConfigurationMode(fmi3Instance c) { return fmi3ExitConfigurationMode(c); }
static fmi3Status c_GetIntervalDecimal(fmi3Instance c) { return fmi3GetIntervalDecimal(c, NULL, 0, NULL, NULL); }
static fmi3Status c_GetIntervalFraction(fmi3Instance c) { return fmi3GetIntervalFraction(c, NULL, 0, NULL, NULL, NULL); }
static fmi3Status c_GetShiftDecimal(fmi3Instance c) { return fmi3GetShiftDecimal(c, NULL, 0, NULL); }
static fmi3Status c_GetShiftFraction(fmi3Instance c) { return fmi3GetShiftFraction(c, NULL, 0, NULL, NULL); }
static fmi3Status c_SetIntervalDecimal(fmi3Instance c) { return fmi3SetIntervalDecimal(c, NULL, 0, NULL); }
static fmi3Status c_SetIntervalFraction(fmi3Instance c) { return fmi3SetIntervalFraction(c, NULL, 0, NULL, NULL); }
static fmi3Status c_SetShiftDecimal(fmi3Instance c) { return fmi3SetShiftDecimal(c, NULL, 0, NULL); }
static fmi3Status c_SetShiftFraction(fmi3Instance c) { return fmi3SetShiftFraction(c, NULL, 0, NULL, NULL); }
static fmi3Status c_EvaluateDiscreteStates(fmi3Instance c) { return fmi3EvaluateDiscreteStates(c); }
static fmi3Status c_UpdateDiscreteStates(fmi3Instance c) {
    fmi3Boolean a, b, d, e, f;
    fmi3Float64 t;
    return fmi3UpdateDiscreteStates(c, &a, &b, &d, &e, &f, &t);
}
static fmi3Status c_EnterContinuousTimeMode(fmi3Instance c) { return fmi3EnterContinuousTimeMode(c); }
static fmi3Status c_CompletedIntegratorStep(fmi3Instance c) { fmi3Boolean a, b; return fmi3CompletedIntegratorStep(c, fmi3False, &a, &b); }
static fmi3Status c_SetTime(fmi3Instance c) { return fmi3SetTime(c, 0.0); }
static fmi3Status c_SetContinuousStates(fmi3Instance c) { fmi3Float64 x[22] = {0}; return fmi3SetContinuousStates(c, x, 22); }
static fmi3Status c_GetContinuousStateDerivatives(fmi3Instance c) { fmi3Float64 x[22]; return fmi3GetContinuousStateDerivatives(c, x, 22); }
static fmi3Status c_GetEventIndicators(fmi3Instance c) { fmi3Float64 z[8]; return fmi3GetEventIndicators(c, z, 8); }
static fmi3Status c_GetContinuousStates(fmi3Instance c) { fmi3Float64 x[22]; return fmi3GetContinuousStates(c, x, 22); }
static fmi3Status c_GetNominalsOfContinuousStates(fmi3Instance c) { fmi3Float64 x[22]; return fmi3GetNominalsOfContinuousStates(c, x, 22); }
static fmi3Status c_GetNumberOfEventIndicators(fmi3Instance c) { size_t n; return fmi3GetNumberOfEventIndicators(c, &n); }
static fmi3Status c_GetNumberOfContinuousStates(fmi3Instance c) { size_t n; return fmi3GetNumberOfContinuousStates(c, &n); }
static fmi3Status c_EnterStepMode(fmi3Instance c) { return fmi3EnterStepMode(c); }
static fmi3Status c_GetOutputDerivatives(fmi3Instance c) { return fmi3GetOutputDerivatives(c, NULL, 0, NULL, NULL, 0); }
static fmi3Status c_DoStep(fmi3Instance c) { return step(c, 0.0, 0.01); }
static fmi3Status c_ActivateModelPartition(fmi3Instance c) { return fmi3ActivateModelPartition(c, 0, 0.0); }

#define GET "NSDT"
#define SET "INS"
static const struct { const char *name; const char *allowed; Call call; } CALLS[] = {
    {"fmi3SetDebugLogging", "INSDTE", c_SetDebugLogging},
    {"fmi3EnterInitializationMode", "I", c_EnterInitializationMode},
    {"fmi3ExitInitializationMode", "N", c_ExitInitializationMode},
    {"fmi3EnterEventMode", "*", c_EnterEventMode},
    {"fmi3Terminate", "SD", c_Terminate},
    {"fmi3Reset", "INSDTE", c_Reset},
    {"fmi3GetFloat32", GET, c_GetFloat32},
    {"fmi3GetFloat64", GET, c_GetFloat64},
    {"fmi3GetInt8", GET, c_GetInt8},
    {"fmi3GetUInt8", GET, c_GetUInt8},
    {"fmi3GetInt16", GET, c_GetInt16},
    {"fmi3GetUInt16", GET, c_GetUInt16},
    {"fmi3GetInt32", GET, c_GetInt32},
    {"fmi3GetUInt32", GET, c_GetUInt32},
    {"fmi3GetInt64", GET, c_GetInt64},
    {"fmi3GetUInt64", GET, c_GetUInt64},
    {"fmi3GetBoolean", GET, c_GetBoolean},
    {"fmi3GetString", GET, c_GetString},
    {"fmi3GetBinary", GET, c_GetBinary},
    {"fmi3GetClock", "*", c_GetClock},
    {"fmi3SetFloat32", SET, c_SetFloat32},
    {"fmi3SetFloat64", SET, c_SetFloat64},
    {"fmi3SetInt8", SET, c_SetInt8},
    {"fmi3SetUInt8", SET, c_SetUInt8},
    {"fmi3SetInt16", SET, c_SetInt16},
    {"fmi3SetUInt16", SET, c_SetUInt16},
    {"fmi3SetInt32", SET, c_SetInt32},
    {"fmi3SetUInt32", SET, c_SetUInt32},
    {"fmi3SetInt64", SET, c_SetInt64},
    {"fmi3SetUInt64", SET, c_SetUInt64},
    {"fmi3SetBoolean", SET, c_SetBoolean},
    {"fmi3SetString", SET, c_SetString},
    {"fmi3SetBinary", SET, c_SetBinary},
    {"fmi3SetClock", "*", c_SetClock},
    {"fmi3GetNumberOfVariableDependencies", "*", c_GetNumberOfVariableDependencies},
    {"fmi3GetVariableDependencies", "*", c_GetVariableDependencies},
    {"fmi3GetFMUState", "INSDT", c_GetFMUState},
    {"fmi3SetFMUState", "INSDTE", c_SetFMUState},
    {"fmi3FreeFMUState", "INSDTE", c_FreeFMUState},
    {"fmi3SerializedFMUStateSize", "INSDT", c_SerializedFMUStateSize},
    {"fmi3SerializeFMUState", "INSDT", c_SerializeFMUState},
    {"fmi3DeserializeFMUState", "INSDT", c_DeserializeFMUState},
    {"fmi3GetDirectionalDerivative", "*", c_GetDirectionalDerivative},
    {"fmi3GetAdjointDerivative", "*", c_GetAdjointDerivative},
    {"fmi3EnterConfigurationMode", "*", c_EnterConfigurationMode},
    {"fmi3ExitConfigurationMode", "*", c_ExitConfigurationMode},
    {"fmi3GetIntervalDecimal", "*", c_GetIntervalDecimal},
    {"fmi3GetIntervalFraction", "*", c_GetIntervalFraction},
    {"fmi3GetShiftDecimal", "*", c_GetShiftDecimal},
    {"fmi3GetShiftFraction", "*", c_GetShiftFraction},
    {"fmi3SetIntervalDecimal", "*", c_SetIntervalDecimal},
    {"fmi3SetIntervalFraction", "*", c_SetIntervalFraction},
    {"fmi3SetShiftDecimal", "*", c_SetShiftDecimal},
    {"fmi3SetShiftFraction", "*", c_SetShiftFraction},
    {"fmi3EvaluateDiscreteStates", "*", c_EvaluateDiscreteStates},
    {"fmi3UpdateDiscreteStates", "*", c_UpdateDiscreteStates},
    {"fmi3EnterContinuousTimeMode", "-", c_EnterContinuousTimeMode},
    {"fmi3CompletedIntegratorStep", "-", c_CompletedIntegratorStep},
    {"fmi3SetTime", "-", c_SetTime},
    {"fmi3SetContinuousStates", "-", c_SetContinuousStates},
    {"fmi3GetContinuousStateDerivatives", "-", c_GetContinuousStateDerivatives},
    {"fmi3GetEventIndicators", "-", c_GetEventIndicators},
    {"fmi3GetContinuousStates", "-", c_GetContinuousStates},
    {"fmi3GetNominalsOfContinuousStates", "-", c_GetNominalsOfContinuousStates},
    {"fmi3GetNumberOfEventIndicators", "-", c_GetNumberOfEventIndicators},
    {"fmi3GetNumberOfContinuousStates", "-", c_GetNumberOfContinuousStates},
    {"fmi3EnterStepMode", "*", c_EnterStepMode},
    {"fmi3GetOutputDerivatives", "*", c_GetOutputDerivatives},
    {"fmi3DoStep", "S", c_DoStep},
    {"fmi3ActivateModelPartition", "*", c_ActivateModelPartition},
};

int main(int argc, char **argv) {
    if (argc != 7) {
        fprintf(stderr, "usage: state_machine <token> <vr road.zIn> <vr road.profile> <vr hull.mass> <vr road.seed> <vr track.inContact>\n");
        return 200;
    }
    token = argv[1];
    vr_zin = (fmi3ValueReference)atoi(argv[2]);
    vr_profile = (fmi3ValueReference)atoi(argv[3]);
    vr_mass = (fmi3ValueReference)atoi(argv[4]);
    vr_seed = (fmi3ValueReference)atoi(argv[5]);
    vr_contact = (fmi3ValueReference)atoi(argv[6]);
    check(strcmp(fmi3GetVersion(), fmi3Version) == 0, "fmi3GetVersion", '-', "not the header's fmi3Version");
    const char *states = "INSDTE";
    int checked = 0;
    for (size_t k = 0; k < sizeof CALLS / sizeof CALLS[0]; k++) {
        for (const char *s = states; *s; s++) {
            fmi3Instance c = in_state(*s);
            int before = messages;
            last_message[0] = 0;
            fmi3Status r = CALLS[k].call(c);
            int said = messages > before;
            const char *allowed = CALLS[k].allowed;
            if (strcmp(allowed, "*") == 0) {
                check(r == fmi3Error && said && strstr(last_message, "not offered"), CALLS[k].name, *s, "a feature not offered must be an error saying so");
            } else if (strcmp(allowed, "-") == 0) {
                check(r == fmi3Error && said && (strstr(last_message, "called on a co-simulation instance") || strstr(last_message, "illegal call")), CALLS[k].name, *s,
                      "a model-exchange function must be refused on a co-simulation instance");
            } else if (strchr(allowed, *s)) {
                check(!(said && strstr(last_message, "illegal call")), CALLS[k].name, *s, "must be allowed");
                check(r == fmi3OK || r == fmi3Warning || r == fmi3Discard, CALLS[k].name, *s, "an allowed call with valid arguments must succeed");
            } else {
                check(r == fmi3Error && said && strstr(last_message, "illegal call"), CALLS[k].name, *s, "must be refused as an illegal call");
            }
            fmi3FreeInstance(c);
            checked++;
        }
    }
    printf("%d calls checked, %d failures\n", checked, failures);
    return failures;
}
