/* The controller's cycle three ways in one process, driven by the same loop: the plain C step
 * (controller_math.h, inlined), the C peer FMU (peer.c) and our ArmController FMU, both as shared
 * libraries loaded with dlopen and called through their FMI 2.0 C ABI: per sample `fmi2SetReal`
 * q, `fmi2GetReal` tau, `fmi2DoStep` (the cycle of benches/steps.rs's fmu_cycle).
 *
 *   cycles time  PEER OURS                 checks the bits, then prints one JSON line of medians
 *   cycles count KIND STEPS PEER OURS      runs STEPS cycles of KIND (plain, peer, ours) inside
 *                                          measured_cycles(), for valgrind --tool=callgrind
 *                                          --collect-atstart=no --toggle-collect=measured_cycles
 *
 * An FMU is given as LIBRARY,GUID,VR_Q1,VR_Q2,VR_TAU1,VR_TAU2 (bench/fmu_cycles.py reads them
 * from the packaged FMU's modelDescription.xml). Before timing, `time` runs all three in lockstep
 * over CHECKED samples and exits 1 at the first torque whose bits differ. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "controller_math.h"
#include "fmi2_abi.h"

enum { SAMPLES = 4096, CHECKED = 8192, STEPS = 200000, REPEATS = 15 };
static const double H = 1e-3;
static double measurements[SAMPLES][2];

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Transition)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);

typedef struct {
    const char *what;
    fmi2Component instance;
    SetReal set_real;
    GetReal get_real;
    DoStep do_step;
    FreeInstance free_instance;
    fmi2ValueReference vr_q[2], vr_tau[2];
    unsigned long k;
    double t;
} Fmu;

typedef struct {
    Params params;
    Observer eso;
    unsigned long k;
    double t;
} Plain;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category, fmi2String message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void *symbol(void *library, const char *name) {
    void *f = dlsym(library, name);
    if (!f) {
        fprintf(stderr, "cycles: %s: %s\n", name, dlerror());
        exit(2);
    }
    return f;
}

/* LIBRARY,GUID,VR_Q1,VR_Q2,VR_TAU1,VR_TAU2: loaded, instantiated and initialised at t = 0. */
static Fmu load(const char *what, const char *spec) {
    char *text = strdup(spec), *fields[6];
    for (int i = 0; i < 6; i++) {
        fields[i] = strtok(i == 0 ? text : NULL, ",");
        if (!fields[i]) {
            fprintf(stderr, "cycles: %s: want LIBRARY,GUID,VR_Q1,VR_Q2,VR_TAU1,VR_TAU2, got %s\n", what, spec);
            exit(2);
        }
    }
    void *library = dlopen(fields[0], RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "cycles: %s\n", dlerror());
        exit(2);
    }
    Fmu f = {.what = what};
    Instantiate instantiate = (Instantiate)symbol(library, "fmi2Instantiate");
    f.instance = instantiate(what, fmi2CoSimulation, fields[1], NULL, &callbacks, fmi2False, fmi2False);
    if (!f.instance) {
        fprintf(stderr, "cycles: %s: fmi2Instantiate refused\n", what);
        exit(2);
    }
    f.set_real = (SetReal)symbol(library, "fmi2SetReal");
    f.get_real = (GetReal)symbol(library, "fmi2GetReal");
    f.do_step = (DoStep)symbol(library, "fmi2DoStep");
    f.free_instance = (FreeInstance)symbol(library, "fmi2FreeInstance");
    for (int i = 0; i < 2; i++) {
        f.vr_q[i] = (fmi2ValueReference)strtoul(fields[2 + i], NULL, 10);
        f.vr_tau[i] = (fmi2ValueReference)strtoul(fields[4 + i], NULL, 10);
    }
    SetupExperiment setup = (SetupExperiment)symbol(library, "fmi2SetupExperiment");
    if (setup(f.instance, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        ((Transition)symbol(library, "fmi2EnterInitializationMode"))(f.instance) != fmi2OK ||
        ((Transition)symbol(library, "fmi2ExitInitializationMode"))(f.instance) != fmi2OK) {
        fprintf(stderr, "cycles: %s: initialisation refused\n", what);
        exit(2);
    }
    free(text);
    return f;
}

/* One sample through the C ABI. Time advances as a master adds up its steps (t += h), and the
 * FMUs step from the communication point they are given, so all three see the same times. */
static inline void fmu_cycle(Fmu *f, double tau[2]) {
    const double *q = measurements[f->k % SAMPLES];
    double t = f->t;
    f->k++;
    f->t += H;
    f->set_real(f->instance, f->vr_q, 2, q);
    f->get_real(f->instance, f->vr_tau, 2, tau);
    if (f->do_step(f->instance, t, H, fmi2True) != fmi2OK) {
        fprintf(stderr, "cycles: %s: fmi2DoStep refused at t = %g\n", f->what, t);
        exit(1);
    }
}

static inline void plain_cycle(Plain *p, double tau[2]) {
    const double *q = measurements[p->k % SAMPLES];
    double t = p->t;
    p->k++;
    p->t += H;
    if (!controller_step(&p->params, &p->eso, q, t, H, tau)) {
        fprintf(stderr, "cycles: plain step refused at t = %g\n", t);
        exit(1);
    }
}

static Plain plain_start(void) {
    /* The parameters pass through a volatile copy, so that the compiler cannot fold the paper's
     * constants into the plain step (the FMUs read theirs from their instances). */
    volatile Params opaque = paper_params(0.01);
    Plain p = {.params = opaque, .k = 0};
    p.eso.position[0] = measurements[0][0];
    p.eso.position[1] = measurements[0][1];
    return p;
}

static double sink;

/* What callgrind counts (--toggle-collect=measured_cycles): `steps` cycles of one kind. */
__attribute__((noinline)) void measured_cycles(Plain *plain, Fmu *fmu, long steps) {
    double tau[2] = {0, 0};
    for (long k = 0; k < steps; k++) {
        if (fmu)
            fmu_cycle(fmu, tau);
        else
            plain_cycle(plain, tau);
        sink += tau[0];
    }
}

static double now_ns(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e9 + t.tv_nsec;
}

static int by_value(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void check_bits(Plain *plain, Fmu *peer, Fmu *ours) {
    for (int k = 0; k < CHECKED; k++) {
        double a[2], b[2], c[2];
        plain_cycle(plain, a);
        fmu_cycle(peer, b);
        fmu_cycle(ours, c);
        if (memcmp(a, b, sizeof a) != 0 || memcmp(a, c, sizeof a) != 0) {
            fprintf(stderr, "cycles: the torques differ at sample %d: plain (%.17g, %.17g), peer (%.17g, %.17g), ours (%.17g, %.17g)\n",
                    k, a[0], a[1], b[0], b[1], c[0], c[1]);
            exit(1);
        }
    }
}

int main(int argc, char **argv) {
    for (int k = 0; k < SAMPLES; k++) {
        double t = k * H;
        measurements[k][0] = 1.15 * cos(M_PI / 6.0 * t) - 1.0 + 1e-4;
        measurements[k][1] = 1.1 * sin(M_PI / 7.0 * t + M_PI / 2.0) - 1.0 - 1e-4;
    }
    Plain plain = plain_start();
    if (argc == 4 && strcmp(argv[1], "time") == 0) {
        Fmu peer = load("peer", argv[2]), ours = load("ours", argv[3]);
        check_bits(&plain, &peer, &ours);
        double times[3][REPEATS];
        for (int r = 0; r < REPEATS; r++) {
            /* The three in turn within each repeat, so that a busy spell of the machine falls on all. */
            for (int which = 0; which < 3; which++) {
                double start = now_ns();
                measured_cycles(&plain, which == 0 ? NULL : which == 1 ? &peer : &ours, STEPS);
                times[which][r] = (now_ns() - start) / STEPS;
            }
        }
        for (int which = 0; which < 3; which++) qsort(times[which], REPEATS, sizeof(double), by_value);
        printf("{\"checked_samples\": %d, \"repeats\": %d, \"steps_per_repeat\": %d, \"plain_c_ns\": %.2f, \"peer_ns\": %.2f, \"ours_ns\": %.2f, \"checksum\": %.6e}\n", CHECKED, REPEATS, STEPS,
               times[0][REPEATS / 2], times[1][REPEATS / 2], times[2][REPEATS / 2], sink);
        peer.free_instance(peer.instance);
        ours.free_instance(ours.instance);
        return 0;
    }
    if (argc == 6 && strcmp(argv[1], "count") == 0) {
        const char *kind = argv[2];
        long steps = atol(argv[3]);
        Fmu peer = load("peer", argv[4]), ours = load("ours", argv[5]);
        /* Warm: the first samples take the paths a start takes (first tick, lazy tables). */
        Fmu *chosen = strcmp(kind, "peer") == 0 ? &peer : strcmp(kind, "ours") == 0 ? &ours : NULL;
        if (!chosen && strcmp(kind, "plain") != 0) {
            fprintf(stderr, "cycles: no kind %s (plain, peer, ours)\n", kind);
            return 2;
        }
        double tau[2];
        for (int k = 0; k < 16; k++) chosen ? fmu_cycle(chosen, tau) : plain_cycle(&plain, tau);
        measured_cycles(&plain, chosen, steps);
        printf("{\"kind\": \"%s\", \"steps\": %ld, \"checksum\": %.6e}\n", kind, steps, sink);
        return 0;
    }
    fprintf(stderr, "usage: cycles time PEER OURS | cycles count plain|peer|ours STEPS PEER OURS\n");
    return 2;
}
