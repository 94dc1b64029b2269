/* test_narx.c -- the one-step predictor interface of pc_narx.h and what is
 * built on it: one-step / k-step / free-run prediction against recursions
 * written out here, the free-run Jacobian against central differences, the
 * multi-record fits of pc_fit.h against their single-series forms (bit for
 * bit) and against rows built by hand (no delay line crosses a record), free-run
 * training (never worse than its start), and the fit percentage. */
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_metrics.h"
#include "pc_narx.h"
#include "pc_nn.h"
#include "pc_rng.h"
#include "pc_tdl.h"
#include "pc_test.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Central-difference step and the relative tolerance it allows: the error of
 * a central difference is O(h^2) times the third derivative (about 1e-10 at
 * h = 1e-5 for these weights), rounding O(eps/h) (about 1e-11). */
#define FD_STEP 1e-5
#define FD_RTOL 1e-6

enum { NS = 40 };

static double max_absdiff(const double *a, const double *b, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static double max_abs(const double *a, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++) m = fmax(m, fabs(a[i]));
    return m;
}

/* A series with some memory, so that feedback matters. */
static void series(double *u, double *y, size_t n, uint64_t seed)
{
    pc_rng r;
    pc_rng_seed(&r, seed);
    double y1 = 0.4;
    for (size_t t = 0; t < n; t++) {
        u[t] = pc_rng_uniform(&r);
        y[t] = 0.3 + 0.55 * (y1 - 0.3) + 0.35 * u[t] + 0.02 * pc_rng_gauss(&r);
        y1 = y[t];
    }
}

/* ---- pc_tdl_row_fed ---- */
static void test_row_fed(void)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 2, 3);
    double u[10], y[10], fed[10], x[7];
    for (int i = 0; i < 10; i++) u[i] = 1.5 + i, y[i] = 20.25 + i, fed[i] = -3.5 - i;
    /* t = 6, own outputs from 5: y(5) <- fed[0]; y(4), y(3) measured */
    pc_tdl_row_fed(&tdl, u, y, fed, 5, 6, x);
    pc_test_ok(x[0] == u[6] && x[1] == u[5] && x[2] == u[4] && x[3] == fed[0] && x[4] == y[4] &&
                   x[5] == y[3],
               "tdl_row_fed_mixes_own_and_measured");
    pc_tdl_row_fed(&tdl, u, y, fed, 7, 6, x); /* t_fed after t: all measured */
    double ref[6];
    pc_tdl_row(&tdl, u, y, 6, ref);
    pc_test_ok(memcmp(x, ref, 6 * sizeof *x) == 0, "tdl_row_fed_equals_row_before_t_fed");
}

/* ---- one-step, k-step, free run ---- */
static void test_simulate(void)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 2, 3);
    pc_nn net;
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), 4, 2.0);
    pc_narx_predictor p;
    pc_narx_predictor_nn(&p, &net);
    double u[NS], y[NS], w[64], a[NS], b[NS], work[64];
    series(u, y, NS, 2385);
    pc_rng rng;
    pc_rng_seed(&rng, 17);
    pc_nn_init_uniform(&net, w, 0.7, &rng);
    const size_t t0 = 5, n = NS - t0;
    pc_test_ok(pc_narx_sim_worklen(&p, 4, n) == p.n_in + 4 && pc_narx_sim_worklen(&p, 0, n) == p.n_in,
               "narx_sim_worklen");
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, 1, work, a);
    pc_narx_predict(&net, w, &tdl, u, y, NS, t0, n, work, b);
    pc_test_ok(memcmp(a, b, n * sizeof *a) == 0, "narx_simulate_h1_is_predict_bitwise");
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, PC_NARX_FREERUN, work, a);
    pc_narx_freerun(&net, w, &tdl, u, y, NS, t0, n, work, b);
    pc_test_ok(memcmp(a, b, n * sizeof *a) == 0, "narx_simulate_freerun_is_freerun_bitwise");
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, n, work, b);
    pc_test_ok(memcmp(a, b, n * sizeof *a) == 0, "narx_kstep_k_ge_n_is_freerun_bitwise");
    /* K = 3 written out: yhat(t) from the chain started at max(t0, t-2), with
     * the measured y before the chain start. */
    const size_t K = 3;
    double ref[NS];
    for (size_t k = 0; k < n; k++) {
        const size_t t = t0 + k, s = t >= t0 + K - 1 ? t - K + 1 : t0;
        double yh[NS];
        memcpy(yh, y, sizeof yh);
        for (size_t i = s; i <= t; i++) {
            double x[6];
            pc_tdl_row(&tdl, u, yh, i, x);
            yh[i] = pc_nn_forward(&net, w, x, NULL);
        }
        ref[k] = yh[t];
    }
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, K, work, a);
    pc_test_ok(memcmp(a, ref, n * sizeof *a) == 0, "narx_kstep3_equals_written_chain_bitwise");
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, 1, work, b);
    pc_test_ok(a[0] == b[0] && a[1] != b[1], "narx_kstep_first_target_one_step_then_own_outputs");
    /* the free run reads y only before t0 */
    double y2[NS];
    memcpy(y2, y, sizeof y2);
    for (size_t t = t0; t < NS; t++) y2[t] = 1e300;
    pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n, PC_NARX_FREERUN, work, a);
    pc_narx_simulate(&p, w, &tdl, u, y2, NS, t0, n, PC_NARX_FREERUN, work, b);
    pc_test_ok(memcmp(a, b, n * sizeof *a) == 0, "narx_freerun_reads_only_the_history");
    /* ARX: the predictor is pc_fit_arx_predict's arithmetic */
    pc_narx_predictor pa;
    pc_narx_predictor_arx(&pa, &tdl);
    double beta[7] = {0.31, -0.12, 0.07, 0.52, -0.21, 0.09, 0.143};
    pc_narx_simulate(&pa, beta, &tdl, u, y, NS, t0, n, 1, work, a);
    pc_fit_arx_predict(&tdl, beta, u, y, NS, t0, n, b);
    pc_test_ok(pa.n_param == 7 && memcmp(a, b, n * sizeof *a) == 0, "arx_predictor_is_arx_predict_bitwise");
    /* errors */
    pc_test_ok(pc_narx_simulate(&p, w, &tdl, u, y, NS, 2, n, 1, work, a) == PC_ESHORT, "narx_simulate_err_short_history");
    pc_test_ok(pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, n + 1, 1, work, a) == PC_ESHORT, "narx_simulate_err_past_end");
    pc_test_ok(pc_narx_simulate(&p, w, &tdl, u, NULL, NS, t0, n, 1, work, a) == PC_EINVAL, "narx_simulate_err_null_y");
    pc_test_ok(pc_narx_simulate(&p, w, &tdl, u, y, NS, t0, 0, 1, work, a) == PC_EINVAL, "narx_simulate_err_zero_targets");
    pc_tdl other;
    pc_tdl_init(&other, 0, 2, 2);
    pc_test_ok(pc_narx_simulate(&p, w, &other, u, y, NS, t0, n, 1, work, a) == PC_EINVAL, "narx_simulate_err_width");
}

/* ---- the free-run Jacobian against central differences ---- */
static void jac_fd(const pc_narx_predictor *p, double *w, const pc_tdl *tdl, const char *name)
{
    double u[NS], y[NS];
    series(u, y, NS, 4711);
    const size_t t0 = 4, n = NS - t0, P = p->n_param;
    double *J = malloc(n * P * sizeof *J), *Jfd = malloc(n * P * sizeof *Jfd);
    double out[NS], o2[NS], op[NS], om[NS], work[128];
    pc_narx_freerun_jacobian(p, w, tdl, u, y, NS, t0, n, work, out, J);
    pc_narx_simulate(p, w, tdl, u, y, NS, t0, n, PC_NARX_FREERUN, work, o2);
    char nm[96];
    snprintf(nm, sizeof nm, "%s_freerun_jacobian_outputs_equal_simulation_bitwise", name);
    pc_test_ok(memcmp(out, o2, n * sizeof *out) == 0, "%s", nm);
    for (size_t j = 0; j < P; j++) {
        double w0 = w[j];
        w[j] = w0 + FD_STEP;
        pc_narx_simulate(p, w, tdl, u, y, NS, t0, n, PC_NARX_FREERUN, work, op);
        w[j] = w0 - FD_STEP;
        pc_narx_simulate(p, w, tdl, u, y, NS, t0, n, PC_NARX_FREERUN, work, om);
        w[j] = w0;
        for (size_t k = 0; k < n; k++) Jfd[k * P + j] = (op[k] - om[k]) / (2 * FD_STEP);
    }
    snprintf(nm, sizeof nm, "%s_freerun_jacobian_fd_relerr", name);
    pc_test_range(max_absdiff(J, Jfd, n * P) / max_abs(Jfd, n * P), 0.0, FD_RTOL, nm);
    /* the recurrence matters: the static (one-step) Jacobian differs late in the run */
    double *Js = malloc(n * P * sizeof *Js);
    for (size_t k = 0; k < n; k++) {
        double x[16];
        pc_tdl_row_fed(tdl, u, y, out, t0, t0 + k, x);
        p->grad(p, w, x, work, Js + k * P, NULL);
    }
    snprintf(nm, sizeof nm, "%s_freerun_jacobian_carries_feedback", name);
    pc_test_ok(max_absdiff(J + (n - 1) * P, Js + (n - 1) * P, P) > 1e-6 &&
                   max_absdiff(J, Js, P) == 0.0,
               "%s", nm);
    free(J), free(Jfd), free(Js);
}

static void test_jacobian(void)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 2, 3);
    pc_nn net;
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), 3, 2.0);
    pc_narx_predictor p;
    pc_narx_predictor_nn(&p, &net);
    double w[64];
    pc_rng rng;
    pc_rng_seed(&rng, 99);
    pc_nn_init_uniform(&net, w, 0.8, &rng);
    jac_fd(&p, w, &tdl, "nn");
    pc_narx_predictor pa;
    pc_narx_predictor_arx(&pa, &tdl);
    double beta[7] = {0.21, -0.13, 0.05, 0.48, -0.22, 0.11, 0.137};
    jac_fd(&pa, beta, &tdl, "arx");
    /* dg/dx of the network against central differences */
    double x[6] = {0.23, 0.71, 0.45, 0.38, 0.62, 0.19}, gx[6], gfd[6], s[3];
    p.grad(&p, w, x, s, NULL, gx);
    for (int i = 0; i < 6; i++) {
        double x0 = x[i];
        x[i] = x0 + FD_STEP;
        double a = p.eval(&p, w, x);
        x[i] = x0 - FD_STEP;
        double b = p.eval(&p, w, x);
        x[i] = x0;
        gfd[i] = (a - b) / (2 * FD_STEP);
    }
    pc_test_range(max_absdiff(gx, gfd, 6) / max_abs(gfd, 6), 0.0, FD_RTOL, "nn_regressor_gradient_fd_relerr");
}

/* ---- multi-record fits ---- */
static void test_segments(void)
{
    enum { N1 = 60, N2 = 50 };
    double u1[N1], y1[N1], u2[N2], y2[N2];
    series(u1, y1, N1, 11);
    series(u2, y2, N2, 12);
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 2, 2);
    const size_t t0 = 2, nc = pc_tdl_ncols(&tdl);
    pc_narx_segment seg[2] = {{u1, y1, N1, t0, N1 - t0}, {u2, y2, N2, t0, N2 - t0}};
    pc_test_ok(pc_fit_segments_total(seg, 2) == N1 + N2 - 2 * t0, "segments_total");
    /* ARX on one segment is the single-series fit, bit for bit */
    double b1[6], b2[6];
    pc_fit_arx_ls(&tdl, u1, y1, N1, t0, N1 - t0, b1);
    pc_fit_arx_ls_segments(&tdl, seg, 1, b2);
    pc_test_ok(memcmp(b1, b2, sizeof b1) == 0, "arx_one_segment_is_single_series_bitwise");
    /* two segments: the fit on the two records' rows, none across the seam */
    const size_t nr = N1 + N2 - 2 * t0;
    double *X = malloc(nr * nc * sizeof *X), *d = malloc(nr * sizeof *d);
    pc_tdl_build(&tdl, u1, y1, N1, t0, N1 - t0, X, d);
    pc_tdl_build(&tdl, u2, y2, N2, t0, N2 - t0, X + (N1 - t0) * nc, d + N1 - t0);
    /* the least-squares solution on exactly these rows: the residual is
     * orthogonal to every column (the normal equations; 1e-10 is far above
     * the rounding of 110 rows of O(1) values) */
    pc_fit_arx_ls_segments(&tdl, seg, 2, b2);
    double g[6] = {0};
    for (size_t k = 0; k < nr; k++) {
        double e = b2[nc] - d[k];
        for (size_t j = 0; j < nc; j++) e += b2[j] * X[k * nc + j];
        for (size_t j = 0; j < nc; j++) g[j] += e * X[k * nc + j];
        g[nc] += e;
    }
    pc_test_range(max_abs(g, 6), 0.0, 1e-10, "arx_two_segments_normal_equations");
    /* NARX-R on one segment equals the single-series fit, bit for bit */
    pc_nn net;
    pc_nn_shape(&net, nc, 3, 2.0);
    const size_t P = pc_nn_nparam(&net);
    double wa[32], wb[32];
    pc_rng rng;
    pc_rng_seed(&rng, 5);
    pc_nn_init_nw(&net, wa, 0, 1, &rng);
    memcpy(wb, wa, sizeof wa);
    pc_sgdreg_param sp;
    pc_sgdreg_param_default(&sp);
    sp.epochs = 20;
    pc_fit_narx_sgdreg(&net, &tdl, u1, y1, N1, t0, N1 - t0, &sp, NULL, wa, NULL);
    pc_fit_narx_sgdreg_segments(&net, &tdl, seg, 1, &sp, NULL, wb, NULL);
    pc_test_ok(memcmp(wa, wb, P * sizeof *wa) == 0, "narx_sgdreg_one_segment_is_single_series_bitwise");
    /* split */
    pc_narx_segment f[2], v[2];
    pc_test_ok(pc_fit_segments_split(seg, 2, 0.8, f, v) == PC_OK && f[0].n == 46 && v[0].t0 == 48 &&
                   v[0].n == 12 && f[1].n + v[1].n == seg[1].n,
               "segments_split_80_20");
    pc_test_ok(pc_fit_segments_split(seg, 2, 1.0, f, v) == PC_EINVAL, "segments_split_err_fraction");
    pc_narx_segment tiny = {u1, y1, N1, t0, 1};
    pc_test_ok(pc_fit_segments_split(&tiny, 1, 0.8, f, v) == PC_ESHORT, "segments_split_err_short");
    pc_test_ok(pc_fit_arx_ls_segments(&tdl, seg, 0, b2) == PC_EINVAL, "arx_segments_err_none");
    /* the free-run LM callback concatenates per-record free runs */
    pc_narx_predictor p;
    pc_narx_predictor_nn(&p, &net);
    double work[64], out[N1], r[N1 + N2], fr[N1 + N2];
    pc_narx_freerun_ctx ctx = {&p, &tdl, seg, 2, work, out};
    pc_narx_freerun_lm_fn(&ctx, wa, r, NULL);
    pc_narx_simulate(&p, wa, &tdl, u1, y1, N1, t0, N1 - t0, 0, work, fr);
    pc_narx_simulate(&p, wa, &tdl, u2, y2, N2, t0, N2 - t0, 0, work, fr + N1 - t0);
    int ok = 1;
    for (size_t k = 0; k < N1 - t0; k++) ok &= r[k] == fr[k] - y1[t0 + k];
    for (size_t k = 0; k < N2 - t0; k++) ok &= r[N1 - t0 + k] == fr[N1 - t0 + k] - y2[t0 + k];
    pc_test_ok(ok, "freerun_lm_fn_concatenates_records");
    /* free-run training lowers the free-run error and never ends above it */
    double sse0 = 0, sse1 = 0, wt[32];
    for (size_t k = 0; k < nr; k++) sse0 += r[k] * r[k];
    memcpy(wt, wa, sizeof wa);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = 30;
    pc_lm_record rec = {0};
    int rc = pc_fit_freerun_lm(&p, &tdl, seg, 2, NULL, 0, &lp, wt, &rec);
    pc_narx_freerun_lm_fn(&ctx, wt, r, NULL);
    for (size_t k = 0; k < nr; k++) sse1 += r[k] * r[k];
    pc_test_ok(rc == PC_OK && sse1 < sse0, "freerun_lm_lowers_the_freerun_error sse0=%.6g sse1=%.6g", sse0, sse1);
    /* with an early-stopping tail the best validation epoch comes back */
    memcpy(wt, wa, sizeof wa);
    pc_fit_segments_split(seg, 2, 0.8, f, v);
    double vm[31];
    pc_lm_record rv = {0};
    rv.val_mse = vm;
    rc = pc_fit_freerun_lm(&p, &tdl, f, 2, v, 2, &lp, wt, &rv);
    double vmin = INFINITY;
    for (size_t e = 0; e <= rv.n_epochs; e++) vmin = fmin(vmin, vm[e]);
    pc_test_ok(rc == PC_OK && vm[rv.best_epoch] == vmin && vmin <= vm[0], "freerun_lm_early_stopping_best_epoch");
    /* ARX as the predictor: an output-error fit from the equation-error one */
    pc_narx_predictor pa;
    pc_narx_predictor_arx(&pa, &tdl);
    pc_fit_arx_ls_segments(&tdl, seg, 2, b1);
    memcpy(b2, b1, sizeof b1);
    pc_narx_freerun_ctx actx = {&pa, &tdl, seg, 2, work, out};
    pc_narx_freerun_lm_fn(&actx, b1, r, NULL);
    sse0 = 0;
    for (size_t k = 0; k < nr; k++) sse0 += r[k] * r[k];
    rc = pc_fit_freerun_lm(&pa, &tdl, seg, 2, NULL, 0, &lp, b2, NULL);
    pc_narx_freerun_lm_fn(&actx, b2, r, NULL);
    sse1 = 0;
    for (size_t k = 0; k < nr; k++) sse1 += r[k] * r[k];
    pc_test_ok(rc == PC_OK && sse1 <= sse0, "freerun_lm_arx_never_worse sse0=%.6g sse1=%.6g", sse0, sse1);
    free(X), free(d);
}

/* ---- least squares by QR ---- */
static void test_ls(void)
{
    /* Polynomial columns 1, t, ..., t^9 on t in [0, 1]: cond(X) about 1e7, so
     * X'X (cond 1e14) keeps about four digits (the normal equations gave
     * 9e-5) and QR about nine.  The data are exact, d = X b_true: the
     * coefficients come back within 1e-7 relative (QR's bound cond eps =
     * 2e-9, with a margin of 50). */
    enum { N = 200, PP = 10 };
    double X[N * PP], d[N], b[PP], bt[PP];
    for (int j = 0; j < PP; j++) bt[j] = 1.0 + 0.5 * j * (j % 2 ? -1 : 1);
    for (int k = 0; k < N; k++) {
        double t = (double)k / (N - 1), v = 1.0;
        d[k] = 0.0;
        for (int j = 0; j < PP; j++, v *= t) X[k * PP + j] = v, d[k] += bt[j] * v;
    }
    int rc = pc_fit_ls(X, N, PP, d, b);
    double worst = 0.0;
    for (int j = 0; j < PP; j++) worst = fmax(worst, fabs(b[j] - bt[j]) / fabs(bt[j]));
    pc_test_ok(rc == PC_OK && worst <= 1e-7, "ls_qr_ill_conditioned_polynomial rc=%d relerr=%.2g want<=1e-7",
               rc, worst);
    /* a square system is solved exactly (to rounding) */
    double A[4] = {2.0, 1.0, 1.0, 3.0}, rhs[2] = {3.0, 5.0}, x[2];
    rc = pc_fit_ls(A, 2, 2, rhs, x);
    pc_test_ok(rc == PC_OK && fabs(x[0] - 0.8) < 1e-15 && fabs(x[1] - 1.4) < 1e-15,
               "ls_square_system rc=%d x=%.17g,%.17g", rc, x[0], x[1]);
    /* a constant column besides the intercept: rank deficient, refused, beta
     * unchanged */
    double C[N * 3], keep[3] = {7.0, 7.0, 7.0};
    for (int k = 0; k < N; k++) C[k * 3] = (double)k / N, C[k * 3 + 1] = 0.25, C[k * 3 + 2] = 1.0;
    rc = pc_fit_ls(C, N, 3, d, keep);
    pc_test_ok(rc == PC_ENUMERIC && keep[0] == 7.0, "ls_constant_column_refused rc=%d", rc);
    /* columns equal to rounding: refused as well */
    for (int k = 0; k < N; k++) C[k * 3 + 1] = C[k * 3] * (1.0 + 1e-17 * k);
    rc = pc_fit_ls(C, N, 3, d, keep);
    pc_test_ok(rc == PC_ENUMERIC, "ls_collinear_columns_refused rc=%d", rc);
    pc_test_ok(pc_fit_ls(X, 5, PP, d, b) == PC_ESHORT, "ls_err_fewer_rows_than_columns");
}

/* ---- fit percentage ---- */
static void test_fit(void)
{
    const double t[4] = {1, 2, 3, 4}, y[4] = {1.5, 2, 3, 3.5};
    /* ||t - y|| = sqrt(0.5), ||t - mean|| = sqrt(5): fit = 100 (1 - sqrt(0.1)) */
    double f;
    pc_metrics_fit_pct(t, y, 4, &f);
    pc_test_rel(f, 100.0 * (1.0 - sqrt(0.1)), 1e-14, "fit_pct_known");
    pc_metrics_fit_pct(t, t, 4, &f);
    pc_test_abs(f, 100.0, 0.0, "fit_pct_perfect");
    const double m[4] = {2.5, 2.5, 2.5, 2.5};
    pc_metrics_fit_pct(t, m, 4, &f);
    pc_test_abs(f, 0.0, 1e-13, "fit_pct_mean_is_zero");
    pc_test_ok(pc_metrics_fit_pct(m, t, 4, &f) == PC_ENUMERIC, "fit_pct_err_constant_target");
    pc_metrics_summary s;
    pc_metrics_summarise(t, y, 4, 2.5, &s);
    pc_test_rel(s.rmse, 2.5 * sqrt(0.125), 1e-14, "summary_rmse_in_output_unit");
    pc_test_rel(s.nrmse, sqrt(0.125), 1e-14, "summary_nrmse");
    pc_metrics_summarise(t, m, 4, 1.0, &s);
    pc_test_ok(isnan(s.r) && s.n == 4, "summary_r_nan_for_constant_output");
}

int main(void)
{
    test_row_fed();
    test_simulate();
    test_jacobian();
    test_segments();
    test_fit();
    test_ls();
    return pc_test_summary();
}
