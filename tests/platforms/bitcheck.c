/*
 * bitcheck: drives the FMU's binary through its C ABI from a script of operations and
 * writes every status and every output's bits, so that the same script run on several
 * platforms can be compared byte for byte (tests/test_platforms.py, docs/platforms.md).
 *
 *     bitcheck <library> <guid> <script> <report> [fmi3]
 *
 * With `fmi3` the same operations go through the FMI 3.0 functions (fmi3InstantiateCoSimulation,
 * fmi3SetFloat64, fmi3SetInt32 and fmi3SetInt64, fmi3DoStep and its lastSuccessfulTime, …), and
 * the report is written in the same words, so that it can be compared with an FMI 2.0 one.
 *
 * The script is plain text, one operation per line; every real number is written as the
 * 16 hex digits of its IEEE 754 bits, so that no platform's strtod or printf takes part:
 *
 *     new <name>                   fmi2Instantiate (co-simulation, logging off)
 *     setr <vr> <bits>             fmi2SetReal
 *     seti <vr> <int>              fmi2SetInteger (an Integer)
 *     sete <vr> <int>              fmi2SetInteger (an Enumeration; FMI 3.0: fmi3SetInt64)
 *     outputs <n> <vr>...          the reals reported after every step
 *     init <tstart> <tstop|none>   fmi2SetupExperiment, Enter- and ExitInitializationMode
 *     step <t> <h>                 fmi2DoStep; then the outputs (OK) or the last good time
 *     save | restore               fmi2GetFMUstate | fmi2SetFMUstate
 *     free                         fmi2FreeInstance
 *
 * The report repeats each operation's status, and the outputs as hex bits.
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *n) { return (void *)GetProcAddress(l, n); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *n) { return dlsym(l, n); }
#endif

typedef void *comp_t;
typedef void *state_t;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *env;
} callbacks_t;

static comp_t (*Instantiate)(const char *, int, const char *, const char *, const callbacks_t *, int, int);
static void (*FreeInstance)(comp_t);
static int (*SetupExperiment)(comp_t, int, double, double, int, double);
static int (*EnterInit)(comp_t);
static int (*ExitInit)(comp_t);
static int (*SetReal)(comp_t, const unsigned *, size_t, const double *);
static int (*SetInteger)(comp_t, const unsigned *, size_t, const int *);
static int (*GetReal)(comp_t, const unsigned *, size_t, double *);
static int (*DoStep)(comp_t, double, double, int);
static int (*GetRealStatus)(comp_t, int, double *);
static int (*GetState)(comp_t, state_t *);
static int (*SetState)(comp_t, state_t);
static int (*FreeState)(comp_t, state_t *);

/* FMI 3.0 (fmi3Boolean is C's bool) */
typedef void (*log3_t)(void *, int, const char *, const char *);
static comp_t (*Instantiate3)(const char *, const char *, const char *, bool, bool, bool, bool, const unsigned *, size_t, void *, log3_t, void *);
static int (*EnterInit3)(comp_t, bool, double, double, bool, double);
static int (*SetFloat64)(comp_t, const unsigned *, size_t, const double *, size_t);
static int (*SetInt32)(comp_t, const unsigned *, size_t, const int32_t *, size_t);
static int (*SetInt64)(comp_t, const unsigned *, size_t, const int64_t *, size_t);
static int (*GetFloat64)(comp_t, const unsigned *, size_t, double *, size_t);
static int (*DoStep3)(comp_t, double, double, bool, bool *, bool *, bool *, double *);

static void logger3(void *env, int status, const char *category, const char *msg) {
    (void)env; (void)status; (void)category; (void)msg;
}

static void logger(void *env, const char *name, int status, const char *category, const char *msg, ...) {
    (void)env; (void)name; (void)status; (void)category; (void)msg;
}

static void die(const char *what) {
    fprintf(stderr, "bitcheck: %s\n", what);
    exit(2);
}

static double real_of(const char *hex) {
    uint64_t u = strtoull(hex, NULL, 16);
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

static uint64_t bits_of(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

#define LOAD(var, name) if (!(*(void **)&var = lib_sym(lib, name))) die("missing " name)

int main(int argc, char **argv) {
    if (argc != 5 && !(argc == 6 && !strcmp(argv[5], "fmi3"))) die("usage: bitcheck <library> <guid> <script> <report> [fmi3]");
    int fmi3 = argc == 6;
    lib_t lib = lib_open(argv[1]);
    if (!lib) die("cannot load the library");
    if (fmi3) {
        LOAD(Instantiate3, "fmi3InstantiateCoSimulation");
        LOAD(EnterInit3, "fmi3EnterInitializationMode");
        LOAD(SetFloat64, "fmi3SetFloat64");
        LOAD(SetInt32, "fmi3SetInt32");
        LOAD(SetInt64, "fmi3SetInt64");
        LOAD(GetFloat64, "fmi3GetFloat64");
        LOAD(DoStep3, "fmi3DoStep");
        LOAD(FreeInstance, "fmi3FreeInstance");
        LOAD(ExitInit, "fmi3ExitInitializationMode");
        LOAD(GetState, "fmi3GetFMUState");
        LOAD(SetState, "fmi3SetFMUState");
        LOAD(FreeState, "fmi3FreeFMUState");
    } else {
    LOAD(Instantiate, "fmi2Instantiate");
    LOAD(FreeInstance, "fmi2FreeInstance");
    LOAD(SetupExperiment, "fmi2SetupExperiment");
    LOAD(EnterInit, "fmi2EnterInitializationMode");
    LOAD(ExitInit, "fmi2ExitInitializationMode");
    LOAD(SetReal, "fmi2SetReal");
    LOAD(SetInteger, "fmi2SetInteger");
    LOAD(GetReal, "fmi2GetReal");
    LOAD(DoStep, "fmi2DoStep");
    LOAD(GetRealStatus, "fmi2GetRealStatus");
    LOAD(GetState, "fmi2GetFMUstate");
    LOAD(SetState, "fmi2SetFMUstate");
    LOAD(FreeState, "fmi2FreeFMUstate");
    }
    FILE *in = fopen(argv[3], "r");
    FILE *out = fopen(argv[4], "wb"); /* binary: the same bytes on every platform */
    if (!in || !out) die("cannot open the script or the report");
    callbacks_t cb = {logger, calloc, free, NULL, NULL};
    comp_t c = NULL;
    state_t saved = NULL;
    unsigned vrs[256];
    double values[256];
    size_t n_out = 0;
    char line[4096];
    long steps = 0;
    while (fgets(line, sizeof line, in)) {
        char op[32] = {0}, a[64] = {0}, b[64] = {0};
        if (sscanf(line, "%31s %63s %63s", op, a, b) < 1) continue;
        if (!strcmp(op, "new")) {
            c = fmi3 ? Instantiate3(a, argv[2], NULL, false, false, false, false, NULL, 0, NULL, logger3, NULL) : Instantiate(a, 1, argv[2], "file:///", &cb, 0, 0);
            fprintf(out, "new %s %s\n", a, c ? "ok" : "null");
            if (!c) die("fmi2Instantiate failed");
        } else if (!strcmp(op, "setr")) {
            unsigned vr = (unsigned)strtoul(a, NULL, 10);
            double x = real_of(b);
            fprintf(out, "setr %u %d\n", vr, fmi3 ? SetFloat64(c, &vr, 1, &x, 1) : SetReal(c, &vr, 1, &x));
        } else if (!strcmp(op, "seti") || !strcmp(op, "sete")) {
            unsigned vr = (unsigned)strtoul(a, NULL, 10);
            int k = atoi(b);
            int32_t k32 = k;
            int64_t k64 = k;
            int status = !fmi3 ? SetInteger(c, &vr, 1, &k) : !strcmp(op, "seti") ? SetInt32(c, &vr, 1, &k32, 1) : SetInt64(c, &vr, 1, &k64, 1);
            fprintf(out, "%s %u %d\n", op, vr, status);
        } else if (!strcmp(op, "outputs")) {
            char *p = line + strlen("outputs");
            n_out = strtoul(p, &p, 10);
            if (n_out > 256) die("too many outputs");
            for (size_t i = 0; i < n_out; i++) vrs[i] = (unsigned)strtoul(p, &p, 10);
        } else if (!strcmp(op, "init")) {
            int has_stop = strcmp(b, "none") != 0;
            /* FMI 3.0 has no fmi2SetupExperiment: its status is reported as 0 */
            int s1 = fmi3 ? 0 : SetupExperiment(c, 0, 0.0, real_of(a), has_stop, has_stop ? real_of(b) : 0.0);
            int s2 = fmi3 ? EnterInit3(c, false, 0.0, real_of(a), has_stop, has_stop ? real_of(b) : 0.0) : EnterInit(c);
            int s3 = ExitInit(c);
            fprintf(out, "init %d %d %d\n", s1, s2, s3);
        } else if (!strcmp(op, "step")) {
            bool event = true, terminate = true, early = true;
            double last3 = -1.0;
            int s = fmi3 ? DoStep3(c, real_of(a), real_of(b), true, &event, &terminate, &early, &last3) : DoStep(c, real_of(a), real_of(b), 1);
            steps++;
            fprintf(out, "step %d", s);
            if (fmi3 && (event || terminate || early)) die("fmi3DoStep set eventHandlingNeeded, terminateSimulation or earlyReturn");
            if (s == 0 || s == 1) {
                int g = fmi3 ? GetFloat64(c, vrs, n_out, values, n_out) : GetReal(c, vrs, n_out, values);
                fprintf(out, " %d", g);
                for (size_t i = 0; i < n_out; i++) fprintf(out, " %016" PRIx64, bits_of(values[i]));
            } else {
                double last = 0.0;
                int g = 0;
                if (fmi3) last = last3;
                else g = GetRealStatus(c, 2 /* fmi2LastSuccessfulTime */, &last);
                fprintf(out, " last %d %016" PRIx64, g, bits_of(last));
            }
            fputc('\n', out);
        } else if (!strcmp(op, "save")) {
            if (saved) FreeState(c, &saved);
            fprintf(out, "save %d\n", GetState(c, &saved));
        } else if (!strcmp(op, "restore")) {
            fprintf(out, "restore %d\n", SetState(c, saved));
        } else if (!strcmp(op, "free")) {
            if (saved) FreeState(c, &saved);
            saved = NULL;
            FreeInstance(c);
            c = NULL;
            fprintf(out, "free\n");
        } else {
            die("unknown operation");
        }
    }
    fclose(out);
    fprintf(stderr, "bitcheck: %ld steps\n", steps);
    return 0;
}
