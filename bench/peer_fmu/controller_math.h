/* The controller's sample of the paper (Tran et al., Actuators 2024) in plain C: the law of eq. 16
 * (the proposed compensator, no filter, no torque limit) on the paper's 2-DOF arm, and one
 * forward-Euler step of the ESO (eq. 5). The same arithmetic as benches/steps.rs `plain::step`,
 * operation for operation, and so the core's bits (bench/peer_fmu/cycles.c checks them against the
 * controller FMU before it times anything). Shared by bench/plain_step.c (the yardstick), the C
 * peer FMU (bench/peer_fmu/peer.c) and the cycle bench, so that all three do the same sums. */
#ifndef FTC_BENCH_CONTROLLER_MATH_H
#define FTC_BENCH_CONTROLLER_MATH_H

#include <math.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct { double position[2], velocity[2], unknown_input[2]; } Observer;
typedef struct { double m1, m2, l1, r1, r2, i1, i2, g, kp, kv, a1, a2, a3; } Params;
/* What the law leaves for the observer's step: the torque, the innovation q − x̂1 and the rigid
 * acceleration M⁻¹(τ − bias) that eq. 5 feeds back. */
typedef struct { double tau[2], innovation[2], rigid[2]; } Command;

/* eq. 5's a_i = gamma_i / epsilon^i, with the paper's gamma = (8, 28, 7) and epsilon = 0.01 the
 * defaults; the arm's m1 … I2 and g, kp = 500, kv = 200. */
static inline Params paper_params(double epsilon) {
    Params p = {1.5, 1.3, 1.0, 0.5, 0.4, 1.0, 0.8, 9.81, 500.0, 200.0,
                8.0 / epsilon, 28.0 / (epsilon * epsilon), 7.0 / (epsilon * epsilon * epsilon)};
    return p;
}

/* The law at time t on the measurement q (eq. 16 with the paper's trajectory as reference);
 * 0 where M(q) is not positive definite (the Cholesky pivots refuse it), 1 otherwise. */
static inline int controller_law(const Params *p, const Observer *eso, const double q[2], double t, Command *out) {
    const double w1 = M_PI / 6.0, w2 = M_PI / 7.0;
    double s1 = sin(w1 * t), c1 = cos(w1 * t);
    double s2 = sin(w2 * t + M_PI / 2.0), c2 = cos(w2 * t + M_PI / 2.0);
    double xd[2] = {1.15 * c1 - 1.0, 1.1 * s2 - 1.0};
    double vd[2] = {-1.15 * w1 * s1, 1.1 * w2 * c2};
    double ad[2] = {-1.15 * w1 * w1 * c1, -1.1 * w2 * w2 * s2};
    double sq2 = sin(q[1]), cq2 = cos(q[1]);
    double m11 = p->m1 * p->r1 * p->r1 + p->m2 * (p->l1 * p->l1 + p->r2 * p->r2 + 2.0 * p->l1 * p->r2 * cq2) + p->i1 + p->i2;
    double m12 = p->m2 * p->r2 * p->r2 + p->m2 * p->l1 * p->r2 * cq2 + p->i2;
    double m22 = p->m2 * p->r2 * p->r2 + p->i2;
    if (!(m11 > 0.0)) return 0;
    double l11 = sqrt(m11), l21 = m12 / l11, d = m22 - l21 * l21;
    if (!(d > 0.0)) return 0;
    double l22 = sqrt(d);
    double cq1 = cos(q[0]), cq12 = cos(q[0] + q[1]);
    double hc = p->m2 * p->l1 * p->r2 * sq2;
    const double *v = eso->velocity;
    /* C(q, q̇) q̇ and G(q) apart, then their sum, as the core adds them. */
    double coriolis[2] = {-hc * v[1] * v[0] + -hc * (v[0] + v[1]) * v[1], hc * v[0] * v[0] + 0.0 * v[1]};
    double gravity[2] = {p->m1 * p->g * p->r1 * cq1 + p->m2 * p->g * (p->l1 * cq1 + p->r2 * cq12), p->m2 * p->g * p->r2 * cq12};
    double bias[2] = {coriolis[0] + gravity[0], coriolis[1] + gravity[1]};
    double outer[2];
    for (int i = 0; i < 2; i++) {
        double z1 = q[i] - xd[i], z2 = v[i] - vd[i];
        out->innovation[i] = q[i] - eso->position[i];
        outer[i] = ad[i] - z2 * p->kv - z1 * p->kp - (out->innovation[i] * p->a2 + eso->unknown_input[i]);
    }
    out->tau[0] = m11 * outer[0] + m12 * outer[1] + bias[0];
    out->tau[1] = m12 * outer[0] + m22 * outer[1] + bias[1];
    /* M⁻¹ (τ − bias): forward, then backward substitution on the Cholesky factor. */
    double b0 = out->tau[0] - bias[0], b1 = out->tau[1] - bias[1];
    double y0 = b0 / l11, y1 = (b1 - y0 * l21) / l22;
    double x1 = y1 / l22, x0 = (y0 - l21 * x1) / l11;
    out->rigid[0] = x0;
    out->rigid[1] = x1;
    return 1;
}

/* One forward-Euler step of the ESO (eq. 5) over h, fed the command the law made. */
static inline void observer_step(const Params *p, Observer *eso, const Command *c, double h) {
    for (int i = 0; i < 2; i++) {
        double e = c->innovation[i], vi = eso->velocity[i];
        eso->position[i] += (e * p->a1 + vi) * h;
        eso->velocity[i] = vi + (c->rigid[i] + e * p->a2 + eso->unknown_input[i]) * h;
        eso->unknown_input[i] += e * p->a3 * h;
    }
}

/* The whole sample: law, then observer; 0 where the law refuses. */
static inline int controller_step(const Params *p, Observer *eso, const double q[2], double t, double h, double tau[2]) {
    Command c;
    if (!controller_law(p, eso, q, t, &c)) return 0;
    tau[0] = c.tau[0];
    tau[1] = c.tau[1];
    observer_step(p, eso, &c, h);
    return 1;
}

#endif
