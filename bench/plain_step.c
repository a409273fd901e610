/* The controller's sample in plain C, on its own: bench/peer_fmu/controller_math.h's law of eq. 16
 * (the proposed compensator, no filter, no torque limit) on the paper's 2-DOF arm and one
 * forward-Euler step of the ESO (eq. 5), the same arithmetic as benches/steps.rs `plain::step`,
 * operation for operation. bench/peer_fmu/cycles.c times the same step beside the C peer FMU and
 * ours in one process (bench/fmu_cycles.py); this program is the step alone.
 *
 *   gcc -O2 -Ibench/peer_fmu -o plain_step bench/plain_step.c -lm && ./plain_step   # one JSON line
 *
 * The parameters pass through a volatile copy, so that the compiler cannot fold the paper's
 * constants, as in the Rust benchmark. */
#include <stdio.h>
#include <time.h>

#include "controller_math.h"

int main(void) {
    volatile Params opaque = paper_params(0.01);
    Params p = opaque;
    enum { SAMPLES = 4096, STEPS = 2000000, REPEATS = 7 };
    static double qs[SAMPLES][2];
    const double h = 1e-3;
    for (int k = 0; k < SAMPLES; k++) {
        double t = k * h;
        qs[k][0] = 1.15 * cos(M_PI / 6.0 * t) - 1.0 + 1e-4;
        qs[k][1] = 1.1 * sin(M_PI / 7.0 * t + M_PI / 2.0) - 1.0 - 1e-4;
    }
    double best[REPEATS], sink = 0.0;
    for (int r = 0; r < REPEATS; r++) {
        Observer eso = {{qs[0][0], qs[0][1]}, {0, 0}, {0, 0}};
        double tau[2];
        struct timespec a, b;
        clock_gettime(CLOCK_MONOTONIC, &a);
        for (long k = 0; k < STEPS; k++) {
            if (!controller_step(&p, &eso, qs[k % SAMPLES], k * h, h, tau)) return 1;
            sink += tau[0];
        }
        clock_gettime(CLOCK_MONOTONIC, &b);
        best[r] = ((b.tv_sec - a.tv_sec) * 1e9 + (b.tv_nsec - a.tv_nsec)) / STEPS;
    }
    /* The median of the repeats, as criterion reports medians. */
    for (int i = 0; i < REPEATS; i++)
        for (int j = i + 1; j < REPEATS; j++)
            if (best[j] < best[i]) { double x = best[i]; best[i] = best[j]; best[j] = x; }
    printf("{\"plain_c_step_ns\": %.2f, \"checksum\": %.6e}\n", best[REPEATS / 2], sink);
    return 0;
}
