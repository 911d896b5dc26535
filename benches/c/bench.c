/* A native host's view of the C API's per-call cost, as a C importer (a hardware-in-the-loop
 * rig, a C++ master) pays it: built against the standard's fmi2Functions.h, the FMU library
 * loaded with dlopen, every call timed with clock_gettime around batches (per-call costs) or
 * one by one (doStep percentiles, the worst case for a real-time host).
 *   bench <library.so> <guid> <resource URI> <h> <steps> <vr_in,vr_in,...> <vr_out,vr_out,...>
 * Prints one line per measurement. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "fmi2Functions.h"

static void logger(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c, fmi2String m, ...) {
    (void)e; (void)n; (void)s; (void)c; (void)m;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static int parse(const char *list, fmi2ValueReference *out, int max) {
    int n = 0;
    for (const char *p = list; *p && n < max;) {
        out[n++] = (fmi2ValueReference)strtoul(p, (char **)&p, 10);
        if (*p == ',') p++;
    }
    return n;
}

static int cmp(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name); if (!name) { fprintf(stderr, #name "\n"); return 2; }

int main(int argc, char **argv) {
    if (argc != 8) { fprintf(stderr, "usage: bench lib guid resources h steps vr_in,... vr_out,...\n"); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance); LOAD(fmi2SetupExperiment);
    LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode);
    LOAD(fmi2SetReal); LOAD(fmi2GetReal); LOAD(fmi2DoStep);
    double h = atof(argv[4]);
    int steps = atoi(argv[5]);
    fmi2ValueReference in[16], out[16];
    int n_in = parse(argv[6], in, 16), n_out = parse(argv[7], out, 16);
    fmi2Real in_values[16], out_values[16];
    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    fmi2Component c = fmi2Instantiate("bench", fmi2CoSimulation, argv[2], argv[3], &cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 1; }
    if (fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) || fmi2EnterInitializationMode(c) ||
        fmi2ExitInitializationMode(c)) { fprintf(stderr, "initialization failed\n"); return 1; }
    fmi2GetReal(c, in, n_in, in_values); /* the inputs' start values, set again and again */

    enum { BATCH = 100000 };
    double t0 = now();
    for (int k = 0; k < BATCH; k++) fmi2GetReal(c, out, n_out, out_values);
    double get = (now() - t0) / BATCH;
    t0 = now();
    for (int k = 0; k < BATCH; k++) fmi2SetReal(c, in, n_in, in_values);
    double set = (now() - t0) / BATCH;
    printf("fmi2GetReal of %d: %.1f ns\n", n_out, 1e9 * get);
    printf("fmi2SetReal of %d: %.1f ns (%.1f ns a value)\n", n_in, 1e9 * set, 1e9 * set / n_in);

    double *dt = malloc(sizeof(double) * steps), t = 0.0;
    for (int k = 0; k < steps; k++) {
        double a = now();
        if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) { fprintf(stderr, "doStep failed at %g\n", t); return 1; }
        dt[k] = now() - a;
        t += h;
    }
    qsort(dt, steps, sizeof(double), cmp);
    printf("fmi2DoStep h = %g s, %d steps: median %.0f ns, 99.9th percentile %.0f ns, worst %.0f ns\n",
           h, steps, 1e9 * dt[steps / 2], 1e9 * dt[(int)(0.999 * (steps - 1))], 1e9 * dt[steps - 1]);
    free(dt);
    fmi2FreeInstance(c);
    return 0;
}
