/* pc_sim.c -- eq. (1) catenary stiffness, eqs. (2)-(4) ternary pantograph, and
 * the fixed-step RK4 integrator with zero-order-held irregularity.  The paper
 * used Simulink (ode45); RK4 at 0.1 ms is converged far below the force noise
 * (see tests/test_sim.c for the order and the tight-tolerance cross-check). */
#include "pc_sim.h"
#include "pc_err.h"
#include "pc_io.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <stddef.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* Points per period used by pc_sim_stiffness_range: the dropper harmonic has
 * 2 L / L1 = 15 periods per span pair, so 20000 points resolve each to
 * better than 1e-5 relative. */
#define STIFFNESS_SCAN_POINTS 20000

void pc_sim_params_default(pc_sim_params *p)
{
    p->v_kmh = 250.0;
    p->L = 60.0;
    p->L1 = 8.0;
    p->k0 = 1925.0;
    p->a1 = 0.0755;
    p->a2 = -0.0735;
    p->a3 = -0.1459;
    p->a4 = -0.0575;
    p->a5 = 0.0699;
    p->F = 90.0;
    p->m1 = 6.21;
    p->m2 = 7.0;
    p->m3 = 12.0;
    p->k1 = 2650.0;
    p->k2 = 10000.0;
    p->c1 = 100.0;
    p->c2 = 100.0;
    p->c3 = 70.0;
}

double pc_sim_stiffness(const pc_sim_params *p, double t)
{
    double v = p->v_kmh / 3.6;
    double f1 = cos(2.0 * PI * v * t / p->L);
    double f2 = cos(2.0 * PI * v * t / p->L1);
    double f3 = cos(PI * v * t / p->L);
    double f4 = cos(PI * v * t / p->L1);
    return p->k0 * (1.0 + p->a1 * f1 + p->a2 * f2 + p->a3 * f1 * f1 +
                    p->a4 * f3 * f3 + p->a5 * f4 * f4);
}

void pc_sim_stiffness_range(const pc_sim_params *p, double *kmin, double *kmax)
{
    double v = p->v_kmh / 3.6;
    double period = 2.0 * p->L / v;
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i <= STIFFNESS_SCAN_POINTS; i++) {
        double k = pc_sim_stiffness(p, period * i / STIFFNESS_SCAN_POINTS);
        if (k < lo) lo = k;
        if (k > hi) hi = k;
    }
    *kmin = lo;
    *kmax = hi;
}

int pc_sim_params_check(const pc_sim_params *p, const char **why)
{
    const char *w = NULL;
    const double all[] = {p->v_kmh, p->L, p->L1, p->k0, p->a1, p->a2, p->a3,
                          p->a4, p->a5, p->F, p->m1, p->m2, p->m3, p->k1,
                          p->k2, p->c1, p->c2, p->c3};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (!isfinite(all[i])) w = "a parameter is not finite";
    if (!w) {
        if (!(p->v_kmh > 0)) w = "speed v must be positive";
        else if (!(p->L > 0)) w = "span length L must be positive";
        else if (!(p->L1 > 0)) w = "dropper spacing L1 must be positive";
        else if (!(p->k0 > 0)) w = "mean stiffness k0 must be positive";
        else if (!(p->m1 > 0)) w = "mass m1 must be positive";
        else if (!(p->m2 > 0)) w = "mass m2 must be positive";
        else if (!(p->m3 > 0)) w = "mass m3 must be positive";
        else if (!(p->k1 > 0)) w = "stiffness k1 must be positive";
        else if (!(p->k2 > 0)) w = "stiffness k2 must be positive";
        else if (!(p->c1 >= 0)) w = "damping c1 must not be negative";
        else if (!(p->c2 >= 0)) w = "damping c2 must not be negative";
        else if (!(p->c3 >= 0)) w = "damping c3 must not be negative";
    }
    if (!w) {
        double kmin, kmax;
        pc_sim_stiffness_range(p, &kmin, &kmax);
        if (!(kmin > 0)) w = "coefficients a1..a5 make the stiffness k(t) non-positive";
    }
    if (why) *why = w;
    return w ? PC_EINVAL : PC_OK;
}

void pc_sim_deriv(const pc_sim_params *p, double k, double u,
                  const double x[PC_SIM_NSTATE], double dx[PC_SIM_NSTATE])
{
    double z1 = x[0], z2 = x[1], z3 = x[2], v1 = x[3], v2 = x[4], v3 = x[5];
    double s12 = p->k1 * (z1 - z2) + p->c1 * (v1 - v2); /* head suspension */
    double s23 = p->k2 * (z2 - z3) + p->c2 * (v2 - v3); /* frame coupling */
    dx[0] = v1;
    dx[1] = v2;
    dx[2] = v3;
    dx[3] = -(s12 + k * (z1 + u)) / p->m1;           /* eq. (2) */
    dx[4] = (s12 - s23) / p->m2;                     /* eq. (3) */
    dx[5] = (s23 - p->c3 * v3 + p->F) / p->m3;       /* eq. (4) */
}

void pc_sim_equilibrium(const pc_sim_params *p, double k, double u,
                        double x[PC_SIM_NSTATE])
{
    x[0] = p->F / k - u;
    x[1] = x[0] + p->F / p->k1;
    x[2] = x[1] + p->F / p->k2;
    x[3] = x[4] = x[5] = 0.0;
}

double pc_sim_contact_force(double k, double u, const double x[PC_SIM_NSTATE])
{
    return k * (x[0] + u);
}

/* k(t) from f1 = cos(2 pi v t / L) and f2 = cos(2 pi v t / L1) alone: the
 * half-angle identities f3^2 = (1 + f1)/2 and f4^2 = (1 + f2)/2 are exact, so
 * this is eq. (1) with two cosines instead of four. */
static double stiffness_f1f2(const pc_sim_params *p, double f1, double f2)
{
    return p->k0 * (1.0 + p->a1 * f1 + p->a2 * f2 + p->a3 * f1 * f1 +
                    p->a4 * 0.5 * (1.0 + f1) + p->a5 * 0.5 * (1.0 + f2));
}

/* Coefficients of eqs. (2)-(4) with the masses inverted once, for the inner
 * loop of pc_sim_run (divisions there cost more than the rest of a step). */
typedef struct {
    double k1, k2, c1, c2, c3, F, im1, im2, im3;
} coeffs;

/* Accelerations of eqs. (2)-(4) at displacements (Z1,Z2,Z3), velocities
 * (V1,V2,V3) and stiffness K, into (A1,A2,A3); q and u from the caller. */
#define ACC(K, Z1, Z2, Z3, V1, V2, V3, A1, A2, A3)                        \
    do {                                                                \
        double s12_ = q.k1 * ((Z1) - (Z2)) + q.c1 * ((V1) - (V2));      \
        double s23_ = q.k2 * ((Z2) - (Z3)) + q.c2 * ((V2) - (V3));      \
        (A1) = -(s12_ + (K) * ((Z1) + u)) * q.im1;                      \
        (A2) = (s12_ - s23_) * q.im2;                                   \
        (A3) = (s23_ - q.c3 * (V3) + q.F) * q.im3;                      \
    } while (0)

/* The paper's integrator: two-sided contact, u_m[i] (or 0 when u_m is NULL)
 * held over each sample, from the state x at t0.  pc_sim_run is this loop
 * with t0 = 0; t0 + i / rate is then i / rate exactly, so its bits are those
 * of the loop before the general run existed. */
static int run_zoh(const pc_sim_params *p, double t0, const double *u_m, double x[PC_SIM_NSTATE],
                   size_t n, double rate_hz, unsigned substeps, double *fc, double *states,
                   size_t *n_loss)
{
    const double h = 1.0 / (rate_hz * substeps), h6 = h / 6.0, hh = 0.5 * h;
    const double v = p->v_kmh / 3.6;
    const double wA = 2.0 * PI * v / p->L, wB = 2.0 * PI * v / p->L1;
    /* The stiffness is needed every half step.  Its two cosines advance by a
     * fixed rotation per half step, re-seeded from cos/sin at every sample so
     * the rounding of the recurrence (~1e-16 per step) never accumulates past
     * 2 * substeps steps; this removes the cosine calls that otherwise
     * dominate the run time. */
    const double cdA = cos(0.5 * h * wA), sdA = sin(0.5 * h * wA);
    const double cdB = cos(0.5 * h * wB), sdB = sin(0.5 * h * wB);
    const coeffs q = {p->k1, p->k2, p->c1, p->c2, p->c3, p->F,
                      1.0 / p->m1, 1.0 / p->m2, 1.0 / p->m3};
    size_t nloss = 0;
    for (size_t i = 0; i < n; i++) {
        double ti = t0 + (double)i / rate_hz;
        double u = u_m ? u_m[i] : 0.0;
        for (int j = 0; j < PC_SIM_NSTATE; j++)
            if (!isfinite(x[j])) return PC_ENUMERIC;
        fc[i] = pc_sim_contact_force(pc_sim_stiffness(p, ti), u, x);
        nloss += fc[i] < 0;
        if (states)
            for (int j = 0; j < PC_SIM_NSTATE; j++) states[i * PC_SIM_NSTATE + j] = x[j];
        if (i + 1 == n) break;
        double cA = cos(wA * ti), sA = sin(wA * ti), cB = cos(wB * ti), sB = sin(wB * ti);
        double ka = stiffness_f1f2(p, cA, cB);
        for (unsigned s = 0; s < substeps; s++) {
            double t;
            t = cA * cdA - sA * sdA, sA = sA * cdA + cA * sdA, cA = t;
            t = cB * cdB - sB * sdB, sB = sB * cdB + cB * sdB, cB = t;
            double kb = stiffness_f1f2(p, cA, cB);
            t = cA * cdA - sA * sdA, sA = sA * cdA + cA * sdA, cA = t;
            t = cB * cdB - sB * sdB, sB = sB * cdB + cB * sdB, cB = t;
            double kc = stiffness_f1f2(p, cA, cB);
            /* One RK4 step written out on scalars so that the state stays in
             * registers; stage j evaluates eqs. (2)-(4) at (z_j, v_j). */
            double z1 = x[0], z2 = x[1], z3 = x[2], v1 = x[3], v2 = x[4], v3 = x[5];
            double a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
            ACC(ka, z1, z2, z3, v1, v2, v3, a1, a2, a3);
            double y1 = z1 + hh * v1, y2 = z2 + hh * v2, y3 = z3 + hh * v3;
            double w1 = v1 + hh * a1, w2 = v2 + hh * a2, w3 = v3 + hh * a3;
            ACC(kb, y1, y2, y3, w1, w2, w3, b1, b2, b3);
            double p1 = z1 + hh * w1, p2 = z2 + hh * w2, p3 = z3 + hh * w3;
            double r1 = v1 + hh * b1, r2 = v2 + hh * b2, r3 = v3 + hh * b3;
            ACC(kb, p1, p2, p3, r1, r2, r3, c1, c2, c3);
            double g1 = z1 + h * r1, g2 = z2 + h * r2, g3 = z3 + h * r3;
            double s1 = v1 + h * c1, s2 = v2 + h * c2, s3 = v3 + h * c3;
            ACC(kc, g1, g2, g3, s1, s2, s3, d1, d2, d3);
            x[0] = z1 + h6 * (v1 + 2.0 * w1 + 2.0 * r1 + s1);
            x[1] = z2 + h6 * (v2 + 2.0 * w2 + 2.0 * r2 + s2);
            x[2] = z3 + h6 * (v3 + 2.0 * w3 + 2.0 * r3 + s3);
            x[3] = v1 + h6 * (a1 + 2.0 * b1 + 2.0 * c1 + d1);
            x[4] = v2 + h6 * (a2 + 2.0 * b2 + 2.0 * c2 + d2);
            x[5] = v3 + h6 * (a3 + 2.0 * b3 + 2.0 * c3 + d3);
            ka = kc;
        }
    }
    if (n_loss) *n_loss = nloss;
    return PC_OK;
}

int pc_sim_run(const pc_sim_params *p, const double *u_m, size_t n,
               double rate_hz, unsigned substeps, double *fc, double *states)
{
    if (n == 0 || substeps == 0 || !(rate_hz > 0) || !isfinite(rate_hz))
        return PC_EINVAL;
    if (pc_sim_params_check(p, NULL) != PC_OK) return PC_EINVAL;
    double x[PC_SIM_NSTATE];
    pc_sim_equilibrium(p, pc_sim_stiffness(p, 0.0), u_m[0], x);
    return run_zoh(p, 0.0, u_m, x, n, rate_hz, substeps, fc, states, NULL);
}

void pc_sim_input_default(pc_sim_input *in)
{
    in->t0 = 0.0;
    in->contact = PC_CONTACT_TWO_SIDED;
    in->u_m = NULL;
    in->track = NULL;
    in->x0_m = 0.0;
    in->x_init = NULL;
}

/* Accelerations of eqs. (2)-(4) with the contact force FC given. */
#define ACCF(FC, Z1, Z2, Z3, V1, V2, V3, A1, A2, A3)                      \
    do {                                                                \
        double s12_ = q.k1 * ((Z1) - (Z2)) + q.c1 * ((V1) - (V2));      \
        double s23_ = q.k2 * ((Z2) - (Z3)) + q.c2 * ((V2) - (V3));      \
        (A1) = -(s12_ + (FC)) * q.im1;                                  \
        (A2) = (s12_ - s23_) * q.im2;                                   \
        (A3) = (s23_ - q.c3 * (V3) + q.F) * q.im3;                      \
    } while (0)

/* The contact force under the run's law. */
static inline double contact(int one_sided, double k, double z1, double u)
{
    double f = k * (z1 + u);
    return one_sided && f < 0.0 ? 0.0 : f;
}

/* The general loop: u from the held samples and the track at every stage,
 * either contact law.  Same stiffness recurrence as run_zoh. */
static int run_general(const pc_sim_params *p, const pc_sim_input *in, double x[PC_SIM_NSTATE],
                       size_t n, double rate_hz, unsigned substeps, double *fc,
                       double *states, size_t *n_loss)
{
    const double h = 1.0 / (rate_hz * substeps), h6 = h / 6.0, hh = 0.5 * h;
    const double v = p->v_kmh / 3.6;
    const double wA = 2.0 * PI * v / p->L, wB = 2.0 * PI * v / p->L1;
    const double cdA = cos(0.5 * h * wA), sdA = sin(0.5 * h * wA);
    const double cdB = cos(0.5 * h * wB), sdB = sin(0.5 * h * wB);
    const coeffs q = {p->k1, p->k2, p->c1, p->c2, p->c3, p->F,
                      1.0 / p->m1, 1.0 / p->m2, 1.0 / p->m3};
    const int one = in->contact == PC_CONTACT_ONE_SIDED;
    const pc_track *tr = in->track;
    size_t hint = 0, nloss = 0;
    for (size_t i = 0; i < n; i++) {
        double ti = in->t0 + (double)i / rate_hz;
        double uh = in->u_m ? in->u_m[i] : 0.0;
        double ua = uh + (tr ? pc_track_eval(tr, in->x0_m + v * ti, &hint) : 0.0);
        for (int j = 0; j < PC_SIM_NSTATE; j++)
            if (!isfinite(x[j])) return PC_ENUMERIC;
        double f0 = pc_sim_stiffness(p, ti) * (x[0] + ua);
        nloss += f0 < 0;
        fc[i] = one && f0 < 0 ? 0.0 : f0;
        if (states)
            for (int j = 0; j < PC_SIM_NSTATE; j++) states[i * PC_SIM_NSTATE + j] = x[j];
        if (i + 1 == n) break;
        double cA = cos(wA * ti), sA = sin(wA * ti), cB = cos(wB * ti), sB = sin(wB * ti);
        double ka = stiffness_f1f2(p, cA, cB);
        for (unsigned s = 0; s < substeps; s++) {
            double t, ub = uh, uc = uh;
            if (tr) {
                /* Stage times from the sample time, not accumulated. */
                double ts = ti + (double)s * h;
                ub += pc_track_eval(tr, in->x0_m + v * (ts + hh), &hint);
                uc += pc_track_eval(tr, in->x0_m + v * (ts + h), &hint);
            }
            t = cA * cdA - sA * sdA, sA = sA * cdA + cA * sdA, cA = t;
            t = cB * cdB - sB * sdB, sB = sB * cdB + cB * sdB, cB = t;
            double kb = stiffness_f1f2(p, cA, cB);
            t = cA * cdA - sA * sdA, sA = sA * cdA + cA * sdA, cA = t;
            t = cB * cdB - sB * sdB, sB = sB * cdB + cB * sdB, cB = t;
            double kc = stiffness_f1f2(p, cA, cB);
            double z1 = x[0], z2 = x[1], z3 = x[2], v1 = x[3], v2 = x[4], v3 = x[5];
            double a1, a2, a3, b1, b2, b3, c1, c2, c3, d1, d2, d3;
            ACCF(contact(one, ka, z1, ua), z1, z2, z3, v1, v2, v3, a1, a2, a3);
            double y1 = z1 + hh * v1, y2 = z2 + hh * v2, y3 = z3 + hh * v3;
            double w1 = v1 + hh * a1, w2 = v2 + hh * a2, w3 = v3 + hh * a3;
            ACCF(contact(one, kb, y1, ub), y1, y2, y3, w1, w2, w3, b1, b2, b3);
            double p1 = z1 + hh * w1, p2 = z2 + hh * w2, p3 = z3 + hh * w3;
            double r1 = v1 + hh * b1, r2 = v2 + hh * b2, r3 = v3 + hh * b3;
            ACCF(contact(one, kb, p1, ub), p1, p2, p3, r1, r2, r3, c1, c2, c3);
            double g1 = z1 + h * r1, g2 = z2 + h * r2, g3 = z3 + h * r3;
            double s1 = v1 + h * c1, s2 = v2 + h * c2, s3 = v3 + h * c3;
            ACCF(contact(one, kc, g1, uc), g1, g2, g3, s1, s2, s3, d1, d2, d3);
            x[0] = z1 + h6 * (v1 + 2.0 * w1 + 2.0 * r1 + s1);
            x[1] = z2 + h6 * (v2 + 2.0 * w2 + 2.0 * r2 + s2);
            x[2] = z3 + h6 * (v3 + 2.0 * w3 + 2.0 * r3 + s3);
            x[3] = v1 + h6 * (a1 + 2.0 * b1 + 2.0 * c1 + d1);
            x[4] = v2 + h6 * (a2 + 2.0 * b2 + 2.0 * c2 + d2);
            x[5] = v3 + h6 * (a3 + 2.0 * b3 + 2.0 * c3 + d3);
            ka = kc;
            ua = uc;
        }
    }
    if (n_loss) *n_loss = nloss;
    return PC_OK;
}

int pc_sim_run_ex(const pc_sim_params *p, const pc_sim_input *in, size_t n, double rate_hz,
                  unsigned substeps, double *fc, double *states, pc_sim_info *info)
{
    if (n == 0 || substeps == 0 || !(rate_hz > 0) || !isfinite(rate_hz)) return PC_EINVAL;
    if (pc_sim_params_check(p, NULL) != PC_OK) return PC_EINVAL;
    if (!isfinite(in->t0) || !isfinite(in->x0_m)) return PC_EINVAL;
    if (in->contact != PC_CONTACT_TWO_SIDED && in->contact != PC_CONTACT_ONE_SIDED)
        return PC_EINVAL;
    const double v = p->v_kmh / 3.6;
    const double t_end = in->t0 + (double)(n - 1) / rate_hz;
    if (in->track && !pc_track_covers(in->track, in->x0_m + v * in->t0, in->x0_m + v * t_end))
        return PC_ESHORT;
    double x[PC_SIM_NSTATE];
    if (in->x_init) {
        for (int j = 0; j < PC_SIM_NSTATE; j++) x[j] = in->x_init[j];
    } else {
        double u0 = (in->u_m ? in->u_m[0] : 0.0) +
                    (in->track ? pc_track_eval(in->track, in->x0_m + v * in->t0, NULL) : 0.0);
        pc_sim_equilibrium(p, pc_sim_stiffness(p, in->t0), u0, x);
    }
    size_t nloss = 0;
    int rc = (!in->track && in->contact == PC_CONTACT_TWO_SIDED)
                 ? run_zoh(p, in->t0, in->u_m, x, n, rate_hz, substeps, fc, states, &nloss)
                 : run_general(p, in, x, n, rate_hz, substeps, fc, states, &nloss);
    if (info) info->n_loss = nloss;
    return rc;
}

double pc_sim_mean_stiffness(const pc_sim_params *p)
{
    return p->k0 * (1.0 + 0.5 * (p->a3 + p->a4 + p->a5));
}

int pc_sim_rational(double r, double rel_tol, unsigned long max, unsigned long *num,
                    unsigned long *den)
{
    if (!(r > 0) || !isfinite(r)) return PC_EINVAL;
    double x = r, h0 = 1, h1 = floor(r), k0 = 0, k1 = 1;
    for (int it = 0; it < 64 && h1 <= (double)max; it++) {
        if (h1 > 0 && fabs(h1 / k1 - r) <= rel_tol * r) {
            *num = (unsigned long)h1;
            *den = (unsigned long)k1;
            return PC_OK;
        }
        double frac = x - floor(x);
        if (frac <= 0) break;
        x = 1.0 / frac;
        double a = floor(x), h2 = a * h1 + h0, k2 = a * k1 + k0;
        if (k2 > (double)max) break;
        h0 = h1, h1 = h2, k0 = k1, k1 = k2;
    }
    return PC_EINVAL;
}

int pc_sim_stiffness_period(const pc_sim_params *p, double *period_s)
{
    if (!(p->L > 0) || !(p->L1 > 0) || !(p->v_kmh > 0) || !isfinite(p->L) ||
        !isfinite(p->L1) || !isfinite(p->v_kmh))
        return PC_EINVAL;
    unsigned long a, b;
    if (pc_sim_rational(p->L / p->L1, 1e-9, PC_SIM_RATIO_MAX, &a, &b) != PC_OK) return PC_EINVAL;
    *period_s = (double)b * p->L / (p->v_kmh / 3.6);
    return PC_OK;
}

/* The checks of the deviation runs: finite, positive where it matters. */
static int params_basic(const pc_sim_params *p, double rate_hz, unsigned substeps)
{
    const double all[] = {p->v_kmh, p->L, p->L1, p->k0, p->a1, p->a2, p->a3, p->a4, p->a5,
                          p->F, p->m1, p->m2, p->m3, p->k1, p->k2, p->c1, p->c2, p->c3};
    for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
        if (!isfinite(all[i])) return PC_EINVAL;
    if (!(p->v_kmh > 0) || !(p->L > 0) || !(p->L1 > 0) || !(p->m1 > 0) || !(p->m2 > 0) ||
        !(p->m3 > 0) || substeps == 0 || !(rate_hz > 0) || !isfinite(rate_hz))
        return PC_EINVAL;
    return PC_OK;
}

int pc_sim_sample_map(const pc_sim_params *p, double t0, double rate_hz, unsigned substeps,
                      double Phi[36], double Gamma[6])
{
    if (params_basic(p, rate_hz, substeps) != PC_OK || !isfinite(t0)) return PC_EINVAL;
    pc_sim_params q = *p;
    q.F = 0.0;
    double fc[2], st[12], x[PC_SIM_NSTATE];
    for (int c = 0; c < PC_SIM_NSTATE; c++) {
        for (int j = 0; j < PC_SIM_NSTATE; j++) x[j] = j == c;
        int rc = run_zoh(&q, t0, NULL, x, 2, rate_hz, substeps, fc, st, NULL);
        if (rc) return rc;
        for (int j = 0; j < PC_SIM_NSTATE; j++) Phi[j * 6 + c] = st[6 + j];
    }
    const double one[2] = {1.0, 0.0};
    for (int j = 0; j < PC_SIM_NSTATE; j++) x[j] = 0.0;
    int rc = run_zoh(&q, t0, one, x, 2, rate_hz, substeps, fc, st, NULL);
    if (rc) return rc;
    for (int j = 0; j < PC_SIM_NSTATE; j++) Gamma[j] = st[6 + j];
    return PC_OK;
}

int pc_sim_deviation(const pc_sim_params *p, double t0, const double *u_m, size_t n,
                     double rate_hz, unsigned substeps, double *dfc)
{
    if (n == 0 || params_basic(p, rate_hz, substeps) != PC_OK || !isfinite(t0))
        return PC_EINVAL;
    pc_sim_params q = *p;
    q.F = 0.0;
    double x[PC_SIM_NSTATE] = {0};
    return run_zoh(&q, t0, u_m, x, n, rate_hz, substeps, dfc, NULL, NULL);
}

/* Eigenvalues of a symmetric 3x3 matrix by cyclic Jacobi rotations. */
static void jacobi3(double a[3][3], double ev[3])
{
    for (int sweep = 0; sweep < 50; sweep++) {
        double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
        if (off == 0.0) break;
        for (int p = 0; p < 2; p++)
            for (int q = p + 1; q < 3; q++) {
                if (a[p][q] == 0.0) continue;
                double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                double t = (theta >= 0 ? 1.0 : -1.0) /
                           (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), s = t * c;
                for (int r = 0; r < 3; r++) { /* columns p, q */
                    double arp = a[r][p], arq = a[r][q];
                    a[r][p] = c * arp - s * arq;
                    a[r][q] = s * arp + c * arq;
                }
                for (int r = 0; r < 3; r++) { /* rows p, q */
                    double apr = a[p][r], aqr = a[q][r];
                    a[p][r] = c * apr - s * aqr;
                    a[q][r] = s * apr + c * aqr;
                }
            }
    }
    for (int i = 0; i < 3; i++) ev[i] = a[i][i];
}

void pc_sim_natural_frequencies(const pc_sim_params *p, double k, double f_hz[3])
{
    /* Symmetric form M^-1/2 K M^-1/2 of the undamped stiffness matrix. */
    double K[3][3] = {{k + p->k1, -p->k1, 0.0},
                      {-p->k1, p->k1 + p->k2, -p->k2},
                      {0.0, -p->k2, p->k2}};
    double m[3] = {p->m1, p->m2, p->m3};
    double A[3][3];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) A[i][j] = K[i][j] / sqrt(m[i] * m[j]);
    double ev[3];
    jacobi3(A, ev);
    for (int i = 0; i < 3; i++) f_hz[i] = sqrt(fmax(ev[i], 0.0)) / (2.0 * PI);
    for (int i = 0; i < 2; i++) /* sort ascending */
        for (int j = i + 1; j < 3; j++)
            if (f_hz[j] < f_hz[i]) { double t = f_hz[i]; f_hz[i] = f_hz[j]; f_hz[j] = t; }
}

#define ENTRY(f, unit, what) {#f, unit, what, offsetof(pc_sim_params, f)}
const pc_sim_param_info pc_sim_param_table[] = {
    {"v", "km/h", "train speed", offsetof(pc_sim_params, v_kmh)},
    ENTRY(L, "m", "span length"),
    ENTRY(L1, "m", "dropper spacing"),
    ENTRY(k0, "N/m", "mean catenary stiffness"),
    ENTRY(a1, "-", "stiffness coefficient of f1"),
    ENTRY(a2, "-", "stiffness coefficient of f2"),
    ENTRY(a3, "-", "stiffness coefficient of f1^2"),
    ENTRY(a4, "-", "stiffness coefficient of f3^2"),
    ENTRY(a5, "-", "stiffness coefficient of f4^2"),
    ENTRY(F, "N", "static uplift force"),
    ENTRY(m1, "kg", "head equivalent mass"),
    ENTRY(m2, "kg", "upper-frame equivalent mass"),
    ENTRY(m3, "kg", "lower-frame equivalent mass"),
    ENTRY(k1, "N/m", "head stiffness"),
    ENTRY(k2, "N/m", "upper-lower frame stiffness"),
    ENTRY(c1, "N s/m", "head damping"),
    ENTRY(c2, "N s/m", "frame damping"),
    ENTRY(c3, "N s/m", "damping to the car body"),
};
#undef ENTRY
const size_t pc_sim_param_count = sizeof pc_sim_param_table / sizeof pc_sim_param_table[0];

int pc_sim_param_set(pc_sim_params *p, const char *name, double value)
{
    for (size_t i = 0; i < pc_sim_param_count; i++)
        if (strcmp(pc_sim_param_table[i].name, name) == 0) {
            *(double *)((char *)p + pc_sim_param_table[i].offset) = value;
            return PC_OK;
        }
    return PC_EINVAL;
}

double pc_sim_param_get(const pc_sim_params *p, size_t i)
{
    return *(const double *)((const char *)p + pc_sim_param_table[i].offset);
}

int pc_sim_params_read(const char *path, pc_sim_params *p, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        pc_err_set(err, errlen, "%s: cannot open parameter file: %s", path, strerror(errno));
        return PC_EIO;
    }
    int rc = pc_sim_params_read_fp(fp, path, p, err, errlen);
    fclose(fp);
    return rc;
}

int pc_sim_params_read_fp(FILE *fp, const char *path, pc_sim_params *p, char *err,
                          size_t errlen)
{
    pc_sim_params q = *p; /* applied to a copy: all or nothing */
    char *line = NULL, shown[200];
    size_t cap = 0;
    pc_io_kv_line kv = {0};
    int rc = PC_OK, got;
    while ((got = pc_io_kv_next(fp, &line, &cap, &kv)) == 1) {
        if (kv.nul_at) {
            pc_err_set(err, errlen, "%s: line %zu: contains a NUL byte (byte %zu)", path,
                       kv.lineno, kv.nul_at);
            rc = PC_EPARSE;
            break;
        }
        if (!kv.key || kv.key[0] == '\0') {
            pc_err_set(err, errlen, "%s: line %zu: expected 'name = value'", path, kv.lineno);
            rc = PC_EPARSE;
            break;
        }
        double v;
        if (pc_parse_double(kv.value, &v) != PC_OK) {
            pc_io_show(shown, sizeof shown, kv.value, kv.value_len);
            pc_err_set(err, errlen, "%s: line %zu: '%s' is not a number", path, kv.lineno, shown);
            rc = PC_EPARSE;
            break;
        }
        const char *name = strcmp(kv.key, "speed_kmh") == 0 ? "v" : kv.key;
        if (pc_sim_param_set(&q, name, v) != PC_OK) {
            pc_io_show(shown, sizeof shown, name, strlen(name));
            pc_err_set(err, errlen, "%s: line %zu: unknown parameter '%s'", path, kv.lineno,
                       shown);
            rc = PC_EINVAL;
            break;
        }
    }
    if (rc == PC_OK && got < 0) {
        rc = got;
        pc_err_set(err, errlen, "%s: %s", path, got == PC_ENOMEM ? "out of memory" : "read error");
    }
    free(line);
    if (rc == PC_OK) *p = q;
    return rc;
}
