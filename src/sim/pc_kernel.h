/* pc_kernel.h -- the true response of the simulated system to the
 * irregularity, by superposition on the noise-free model.  With the paper's
 * two-sided contact, eqs. (1)-(4) are linear in u with a time-varying
 * coefficient k(t): the contact-force increment is dFc(t_i) = sum_l
 * h(t_{i-l}; l) u(t_{i-l}) for a zero-order-held u, where h(t0; l) is the
 * response at t0 + l T to a one-sample pulse of 1 mm starting at t0 (N/mm).
 * k(t) has the period lcm(L, L1)/v (pc_sim_stiffness_period), so h depends
 * on the span phase of t0 only.  This module computes that kernel at a set of
 * phases, its average over them (the time-invariant part, h-bar), the spread
 * over phases, how much of a record's force increment h-bar explains, and
 * DTFTs.  pc_lti.h gives the closed form it is compared with.
 *
 * Phases.  When T rate (samples per stiffness period) is a ratio p / q of
 * integers, the sample grid meets the span at p distinct phases (the grid
 * repeats after p samples, q periods): for the paper, T = 120 m / (250/3.6
 * m/s) = 1.728 s, 172.8 samples, p = 864, q = 5.  The kernel is computed at
 * those p phases t0 = j / rate exactly.  Otherwise (or when p exceeds a
 * limit, or a uniform grid is asked for) the phases are a uniform grid
 * t0 = j T / N, j = 0..N-1, over one period; as h is smooth and periodic in
 * t0, the average over a uniform grid converges fast in N (the tests compare
 * the two averages).  Units: h in N per mm of irregularity per lag. */
#ifndef PC_KERNEL_H
#define PC_KERNEL_H

#include <stddef.h>
#include "pc_sim.h"

/* Where the kernel is evaluated along the span. */
typedef struct {
    size_t n;          /* number of phases */
    int on_grid;       /* 1: t0_j = j / rate, the sample grid's distinct phases;
                          0: t0_j = j period_s / n, a uniform grid over one period */
    double period_s;   /* stiffness period T (s) */
    size_t n_periods;  /* on the grid: the periods the n samples span (q); else 1 */
} pc_kernel_phases;

/* Default limit on the number of on-grid phases (pc_kernel_plan): beyond it
 * the uniform grid is used. */
#define PC_KERNEL_MAX_PHASES 100000

/* Plan the phases at rate_hz: n_uniform > 0 asks for a uniform grid of
 * n_uniform phases; otherwise the sample grid's distinct phases if T rate is
 * a ratio p / q (q <= PC_SIM_RATIO_MAX, relative error 1e-9) with
 * p <= max_phases, else a uniform grid of ceil(T rate) phases (one per sample
 * interval).  Returns 0, or PC_EINVAL when k(t) has no period (L / L1 is not
 * a ratio of integers, pc_sim_stiffness_period) or the rate is not positive. */
int pc_kernel_plan(const pc_sim_params *p, double rate_hz, size_t n_uniform,
                   size_t max_phases, pc_kernel_phases *ph);

/* The start time (s) of phase j of the plan at rate_hz. */
double pc_kernel_phase_time(const pc_kernel_phases *ph, double rate_hz, size_t j);

/* The kernel at a set of phases and its statistics over them. */
typedef struct {
    size_t n_phases;  /* number of phases */
    size_t n_lags;    /* lags 0..n_lags-1 */
    double rate_hz;   /* sampling rate (Hz); lag l is l / rate_hz seconds */
    double *t0;       /* n_phases start times (s) */
    double *mean;     /* n_lags: h-bar, the average over the phases (N/mm) */
    double *sd;       /* n_lags: standard deviation over the phases (N/mm) */
    double *min;      /* n_lags: smallest value over the phases (N/mm) */
    double *max;      /* n_lags: largest value over the phases (N/mm) */
    double *full;     /* n_phases x n_lags, row j = phase j (N/mm), or NULL */
} pc_kernel;

/* Compute the kernel of parameters p at the phases of ph, rate_hz and
 * `substeps` RK4 steps per sample, lags 0..n_lags-1, keeping every phase's
 * kernel in k->full when keep_full is non-zero.  On-grid phases use the
 * simulator's one-sample maps (pc_sim_sample_map, one per distinct phase,
 * chained); uniform phases run the deviation system from rest at each phase
 * (pc_sim_deviation).  Both are the two-sided model's exact superposition.
 * Returns 0; PC_EINVAL (invalid parameters, no phases or lags, rate or
 * substeps), PC_ENOMEM, PC_ENUMERIC; on failure *k is empty. */
int pc_kernel_compute(const pc_sim_params *p, const pc_kernel_phases *ph, double rate_hz,
                      unsigned substeps, size_t n_lags, int keep_full, pc_kernel *k);

/* Release a kernel's memory; a zeroed one is fine. */
void pc_kernel_free(pc_kernel *k);

/* The kernel at the single phase t0 (s): h[l] (N/mm), the deviation system
 * from rest under a 1 mm pulse over [t0, t0 + 1/rate).  Returns 0,
 * PC_EINVAL or PC_ENUMERIC; needs n_lags doubles of scratch in work. */
int pc_kernel_at(const pc_sim_params *p, double t0, double rate_hz, unsigned substeps,
                 size_t n_lags, double *h, double *work);

/* y[i] = sum_{l = 0}^{min(i, n_lags - 1)} h[l] u[i - l]: the response of the
 * kernel h (N/mm) to u (mm) with u zero before sample 0, i = 0..n-1 (N). */
void pc_kernel_convolve(const double *h, size_t n_lags, const double *u, size_t n, double *y);

/* The share of the force increment dF (N) that the time-invariant kernel h
 * (N/mm) explains from u (mm), over samples skip..n-1:
 * 1 - sum (dF - h * u)^2 / sum dF^2, written to *share.  scratch holds n
 * doubles.  Returns 0, PC_EINVAL (skip >= n, no lags) or PC_ENUMERIC (dF is
 * zero there). */
int pc_kernel_explained(const double *h, size_t n_lags, const double *u_mm, const double *dF,
                        size_t n, size_t skip, double *scratch, double *share);

/* The DTFT of h at f_hz: sum_l h[l] exp(-2 pi i f l / rate) (units of h). */
void pc_kernel_dtft(const double *h, size_t n_lags, double rate_hz, double f_hz, double *re,
                    double *im);

#endif
