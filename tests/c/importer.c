/* A C importer built against the standard's own fmi2Functions.h: it loads an FMU library with
 * dlopen, takes every function with the header's function types, and drives a short lifecycle.
 * Its logger formats with vsnprintf, as real hosts do, so a '%' passed as a format would show.
 *   importer <library.so> <guid> <real vr to set> <real vr to read> [resource URI]
 * Prints "N passed, M failed" and exits 1 on any failure. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi2Functions.h"

static int passed = 0, failed = 0;
static char last[4096];

#define CHECK(cond, what) do { if (cond) passed++; else { failed++; fprintf(stderr, "FAILED: %s\n", what); } } while (0)

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list args;
    va_start(args, message);
    vsnprintf(last, sizeof last, message, args);
    va_end(args);
    (void)env; (void)name; (void)status; (void)category;
}

#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name); CHECK(name != NULL, #name " exported")

int main(int argc, char **argv) {
    if (argc != 5 && argc != 6) { fprintf(stderr, "usage: importer lib guid vr_in vr_out [resources]\n"); return 2; }
    const char *resources = argc == 6 ? argv[5] : "file:///tmp";
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2GetVersion); LOAD(fmi2GetTypesPlatform); LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance);
    LOAD(fmi2SetupExperiment); LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode);
    LOAD(fmi2SetReal); LOAD(fmi2GetReal); LOAD(fmi2DoStep); LOAD(fmi2Terminate); LOAD(fmi2SetDebugLogging);
    LOAD(fmi2GetFMUstate); LOAD(fmi2SetFMUstate); LOAD(fmi2FreeFMUstate); LOAD(fmi2GetRealStatus);
    LOAD(fmi2Reset);
    if (failed) return 1;

    CHECK(strcmp(fmi2GetVersion(), fmi2Version) == 0, "fmi2GetVersion is " fmi2Version);
    CHECK(strcmp(fmi2GetTypesPlatform(), fmi2TypesPlatform) == 0, "fmi2GetTypesPlatform is " fmi2TypesPlatform);

    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    fmi2Component c = fmi2Instantiate("c importer", fmi2CoSimulation, argv[2], resources, &cb, fmi2False, fmi2False);
    CHECK(c != NULL, "instantiate");
    if (!c) return 1;
    fmi2String cats[] = { "%s%s%n%s" };
    CHECK(fmi2SetDebugLogging(c, fmi2True, 1, cats) == fmi2Error, "unknown category refused");
    CHECK(strstr(last, "'%s%s%n%s'") != NULL, "a '%' in a message arrives as text");
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2Error, "an error is the error state");
    CHECK(fmi2Reset(c) == fmi2OK, "fmi2Reset leaves the error state");
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    CHECK(fmi2EnterInitializationMode(c) == fmi2OK, "enter initialization");
    CHECK(fmi2ExitInitializationMode(c) == fmi2OK, "exit initialization");
    fmi2ValueReference in = (fmi2ValueReference)atoi(argv[3]), out = (fmi2ValueReference)atoi(argv[4]);
    fmi2Real one = 0.5, value = 0.0, t_ok = 0.0;
    CHECK(fmi2SetReal(c, &in, 1, &one) == fmi2OK, "set input");
    fmi2FMUstate s = NULL;
    CHECK(fmi2GetFMUstate(c, &s) == fmi2OK && s != NULL, "get FMU state");
    for (int k = 0; k < 100; k++) CHECK(fmi2DoStep(c, k * 0.5, 0.5, fmi2True) == fmi2OK, "doStep");
    fmi2Real end_value;
    CHECK(fmi2GetReal(c, &out, 1, &end_value) == fmi2OK, "get output");
    CHECK(fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t_ok) == fmi2OK && t_ok == 50.0, "last successful time");
    CHECK(fmi2SetFMUstate(c, s) == fmi2OK, "set FMU state");
    for (int k = 0; k < 100; k++) fmi2DoStep(c, k * 0.5, 0.5, fmi2True);
    CHECK(fmi2GetReal(c, &out, 1, &value) == fmi2OK && value == end_value, "restored run is identical");
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK && s == NULL, "free FMU state");
    CHECK(fmi2GetFMUstate(c, &s) == fmi2OK, "get FMU state at the end");
    CHECK(fmi2DoStep(c, 0.0, 1.0, fmi2True) == fmi2Error, "discontinuous step refused");
    CHECK(fmi2Terminate(c) == fmi2Error, "the error state refuses terminate");
    CHECK(fmi2GetReal(c, &out, 1, &value) == fmi2OK && value == end_value, "values readable in the error state");
    CHECK(fmi2SetFMUstate(c, s) == fmi2OK, "an FMU state leaves the error state");
    CHECK(fmi2FreeFMUstate(c, &s) == fmi2OK, "free FMU state");
    CHECK(fmi2Terminate(c) == fmi2OK, "terminate");
    fmi2FreeInstance(c);
    printf("c importer: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
