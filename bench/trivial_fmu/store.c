/* A trivial FMI 2.0 co-simulation FMU that stores what it is given: Reals and Integers
 * kept by value reference (up to 4096), read back as stored; doStep does nothing (or, with
 * SPIN_NS defined, waits that long). With the
 * model description of a real FMU it stands in for it in a system, so that an engine's own
 * cost (its calls, its value transfer) can be measured: bench/vehicle_cosim.py. */
#include <stddef.h>
#include <stdlib.h>
#define N 4096
typedef void *C;
typedef struct { double r[N]; int i[N]; } S;
typedef struct { void *logger, *alloc, *free, *step; void *env; } CB;
const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }
int fmi2SetDebugLogging(C c, int on, size_t n, const char *const *cat) { return 0; }
C fmi2Instantiate(const char *n, int type, const char *g, const char *r, const CB *cb, int v, int l) { return calloc(1, sizeof(S)); }
void fmi2FreeInstance(C c) { free(c); }
int fmi2SetupExperiment(C c, int td, double tol, double t0, int sd, double t1) { return 0; }
int fmi2EnterInitializationMode(C c) { return 0; }
int fmi2ExitInitializationMode(C c) { return 0; }
int fmi2Terminate(C c) { return 0; }
int fmi2Reset(C c) { return 0; }
int fmi2GetReal(C c, const unsigned *vr, size_t n, double *v) { for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return 3; v[k] = ((S *)c)->r[vr[k]]; } return 0; }
int fmi2GetInteger(C c, const unsigned *vr, size_t n, int *v) { for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return 3; v[k] = ((S *)c)->i[vr[k]]; } return 0; }
int fmi2GetBoolean(C c, const unsigned *vr, size_t n, int *v) { for (size_t k = 0; k < n; k++) v[k] = 0; return 0; }
int fmi2GetString(C c, const unsigned *vr, size_t n, const char **v) { for (size_t k = 0; k < n; k++) v[k] = ""; return 0; }
int fmi2SetReal(C c, const unsigned *vr, size_t n, const double *v) { for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return 3; ((S *)c)->r[vr[k]] = v[k]; } return 0; }
int fmi2SetInteger(C c, const unsigned *vr, size_t n, const int *v) { for (size_t k = 0; k < n; k++) { if (vr[k] >= N) return 3; ((S *)c)->i[vr[k]] = v[k]; } return 0; }
int fmi2SetBoolean(C c, const unsigned *vr, size_t n, const int *v) { return 0; }
int fmi2SetString(C c, const unsigned *vr, size_t n, const char *const *v) { return 0; }
int fmi2GetFMUstate(C c, void **s) { return 3; }
int fmi2SetFMUstate(C c, void *s) { return 3; }
int fmi2FreeFMUstate(C c, void **s) { return 3; }
int fmi2SerializedFMUstateSize(C c, void *s, size_t *n) { return 3; }
int fmi2SerializeFMUstate(C c, void *s, char *b, size_t n) { return 3; }
int fmi2DeSerializeFMUstate(C c, const char *b, size_t n, void **s) { return 3; }
int fmi2GetDirectionalDerivative(C c, const unsigned *a, size_t na, const unsigned *b, size_t nb, const double *x, double *y) { return 3; }
int fmi2SetRealInputDerivatives(C c, const unsigned *vr, size_t n, const int *o, const double *v) { return 3; }
int fmi2GetRealOutputDerivatives(C c, const unsigned *vr, size_t n, const int *o, double *v) { return 3; }
#ifdef SPIN_NS
/* compiled with -DSPIN_NS=n: doStep busy-waits n ns, a stand-in for an FMU whose step costs
 * that much (bench/vehicle_cosim.py --response) */
#include <time.h>
int fmi2DoStep(C c, double t, double h, int np) {
    struct timespec a, b;
    clock_gettime(CLOCK_MONOTONIC, &a);
    do clock_gettime(CLOCK_MONOTONIC, &b);
    while ((b.tv_sec - a.tv_sec) * 1000000000L + (b.tv_nsec - a.tv_nsec) < SPIN_NS);
    return 0;
}
#else
int fmi2DoStep(C c, double t, double h, int np) { return 0; }
#endif
int fmi2CancelStep(C c) { return 3; }
int fmi2GetStatus(C c, int k, int *v) { return 3; }
int fmi2GetRealStatus(C c, int k, double *v) { return 3; }
int fmi2GetIntegerStatus(C c, int k, int *v) { return 3; }
int fmi2GetBooleanStatus(C c, int k, int *v) { return 3; }
int fmi2GetStringStatus(C c, int k, const char **v) { return 3; }
