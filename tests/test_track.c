/* test_track.c -- the irregularity along the track (src/sim/pc_track.c): the
 * spline through given points (exact at knots and for straight lines, fourth
 * order in the spacing), the spectral-representation synthesis (exact RMS
 * over one repeat length, components in the band, the n^-2 slope, the
 * interpolation error against the component sum at the default spacing),
 * determinism, and every error path. */
#include "pc_err.h"
#include "pc_rng.h"
#include "pc_test.h"
#include "pc_track.h"
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

static void test_points(void)
{
    /* Irregular knots, a straight line: the natural spline is the line. */
    double x[6] = {-1.0, 0.3, 0.45, 2.385, 4.0, 7.5}, u[6];
    for (int i = 0; i < 6; i++) u[i] = 0.25 * x[i] - 0.125;
    pc_track t;
    char err[200];
    int rc = pc_track_from_points(x, u, 6, &t, err, sizeof err);
    double e = 0;
    size_t hint = 0;
    for (int i = 0; i <= 100; i++) {
        double xx = -1.0 + 8.5 * i / 100.0;
        e = fmax(e, fabs(pc_track_eval(&t, xx, &hint) - (0.25 * xx - 0.125)));
    }
    pc_test_ok(rc == PC_OK && t.uniform == 0 && e < 1e-14, "track_spline_line_exact max_err=%.3g", e);
    pc_track_free(&t);

    /* sin on a grid of spacing d: the interior error of a cubic spline falls
     * as d^4 (ratio 16 per halving; the natural ends are kept 2 units away).
     * Knots deliberately non-uniform in storage (uniform = 0: from points). */
    double err_d[2];
    for (int r = 0; r < 2; r++) {
        double d = r ? 0.05 : 0.1;
        size_t n = (size_t)(10.0 / d) + 1;
        double *xs = malloc(n * sizeof *xs), *us = malloc(n * sizeof *us);
        for (size_t i = 0; i < n; i++) xs[i] = i * d, us[i] = sin(2 * PI * xs[i] / 1.0);
        pc_track_from_points(xs, us, n, &t, err, sizeof err);
        double m = 0;
        hint = 0;
        for (int i = 0; i <= 6000; i++) {
            double xx = 2.0 + 6.0 * i / 6000.0;
            m = fmax(m, fabs(pc_track_eval(&t, xx, &hint) - sin(2 * PI * xx)));
        }
        err_d[r] = m;
        /* knots reproduced, hint or not */
        double k = 0;
        for (size_t i = 0; i < n; i += 7) k = fmax(k, fabs(pc_track_eval(&t, xs[i], NULL) - us[i]));
        pc_test_abs(k, 0.0, 1e-15, r ? "track_spline_knots_exact_d0.05" : "track_spline_knots_exact_d0.1");
        pc_track_free(&t);
        free(xs), free(us);
    }
    pc_test_range(log2(err_d[0] / err_d[1]), 3.8, 4.2, "track_spline_fourth_order");

    /* Hint: a backward jump and a far jump give the same value as no hint. */
    double xs[5] = {0, 1, 2.5, 3, 10}, us[5] = {0, 2, -1, 0.5, 3};
    pc_track_from_points(xs, us, 5, &t, err, sizeof err);
    hint = 3;
    double a = pc_track_eval(&t, 0.7, &hint), b = pc_track_eval(&t, 0.7, NULL);
    size_t h2 = 0;
    double c = pc_track_eval(&t, 9.0, &h2), d = pc_track_eval(&t, 9.0, NULL);
    pc_test_ok(a == b && c == d && hint == 0 && h2 == 3, "track_eval_hint_any_start");
    pc_test_ok(pc_track_covers(&t, 0, 10) && !pc_track_covers(&t, -0.1, 5) &&
                   !pc_track_covers(&t, 1, 10.5),
               "track_covers");
    pc_track_free(&t);

    /* errors */
    double bad[3] = {0, 1, 1};
    rc = pc_track_from_points(bad, us, 3, &t, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "not strictly increasing at point 2") && t.n == 0,
               "track_points_not_increasing_rejected msg=%s", err);
    double back[3] = {0, 2, 1};
    rc = pc_track_from_points(back, us, 3, &t, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "point 2"), "track_points_decreasing_rejected");
    rc = pc_track_from_points(xs, us, 1, &t, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "at least 2"), "track_points_one_point_rejected");
    double nan_u[3] = {0, NAN, 1};
    rc = pc_track_from_points(xs, nan_u, 3, &t, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "point 1 is not finite"), "track_points_nan_rejected");
    pc_track_free(&t); /* zeroed: a no-op */
}

static pc_track_spec spec_default(void)
{
    pc_track_spec s = {1.0, 60.0, PC_TRACK_FLAT, 2.385e-3, 1500.0, 1.0 / 32};
    return s;
}

static void test_synth(void)
{
    pc_track_spec s = spec_default();
    pc_rng r;
    pc_rng_seed(&r, 7);
    pc_track t;
    pc_track_comps c;
    /* One repeat length exactly: [0, P). */
    int rc = pc_track_synth(&s, &r, 0.0, s.period_m, &t, &c);
    pc_test_ok(rc == PC_OK && t.uniform, "track_synth_ok");
    /* Band: n_k = k / P for k = 25 (1500/60) .. 1500. */
    pc_test_ok(c.n == 1476 && fabs(c.freq[0] - 1.0 / 60) < 1e-15 && fabs(c.freq[c.n - 1] - 1.0) < 1e-15,
               "track_synth_band_components n=%zu first=%.6g last=%.6g", c.n, c.freq[0],
               c.freq[c.n - 1]);
    double sa = 0;
    for (size_t k = 0; k < c.n; k++) sa += c.amp[k] * c.amp[k] / 2;
    pc_test_rel(sqrt(sa), s.rms_m, 1e-13, "track_synth_amplitudes_give_rms");
    /* The grid values over one period are the component sum; their mean
     * square is exactly sum a^2/2 (discrete orthogonality). */
    size_t M = (size_t)floor(s.period_m / t.dx + 0.5), j0 = PC_TRACK_MARGIN;
    pc_test_ok(t.dx <= s.dx_m && (M & (M - 1)) == 0, "track_synth_grid_power_of_two M=%zu dx=%.6g", M, t.dx);
    double ss = 0, mean = 0, eg = 0;
    for (size_t i = 0; i < M; i++) {
        ss += t.u[j0 + i] * t.u[j0 + i];
        mean += t.u[j0 + i];
        if (i % 997 == 0) eg = fmax(eg, fabs(t.u[j0 + i] - pc_track_comps_eval(&c, t.x[j0 + i])));
    }
    pc_test_rel(sqrt(ss / M), s.rms_m, 1e-12, "track_synth_rms_over_period_exact");
    pc_test_abs(mean / M / s.rms_m, 0.0, 1e-12, "track_synth_zero_mean");
    /* The direct sum's cosines take arguments up to 2 pi x n ~ 1e4 rad, so it
     * is itself only good to ~1e4 eps per term: 1e-10 of the RMS. */
    pc_test_abs(eg / s.rms_m, 0.0, 1e-10, "track_synth_grid_equals_component_sum");
    /* Interpolation between knots against the component sum, relative to the
     * RMS, at the default spacing lmin/32 (flat spectrum: the 1 m components
     * carry as much as the 60 m ones, the hardest case).  A cubic spline's
     * error at 32 points per wavelength is (2 pi/32)^4/384 ~ 4e-6 of a
     * component's amplitude; 1e-4 of the RMS bounds the sum. */
    pc_rng q;
    pc_rng_seed(&q, 11);
    double ei = 0, e2 = 0;
    const int NPT = 4000;
    for (int i = 0; i < NPT; i++) {
        double xx = pc_rng_uniform_range(&q, 0.0, s.period_m);
        double d = pc_track_eval(&t, xx, NULL) - pc_track_comps_eval(&c, xx);
        ei = fmax(ei, fabs(d));
        e2 += d * d;
    }
    pc_test_ok(ei / s.rms_m < 1e-4, "track_spline_interpolation_error_flat max_rel_rms=%.3g rms_rel=%.3g tol=1e-4",
               ei / s.rms_m, sqrt(e2 / NPT) / s.rms_m);
    /* Beyond one period the process repeats. */
    pc_track t2;
    pc_rng_seed(&r, 7);
    pc_track_synth(&s, &r, -2 * s.period_m, -2 * s.period_m + 100, &t2, NULL);
    double rep = 0;
    for (int i = 0; i < 50; i++) {
        double xx = -2 * s.period_m + 2.0 * i + 0.37;
        rep = fmax(rep, fabs(pc_track_eval(&t2, xx, NULL) - pc_track_eval(&t, xx + 2 * s.period_m, NULL)));
    }
    pc_test_abs(rep / s.rms_m, 0.0, 1e-9, "track_synth_repeats_with_period");
    pc_track_free(&t2);
    pc_track_free(&t);
    pc_track_comps_free(&c);

    /* n^-2: a_k proportional to 1/n_k. */
    s.slope = PC_TRACK_N2;
    pc_rng_seed(&r, 7);
    pc_track_synth(&s, &r, 0.0, 10.0, &t, &c);
    double ratio = c.amp[0] * c.freq[0] / (c.amp[c.n - 1] * c.freq[c.n - 1]);
    pc_test_rel(ratio, 1.0, 1e-12, "track_synth_n2_amplitude_slope");
    sa = 0;
    for (size_t k = 0; k < c.n; k++) sa += c.amp[k] * c.amp[k] / 2;
    pc_test_rel(sqrt(sa), s.rms_m, 1e-13, "track_synth_n2_rms");
    pc_track_free(&t);
    pc_track_comps_free(&c);

    /* Same seed, same track; another seed, another one. */
    s = spec_default();
    pc_track a, b, d;
    pc_rng_seed(&r, 3);
    pc_track_synth(&s, &r, 10, 200, &a, NULL);
    pc_rng_seed(&r, 3);
    pc_track_synth(&s, &r, 10, 200, &b, NULL);
    pc_rng_seed(&r, 4);
    pc_track_synth(&s, &r, 10, 200, &d, NULL);
    pc_test_ok(a.n == b.n && memcmp(a.u, b.u, a.n * sizeof *a.u) == 0, "track_synth_deterministic");
    pc_test_ok(a.n == d.n && memcmp(a.u, d.u, a.n * sizeof *a.u) != 0, "track_synth_seed_matters");
    pc_test_ok(pc_track_covers(&a, 10, 200) && a.x[0] < 10 - 20 * a.dx, "track_synth_margin");
    pc_track_free(&a), pc_track_free(&b), pc_track_free(&d);

    /* Zero RMS: a track of zeros. */
    s.rms_m = 0;
    pc_track_synth(&s, &r, 0, 50, &a, NULL);
    double mx = 0;
    for (size_t i = 0; i < a.n; i++) mx = fmax(mx, fabs(a.u[i]));
    pc_test_ok(mx == 0.0, "track_synth_zero_rms_is_zero");
    pc_track_free(&a);
}

static void test_spec_errors(void)
{
    struct {
        const char *name, *want;
        pc_track_spec s;
    } cases[] = {
        {"lmin_zero", "lmin must be positive", {0, 60, PC_TRACK_FLAT, 1e-3, 1000, 0.01}},
        {"lmin_ge_lmax", "greater than lmin", {60, 60, PC_TRACK_FLAT, 1e-3, 1000, 1}},
        {"lmin_gt_lmax", "greater than lmin", {70, 60, PC_TRACK_FLAT, 1e-3, 1000, 1}},
        {"negative_rms", "RMS must not be negative", {1, 60, PC_TRACK_FLAT, -1e-3, 1000, 0.01}},
        {"nan_rms", "RMS must not be negative", {1, 60, PC_TRACK_FLAT, NAN, 1000, 0.01}},
        {"period_below_lmax", "at least lmax", {1, 60, PC_TRACK_FLAT, 1e-3, 50, 0.01}},
        {"coarse_grid", "at most lmin/4", {1, 60, PC_TRACK_FLAT, 1e-3, 1000, 0.3}},
        {"huge_grid", "2^27", {1, 60, PC_TRACK_FLAT, 1e-3, 1e9, 0.01}},
        {"bad_slope", "unknown spectrum slope", {1, 60, (pc_track_slope)7, 1e-3, 1000, 0.01}},
        {"no_component", "no component", {1, 1.2, PC_TRACK_FLAT, 1e-3, 1.25, 0.01}},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const char *why = NULL;
        int rc = pc_track_spec_check(&cases[i].s, &why);
        pc_track t;
        pc_rng r;
        pc_rng_seed(&r, 1);
        int rs = pc_track_synth(&cases[i].s, &r, 0, 10, &t, NULL);
        pc_test_ok(rc == PC_EINVAL && why && strstr(why, cases[i].want) && rs == PC_EINVAL &&
                       t.n == 0,
                   "track_spec_%s_rejected why=%s", cases[i].name, why ? why : "(none)");
    }
    pc_track_spec s = spec_default();
    const char *why = "x";
    pc_test_ok(pc_track_spec_check(&s, &why) == PC_OK && why == NULL, "track_spec_default_valid");
    pc_track t;
    pc_rng r;
    pc_rng_seed(&r, 1);
    pc_test_ok(pc_track_synth(&s, &r, 10, 5, &t, NULL) == PC_EINVAL, "track_synth_reversed_range_rejected");
    pc_test_ok(pc_track_synth(&s, &r, 0, INFINITY, &t, NULL) == PC_EINVAL, "track_synth_infinite_range_rejected");
}

int main(void)
{
    test_points();
    test_synth();
    test_spec_errors();
    return pc_test_summary();
}
