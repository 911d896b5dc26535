/* An FMI 3.0 C importer built against the standard's own fmi3Functions.h: it loads an FMU library
 * with dlopen, takes every function it calls with the header's function types, and drives a
 * short lifecycle: instantiation, a refused call into Terminated and fmi3Reset out of it, steps
 * with their out-arguments, an FMU state round trip, the typed value functions.
 *   importer3 <library.so> <instantiationToken> <Float64 vr to set> <Float64 vr to read> [resource path]
 * Prints "N passed, M failed" and exits 1 on any failure. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fmi3Functions.h"

static int passed = 0, failed = 0;
static char last[4096];
static fmi3Status last_status = fmi3OK;

#define CHECK(cond, what) do { if (cond) passed++; else { failed++; fprintf(stderr, "FAILED: %s\n", what); } } while (0)

static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    snprintf(last, sizeof last, "%s", message);
    last_status = status;
    (void)env; (void)category;
}

#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name); CHECK(name != NULL, #name " exported")

int main(int argc, char **argv) {
    if (argc != 5 && argc != 6) { fprintf(stderr, "usage: importer3 lib token vr_in vr_out [resources]\n"); return 2; }
    const char *resources = argc == 6 ? argv[5] : NULL;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi3GetVersion); LOAD(fmi3InstantiateCoSimulation); LOAD(fmi3FreeInstance);
    LOAD(fmi3EnterInitializationMode); LOAD(fmi3ExitInitializationMode); LOAD(fmi3SetFloat64);
    LOAD(fmi3GetFloat64); LOAD(fmi3GetInt64); LOAD(fmi3DoStep); LOAD(fmi3Terminate); LOAD(fmi3Reset);
    LOAD(fmi3GetFMUState); LOAD(fmi3SetFMUState); LOAD(fmi3FreeFMUState); LOAD(fmi3EnterEventMode);
    LOAD(fmi3SetDebugLogging);
    if (failed) return 1;

    CHECK(strcmp(fmi3GetVersion(), fmi3Version) == 0, "fmi3GetVersion is " fmi3Version);
    fmi3Instance c = fmi3InstantiateCoSimulation("c importer", argv[2], resources, fmi3False, fmi3True, fmi3False,
                                                 fmi3False, NULL, 0, NULL, log_message, NULL);
    CHECK(c != NULL, "instantiate");
    if (!c) { fprintf(stderr, "%s\n", last); return 1; }
    fmi3String cats[] = { "#1# and %s" };
    CHECK(fmi3SetDebugLogging(c, fmi3True, 1, cats) == fmi3Error, "unknown category refused");
    CHECK(strstr(last, "'##1## and %s'") != NULL, "a '#' in a message is escaped, a '%' arrives as text");
    CHECK(fmi3Reset(c) == fmi3OK, "fmi3Reset leaves Terminated");
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK, "enter initialization");
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK, "exit initialization into Step Mode");
    fmi3ValueReference in = (fmi3ValueReference)atoi(argv[3]), out = (fmi3ValueReference)atoi(argv[4]), time_vr = 0;
    fmi3Float64 half = 0.5, value = 0.0, t = -1.0;
    CHECK(fmi3SetFloat64(c, &in, 1, &half, 1) == fmi3OK, "set input");
    fmi3FMUState s = NULL;
    CHECK(fmi3GetFMUState(c, &s) == fmi3OK && s != NULL, "get FMU state");
    fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
    fmi3Float64 last_time = -1.0;
    for (int k = 0; k < 100; k++) {
        CHECK(fmi3DoStep(c, k * 0.5, 0.5, fmi3True, &event, &terminate, &early, &last_time) == fmi3OK, "doStep");
    }
    CHECK(!event && !terminate && !early && last_time == 50.0, "doStep's out-arguments");
    CHECK(fmi3GetFloat64(c, &time_vr, 1, &t, 1) == fmi3OK && t == 50.0, "time is value reference 0");
    fmi3Float64 end_value;
    CHECK(fmi3GetFloat64(c, &out, 1, &end_value, 1) == fmi3OK, "get output");
    fmi3Int64 wrong;
    CHECK(fmi3GetInt64(c, &out, 1, &wrong, 1) == fmi3Error && strstr(last, "a Float64, not an Int64"), "a Float64 is no Int64");
    CHECK(fmi3DoStep(c, 50.0, 0.5, fmi3True, &event, &terminate, &early, &last_time) == fmi3Error, "Terminated after an error");
    CHECK(fmi3GetFloat64(c, &out, 1, &value, 1) == fmi3OK && value == end_value, "values readable in Terminated");
    CHECK(fmi3SetFMUState(c, s) == fmi3OK, "set FMU state leaves Terminated");
    for (int k = 0; k < 100; k++) fmi3DoStep(c, k * 0.5, 0.5, fmi3True, &event, &terminate, &early, &last_time);
    CHECK(fmi3GetFloat64(c, &out, 1, &value, 1) == fmi3OK && value == end_value, "restored run is identical");
    CHECK(fmi3FreeFMUState(c, &s) == fmi3OK && s == NULL, "free FMU state");
    CHECK(fmi3EnterEventMode(c) == fmi3Error && strstr(last, "hasEventMode = false"), "no event mode");
    CHECK(fmi3Reset(c) == fmi3OK, "reset");
    CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) == fmi3OK, "again");
    CHECK(fmi3ExitInitializationMode(c) == fmi3OK, "exit initialization");
    CHECK(fmi3DoStep(c, 0.0, 0.5, fmi3True, &event, &terminate, &early, &last_time) == fmi3OK, "a step");
    CHECK(fmi3Terminate(c) == fmi3OK, "terminate");
    fmi3FreeInstance(c);
    printf("c importer: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
