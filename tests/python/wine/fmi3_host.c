/* A minimal FMI 3.0 co-simulation host for Windows, for tests/python/test_win64.py: loads the
 * x86_64-windows library of the FMI 3.0 FMUs (one DLL serves the controller and the plant),
 * runs the paper's loop through fmi3* calls (get plant q, set controller q, get controller tau,
 * set plant tau, step both) and prints every sample as "q1 q2 tau1 tau2" in C99 hexadecimal
 * floating point (exact). Built with MinGW and run under wine; fmpy's remoting serves FMI 2.0
 * only. The few FMI 3.0 types it needs are declared here (fmi3FunctionTypes.h has them all).
 *
 * fmi3_host.exe DLL CONTROLLER_TOKEN PLANT_TOKEN STEPS H PLANT_Q PLANT_TAU CONTROLLER_Q
 *               CONTROLLER_TAU FAULT FAULT_VALUE ONSET ONSET_VALUE
 * (value references of the arrays q and tau of each, of the plant's fault selector and of its
 * two-element array of fault onsets, each given the value that follows it). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <windows.h>

typedef void *Instance;
typedef unsigned int Status;
typedef void (*LogMessage)(void *environment, Status status, const char *category, const char *message);
typedef Instance (*InstantiateCoSimulation)(const char *, const char *, const char *, bool, bool, bool, bool,
                                            const uint32_t *, size_t, void *, LogMessage, void *);
typedef Status (*EnterInitializationMode)(Instance, bool, double, double, bool, double);
typedef Status (*OneInstance)(Instance);
typedef Status (*Float64Access)(Instance, const uint32_t *, size_t, double *, size_t);
typedef Status (*Int32Set)(Instance, const uint32_t *, size_t, const int32_t *, size_t);
typedef Status (*DoStep)(Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef void (*FreeInstance)(Instance);

static void log_message(void *environment, Status status, const char *category, const char *message) {
    fprintf(stderr, "[%s %u %s] %s\n", (const char *)environment, status, category, message);
}

static void *function(HMODULE dll, const char *name) {
    void *f = (void *)GetProcAddress(dll, name);
    if (!f) {
        fprintf(stderr, "the DLL exports no %s\n", name);
        exit(2);
    }
    return f;
}

static void ok(Status status, const char *what) {
    if (status != 0) {
        fprintf(stderr, "%s returned %u\n", what, status);
        exit(3);
    }
}

int main(int argc, char **argv) {
    if (argc != 14) {
        fprintf(stderr, "usage: see the head of fmi3_host.c\n");
        return 1;
    }
    HMODULE dll = LoadLibraryA(argv[1]);
    if (!dll) {
        fprintf(stderr, "cannot load %s (error %lu)\n", argv[1], GetLastError());
        return 2;
    }
    InstantiateCoSimulation instantiate = (InstantiateCoSimulation)function(dll, "fmi3InstantiateCoSimulation");
    EnterInitializationMode enter = (EnterInitializationMode)function(dll, "fmi3EnterInitializationMode");
    OneInstance exit_init = (OneInstance)function(dll, "fmi3ExitInitializationMode");
    OneInstance terminate = (OneInstance)function(dll, "fmi3Terminate");
    Float64Access get = (Float64Access)function(dll, "fmi3GetFloat64");
    Float64Access set = (Float64Access)function(dll, "fmi3SetFloat64");
    Int32Set set_int = (Int32Set)function(dll, "fmi3SetInt32");
    DoStep step = (DoStep)function(dll, "fmi3DoStep");
    FreeInstance free_instance = (FreeInstance)function(dll, "fmi3FreeInstance");

    long steps = strtol(argv[4], NULL, 10);
    double h = strtod(argv[5], NULL);
    uint32_t plant_q = strtoul(argv[6], NULL, 10), plant_tau = strtoul(argv[7], NULL, 10);
    uint32_t controller_q = strtoul(argv[8], NULL, 10), controller_tau = strtoul(argv[9], NULL, 10);
    uint32_t fault = strtoul(argv[10], NULL, 10), onset = strtoul(argv[12], NULL, 10);
    int32_t fault_value = (int32_t)strtol(argv[11], NULL, 10);
    double onsets[2] = {strtod(argv[13], NULL), strtod(argv[13], NULL)};

    Instance controller = instantiate("controller", argv[2], NULL, false, false, false, false, NULL, 0, "controller", log_message, NULL);
    Instance plant = instantiate("plant", argv[3], NULL, false, false, false, false, NULL, 0, "plant", log_message, NULL);
    if (!controller || !plant) {
        fprintf(stderr, "instantiation failed\n");
        return 3;
    }
    ok(set_int(plant, &fault, 1, &fault_value, 1), "set fault");
    ok(set(plant, &onset, 1, onsets, 2), "set the onsets");
    double q[2], tau[2];
    ok(enter(controller, false, 0.0, 0.0, false, 0.0), "enter (controller)");
    ok(enter(plant, false, 0.0, 0.0, false, 0.0), "enter (plant)");
    /* The observer starts at the measured position, as python/ftc_master.py does. */
    ok(get(plant, &plant_q, 1, q, 2), "get q");
    ok(set(controller, &controller_q, 1, q, 2), "set q");
    ok(exit_init(controller), "exit (controller)");
    ok(exit_init(plant), "exit (plant)");
    bool event, stop, early;
    double last;
    for (long k = 0; k <= steps; k++) {
        double t = k * h;
        ok(get(plant, &plant_q, 1, q, 2), "get q");
        ok(set(controller, &controller_q, 1, q, 2), "set q");
        ok(get(controller, &controller_tau, 1, tau, 2), "get tau");
        printf("%a %a %a %a\n", q[0], q[1], tau[0], tau[1]);
        if (k == steps) break;
        ok(set(plant, &plant_tau, 1, tau, 2), "set tau");
        ok(step(controller, t, h, true, &event, &stop, &early, &last), "step (controller)");
        ok(step(plant, t, h, true, &event, &stop, &early, &last), "step (plant)");
        if (event || stop || early || last != t + h) {
            fprintf(stderr, "unexpected step outputs at t = %g\n", t);
            return 4;
        }
    }
    ok(terminate(controller), "terminate (controller)");
    ok(terminate(plant), "terminate (plant)");
    free_instance(controller);
    free_instance(plant);
    return 0;
}
