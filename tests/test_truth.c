/* test_truth.c -- the ground truth of the response to the irregularity: the
 * time-varying kernel (src/sim/pc_kernel.c) against the difference of two full
 * simulations and against the deviation run, its phase average h-bar against
 * the closed form of the pantograph on the mean spring (src/sim/pc_lti.c) at
 * three speeds and on another configuration, the closed form against a fine
 * RK4 written here and the constant-stiffness simulator, the matrix
 * exponential against analytic cases, the modes against the undamped
 * frequencies and the characteristic polynomial, the explained share, and
 * the error paths. */
#include "pc_data.h"
#include "pc_err.h"
#include "pc_kernel.h"
#include "pc_lti.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_stream.h"
#include "pc_test.h"
#include <complex.h>
#include <stdlib.h>
#include <string.h>

/* Lags of the kernels compared here: 5 s at 100 Hz.  The slowest mode decays
 * as exp(-zeta w t) with zeta w = 2.05 1/s, so the tail beyond is ~3e-5 of
 * the first lag. */
#define NLAGS 500

/* h-bar against the closed form: the bound (0.5 %), on the L2 norm
 * over the lags and on |H| over 0-20 Hz. */
#define CLOSED_FORM_TOL 5e-3

static double l2rel(const double *a, const double *b, size_t n)
{
    double e = 0, m = 0;
    for (size_t i = 0; i < n; i++) e += (a[i] - b[i]) * (a[i] - b[i]), m += b[i] * b[i];
    return sqrt(e / m);
}

/* L2 of |H_a| - |H_b| over 0..20 Hz in 0.05 Hz steps, relative to |H_b|. */
static double mag_rel(const double *h, size_t nl, double rate, const pc_lti_disc *d)
{
    double e = 0, m = 0;
    for (int i = 0; i <= 400; i++) {
        double f = 0.05 * i, r1, i1, r2, i2;
        pc_kernel_dtft(h, nl, rate, f, &r1, &i1);
        pc_lti_disc_freq(d, f, &r2, &i2);
        double a = hypot(r1, i1), b = hypot(r2, i2);
        e += (a - b) * (a - b), m += b * b;
    }
    return sqrt(e / m);
}

static void test_kernel_exact(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_kernel_phases ph;
    int rc = pc_kernel_plan(&p, 100, 0, PC_KERNEL_MAX_PHASES, &ph);
    pc_test_ok(rc == PC_OK && ph.on_grid && ph.n == 864 && ph.n_periods == 5,
               "kernel_plan_paper_864_phases n=%zu periods=%zu", ph.n, ph.n_periods);
    pc_kernel k;
    rc = pc_kernel_compute(&p, &ph, 100, 100, NLAGS, 1, &k);
    pc_test_ok(rc == PC_OK && k.full && k.n_phases == 864, "kernel_compute_ok");

    /* Phase j = 137 against the difference of two full simulations of the
     * paper's model (pc_sim_run from its equilibrium start), a 1 mm pulse at
     * sample 137 and none: rounding of two ~90 N forces, ~1e-14 N. */
    const size_t j = 137, n = j + 300;
    double *u = calloc(n, sizeof *u), *z = calloc(n, sizeof *z), *fa = malloc(n * sizeof *fa),
           *fb = malloc(n * sizeof *fb), *h = malloc(NLAGS * sizeof *h), *w = malloc(NLAGS * sizeof *w);
    u[j] = 1e-3;
    pc_sim_run(&p, u, n, 100, 100, fa, NULL);
    pc_sim_run(&p, z, n, 100, 100, fb, NULL);
    double e = 0, m = 0;
    for (size_t l = 0; l < 300; l++) {
        e = fmax(e, fabs((fa[j + l] - fb[j + l]) - k.full[j * NLAGS + l]));
        m = fmax(m, fabs(k.full[j * NLAGS + l]));
    }
    pc_test_ok(e / m < 1e-10, "kernel_phase_equals_difference_of_simulations rel=%.3g tol=1e-10", e / m);
    /* ... and against the deviation run at that phase (pc_kernel_at). */
    pc_kernel_at(&p, j / 100.0, 100, 100, NLAGS, h, w);
    e = 0;
    for (size_t l = 0; l < NLAGS; l++) e = fmax(e, fabs(h[l] - k.full[j * NLAGS + l]));
    pc_test_ok(e / m < 1e-12, "kernel_maps_equal_deviation_run rel=%.3g tol=1e-12", e / m);
    /* A phase that wraps around the grid (j + l beyond 864). */
    pc_kernel_at(&p, 850 / 100.0, 100, 100, NLAGS, h, w);
    e = 0;
    for (size_t l = 0; l < NLAGS; l++) e = fmax(e, fabs(h[l] - k.full[850 * NLAGS + l]));
    pc_test_ok(e / m < 1e-10, "kernel_maps_wrap_around rel=%.3g tol=1e-10", e / m);

    /* Lag 0 is k(t0) * 1 mm at every phase; its mean is the mean stiffness. */
    e = 0;
    for (size_t q = 0; q < k.n_phases; q++)
        e = fmax(e, fabs(k.full[q * NLAGS] - pc_sim_stiffness(&p, k.t0[q]) / 1000));
    pc_test_abs(e, 0.0, 1e-13, "kernel_lag0_is_stiffness_per_1000");
    pc_test_rel(k.mean[0], pc_sim_mean_stiffness(&p) / 1000, 1e-12, "kernel_mean_lag0_is_mean_stiffness");
    /* No spring ties the pantograph to the ground: zero static gain. */
    double s = 0;
    for (size_t l = 0; l < NLAGS; l++) s += k.mean[l];
    pc_test_abs(s, 0.0, 1e-4, "kernel_lags_sum_to_zero_N_per_mm");
    /* The spread over phases holds the mean. */
    int ok = 1;
    for (size_t l = 0; l < NLAGS; l++) ok &= k.min[l] <= k.mean[l] && k.mean[l] <= k.max[l] && k.sd[l] >= 0;
    pc_test_ok(ok, "kernel_min_mean_max_ordered");

    /* A uniform grid of 173 phases over one period averages to the same h-bar
     * (a smooth periodic function of the phase; trapezoid sums converge fast). */
    pc_kernel_phases pu;
    pc_kernel_plan(&p, 100, 173, 0, &pu);
    pc_kernel ku;
    rc = pc_kernel_compute(&p, &pu, 100, 100, NLAGS, 0, &ku);
    double d = l2rel(ku.mean, k.mean, NLAGS);
    pc_test_ok(rc == PC_OK && !pu.on_grid && ku.full == NULL && d < 1e-6,
               "kernel_uniform_phases_equal_grid_average rel=%.3g tol=1e-6", d);
    pc_kernel_free(&ku);
    pc_kernel_free(&k);
    free(u), free(z), free(fa), free(fb), free(h), free(w);
}

/* h-bar against the closed form at speed v (km/h); returns 1 if both norms
 * are within CLOSED_FORM_TOL. */
static void closed_form_case(const char *name, const pc_sim_params *p)
{
    pc_kernel_phases ph;
    pc_kernel k;
    int rc = pc_kernel_plan(p, 100, 0, PC_KERNEL_MAX_PHASES, &ph);
    rc |= pc_kernel_compute(p, &ph, 100, 100, NLAGS, 0, &k);
    pc_lti s;
    pc_lti_disc d;
    pc_lti_model(p, pc_sim_mean_stiffness(p), &s);
    rc |= pc_lti_discretise(&s, 100, &d);
    double hc[NLAGS];
    pc_lti_disc_impulse(&d, NLAGS, hc);
    double e = l2rel(k.mean, hc, NLAGS), em = mag_rel(k.mean, NLAGS, 100, &d);
    pc_test_ok(rc == PC_OK && e <= CLOSED_FORM_TOL,
               "kernel_mean_vs_closed_form_L2_%s rel=%.3g tol=%.3g (phases %zu%s)", name, e,
               CLOSED_FORM_TOL, ph.n, ph.on_grid ? " on the grid" : " uniform");
    pc_test_ok(rc == PC_OK && em <= CLOSED_FORM_TOL,
               "kernel_mean_vs_closed_form_mag_0_20Hz_%s rel=%.3g tol=%.3g", name, em, CLOSED_FORM_TOL);
    pc_kernel_free(&k);
}

static void test_closed_form_speeds(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    static const double v[3] = {150, 250, 350};
    char name[32];
    for (int i = 0; i < 3; i++) {
        p.v_kmh = v[i];
        snprintf(name, sizeof name, "%gkmh", v[i]);
        closed_form_case(name, &p);
    }
    /* A speed whose period is not commensurate with the samples: 233.3 km/h
     * gives 185.17... samples per period, 432000 distinct phases, more than
     * the limit: a uniform grid of ceil = 186 phases. */
    p.v_kmh = 233.3;
    pc_kernel_phases ph;
    pc_kernel_plan(&p, 100, 0, PC_KERNEL_MAX_PHASES, &ph);
    pc_test_ok(!ph.on_grid && ph.n == 186, "kernel_plan_incommensurate_uniform n=%zu", ph.n);
    closed_form_case("233.3kmh", &p);
    /* Another pantograph and catenary: heavier head, stiffer suspension,
     * 50 m spans with 5 m droppers, at 300 km/h. */
    pc_sim_params_default(&p);
    p.m1 = 8.5, p.k1 = 5200, p.c1 = 45, p.m2 = 9.3, p.k2 = 7000, p.c3 = 110, p.k0 = 2600,
    p.L = 50, p.L1 = 5, p.v_kmh = 300;
    closed_form_case("other_config", &p);
}

/* RHS of the LTI pantograph written out again (constant k, F = 0, u held). */
static void lti_rhs(double k, double u, const double *x, double *dx)
{
    dx[0] = x[3], dx[1] = x[4], dx[2] = x[5];
    dx[3] = (-2650 * (x[0] - x[1]) - 100 * (x[3] - x[4]) - k * (x[0] + u)) / 6.21;
    dx[4] = (-2650 * (x[1] - x[0]) - 10000 * (x[1] - x[2]) - 100 * (x[4] - x[3]) -
             100 * (x[4] - x[5])) / 7.0;
    dx[5] = (-10000 * (x[2] - x[1]) - 100 * (x[5] - x[4]) - 70 * x[5]) / 12.0;
}

static void test_closed_form_independent(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    const double kb = pc_sim_mean_stiffness(&p);
    pc_lti s;
    pc_lti_disc d;
    pc_lti_model(&p, kb, &s);
    pc_lti_discretise(&s, 100, &d);
    double hc[NLAGS], hr[NLAGS], hs[NLAGS], w[NLAGS];
    pc_lti_disc_impulse(&d, NLAGS, hc);
    /* A fine classical RK4 (10 us steps, 1000 per sample) of the hand-written
     * equations: its error ~ (w h)^4 ~ 1e-14 relative. */
    double x[6] = {0}, y[6], k1[6], k2[6], k3[6], k4[6];
    const int sub = 1000;
    const double hh = 0.01 / sub;
    for (int l = 0; l < NLAGS; l++) {
        double u = l == 0 ? 1e-3 : 0.0;
        hr[l] = kb * (x[0] + u);
        for (int q = 0; q < sub; q++) {
            lti_rhs(kb, u, x, k1);
            for (int i = 0; i < 6; i++) y[i] = x[i] + 0.5 * hh * k1[i];
            lti_rhs(kb, u, y, k2);
            for (int i = 0; i < 6; i++) y[i] = x[i] + 0.5 * hh * k2[i];
            lti_rhs(kb, u, y, k3);
            for (int i = 0; i < 6; i++) y[i] = x[i] + hh * k3[i];
            lti_rhs(kb, u, y, k4);
            for (int i = 0; i < 6; i++) x[i] += hh / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
        }
    }
    double e = l2rel(hc, hr, NLAGS);
    pc_test_ok(e < 1e-10, "lti_impulse_vs_fine_rk4 rel=%.3g tol=1e-10", e);
    /* The simulator itself with a constant stiffness k0 = k-bar (a1..a5 = 0)
     * is the LTI model: RK4 at 0.1 ms, error ~1e-9 relative. */
    pc_sim_params q = p;
    q.a1 = q.a2 = q.a3 = q.a4 = q.a5 = 0, q.k0 = kb;
    pc_kernel_at(&q, 0.37, 100, 100, NLAGS, hs, w);
    e = l2rel(hs, hc, NLAGS);
    pc_test_ok(e < 1e-8, "lti_impulse_vs_constant_stiffness_simulator rel=%.3g tol=1e-8", e);
    pc_test_rel(hc[0], kb / 1000, 1e-15, "lti_impulse_lag0_is_k_per_1000");

    /* The discrete frequency response is the DTFT of the impulse response
     * (2000 lags: the tail is below 1e-17). */
    double hl[2000];
    pc_lti_disc_impulse(&d, 2000, hl);
    double em = 0;
    for (int i = 0; i <= 40; i++) {
        double f = 0.5 * i, r1, i1, r2, i2;
        pc_kernel_dtft(hl, 2000, 100, f, &r1, &i1);
        pc_lti_disc_freq(&d, f, &r2, &i2);
        em = fmax(em, hypot(r1 - r2, i1 - i2));
    }
    pc_test_abs(em, 0.0, 1e-12, "lti_disc_freq_is_dtft_of_impulse");
    /* Continuous response: zero at 0 Hz (no spring to ground), the spring
     * alone at high frequency (the masses cannot follow). */
    double re, im, re2, im2;
    pc_lti_freq(&s, 0.0, &re, &im);
    pc_test_abs(hypot(re, im), 0.0, 1e-12, "lti_freq_zero_static_gain");
    pc_lti_freq(&s, 1e5, &re, &im);
    pc_test_rel(hypot(re, im), kb / 1000, 1e-5, "lti_freq_high_frequency_is_spring");
    /* The zero-order hold delays the input by T/2: at 2 Hz, where the spring
     * term and the dynamic term nearly cancel (|H| ~ 0.3 k), that is a few
     * per cent at 100 Hz, and it falls as 1/rate (ratio ~10 from 100 to
     * 1000 Hz). */
    pc_lti_freq(&s, 2.0, &re, &im);
    double hcm = hypot(re, im), dif[2];
    for (int r = 0; r < 2; r++) {
        pc_lti_disc dd;
        pc_lti_discretise(&s, r ? 1000 : 100, &dd);
        pc_lti_disc_freq(&dd, 2.0, &re2, &im2);
        dif[r] = fabs(hypot(re2, im2) - hcm) / hcm;
    }
    pc_test_range(dif[0] / dif[1], 8, 12, "lti_disc_tends_to_continuous_as_1_over_rate");
    printf("# |H| at 2 Hz: discrete vs continuous %.3g at 100 Hz, %.3g at 1000 Hz\n", dif[0], dif[1]);
}

static void test_expm(void)
{
    /* exp of [[0, 1], [-w^2, 0]] t: [[cos, sin/w], [-w sin, cos]] (w t = 50
     * rad exercises the scaling and squaring). */
    const double wv = 25.0, t = 2.0;
    double M[4] = {0, t, -wv * wv * t, 0}, E[4];
    int rc = pc_lti_expm(2, M, E);
    double c = cos(wv * t), sn = sin(wv * t);
    double e = fmax(fmax(fabs(E[0] - c), fabs(E[1] - sn / wv)),
                    fmax(fabs(E[2] + wv * sn) / wv, fabs(E[3] - c)));
    pc_test_ok(rc == PC_OK && e < 1e-11, "lti_expm_oscillator err=%.3g tol=1e-11", e);
    double Z[9] = {0}, EZ[9];
    pc_lti_expm(3, Z, EZ);
    pc_test_ok(EZ[0] == 1 && EZ[4] == 1 && EZ[8] == 1 && EZ[1] == 0, "lti_expm_zero_is_identity");
    double Dg[4] = {-2.385, 0, 0, 1.5}, ED[4];
    pc_lti_expm(2, Dg, ED);
    pc_test_ok(fabs(ED[0] - exp(-2.385)) < 1e-15 && fabs(ED[3] - exp(1.5)) < 4e-15 && ED[1] == 0,
               "lti_expm_diagonal");
    pc_test_ok(pc_lti_expm(0, M, E) == PC_EINVAL && pc_lti_expm(PC_LTI_EXPM_MAX + 1, M, E) == PC_EINVAL,
               "lti_expm_bad_size_rejected");
    double bad[4] = {0, NAN, 0, 0};
    pc_test_ok(pc_lti_expm(2, bad, E) == PC_EINVAL, "lti_expm_nan_rejected");
    pc_lti s;
    pc_lti_disc d;
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_lti_model(&p, 1800, &s);
    pc_test_ok(pc_lti_discretise(&s, 0, &d) == PC_EINVAL, "lti_discretise_zero_rate_rejected");
}

static void test_modes(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    const double kb = pc_sim_mean_stiffness(&p);
    pc_lti s;
    size_t nm;
    double f[3], z[3], er[6], ei[6];
    pc_lti_model(&p, kb, &s);
    int rc = pc_lti_modes(&s, &nm, f, z, er, ei);
    pc_test_ok(rc == PC_OK && nm == 3, "lti_modes_three");
    /* Each eigenvalue is a root of det(lambda^2 M + lambda C + K) (3 x 3,
     * expanded here), relative to the product of the diagonal's sizes. */
    const double m[3] = {p.m1, p.m2, p.m3};
    double worst = 0;
    for (int i = 0; i < 6; i++) {
        double complex L = er[i] + I * ei[i];
        double complex a11 = m[0] * L * L + p.c1 * L + p.k1 + kb, a12 = -(p.c1 * L + p.k1);
        double complex a22 = m[1] * L * L + (p.c1 + p.c2) * L + p.k1 + p.k2, a23 = -(p.c2 * L + p.k2);
        double complex a33 = m[2] * L * L + (p.c2 + p.c3) * L + p.k2;
        double complex det = a11 * (a22 * a33 - a23 * a23) - a12 * (a12 * a33);
        double scale = cabs(m[0] * L * L) * cabs(m[1] * L * L) * cabs(m[2] * L * L) + 1.0;
        worst = fmax(worst, cabs(det) / scale);
    }
    pc_test_abs(worst, 0.0, 1e-10, "lti_modes_roots_of_characteristic_polynomial");
    /* The values an outside prototype found (1.13, 4.35, 7.86 Hz; 0.29, 0.31,
     * 0.38), to its printed digits. */
    static const double fw[3] = {1.13, 4.35, 7.86}, zw[3] = {0.29, 0.31, 0.38};
    for (int i = 0; i < 3; i++) {
        char name[48];
        snprintf(name, sizeof name, "lti_mode_%d_frequency_Hz", i + 1);
        pc_test_abs(f[i], fw[i], 0.006, name);
        snprintf(name, sizeof name, "lti_mode_%d_damping_ratio", i + 1);
        pc_test_abs(z[i], zw[i], 0.006, name);
    }
    /* Undamped limit: the frequencies of pc_sim_natural_frequencies (Jacobi
     * on the symmetric form), zero damping. */
    pc_sim_params q = p;
    q.c1 = q.c2 = q.c3 = 0;
    pc_lti_model(&q, kb, &s);
    pc_lti_modes(&s, &nm, f, z, NULL, NULL);
    double fu[3];
    pc_sim_natural_frequencies(&q, kb, fu);
    double e = 0, ez = 0;
    for (int i = 0; i < 3; i++) e = fmax(e, fabs(f[i] - fu[i]) / fu[i]), ez = fmax(ez, fabs(z[i]));
    pc_test_ok(nm == 3 && e < 1e-10 && ez < 1e-10, "lti_modes_undamped_equal_natural_frequencies rel=%.3g zeta=%.3g", e, ez);
}

static void test_explained_and_errors(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_kernel_phases ph;
    pc_kernel k;
    pc_kernel_plan(&p, 100, 0, PC_KERNEL_MAX_PHASES, &ph);
    pc_kernel_compute(&p, &ph, 100, 100, NLAGS, 0, &k);
    /* The paper's record (seed 1's irregularity stream, 2000 samples): the
     * increment the irregularity causes from rest, and how much of it h-bar
     * explains (the rest is the span-periodic modulation of the response). */
    const size_t n = 2000;
    double *u = malloc(n * sizeof *u), *um = malloc(n * sizeof *um), *dF = malloc(n * sizeof *dF),
           *sc = malloc(n * sizeof *sc);
    pc_rng r;
    pc_rng_seed_stream(&r, 1, PC_STREAM_IRREGULARITY);
    pc_data_irregularity(&r, 0.5, n, u);
    for (size_t i = 0; i < n; i++) um[i] = 1e-3 * u[i];
    pc_sim_deviation(&p, 0, um, n, 100, 100, dF);
    double share = 0;
    int rc = pc_kernel_explained(k.mean, NLAGS, u, dF, n, 0, sc, &share);
    pc_test_ok(rc == PC_OK && share >= 0.99 && share < 1, "kernel_explained_share_paper_record got=%.4f %% want>=99 %%",
               100 * share);
    /* The kernel at the right phases reproduces dF exactly (superposition),
     * over the first NLAGS samples, where no lag is cut off. */
    pc_kernel_phases pg;
    pc_kernel kf;
    pc_kernel_plan(&p, 100, 0, PC_KERNEL_MAX_PHASES, &pg);
    pc_kernel_compute(&p, &pg, 100, 100, NLAGS, 1, &kf);
    double e = 0, m = 0;
    for (size_t i = 0; i < NLAGS; i++) {
        double s = 0;
        for (size_t l = 0; l <= i; l++) s += kf.full[((i - l) % 864) * NLAGS + l] * u[i - l];
        e = fmax(e, fabs(s - dF[i])), m = fmax(m, fabs(dF[i]));
    }
    pc_test_ok(e / m < 1e-10, "kernel_time_varying_superposition_exact rel=%.3g tol=1e-10", e / m);
    pc_kernel_free(&kf);

    /* errors */
    pc_test_ok(pc_kernel_explained(k.mean, NLAGS, u, dF, n, n, sc, &share) == PC_EINVAL,
               "kernel_explained_skip_all_rejected");
    double zero[4] = {0};
    pc_test_ok(pc_kernel_explained(k.mean, NLAGS, zero, zero, 4, 0, sc, &share) == PC_ENUMERIC,
               "kernel_explained_zero_increment_is_numeric");
    pc_sim_params q = p;
    q.L1 = 8 * sqrt(3.0);
    pc_test_ok(pc_kernel_plan(&q, 100, 0, 100, &ph) == PC_EINVAL, "kernel_plan_no_period_rejected");
    pc_test_ok(pc_kernel_plan(&p, 0, 0, 100, &ph) == PC_EINVAL, "kernel_plan_zero_rate_rejected");
    pc_kernel_plan(&p, 100, 0, 100, &ph); /* 864 > 100: uniform */
    pc_test_ok(!ph.on_grid && ph.n == 173, "kernel_plan_limit_gives_uniform n=%zu", ph.n);
    pc_kernel bad;
    pc_test_ok(pc_kernel_compute(&p, &ph, 100, 100, 0, 0, &bad) == PC_EINVAL && bad.mean == NULL,
               "kernel_compute_zero_lags_rejected");
    q = p;
    q.m3 = 0;
    pc_test_ok(pc_kernel_compute(&q, &ph, 100, 100, 10, 0, &bad) == PC_EINVAL, "kernel_compute_bad_params_rejected");
    pc_kernel_free(&bad);
    pc_kernel_free(NULL);
    pc_kernel_free(&k);
    free(u), free(um), free(dF), free(sc);
}

int main(void)
{
    test_kernel_exact();
    test_closed_form_speeds();
    test_closed_form_independent();
    test_expm();
    test_modes();
    test_explained_and_errors();
    return pc_test_summary();
}
