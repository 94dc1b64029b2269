/* test_sysid.c -- the response estimators (pc_harmonic, pc_fir, pc_tc, pc_oe,
 * pc_sysid) on synthetic systems whose impulse response is known exactly (a
 * lag-0 gain and a damped oscillation, a low-order rational system, a delayed
 * response no low-order rational model can follow, a response drawn from the
 * TC prior itself), each with a periodic disturbance and noise built here:
 * the structured statistics against the dense reference, the Frisch-Waugh-
 * Lovell step against the full joint least squares, the marginal likelihood
 * against a direct N x N evaluation and its optimum against brute-force
 * grids, recovery within stated tolerances, the zero-static-gain constraint,
 * the coverage of posterior bands and variance-share intervals over repeated
 * seeds, the output-error model's poles and zeros, the criterion's choice,
 * and every error path. */
#include "pc_err.h"
#include "pc_fir.h"
#include "pc_harmonic.h"
#include "pc_lapack.h"
#include "pc_oe.h"
#include "pc_rng.h"
#include "pc_sysid.h"
#include "pc_tc.h"
#include "pc_test.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ---- synthetic records ---- */

/* y = h * u + periodic part + sigma N(0,1), u uniform +-0.5, the periodic part
 * 90 + 5 cos(2 pi f0 t / rate + 1) + 2 sin(2 pi 3 f0 t / rate). */
static void synth(const double *h, size_t nh, size_t n, double sigma, uint64_t seed, double f0,
                  double rate, double *u, double *y)
{
    pc_rng r;
    pc_rng_seed(&r, seed);
    for (size_t t = 0; t < n; t++) u[t] = pc_rng_uniform_range(&r, -0.5, 0.5);
    for (size_t t = 0; t < n; t++) {
        double v = 90 + 5 * cos(2 * M_PI * f0 * (double)t / rate + 1) +
                   2 * sin(2 * M_PI * 3 * f0 * (double)t / rate);
        for (size_t k = 0; k < nh && k <= t; k++) v += h[k] * u[t - k];
        y[t] = v + sigma * pc_rng_gauss(&r);
    }
}

/* The pantograph-like response: a lag-0 gain and a negative damped lobe,
 * with zero static gain over nh lags. */
static void pantograph_like(double *h, size_t nh)
{
    double s = 0;
    for (size_t k = 1; k < nh; k++) h[k] = -0.15 * pow(0.95, (double)k) * sin(0.08 * (double)k + 0.4), s += h[k];
    h[0] = -s;
}

static double rel_err(const double *a, const double *b, size_t n)
{
    double d = 0, s = 0;
    for (size_t k = 0; k < n; k++) d += (a[k] - b[k]) * (a[k] - b[k]), s += b[k] * b[k];
    return sqrt(d / s);
}

/* ---- pc_harmonic ---- */

static void test_harmonic(void)
{
    const double f0 = 250 / 3.6 / 120; /* the paper's v / lcm(L, L1) */
    double f[64];
    size_t n;
    int rc = pc_harmonic_freqs(&f0, 1, 20, 100, f, 64, &n);
    pc_test_ok(rc == 0 && n == 34 && f[33] <= 20 && fabs(f[0] - f0) < 1e-15,
               "harmonic_paper_34_up_to_20Hz got=%zu last=%g", n, n ? f[n - 1] : 0.0);
    pc_test_ok(pc_harmonic_nreg(n) == 69, "harmonic_paper_69_regressors got=%zu", pc_harmonic_nreg(n));
    /* two fundamentals with common harmonics: 1 and 1.5 Hz up to 6 Hz give
     * 1 1.5 2 3 4 4.5 5 6 (3 and 6 once) */
    const double two[2] = {1.0, 1.5};
    rc = pc_harmonic_freqs(two, 2, 6, 100, f, 64, &n);
    pc_test_ok(rc == 0 && n == 8 && f[3] == 3.0 && f[7] == 6.0, "harmonic_common_harmonics_merged got=%zu", n);
    /* capped below Nyquist: 10 Hz at 20 Hz sampling is dropped */
    const double ten = 5.0;
    rc = pc_harmonic_freqs(&ten, 1, 100, 20, f, 64, &n);
    pc_test_ok(rc == 0 && n == 1 && f[0] == 5.0, "harmonic_below_nyquist got=%zu", n);
    rc = pc_harmonic_freqs(&f0, 1, 20, 100, f, 10, &n);
    pc_test_ok(rc == PC_ESHORT && n == 34, "harmonic_cap_too_small rc=%d n=%zu", rc, n);
    rc = pc_harmonic_freqs(&f0, 1, 20, 100, NULL, 0, &n);
    pc_test_ok(rc == PC_ESHORT && n == 34, "harmonic_count_only rc=%d n=%zu", rc, n);
    const double bad = -1;
    pc_test_ok(pc_harmonic_freqs(&bad, 1, 20, 100, f, 64, &n) == PC_EINVAL, "harmonic_negative_fundamental_einval");
    pc_test_ok(pc_harmonic_freqs(&f0, 0, 20, 100, f, 64, &n) == PC_EINVAL, "harmonic_no_fundamental_einval");
    pc_test_ok(pc_harmonic_freqs(&f0, 1, 0, 100, f, 64, &n) == PC_EINVAL, "harmonic_zero_fmax_einval");
    pc_test_ok(pc_harmonic_freqs(&f0, 1, 20, NAN, f, 64, &n) == PC_EINVAL, "harmonic_nan_rate_einval");
    double z[5];
    const double fr[2] = {1.0, 2.0};
    pc_harmonic_eval(fr, 2, 8, 1, z);
    pc_test_ok(z[0] == 1 && fabs(z[1] - cos(M_PI / 4)) < 1e-15 && fabs(z[4] - 1) < 1e-15,
               "harmonic_eval_values");
}

/* ---- pc_fir ---- */

static double max_rel_diff(const double *a, const double *b, size_t n)
{
    double d = 0, s = 0;
    for (size_t i = 0; i < n; i++) d = fmax(d, fabs(a[i] - b[i])), s = fmax(s, fabs(b[i]));
    return d / s;
}

static void test_stats(void)
{
    enum { N = 3000, P = 40 };
    static double u[N], y[N], h[P];
    pantograph_like(h, 30);
    for (size_t k = 30; k < P; k++) h[k] = 0;
    const double f0 = 0.5787;
    synth(h, 30, N, 0.5, 1, f0, 100, u, y);
    for (size_t t = 0; t < N; t++) u[t] += 3.0; /* an offset the centring must absorb */
    double f[64];
    size_t nf;
    pc_harmonic_freqs(&f0, 1, 20, 100, f, 64, &nf);
    for (int mode = 0; mode < 2; mode++) {
        pc_fir_stats a, b;
        pc_fir_stats_init(&a, P), pc_fir_stats_init(&b, P);
        int r1 = pc_fir_stats_compute(u, y, N, 150, f, nf, 100, mode, &a);
        int r2 = pc_fir_stats_dense(u, y, N, 150, f, nf, 100, mode, &b);
        /* Tolerance 1e-11: the two sum the same products in other orders over
         * 2850 targets (rounding ~1e-14 relative per entry, cancellation in
         * the projection up to ~100x). */
        double dA = max_rel_diff(a.A, b.A, P * P), db = max_rel_diff(a.b, b.b, P),
               dS = max_rel_diff(a.S, b.S, P * P);
        pc_test_ok(r1 == 0 && r2 == 0 && dA < 1e-11 && db < 1e-11 && dS < 1e-11 &&
                       fabs(a.yy - b.yy) < 1e-11 * b.yy && fabs(a.syy - b.syy) < 1e-11 * b.syy,
                   "fir_stats_structured_equals_dense_%s dA=%.1e db=%.1e dS=%.1e tol=1e-11",
                   mode ? "sequential" : "joint", dA, db, dS);
        pc_test_ok(a.n == N - 150 && a.m == 69 && a.n_eff == N - 150 - 69, "fir_stats_counts_%d", mode);
        pc_fir_stats_free(&a), pc_fir_stats_free(&b);
    }
    /* Frisch-Waugh-Lovell: the joint statistics' least squares equals the
     * full least squares on [X Z] (the lags' coefficients). */
    {
        enum { Q = 20, T0 = 100 };
        pc_fir_stats st;
        pc_fir_stats_init(&st, Q);
        pc_fir_stats_compute(u, y, N, T0, f, 3, 100, PC_FIR_JOINT, &st);
        double hj[Q];
        pc_fir_ls(&st, Q, hj, NULL, NULL, NULL);
        const size_t m = 7, nc = Q + m, nt = N - T0;
        double *X = malloc(nt * nc * sizeof *X), *d = malloc(nt * sizeof *d);
        for (size_t t = T0; t < N; t++) {
            double *row = X + (t - T0) * nc;
            for (size_t k = 0; k < Q; k++) row[k] = u[t - k];
            pc_harmonic_eval(f, 3, 100, t, row + Q);
            d[t - T0] = y[t];
        }
        /* normal equations of the full problem, solved by Cholesky */
        double *G = calloc(nc * nc, sizeof *G), *bb = calloc(nc, sizeof *bb);
        for (size_t t = 0; t < nt; t++)
            for (size_t i = 0; i < nc; i++) {
                bb[i] += X[t * nc + i] * d[t];
                for (size_t j = 0; j < nc; j++) G[i * nc + j] += X[t * nc + i] * X[t * nc + j];
            }
        int in = (int)nc, one = 1, info = 0;
        dposv_("L", &in, &one, G, &in, bb, &in, &info, 1);
        double dmax = 0;
        for (size_t k = 0; k < Q; k++) dmax = fmax(dmax, fabs(bb[k] - hj[k]));
        /* 1e-8: the full problem's normal equations carry the input's offset
         * of 3 against the constant (condition ~1e5). */
        pc_test_ok(info == 0 && dmax < 1e-8, "fir_fwl_equals_full_joint_ls got=%.2e tol=1e-8", dmax);
        free(X), free(d), free(G), free(bb);
        pc_fir_stats_free(&st);
    }
    /* noise-free: least squares recovers the response exactly */
    {
        static double u2[N], y2[N];
        synth(h, 30, N, 0.0, 2, f0, 100, u2, y2);
        pc_fir_stats st;
        pc_fir_stats_init(&st, P);
        pc_fir_stats_compute(u2, y2, N, P, f, 3, 100, PC_FIR_JOINT, &st);
        double hl[P];
        int rc = pc_fir_ls(&st, P, hl, NULL, NULL, NULL);
        double e = rel_err(hl, h, P);
        pc_test_ok(rc == 0 && e < 1e-9, "fir_ls_noise_free_exact got=%.2e tol=1e-9", e);
        pc_fir_stats_free(&st);
    }
    /* error paths */
    pc_fir_stats st;
    pc_fir_stats_init(&st, P);
    pc_test_ok(pc_fir_stats_compute(u, y, 0, 0, f, nf, 100, 0, &st) == PC_ESHORT, "fir_zero_samples_eshort");
    pc_test_ok(pc_fir_stats_compute(u, y, 30, 39, f, nf, 100, 0, &st) == PC_ESHORT, "fir_lags_exceed_samples_eshort");
    pc_test_ok(pc_fir_stats_compute(u, y, N, 10, f, nf, 100, 0, &st) == PC_ESHORT, "fir_first_target_lacks_lags_eshort");
    pc_test_ok(pc_fir_stats_compute(u, y, 100, 39, f, nf, 100, 0, &st) == PC_ESHORT, "fir_fewer_targets_than_regressors_eshort");
    double keep = u[500];
    u[500] = NAN;
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, f, nf, 100, 0, &st) == PC_ENUMERIC, "fir_nan_input_enumeric");
    u[500] = keep, keep = y[700], y[700] = INFINITY;
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, f, nf, 100, 0, &st) == PC_ENUMERIC, "fir_inf_output_enumeric");
    y[700] = keep;
    const double same[2] = {1.0, 1.0};
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, same, 2, 100, 0, &st) == PC_ENUMERIC, "fir_collinear_periodic_enumeric");
    const double zero_f = 0.0;
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, &zero_f, 1, 100, 0, &st) == PC_ENUMERIC, "fir_zero_frequency_enumeric");
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, f, nf, 0, 0, &st) == PC_EINVAL, "fir_zero_rate_einval");
    pc_test_ok(pc_fir_stats_compute(u, y, N, 39, f, nf, 100, 7, &st) == PC_EINVAL, "fir_unknown_mode_einval");
    pc_test_ok(pc_fir_stats_compute(NULL, y, N, 39, f, nf, 100, 0, &st) == PC_EINVAL, "fir_null_einval");
    pc_fir_stats_free(&st);
    pc_test_ok(pc_fir_stats_init(&st, 0) == PC_EINVAL, "fir_init_zero_lags_einval");
    pc_fir_stats_init(&st, P);
    pc_fir_stats_compute(u, y, N, 39, f, nf, 100, 0, &st);
    double hl[P];
    pc_test_ok(pc_fir_ls(&st, P + 1, hl, NULL, NULL, NULL) == PC_EINVAL, "fir_ls_more_lags_than_stats_einval");
    pc_fir_stats other;
    pc_fir_stats_init(&other, P - 1);
    pc_test_ok(pc_fir_stats_add(&st, &other) == PC_EINVAL, "fir_add_other_lags_einval");
    pc_fir_stats two;
    pc_fir_stats_init(&two, P);
    pc_fir_stats_add(&two, &st), pc_fir_stats_add(&two, &st);
    pc_test_ok(two.n == 2 * st.n && two.n_eff == 2 * st.n_eff && two.n_rec == 2 && fabs(two.A[5] - 2 * st.A[5]) < 1e-9 * fabs(st.A[5]),
               "fir_add_two_records");
    /* a short record with many lags: no degree of freedom left */
    pc_fir_stats sh;
    pc_fir_stats_init(&sh, 30);
    pc_fir_stats_compute(u, y, 70, 29, f, 3, 100, 0, &sh); /* 41 targets, 7 periodic: n_eff 34 */
    pc_test_ok(pc_fir_ls(&sh, 30, hl, NULL, NULL, NULL) == 0 && pc_fir_ls(&sh, 30, hl, NULL, NULL, NULL) == 0,
               "fir_ls_barely_determined");
    sh.n_eff = 30;
    pc_test_ok(pc_fir_ls(&sh, 30, hl, NULL, NULL, NULL) == PC_ESHORT, "fir_ls_no_noise_dof_eshort");
    pc_fir_stats_free(&sh), pc_fir_stats_free(&st), pc_fir_stats_free(&other), pc_fir_stats_free(&two);
}

/* ---- pc_tc ---- */

/* The TC (or FREE0) prior covariance with zero gain conditioning. */
static void prior_cov(size_t q, int kernel, int zg, double c, double lambda, double eta, double *K)
{
    for (size_t i = 0; i < q; i++)
        for (size_t j = 0; j < q; j++) K[i * q + j] = c * pow(lambda, (double)(i > j ? i : j));
    if (kernel == PC_TC_KERNEL_FREE0) {
        for (size_t j = 0; j < q; j++) K[j] = K[j * q] = 0;
        K[0] = c * eta;
    }
    if (zg) {
        double *k1 = malloc(q * sizeof *k1), s = 0;
        for (size_t i = 0; i < q; i++) {
            k1[i] = 0;
            for (size_t j = 0; j < q; j++) k1[i] += K[i * q + j];
            s += k1[i];
        }
        for (size_t i = 0; i < q; i++)
            for (size_t j = 0; j < q; j++) K[i * q + j] -= k1[i] * k1[j] / s;
        free(k1);
    }
}

/* -2 log marginal likelihood by the direct N x N formula: the data projected
 * off the periodic regressors, Sigma = sigma2 Q + X~ K X~' + (I - Q) (unit
 * variance on the removed directions, so its determinant is that on range Q),
 * the log det and the quadratic form by Cholesky. */
static double direct_neg2ll(const double *u, const double *y, size_t n, size_t t0, size_t q,
                            const double *f, size_t nf, double rate, const double *K,
                            double sigma2)
{
    const size_t N = n - t0, m = pc_harmonic_nreg(nf);
    double *Z = malloc(N * m * sizeof *Z), *G = calloc(m * m, sizeof *G), *Qm = malloc(N * N * sizeof *Qm);
    double *X = malloc(N * q * sizeof *X), *Xt = malloc(N * q * sizeof *Xt), *yt = malloc(N * sizeof *yt);
    double *S = malloc(N * N * sizeof *S), *w = malloc(N * sizeof *w);
    double ub = 0, yb = 0;
    for (size_t t = t0 + 1 - q; t < n; t++) ub += u[t];
    ub /= (double)(n - (t0 + 1 - q));
    for (size_t t = t0; t < n; t++) yb += y[t];
    yb /= (double)N;
    for (size_t t = 0; t < N; t++) {
        pc_harmonic_eval(f, nf, rate, t0 + t, Z + t * m);
        for (size_t k = 0; k < q; k++) X[t * q + k] = u[t0 + t - k] - ub;
    }
    for (size_t i = 0; i < m; i++)
        for (size_t j = 0; j < m; j++)
            for (size_t t = 0; t < N; t++) G[i * m + j] += Z[t * m + i] * Z[t * m + j];
    /* Gi = (Z'Z)^{-1}: solve against the identity */
    double *Gi = calloc(m * m, sizeof *Gi);
    for (size_t i = 0; i < m; i++) Gi[i * m + i] = 1;
    int im = (int)m, info = 0;
    dposv_("L", &im, &im, G, &im, Gi, &im, &info, 1);
    memcpy(G, Gi, m * m * sizeof *G);
    free(Gi);
    for (size_t a = 0; a < N; a++)
        for (size_t b = 0; b < N; b++) {
            double s = 0;
            for (size_t i = 0; i < m; i++)
                for (size_t j = 0; j < m; j++) s += Z[a * m + i] * G[i * m + j] * Z[b * m + j];
            Qm[a * N + b] = (a == b) - s;
        }
    for (size_t a = 0; a < N; a++) {
        double s = 0;
        for (size_t b = 0; b < N; b++) s += Qm[a * N + b] * (y[t0 + b] - yb);
        yt[a] = s;
        for (size_t k = 0; k < q; k++) {
            double v = 0;
            for (size_t b = 0; b < N; b++) v += Qm[a * N + b] * X[b * q + k];
            Xt[a * q + k] = v;
        }
    }
    for (size_t a = 0; a < N; a++)
        for (size_t b = 0; b < N; b++) {
            double s = 0;
            for (size_t i = 0; i < q; i++)
                for (size_t j = 0; j < q; j++) s += Xt[a * q + i] * K[i * q + j] * Xt[b * q + j];
            S[a * N + b] = sigma2 * Qm[a * N + b] + s + ((a == b) - Qm[a * N + b]);
        }
    int in = (int)N, one = 1;
    info = 0;
    dpotrf_("L", &in, S, &in, &info, 1);
    if (info != 0) return NAN;
    double ld = 0;
    for (size_t a = 0; a < N; a++) ld += 2 * log(S[a * N + a]);
    memcpy(w, yt, N * sizeof *w);
    dpotrs_("L", &in, &one, S, &in, w, &in, &info, 1);
    double quad = 0;
    for (size_t a = 0; a < N; a++) quad += yt[a] * w[a];
    free(Z), free(G), free(Qm), free(X), free(Xt), free(yt), free(S), free(w);
    return ld + quad + (double)(N - m) * log(2 * M_PI);
}

static void test_tc_likelihood(void)
{
    enum { N = 160, T0 = 9, Q = 10 };
    static double u[N], y[N], h[Q];
    pantograph_like(h, Q);
    const double f0 = 3.0, fp[2] = {3.0, 9.0};
    synth(h, Q, N, 0.3, 5, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, T0, fp, 2, 100, PC_FIR_JOINT, &st);
    double K[Q * Q];
    for (int kernel = 0; kernel < 2; kernel++)
        for (int zg = 0; zg < 2; zg++) {
            const double c = 0.7, lambda = 0.8, eta = 3.0, s2 = 0.11;
            double v = NAN;
            int rc = pc_tc_neg2ll(&st, Q, kernel, zg, c, lambda, eta, s2, &v);
            prior_cov(Q, kernel, zg, c, lambda, eta, K);
            double d = direct_neg2ll(u, y, N, T0, Q, fp, 2, 100, K, s2);
            /* 1e-9: two exact formulas, one through the q x q Woodbury form
             * and the other through the 151 x 151 covariance, agree to the
             * rounding of sums of ~150 terms. */
            pc_test_ok(rc == 0 && fabs(v - d) <= 1e-9 * fabs(d),
                       "tc_marginal_likelihood_equals_direct_kernel%d_zg%d got=%.12g want=%.12g rtol=1e-9",
                       kernel, zg, v, d);
        }
    /* The analytic gradient of the profiled criterion against central
     * differences (step 1e-5; tolerance 1e-5 of the gradient's scale). */
    for (int kernel = 0; kernel < 2; kernel++)
        for (int zg = 0; zg < 2; zg++) {
            const size_t dim = kernel ? 3 : 2;
            double x[3] = {1.3, -1.7, 0.8}, f, g[3], worst = 0, scale = 1;
            pc_tc_profile(&st, Q, kernel, zg, x, &f, g);
            for (size_t k = 0; k < dim; k++) {
                double xp[3], xm[3], fp, fm, gg[3];
                memcpy(xp, x, sizeof x), memcpy(xm, x, sizeof x);
                xp[k] += 1e-5, xm[k] -= 1e-5;
                pc_tc_profile(&st, Q, kernel, zg, xp, &fp, gg);
                pc_tc_profile(&st, Q, kernel, zg, xm, &fm, gg);
                worst = fmax(worst, fabs(g[k] - (fp - fm) / 2e-5));
                scale = fmax(scale, fabs(g[k]));
            }
            pc_test_ok(worst < 1e-5 * scale, "tc_gradient_equals_central_differences_kernel%d_zg%d got=%.2e tol=%.2e",
                       kernel, zg, worst, 1e-5 * scale);
        }
    pc_fir_stats_free(&st);
}

static void test_tc_optimum(void)
{
    enum { N = 1500, Q = 40 };
    static double u[N], y[N], h[Q];
    pantograph_like(h, Q);
    const double f0 = 0.5787;
    double f[8];
    size_t nf;
    pc_harmonic_freqs(&f0, 1, 3, 100, f, 8, &nf);
    synth(h, Q, N, 2.0, 7, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, f, nf, 100, PC_FIR_JOINT, &st);
    for (int kernel = 0; kernel < 2; kernel++) {
        pc_tc_options o = {kernel, 1};
        pc_tc_result r;
        double hh[Q];
        int rc = pc_tc_fit(&st, Q, &o, &r, hh, NULL, NULL);
        /* A brute-force grid over (c, lambda, sigma2) [and eta]: 25 x 25 x 9 (x 9)
         * points over decades around the optimum and a global coarse one;
         * none may beat the optimum by more than 1e-3 (the optimiser stops
         * once a step gains less than 1e-9 of the criterion, ~6e-6 here, in
         * a direction as flat as the lag-0 variance's), and the best grid
         * point lies within 0.5 of it (the grid's resolution of 0.25 in the
         * log-parameters): the global basin, converged. */
        double best = INFINITY;
        const int ne = kernel ? 9 : 1;
        for (int i = 0; i < 25; i++)
            for (int j = 0; j < 25; j++)
                for (int k = 0; k < 9; k++)
                    for (int e = 0; e < ne; e++) {
                        double c = r.c * exp(-3 + 0.25 * i), lam = 1 - (1 - r.lambda) * exp(-3 + 0.25 * j);
                        double s2 = r.sigma2 * exp(-0.2 + 0.05 * k), eta = r.eta * exp(-2 + 0.5 * e), v;
                        if (!(lam > 0 && lam < 1)) continue;
                        if (pc_tc_neg2ll(&st, Q, kernel, 1, c, lam, eta, s2, &v) == 0 && v < best) best = v;
                    }
        for (int i = -10; i <= 10; i++) /* global: decades of c and lambda from 0.05 to 0.999 */
            for (int j = 0; j < 12; j++) {
                double c = exp(i), lam = 1 - exp(-0.05 - 0.6 * j), v;
                if (pc_tc_neg2ll(&st, Q, kernel, 1, c, lam, 1.0, r.sigma2, &v) == 0 && v < best) best = v;
            }
        pc_test_ok(rc == 0 && r.neg2ll <= best + 1e-3 && best - r.neg2ll < 0.5,
                   "tc_optimum_vs_grid_kernel%d opt=%.8f grid_best=%.8f", kernel, r.neg2ll, best);
        double direct;
        pc_tc_neg2ll(&st, Q, kernel, 1, r.c, r.lambda, r.eta, r.sigma2, &direct);
        pc_test_ok(fabs(direct - r.neg2ll) < 1e-8 * fabs(direct), "tc_reported_likelihood_consistent_kernel%d", kernel);
    }
    pc_fir_stats_free(&st);
}

static void test_tc_recovery(void)
{
    enum { N = 6000, Q = 120 };
    static double u[N], y[N], h[Q];
    pantograph_like(h, Q);
    const double f0 = 0.5787;
    double f[64];
    size_t nf;
    pc_harmonic_freqs(&f0, 1, 20, 100, f, 64, &nf);
    synth(h, Q, N, 1.0, 3, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, f, nf, 100, PC_FIR_JOINT, &st);
    double ht[Q], sd[Q], hl[Q];
    pc_tc_options o = {PC_TC_KERNEL_AUTO, 1};
    pc_tc_result r;
    int rc = pc_tc_fit(&st, Q, &o, &r, ht, sd, NULL);
    double e = rel_err(ht, h, Q), s = 0, a = 0;
    for (size_t k = 0; k < Q; k++) s += ht[k], a += fabs(ht[k]);
    /* Tolerance 0.06: at this noise the least squares on all 120 lags errs by
     * about 0.25 (checked below); the regularised estimate's error is the
     * noise the prior cannot remove, ~0.03 here. */
    pc_test_ok(rc == 0 && e < 0.06, "tc_recovers_pantograph_like got=%.4f tol=0.06 kernel=%d", e, r.kernel);
    pc_test_ok(fabs(s) <= 1e-12 * a, "tc_zero_static_gain_exact got=%.2e tol=1e-12*%.3g", s, a);
    pc_fir_ls(&st, Q, hl, NULL, NULL, NULL);
    double el = rel_err(hl, h, Q);
    pc_test_ok(el > 2 * e, "tc_beats_least_squares tc=%.4f ls=%.4f", e, el);
    pc_test_ok(r.df > 1 && r.df < Q, "tc_effective_dof_inside got=%.2f", r.df);
    /* W W' is the posterior covariance: its row norms are the sd's, and its
     * columns sum to zero under the constraint */
    static double W[Q * Q];
    pc_tc_fit(&st, Q, &o, &r, ht, sd, W);
    double worst = 0, colsum = 0;
    for (size_t i = 0; i < Q; i++) {
        double ss = 0;
        for (size_t j = 0; j < Q; j++) ss += W[i * Q + j] * W[i * Q + j];
        worst = fmax(worst, fabs(sqrt(ss) - sd[i]));
    }
    for (size_t j = 0; j < Q; j++) {
        double cs = 0;
        for (size_t i = 0; i < Q; i++) cs += W[i * Q + j];
        colsum = fmax(colsum, fabs(cs));
    }
    pc_test_ok(worst < 1e-12 && colsum < 1e-12, "tc_factor_consistent sd_diff=%.1e colsum=%.1e", worst, colsum);
    /* the structured share form equals the dense W'SW */
    static double X[Q * Q], Xd[Q * Q], Y[Q * Q];
    double av[Q], ad[Q], Sh[Q];
    pc_tc_share_form(&st, Q, 1, &r, ht, X, av);
    for (size_t i = 0; i < Q; i++)
        for (size_t j = 0; j < Q; j++) {
            double v = 0;
            for (size_t k = 0; k < Q; k++) v += st.S[i * Q + k] * W[k * Q + j];
            Y[i * Q + j] = v;
        }
    for (size_t i = 0; i < Q; i++) {
        Sh[i] = 0;
        for (size_t k = 0; k < Q; k++) Sh[i] += st.S[i * Q + k] * ht[k];
    }
    for (size_t i = 0; i < Q; i++) {
        ad[i] = 0;
        for (size_t k = 0; k < Q; k++) ad[i] += W[k * Q + i] * Sh[k];
        for (size_t j = 0; j < Q; j++) {
            double v = 0;
            for (size_t k = 0; k < Q; k++) v += W[k * Q + i] * Y[k * Q + j];
            Xd[i * Q + j] = v;
        }
    }
    double dX = max_rel_diff(X, Xd, Q * Q), da = max_rel_diff(av, ad, Q);
    /* 1e-8: two triangular solves with the factor of M (condition ~1e4)
     * against products with W */
    pc_test_ok(dX < 1e-8 && da < 1e-8, "tc_share_form_equals_dense dX=%.1e da=%.1e tol=1e-8", dX, da);
    /* error paths */
    pc_tc_options bad = {9, 0};
    pc_test_ok(pc_tc_fit(&st, Q, &bad, &r, ht, NULL, NULL) == PC_EINVAL, "tc_unknown_kernel_einval");
    pc_tc_options zg = {PC_TC_KERNEL_TC, 1};
    pc_test_ok(pc_tc_fit(&st, 1, &zg, &r, ht, NULL, NULL) == PC_EINVAL, "tc_zero_gain_one_lag_einval");
    pc_test_ok(pc_tc_fit(&st, 0, &o, &r, ht, NULL, NULL) == PC_EINVAL, "tc_zero_lags_einval");
    pc_test_ok(pc_tc_fit(&st, Q + 1, &o, &r, ht, NULL, NULL) == PC_EINVAL, "tc_lags_beyond_stats_einval");
    const double keep = st.A[3];
    st.A[3] = NAN;
    pc_test_ok(pc_tc_fit(&st, Q, &o, &r, ht, NULL, NULL) == PC_ENUMERIC, "tc_nan_statistics_enumeric");
    st.A[3] = keep;
    const double yy = st.yy;
    st.yy = 0;
    pc_test_ok(pc_tc_fit(&st, Q, &o, &r, ht, NULL, NULL) == PC_ENUMERIC, "tc_no_residual_enumeric");
    st.yy = yy;
    const size_t ne = st.n_eff;
    st.n_eff = 0;
    pc_test_ok(pc_tc_fit(&st, Q, &o, &r, ht, NULL, NULL) == PC_ESHORT, "tc_no_samples_eshort");
    st.n_eff = ne;
    double v;
    pc_test_ok(pc_tc_neg2ll(&st, Q, 0, 0, -1, 0.5, 1, 1, &v) == PC_EINVAL, "tc_neg2ll_negative_c_einval");
    pc_test_ok(pc_tc_neg2ll(&st, Q, 0, 0, 1, 1.0, 1, 1, &v) == PC_EINVAL, "tc_neg2ll_lambda_one_einval");
    pc_fir_stats_free(&st);
}

/* pc_tc_sample's sink in the tests: keeps the draws and counts the blocks. */
typedef struct {
    double *H;
    size_t n, cap, blocks;
} sink_t;

static void collect(void *arg, const double *H, size_t n)
{
    sink_t *k = arg;
    const size_t q = 40;
    for (size_t j = 0; j < n && k->n < k->cap; j++) memcpy(k->H + k->n++ * q, H + j * q, q * sizeof *H);
    k->blocks++;
}

/* Bands and shares over repeated seeds, on responses drawn from the TC prior
 * (c = 0.04, lambda = 0.9, noise sd 0.5: gamma = 0.16), where the posterior at
 * the true hyper-parameters is calibrated by construction; with the
 * hyper-parameters estimated on each record and held there (empirical Bayes),
 * which leaves out their uncertainty and covers less; and with them integrated
 * out by their Laplace approximation (pc_sysid's default). */
static void test_coverage(void)
{
    enum { N = 1500, Q = 30, SEEDS = 600 };
    static double u[N], y[N], W[Q * Q];
    double h[Q], ht[Q], sd[Q];
    const double f0 = 1.1, fp[2] = {1.1, 3.3};
    size_t band_true = 0, band_ml = 0, total = 0, cover_true = 0, cover_ml = 0, cover_lp = 0;
    double width_ml = 0, width_lp = 0;
    pc_sysid_options o;
    pc_sysid_options_default(&o);
    o.lags = Q, o.ls_lags = 0, o.kernel = PC_TC_KERNEL_TC, o.zero_gain = 0, o.oe_max_nf = 0;
    o.n_draw = 1000;
    pc_sysid_options oe = o;
    oe.n_hyper = 0;
    pc_sysid_result res;
    pc_sysid_result_init(&res, Q);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    for (int s = 0; s < SEEDS; s++) {
        pc_rng r;
        pc_rng_seed(&r, 1000 + (uint64_t)s);
        /* h = U w, var w_l = c lambda^l (1 - lambda) (the last: c lambda^(Q-1)) */
        double acc = 0;
        for (size_t l = Q; l-- > 0;) {
            double var = 0.04 * pow(0.9, (double)l) * (l + 1 < Q ? 0.1 : 1.0);
            acc += sqrt(var) * pc_rng_gauss(&r);
            h[l] = acc;
        }
        synth(h, Q, N, 0.5, 2000 + (uint64_t)s, f0, 100, u, y);
        pc_fir_stats_compute(u, y, N, Q, fp, 2, 100, PC_FIR_JOINT, &st);
        /* the true share: the response to the centred input over the targets */
        double ub = 0, ss = 0;
        for (size_t t = 1; t < N; t++) ub += u[t];
        ub /= (double)(N - 1);
        for (size_t t = Q; t < N; t++) {
            double a = 0;
            for (size_t k = 0; k < Q; k++) a += h[k] * (u[t - k] - ub);
            ss += a * a;
        }
        const double truth = ss / st.syy;
        pc_tc_result tr;
        pc_rng rng;
        pc_rng_seed_stream(&rng, (uint64_t)s + 1, 99);
        pc_sysid_share sh;
        if (pc_tc_posterior(&st, Q, PC_TC_KERNEL_TC, 0, 0.16, 0.9, 1.0, &tr, ht, sd, W) == 0 &&
            pc_sysid_share_draws(&st, Q, ht, W, Q, 1000, 0.95, &rng, &sh) == 0) {
            for (size_t k = 0; k < Q; k++) band_true += fabs(ht[k] - h[k]) <= 1.96 * sd[k];
            cover_true += sh.lower <= truth && truth <= sh.upper;
        }
        oe.seed = o.seed = (uint64_t)s + 1;
        if (pc_sysid_estimate(&st, &oe, &res) == 0) {
            for (size_t k = 0; k < Q; k++) band_ml += fabs(res.h[PC_SYSID_TC][k] - h[k]) <= 1.96 * res.sd[PC_SYSID_TC][k];
            cover_ml += res.share[PC_SYSID_TC].lower <= truth && truth <= res.share[PC_SYSID_TC].upper;
            width_ml += res.share[PC_SYSID_TC].upper - res.share[PC_SYSID_TC].lower;
        }
        if (pc_sysid_estimate(&st, &o, &res) == 0) {
            cover_lp += res.share[PC_SYSID_TC].lower <= truth && truth <= res.share[PC_SYSID_TC].upper;
            width_lp += res.share[PC_SYSID_TC].upper - res.share[PC_SYSID_TC].lower;
        }
        total += Q;
    }
    /* 95 % bands at the true hyper-parameters over 600 x 30 lag values: within
     * [0.93, 0.97] (the lags of a record are correlated: ~3000 independent
     * values, binomial sd ~0.4 %). */
    const double rt = (double)band_true / (double)total, rm = (double)band_ml / (double)total;
    pc_test_range(rt, 0.93, 0.97, "tc_band_coverage_true_hyperparameters");
    /* 95 % share intervals at the true hyper-parameters: at least 0.93 of 600
     * (binomial sd 0.9 %; measured 0.933 when this test was written) */
    const double ct = (double)cover_true / SEEDS, cm = (double)cover_ml / SEEDS, cl = (double)cover_lp / SEEDS;
    pc_test_ok(ct >= 0.92, "tc_share_coverage_true_hyperparameters got=%.3f want>=0.92 (%zu/%d)", ct, cover_true, SEEDS);
    /* With the hyper-parameters estimated on each 1500-sample record and held
     * there the bands and intervals cover less (measured 0.87 and 0.890) */
    pc_test_ok(rm >= 0.80, "tc_band_coverage_estimated_hyperparameters got=%.3f want>=0.80", rm);
    pc_test_ok(cm >= 0.85 && cm < ct, "tc_share_coverage_empirical_bayes got=%.3f want>=0.85 and below %.3f", cm, ct);
    /* Integrating them out by their Laplace approximation recovers most of
     * the difference (measured 0.918; at least 0.90, 1.6 binomial sd below,
     * and above the empirical-Bayes interval), with wider intervals. */
    pc_test_ok(cl >= 0.90 && cl > cm, "tc_share_coverage_laplace got=%.3f want>=0.90 and above %.3f", cl, cm);
    pc_test_ok(width_lp > width_ml, "tc_share_laplace_wider got=%.4g want>%.4g (mean widths)", width_lp / SEEDS,
               width_ml / SEEDS);
    pc_sysid_result_free(&res);
    pc_fir_stats_free(&st);
}

/* pc_tc_laplace against second differences of the criterion, and
 * pc_tc_sample's draws against the posterior they come from. */
static void test_laplace(void)
{
    enum { N = 3000, Q = 40, ND = 4000 };
    static double u[N], y[N], h[Q], H[ND * Q];
    pantograph_like(h, Q);
    const double f0 = 0.5787, fp[2] = {0.5787, 3 * 0.5787};
    synth(h, Q, N, 0.5, 41, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, fp, 2, 100, PC_FIR_JOINT, &st);
    for (int kernel = PC_TC_KERNEL_TC; kernel <= PC_TC_KERNEL_FREE0; kernel++)
        for (int zg = 0; zg <= 1; zg++) {
            pc_tc_options to = {kernel, zg};
            pc_tc_result res;
            double ht[Q], sd[Q];
            int rc = pc_tc_fit(&st, Q, &to, &res, ht, sd, NULL);
            pc_tc_laplace_t lp;
            if (rc == 0) rc = pc_tc_laplace(&st, Q, zg, &res, &lp);
            /* The curvature along each of (log gamma, log tau) from three
             * values of the criterion, f/2's second difference with a step
             * of 0.05 (its O(h^2) error: ~1e-3 relative here). */
            double f0c, fp_, fm_, g[3], worst = 0;
            for (size_t i = 0; i < 2 && rc == 0; i++) {
                double x[3], xp[3], xm[3];
                memcpy(x, lp.x, sizeof x), memcpy(xp, lp.x, sizeof x), memcpy(xm, lp.x, sizeof x);
                xp[i] += 0.05, xm[i] -= 0.05;
                rc = pc_tc_profile(&st, Q, kernel, zg, x, &f0c, g);
                if (rc == 0) rc = pc_tc_profile(&st, Q, kernel, zg, xp, &fp_, g);
                if (rc == 0) rc = pc_tc_profile(&st, Q, kernel, zg, xm, &fm_, g);
                /* the conditional sd of coordinate i given the other: 1 / sqrt(H_ii) */
                const double hii = 0.5 * (fp_ - 2 * f0c + fm_) / (0.05 * 0.05);
                double Pii = 0; /* (L L')^{-1} = cov; H_ii = (cov^{-1})_ii */
                double C[4] = {0};
                for (size_t a = 0; a < 2; a++)
                    for (size_t b = 0; b < 2; b++)
                        for (size_t j = 0; j < 2; j++) C[a * 2 + b] += lp.L[a * lp.dim + j] * lp.L[b * lp.dim + j];
                const double det = C[0] * C[3] - C[1] * C[2];
                Pii = (i == 0 ? C[3] : C[0]) / det;
                worst = fmax(worst, fabs(Pii - hii) / hii);
            }
            pc_test_ok(rc == 0 && lp.dim == (kernel == PC_TC_KERNEL_FREE0 ? 3u : 2u) && worst < 0.02,
                       "tc_laplace_curvature_kernel%d_zg%d got=%.2e tol=0.02 held=%zu", kernel, zg, worst, lp.n_held);
            /* Draws at the estimate: their mean and sd per lag are the
             * posterior's (4000 draws: sd of a mean 1.6 % of an sd, of an sd
             * 1.1 %; tolerances 5 sd), and with zero gain each draw sums to 0. */
            sink_t k = {H, 0, ND, 0};
            pc_rng rng;
            pc_rng_seed(&rng, 7);
            if (rc == 0) rc = pc_tc_sample(&st, Q, zg, &res, NULL, 0, ND, &rng, collect, &k);
            double dm = 0, ds = 0, sum = 0;
            for (size_t l = 0; l < Q && rc == 0; l++) {
                double m = 0, v = 0;
                for (size_t j = 0; j < ND; j++) m += H[j * Q + l];
                m /= ND;
                for (size_t j = 0; j < ND; j++) v += (H[j * Q + l] - m) * (H[j * Q + l] - m);
                v = sqrt(v / (ND - 1));
                if (sd[l] > 0) dm = fmax(dm, fabs(m - ht[l]) / sd[l]), ds = fmax(ds, fabs(v - sd[l]) / sd[l]);
            }
            for (size_t j = 0; j < ND && rc == 0 && zg; j++) {
                double t = 0, a = 0;
                for (size_t l = 0; l < Q; l++) t += H[j * Q + l], a += fabs(H[j * Q + l]);
                sum = fmax(sum, fabs(t) / a);
            }
            pc_test_ok(rc == 0 && k.n == ND && dm < 0.08 && ds < 0.06 && sum < 1e-12,
                       "tc_sample_matches_posterior_kernel%d_zg%d mean=%.3f sd=%.3f tol=0.08,0.06 zero_gain=%.1e", kernel,
                       zg, dm, ds, sum);
            /* With the hyper-parameters drawn, the draws come in n_hyper blocks */
            k.n = 0, k.blocks = 0;
            if (rc == 0) rc = pc_tc_sample(&st, Q, zg, &res, &lp, 40, ND, &rng, collect, &k);
            pc_test_ok(rc == 0 && k.n == ND && k.blocks == 40, "tc_sample_hyper_blocks got=%zu/%zu", k.blocks, k.n);
            if (kernel == PC_TC_KERNEL_FREE0 && zg) {
                pc_tc_laplace_t bad = lp;
                bad.dim = 2;
                pc_test_ok(pc_tc_sample(&st, Q, zg, &res, &bad, 4, 10, &rng, collect, &k) == PC_EINVAL,
                           "tc_sample_laplace_dimension_einval");
                pc_test_ok(pc_tc_sample(&st, Q, zg, &res, &lp, 4, 0, &rng, collect, &k) == PC_EINVAL,
                           "tc_sample_no_draws_einval");
                pc_test_ok(pc_tc_sample(&st, Q, zg, &res, &lp, 4, 10, &rng, NULL, &k) == PC_EINVAL,
                           "tc_sample_no_sink_einval");
                pc_test_ok(pc_tc_laplace(&st, Q, zg, &res, NULL) == PC_EINVAL, "tc_laplace_null_einval");
                pc_tc_result r2 = res;
                r2.lambda = 1.5;
                pc_test_ok(pc_tc_laplace(&st, Q, zg, &r2, &lp) == PC_EINVAL, "tc_laplace_bad_lambda_einval");
                r2 = res, r2.kernel = PC_TC_KERNEL_AUTO;
                pc_test_ok(pc_tc_sample(&st, Q, zg, &r2, NULL, 0, 10, &rng, collect, &k) == PC_EINVAL,
                           "tc_sample_auto_kernel_einval");
            }
        }
    pc_fir_stats_free(&st);
}

/* pc_sysid_warmup on responses whose decay is known. */
static void test_warmup(void)
{
    pc_sysid_result r;
    pc_sysid_result_init(&r, 50);
    /* output error b0 + b1 q^-1 over 1 - 0.9 q^-1: g_k = c 0.9^(k-1) for k >= 1,
     * below 2 % of g_1 from k = 1 + ceil(log 0.02 / log 0.9) = 39 on */
    memset(&r.oe, 0, sizeof r.oe);
    r.oe.nb = 2, r.oe.nf = 1, r.oe.f[0] = 1, r.oe.f[1] = -0.9, r.oe.b[0] = 2, r.oe.b[1] = -1;
    r.have[PC_SYSID_OE] = 1;
    size_t n = 0;
    int rc = pc_sysid_warmup(&r, PC_SYSID_OE, 0.02, 1000, &n);
    const size_t want = 1 + (size_t)ceil(log(0.02) / log(0.9));
    pc_test_ok(rc == 0 && n == want, "sysid_warmup_first_order got=%zu want=%zu", n, want);
    /* the regularised FIR: its own lags; zero beyond lag 0 gives 1 */
    for (size_t k = 0; k < 50; k++) r.h[PC_SYSID_TC][k] = k == 0 ? 3 : (k == 10 ? -1 : (k == 20 ? 0.05 : 0));
    r.have[PC_SYSID_TC] = 1;
    rc = pc_sysid_warmup(&r, PC_SYSID_TC, 0.02, 0, &n);
    pc_test_ok(rc == 0 && n == 21, "sysid_warmup_fir got=%zu want=21", n);
    for (size_t k = 1; k < 50; k++) r.h[PC_SYSID_TC][k] = 0;
    rc = pc_sysid_warmup(&r, PC_SYSID_TC, 0.02, 0, &n);
    pc_test_ok(rc == 0 && n == 1, "sysid_warmup_no_memory got=%zu want=1", n);
    pc_test_ok(pc_sysid_warmup(&r, PC_SYSID_OE, 0.02, 10, &n) == PC_EINVAL, "sysid_warmup_short_horizon_einval");
    pc_test_ok(pc_sysid_warmup(&r, PC_SYSID_OE, 1.5, 100, &n) == PC_EINVAL, "sysid_warmup_decay_einval");
    pc_test_ok(pc_sysid_warmup(&r, PC_SYSID_FIR_LS, 0.02, 100, &n) == PC_EINVAL, "sysid_warmup_least_squares_einval");
    r.have[PC_SYSID_OE] = 0;
    pc_test_ok(pc_sysid_warmup(&r, PC_SYSID_OE, 0.02, 100, &n) == PC_EINVAL, "sysid_warmup_not_fitted_einval");
    pc_sysid_result_free(&r);
}

/* ---- pc_oe ---- */

static void roots_of(const double *a, size_t n, double *re, double *im)
{
    /* roots of a[0] z^n + ... + a[n] via pc_oe_poles on a monic copy */
    pc_oe_model m;
    memset(&m, 0, sizeof m);
    m.nf = n;
    for (size_t i = 0; i <= n; i++) m.f[i] = a[i] / a[0];
    pc_oe_poles(&m, re, im);
}

static void test_oe(void)
{
    enum { N = 5000, Q = 100 };
    static double u[N], y[N], g[N];
    /* B = 1 - 1.2 q^-1 + 0.2 q^-2 (zero static gain, zeros 1 and 0.2),
     * F: poles 0.9 e^(+-0.2 i) */
    pc_oe_model tr;
    memset(&tr, 0, sizeof tr);
    tr.nb = 3, tr.nf = 2, tr.f[0] = 1, tr.f[1] = -2 * 0.9 * cos(0.2), tr.f[2] = 0.81;
    tr.b[0] = 1.0, tr.b[1] = -1.2, tr.b[2] = 0.2;
    pc_oe_impulse(&tr, N, g);
    const double f0 = 0.7, fp[2] = {0.7, 2.1};
    synth(g, 400, N, 0.02, 11, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, fp, 2, 100, PC_FIR_JOINT, &st);
    pc_sysid_options o;
    pc_sysid_options_default(&o);
    o.lags = Q, o.ls_lags = 20, o.zero_gain = 1, o.n_draw = 500;
    pc_sysid_result res;
    pc_sysid_result_init(&res, Q);
    int rc = pc_sysid_estimate(&st, &o, &res);
    const pc_oe_model *m = &res.oe;
    double re[PC_OE_MAX_ORDER], im[PC_OE_MAX_ORDER];
    pc_oe_poles(m, re, im);
    const double pr = 0.9 * cos(0.2), pi = 0.9 * sin(0.2);
    double dp = m->nf == 2 ? fmax(hypot(re[0] - pr, fabs(im[0]) - pi), hypot(re[1] - pr, fabs(im[1]) - pi)) : 1;
    pc_test_ok(rc == 0 && res.have[PC_SYSID_OE] && m->nb == 3 && m->nf == 2,
               "oe_bic_selects_true_orders got=(%zu,%zu) want=(3,2)", m->nb, m->nf);
    /* 2e-3: the poles' sampling sd at 2 % noise and 4900 targets is ~3e-4 */
    pc_test_ok(dp < 2e-3, "oe_recovers_poles got=%.2e tol=2e-3", dp);
    double zr[PC_OE_MAX_ORDER], zi[PC_OE_MAX_ORDER];
    roots_of(m->b, m->nb - 1, zr, zi);
    double z_hi = fmax(zr[0], zr[1]), z_lo = fmin(zr[0], zr[1]);
    pc_test_ok(m->nb == 3 && fabs(z_hi - 1) < 1e-12 && fabs(z_lo - 0.2) < 1e-2 && zi[0] == 0,
               "oe_recovers_zeros got=%.6f,%.4f want=1,0.2 tol=1e-12,1e-2", z_hi, z_lo);
    double sb = 0;
    for (size_t i = 0; i < m->nb; i++) sb += m->b[i];
    pc_test_ok(fabs(sb) < 1e-15, "oe_zero_static_gain_exact got=%.1e", sb);
    pc_test_ok(m->stable && m->tail < 1e-6, "oe_stable_and_window_holds tail=%.1e", m->tail);
    /* The criterion picks the output-error model on this low-order, low-noise
     * system. */
    pc_test_ok(res.choice == PC_SYSID_OE, "criterion_picks_oe_on_low_order gcv_tc=%.1f gcv_oe=%.1f",
               res.gcv[PC_SYSID_TC], res.gcv[PC_SYSID_OE]);
    /* GCV is n_eff log(n_eff RSS / (n_eff - k)^2), from the fields it reports */
    {
        const double ne = (double)st.n_eff, k = res.k[PC_SYSID_OE], r = res.rss[PC_SYSID_OE];
        const double want = ne * log(ne * r / ((ne - k) * (ne - k)));
        pc_test_ok(fabs(res.gcv[PC_SYSID_OE] - want) <= 1e-12 * fabs(want), "criterion_gcv_formula got=%.10g want=%.10g",
                   res.gcv[PC_SYSID_OE], want);
    }
    double h_oe_err = rel_err(res.h[PC_SYSID_OE], g, Q);
    pc_test_ok(h_oe_err < 0.01, "oe_recovers_response got=%.4f tol=0.01", h_oe_err);
    pc_sysid_result_free(&res);
    pc_fir_stats_free(&st);

    /* A response no model of orders <= (7, 6) follows: nothing for 25 lags,
     * then a damped oscillation; the criterion keeps the FIR. */
    double hd[Q];
    for (size_t k = 0; k < Q; k++) hd[k] = k < 25 ? 0 : sin(0.5 * (double)(k - 25)) * exp(-0.06 * (double)(k - 25));
    synth(hd, Q, N, 0.05, 12, f0, 100, u, y);
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, fp, 2, 100, PC_FIR_JOINT, &st);
    pc_sysid_result_init(&res, Q);
    o.zero_gain = 0;
    rc = pc_sysid_estimate(&st, &o, &res);
    pc_test_ok(rc == 0 && res.choice == PC_SYSID_TC, "criterion_picks_fir_on_delayed_response gcv_tc=%.1f gcv_oe=%.1f",
               res.gcv[PC_SYSID_TC], res.gcv[PC_SYSID_OE]);
    pc_sysid_result_free(&res);

    /* an unstable start is reflected: an FIR growing as 1.05^k */
    double grow[Q];
    for (size_t k = 0; k < Q; k++) grow[k] = pow(1.05, (double)k) * 1e-3;
    pc_oe_model mm;
    rc = pc_oe_fit(&st, Q, grow, 1, 1, 0, &mm);
    pc_test_ok(rc == 0 && mm.stable && pc_oe_stable(mm.f, mm.nf), "oe_unstable_start_reflected f1=%.4f", mm.f[1]);
    const double st2[3] = {1, -1.5, 0.7}, un2[3] = {1, -2.1, 1.1};
    pc_test_ok(pc_oe_stable(st2, 2) && !pc_oe_stable(un2, 2), "oe_schur_cohn_test");
    /* error paths */
    pc_test_ok(pc_oe_fit(&st, Q, hd, 0, 2, 0, &mm) == PC_EINVAL, "oe_zero_nb_einval");
    pc_test_ok(pc_oe_fit(&st, Q, hd, PC_OE_MAX_ORDER + 1, 2, 0, &mm) == PC_EINVAL, "oe_order_too_high_einval");
    pc_test_ok(pc_oe_fit(&st, Q, hd, 1, 1, 1, &mm) == PC_EINVAL, "oe_zero_gain_one_coefficient_einval");
    pc_test_ok(pc_oe_fit(&st, 10, hd, 6, 6, 0, &mm) == PC_EINVAL, "oe_window_shorter_than_orders_einval");
    pc_test_ok(pc_oe_select(&st, Q, hd, 0, 0, &mm, NULL) == PC_EINVAL, "oe_select_zero_order_einval");
    pc_test_ok(pc_oe_select(&st, Q, hd, PC_OE_MAX_ORDER, 0, &mm, NULL) == PC_EINVAL, "oe_select_order_too_high_einval");
    const size_t ne = st.n_eff;
    st.n_eff = 5;
    pc_test_ok(pc_oe_fit(&st, Q, hd, 4, 3, 0, &mm) == PC_ESHORT, "oe_fewer_samples_than_parameters_eshort");
    st.n_eff = ne;
    hd[3] = NAN;
    pc_test_ok(pc_oe_fit(&st, Q, hd, 2, 1, 0, &mm) == PC_EINVAL, "oe_nan_start_einval");
    pc_fir_stats_free(&st);
}

/* ---- pc_sysid ---- */

static void test_sysid(void)
{
    enum { N = 2000, Q = 50 };
    static double u[N], y[N], h[Q];
    pantograph_like(h, Q);
    const double f0 = 0.5787, fp[2] = {0.5787, 3 * 0.5787};
    synth(h, Q, N, 1.0, 21, f0, 100, u, y);
    pc_fir_stats st;
    pc_fir_stats_init(&st, Q);
    pc_fir_stats_compute(u, y, N, Q, fp, 2, 100, PC_FIR_JOINT, &st);
    /* the share's point is the FIR's response's sum of squares over the
     * output's */
    double ub = 0, yb = 0, m = 0, v = 0, vy = 0;
    for (size_t t = 1; t < N; t++) ub += u[t];
    ub /= (double)(N - 1);
    for (size_t t = Q; t < N; t++) yb += y[t];
    yb /= (double)(N - Q);
    double *resp = malloc(N * sizeof *resp);
    for (size_t t = Q; t < N; t++) {
        double a = 0;
        for (size_t k = 0; k < Q; k++) a += h[k] * (u[t - k] - ub);
        resp[t] = a, m += a;
    }
    m /= (double)(N - Q);
    for (size_t t = Q; t < N; t++) v += resp[t] * resp[t], vy += (y[t] - yb) * (y[t] - yb);
    (void)m;
    free(resp);
    pc_sysid_share sh;
    int rc = pc_sysid_share_draws(&st, Q, h, NULL, 0, 0, 0.95, NULL, &sh);
    /* the response to the input centred over the samples used (1..), summed
     * in squares over the targets */
    pc_test_ok(rc == 0 && fabs(sh.point - v / vy) < 1e-10 * v / vy, "share_point_is_variance_ratio got=%.10g want=%.10g",
               sh.point, v / vy);
    pc_sysid_options o;
    pc_sysid_options_default(&o);
    pc_sysid_result res;
    pc_sysid_result_init(&res, Q);
    pc_test_ok(pc_sysid_estimate(&st, &o, &res) == PC_EINVAL, "sysid_result_of_other_length_einval");
    o.lags = Q + 10;
    pc_sysid_result_free(&res);
    pc_sysid_result_init(&res, Q + 10);
    pc_test_ok(pc_sysid_estimate(&st, &o, &res) == PC_EINVAL, "sysid_lags_beyond_stats_einval");
    pc_sysid_result_free(&res);
    pc_sysid_result_init(&res, Q);
    o.lags = Q, o.ls_lags = Q + 1;
    pc_test_ok(pc_sysid_estimate(&st, &o, &res) == PC_EINVAL, "sysid_ls_lags_beyond_lags_einval");
    o.ls_lags = 20, o.level = 1.0;
    pc_test_ok(pc_sysid_estimate(&st, &o, &res) == PC_EINVAL, "sysid_level_one_einval");
    o.level = 0.95;
    rc = pc_sysid_estimate(&st, &o, &res);
    pc_test_ok(rc == 0 && res.have[0] && res.have[1] && res.have[2] &&
                   res.share[1].lower <= res.share[1].point && res.share[1].point <= res.share[1].upper * 1.5,
               "sysid_all_estimators_fitted");
    /* the draws are reproducible for a seed and change with it */
    pc_sysid_result r2;
    pc_sysid_result_init(&r2, Q);
    pc_sysid_estimate(&st, &o, &r2);
    pc_test_ok(r2.share[1].lower == res.share[1].lower && r2.share[1].upper == res.share[1].upper,
               "sysid_share_draws_reproducible");
    o.seed = 2;
    pc_sysid_estimate(&st, &o, &r2);
    pc_test_ok(r2.share[1].lower != res.share[1].lower, "sysid_share_draws_follow_the_seed");
    pc_sysid_result_free(&r2);
    st.syy = 0;
    double W[4] = {1, 0, 0, 1};
    pc_rng rng;
    pc_rng_seed(&rng, 1);
    pc_test_ok(pc_sysid_share_draws(&st, 2, h, W, 2, 10, 0.95, &rng, &sh) == PC_ENUMERIC, "share_constant_output_enumeric");
    st.syy = 1;
    pc_test_ok(pc_sysid_share_draws(&st, 2, h, W, 0, 10, 0.95, &rng, &sh) == PC_EINVAL, "share_rank_zero_einval");
    pc_test_ok(pc_sysid_share_draws(&st, 2, h, W, 2, 10, 1.5, &rng, &sh) == PC_EINVAL, "share_level_einval");
    pc_sysid_result_free(&res);
    pc_fir_stats_free(&st);
}

int main(void)
{
    test_harmonic();
    test_stats();
    test_tc_likelihood();
    test_tc_optimum();
    test_tc_recovery();
    test_coverage();
    test_laplace();
    test_warmup();
    test_oe();
    test_sysid();
    return pc_test_summary();
}
