/* test_nn.c -- checks of the neural-network core: finite-difference
 * agreement of every gradient and Jacobian, one hand-computed update of eqs.
 * (9)-(12), Levenberg-Marquardt recovery and mu schedule, NARX free-run against the
 * recursion written out, metrics on known answers, determinism, error paths. */
#include "pc_act.h"
#include "pc_err.h"
#include "pc_lm.h"
#include "pc_metrics.h"
#include "pc_narx.h"
#include "pc_nn.h"
#include "pc_rng.h"
#include "pc_sgdreg.h"
#include "pc_tdl.h"
#include "pc_test.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Central-difference step: truncation ~h^2 |f'''| ~ 1e-10 and rounding
 * ~eps/h ~ 1e-11 for outputs of order 1, well inside the 1e-6 criterion. */
#define FD_STEP 1e-5
/* The criterion: relative error of a derivative against central
 * differences, max |analytic - fd| / max |fd| over the whole matrix. */
#define FD_RTOL 1e-6

static double max_abs(const double *a, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++) if (fabs(a[i]) > m) m = fabs(a[i]);
    return m;
}

static double max_absdiff(const double *a, const double *b, size_t n)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++) if (fabs(a[i] - b[i]) > m) m = fabs(a[i] - b[i]);
    return m;
}

/* ---- feed-forward gradient and Jacobian against central differences ---- */
static void test_ff_fd(double lambda)
{
    pc_nn net;
    pc_nn_shape(&net, 5, 4, lambda);
    const size_t P = pc_nn_nparam(&net), N = 7;
    double w[64], X[7 * 5], d[7], hid[4], J[7 * 64], Jfd[7 * 64] = {0}, g[64], gfd[64] = {0}, scratch[64];
    double r[7], rp[7], rm[7];
    pc_rng rng;
    pc_rng_seed(&rng, 20130113);
    pc_nn_init_uniform(&net, w, 1.3, &rng);
    for (size_t k = 0; k < N * 5; k++) X[k] = pc_rng_uniform_range(&rng, -1.2, 1.7);
    for (size_t k = 0; k < N; k++) d[k] = pc_rng_uniform_range(&rng, -0.8, 0.9);
    pc_nn_residual_jacobian(&net, w, X, d, N, hid, r, J);
    pc_nn_grad(&net, w, X, d, N, hid, g, NULL);
    for (size_t p = 0; p < P; p++) {
        double w0 = w[p], ep, em;
        w[p] = w0 + FD_STEP;
        pc_nn_residual_jacobian(&net, w, X, d, N, hid, rp, NULL);
        pc_nn_grad(&net, w, X, d, N, hid, scratch, &ep);
        w[p] = w0 - FD_STEP;
        pc_nn_residual_jacobian(&net, w, X, d, N, hid, rm, NULL);
        pc_nn_grad(&net, w, X, d, N, hid, scratch, &em);
        w[p] = w0;
        for (size_t k = 0; k < N; k++) Jfd[k * P + p] = (rp[k] - rm[k]) / (2 * FD_STEP);
        gfd[p] = (ep - em) / (2 * FD_STEP); /* d(SSE/2)/dw_p */
    }
    double jerr = max_absdiff(J, Jfd, N * P) / max_abs(Jfd, N * P);
    double gerr = max_absdiff(g, gfd, P) / max_abs(gfd, P);
    pc_test_range(jerr, 0.0, FD_RTOL, lambda == 2.0 ? "ff_jacobian_fd_relerr_lambda2"
                                                    : "ff_jacobian_fd_relerr_lambda1.7");
    pc_test_range(gerr, 0.0, FD_RTOL, lambda == 2.0 ? "ff_gradient_fd_relerr_lambda2"
                                                    : "ff_gradient_fd_relerr_lambda1.7");
    /* the residual is y - d */
    pc_test_abs(r[3], pc_nn_forward(&net, w, X + 15, NULL) - d[3], 0.0,
                lambda == 2.0 ? "ff_residual_is_y_minus_d_lambda2"
                              : "ff_residual_is_y_minus_d_lambda1.7");
}

/* ---- NARX one-step-ahead Jacobian against central differences ---- */
static void test_narx_fd(void)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 3, 2);
    pc_nn net;
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), 3, 2.0);
    enum { NS = 20 };
    const size_t P = pc_nn_nparam(&net), t0 = 3, n = NS - 3;
    double u[NS], y[NS], w[32], X[NS * 6], d[NS], hid[3], r[NS], J[NS * 32];
    double Jfd[NS * 32] = {0}, op[NS], om[NS], row[6];
    pc_rng rng;
    pc_rng_seed(&rng, 4711);
    for (size_t t = 0; t < NS; t++) {
        u[t] = pc_rng_uniform_range(&rng, 0, 1);
        y[t] = pc_rng_uniform_range(&rng, 0, 1);
    }
    pc_nn_init_uniform(&net, w, 0.9, &rng);
    pc_tdl_build(&tdl, u, y, NS, t0, n, X, d);
    pc_nn_residual_jacobian(&net, w, X, d, n, hid, r, J);
    for (size_t p = 0; p < P; p++) {
        double w0 = w[p];
        w[p] = w0 + FD_STEP;
        pc_narx_predict(&net, w, &tdl, u, y, NS, t0, n, row, op);
        w[p] = w0 - FD_STEP;
        pc_narx_predict(&net, w, &tdl, u, y, NS, t0, n, row, om);
        w[p] = w0;
        for (size_t k = 0; k < n; k++) Jfd[k * P + p] = (op[k] - om[k]) / (2 * FD_STEP);
    }
    pc_test_range(max_absdiff(J, Jfd, n * P) / max_abs(Jfd, n * P), 0.0, FD_RTOL,
                  "narx_jacobian_fd_relerr");
    /* column order: u(t), u(t-1), u(t-2), u(t-3), y(t-1), y(t-2) */
    pc_test_ok(X[2 * 6 + 0] == u[5] && X[2 * 6 + 3] == u[2] && X[2 * 6 + 4] == y[4] &&
                   X[2 * 6 + 5] == y[3] && d[2] == y[5],
               "tdl_column_order");
    pc_tdl tdl1;
    pc_tdl_init(&tdl1, 1, 2, 0);
    double x1[2];
    pc_tdl_row(&tdl1, u, NULL, 7, x1);
    pc_test_ok(pc_tdl_ncols(&tdl1) == 2 && x1[0] == u[6] && x1[1] == u[5],
               "tdl_delays_1_to_R_no_feedback");
}

/* ---- one hand-computed update of eqs. (9)-(12), 2-2-1, lambda = 2 ---- */
static void test_sgd_hand(void)
{
    /* weights, written out: W1 = [[0.31,-0.47],[0.23,0.59]], b1 = [0.11,-0.07],
     * w2 = [0.83,-0.61], b2 = 0.05; sample x = (0.72, -0.38), d = 0.47 */
    const double w11 = 0.31, w12 = -0.47, w21 = 0.23, w22 = 0.59;
    const double b1 = 0.11, b2h = -0.07, v1 = 0.83, v2 = -0.61, c = 0.05;
    const double x1 = 0.72, x2 = -0.38, dd = 0.47;
    const double gamma = 0.3, eta = 0.2, lam = 2.0;
    const double Nw = 6.0; /* 4 input weights + 2 output weights; biases not counted */
    double h1 = 2.0 / (1.0 + exp(-lam * (w11 * x1 + w12 * x2 + b1))) - 1.0;
    double h2 = 2.0 / (1.0 + exp(-lam * (w21 * x1 + w22 * x2 + b2h))) - 1.0;
    double y = v1 * h1 + v2 * h2 + c;
    double e = dd - y;
    double reg = 2.0 * gamma / Nw;
    /* eq. (9) */
    double dv1 = -(1 - gamma) * e * h1 + reg * v1;
    double dv2 = -(1 - gamma) * e * h2 + reg * v2;
    /* eq. (10) */
    double dw11 = -(1 - gamma) * (lam / 2) * e * v1 * (1 - h1 * h1) * x1 + reg * w11;
    double dw12 = -(1 - gamma) * (lam / 2) * e * v1 * (1 - h1 * h1) * x2 + reg * w12;
    double dw21 = -(1 - gamma) * (lam / 2) * e * v2 * (1 - h2 * h2) * x1 + reg * w21;
    double dw22 = -(1 - gamma) * (lam / 2) * e * v2 * (1 - h2 * h2) * x2 + reg * w22;
    /* thresholds: data term only */
    double db1 = -(1 - gamma) * (lam / 2) * e * v1 * (1 - h1 * h1);
    double db2 = -(1 - gamma) * (lam / 2) * e * v2 * (1 - h2 * h2);
    double dc = -(1 - gamma) * e;
    double want[9] = {w11 - eta * dw11, w12 - eta * dw12, w21 - eta * dw21,
                      w22 - eta * dw22, b1 - eta * db1, b2h - eta * db2,
                      v1 - eta * dv1, v2 - eta * dv2, c - eta * dc};
    double w[9] = {w11, w12, w21, w22, b1, b2h, v1, v2, c};
    double X[2] = {x1, x2}, D[1] = {dd}, rm[1];
    pc_nn net;
    pc_nn_shape(&net, 2, 2, lam);
    pc_test_ok(pc_nn_nweight(&net) == 6, "sgd_Nw_counts_weights_only");
    pc_sgdreg_param p = {.gamma = gamma, .eta = eta, .epochs = 1, .shuffle = 0};
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(2, 2, 1);
    int rc = pc_sgdreg_train(&net, w, X, D, 1, &p, NULL, ws, rm);
    pc_test_ok(rc == PC_OK, "sgd_hand_rc");
    static const char *names[9] = {"w11", "w12", "w21", "w22", "b1", "b2", "w1out",
                                   "w2out", "bout"};
    char nm[64];
    /* the library rearranges w - eta*dw as decay*w + step: a few ulps apart */
    for (int i = 0; i < 9; i++) {
        snprintf(nm, sizeof nm, "sgd_hand_update_%s", names[i]);
        pc_test_abs(w[i], want[i], 1e-15, nm);
    }
    /* the gamma terms matter here: without them w11 would differ by eta*reg*w11 */
    pc_test_ok(fabs((w11 - eta * (dw11 - reg * w11)) - w[0]) > 1e-4,
               "sgd_hand_gamma_term_visible");
    /* the epoch RMSE is after the update */
    double y1 = pc_nn_forward(&net, w, X, NULL);
    pc_test_abs(rm[0], fabs(dd - y1), 1e-15, "sgd_hand_epoch_rmse_after_update");
    pc_sgdreg_workspace_free(ws);
}

/* ---- several samples and epochs against eqs. (9)-(12) written as plain loops
 * (the library fuses the next sample's forward pass into the update sweep and
 * works on its own transposed, padded copy of the weights) ---- */
/* The plain loops use libm's tanh and sum the net input in one sequential sum;
 * the library uses pc_act_eval and four partial sums: a few ulps per operation,
 * amplified a little over the samples, far inside 1e-13 for these sizes. */
#define SGD_REF_TOL 1e-13
static double sgd_reference_err(size_t NI, size_t NH, size_t N, size_t EP, uint64_t seed)
{
    pc_nn net;
    pc_nn_shape(&net, NI, NH, 2.0);
    const size_t P = pc_nn_nparam(&net);
    double *w = malloc(P * sizeof *w), *v = malloc(P * sizeof *v), *old = malloc(P * sizeof *old);
    double *X = malloc(N * NI * sizeof *X), *d = malloc(N * sizeof *d), *h = malloc(NH * sizeof *h);
    pc_rng rng;
    pc_rng_seed(&rng, seed);
    pc_nn_init_uniform(&net, w, 0.9, &rng);
    memcpy(v, w, P * sizeof *w);
    for (size_t k = 0; k < N * NI; k++) X[k] = pc_rng_uniform(&rng);
    for (size_t k = 0; k < N; k++) d[k] = pc_rng_uniform(&rng);
    const double gamma = 0.2, eta = 0.3, Nw = (double)(NH * NI + NH);
    for (size_t ep = 0; ep < EP; ep++)
        for (size_t k = 0; k < N; k++) {
            const double *x = X + k * NI;
            double y = v[NH * NI + 2 * NH];
            for (size_t j = 0; j < NH; j++) {
                double a = v[NH * NI + j];
                for (size_t i = 0; i < NI; i++) a += v[j * NI + i] * x[i];
                h[j] = tanh(a);
                y += v[NH * NI + NH + j] * h[j];
            }
            double e = d[k] - y;
            memcpy(old, v, P * sizeof *v);
            for (size_t j = 0; j < NH; j++) {
                double wjk = old[NH * NI + NH + j];
                for (size_t i = 0; i < NI; i++)
                    v[j * NI + i] -= eta * (-(1 - gamma) * e * wjk * (1 - h[j] * h[j]) * x[i] +
                                            2 * gamma / Nw * old[j * NI + i]);
                v[NH * NI + j] -= eta * (-(1 - gamma) * e * wjk * (1 - h[j] * h[j]));
                v[NH * NI + NH + j] -= eta * (-(1 - gamma) * e * h[j] + 2 * gamma / Nw * wjk);
            }
            v[NH * NI + 2 * NH] -= eta * (-(1 - gamma) * e);
        }
    pc_sgdreg_param p = {.gamma = gamma, .eta = eta, .epochs = EP, .shuffle = 0};
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(NI, NH, N);
    int rc = pc_sgdreg_train(&net, w, X, d, N, &p, NULL, ws, NULL);
    double err = rc == PC_OK ? max_absdiff(w, v, P) : INFINITY;
    pc_sgdreg_workspace_free(ws);
    free(w); free(v); free(old); free(X); free(d); free(h);
    return err;
}

static void test_sgd_reference(void)
{
    pc_test_abs(sgd_reference_err(3, 2, 5, 3, 6021), 0.0, SGD_REF_TOL,
                "sgd_5_samples_3_epochs_equal_plain_loops");
    /* sizes that exercise the trainer's remainders: inputs not a multiple of 4
     * (tail of the dot product), hidden nodes not a multiple of 4 (padding
     * lanes) and exactly 4 (no padding), more than one block of hidden nodes */
    pc_test_abs(sgd_reference_err(7, 5, 9, 4, 7411), 0.0, SGD_REF_TOL,
                "sgd_7in_5hid_equal_plain_loops");
    pc_test_abs(sgd_reference_err(9, 4, 6, 3, 7412), 0.0, SGD_REF_TOL,
                "sgd_9in_4hid_equal_plain_loops");
    pc_test_abs(sgd_reference_err(13, 9, 8, 2, 7413), 0.0, SGD_REF_TOL,
                "sgd_13in_9hid_equal_plain_loops");
}

/* ---- the trainer's forward passes are pc_nn_forward's, bit for bit; the two
 * code variants (AVX2, baseline) give the same bits ---- */
static void test_sgd_bits(void)
{
    enum { NI = 23, NH = 17, N = 101, EP = 6 };
    pc_nn net;
    pc_nn_shape(&net, NI, NH, 2.0);
    const size_t P = pc_nn_nparam(&net);
    double w0[NH * NI + 2 * NH + 1], wa[sizeof w0 / sizeof *w0], wb[sizeof w0 / sizeof *w0];
    double X[N * NI], d[N], rma[EP], rmb[EP];
    pc_rng rng, ra, rb;
    pc_rng_seed(&rng, 90210);
    pc_nn_init_nw(&net, w0, 0.0, 1.0, &rng);
    for (size_t k = 0; k < N * NI; k++) X[k] = pc_rng_uniform(&rng);
    for (size_t k = 0; k < N; k++) d[k] = 0.2 + 0.6 * X[k * NI] * X[k * NI + 5] + 0.01 * pc_rng_gauss(&rng);
    pc_sgdreg_param p = {.gamma = 0.1, .eta = 0.02, .epochs = EP, .shuffle = 1};
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(NI, NH, N);
    /* the per-epoch RMSE equals the RMSE pc_nn_forward gives on the weights */
    memcpy(wa, w0, sizeof w0);
    pc_rng_seed(&ra, 5);
    pc_sgdreg_train(&net, wa, X, d, N, &p, &ra, ws, rma);
    double s2 = 0.0;
    for (size_t k = 0; k < N; k++) {
        double e = d[k] - pc_nn_forward(&net, wa, X + k * NI, NULL);
        s2 += e * e;
    }
    double rm_fwd = sqrt(s2 / (double)N);
    pc_test_ok(rm_fwd == rma[EP - 1], "sgd_rmse_record_is_pc_nn_forward_bitwise got=%.17g want=%.17g",
               rma[EP - 1], rm_fwd);
    /* AVX2 against baseline, shuffled, with the RMSE record */
    if (pc_sgdreg_variant_available(PC_SGDREG_AVX2)) {
        memcpy(wa, w0, sizeof w0);
        memcpy(wb, w0, sizeof w0);
        pc_rng_seed(&ra, 6);
        pc_rng_seed(&rb, 6);
        int rc = pc_sgdreg_train_variant(PC_SGDREG_AVX2, &net, wa, X, d, N, &p, &ra, ws, rma);
        rc |= pc_sgdreg_train_variant(PC_SGDREG_BASELINE, &net, wb, X, d, N, &p, &rb, ws, rmb);
        size_t ndiff = 0;
        for (size_t q = 0; q < P; q++) ndiff += memcmp(wa + q, wb + q, sizeof *wa) != 0;
        pc_test_ok(rc == PC_OK && ndiff == 0 && memcmp(rma, rmb, sizeof rma) == 0,
                   "sgd_avx2_and_baseline_bit_identical differing_weights=%zu of %zu", ndiff, P);
        /* and the rng consumed the same draws */
        pc_test_ok(pc_rng_uniform(&ra) == pc_rng_uniform(&rb), "sgd_variants_same_draws");
    } else {
        pc_test_ok(1, "sgd_avx2_and_baseline_bit_identical skipped=no_avx2_on_this_cpu");
    }
    /* the shuffle draws n-1 uniforms an epoch from the caller's stream, Fisher-Yates
     * from the last position down: the stream after training is the stream after
     * EP*(N-1) draws */
    pc_rng_seed(&ra, 7);
    pc_rng_seed(&rb, 7);
    memcpy(wa, w0, sizeof w0);
    pc_sgdreg_train(&net, wa, X, d, N, &p, &ra, ws, NULL);
    for (size_t q = 0; q < (size_t)EP * (N - 1); q++) pc_rng_uniform(&rb);
    pc_test_ok(pc_rng_uniform(&ra) == pc_rng_uniform(&rb), "sgd_shuffle_draws_n_minus_1_per_epoch");
    /* error paths of the variant interface */
    pc_test_ok(pc_sgdreg_variant_available(99) == 0 && pc_sgdreg_variant_available(PC_SGDREG_BASELINE) == 1,
               "sgd_variant_available_unknown_and_baseline");
    pc_test_ok(pc_sgdreg_train_variant(99, &net, wa, X, d, N, &p, &ra, ws, NULL) == PC_EINVAL,
               "sgd_err_unknown_variant");
    pc_sgdreg_workspace *small = pc_sgdreg_workspace_alloc(NI - 1, NH, N);
    pc_test_ok(pc_sgdreg_train(&net, wa, X, d, N, &p, &ra, small, NULL) == PC_EINVAL,
               "sgd_err_workspace_too_few_inputs");
    pc_sgdreg_workspace_free(small);
    small = pc_sgdreg_workspace_alloc(NI, 16, N); /* 16 pads to 16, 17 needs 20 */
    pc_test_ok(pc_sgdreg_train(&net, wa, X, d, N, &p, &ra, small, NULL) == PC_EINVAL,
               "sgd_err_workspace_too_few_hidden");
    pc_sgdreg_workspace_free(small);
    pc_sgdreg_workspace_free(ws);
}

/* ---- SGD sanity, determinism and error paths ---- */
/* An sgdreg observer that counts the epochs it sees. */
static int count_epochs(void *ctx, size_t done, const double *w)
{
    (void)w;
    *(size_t *)ctx = done;
    return 0;
}

static void test_sgd_misc(void)
{
    pc_nn net;
    pc_nn_shape(&net, 3, 5, 2.0);
    enum { N = 200 };
    double X[N * 3], d[N], w[64], w2[64], rm[100], rm2[100];
    pc_rng rng;
    pc_rng_seed(&rng, 99);
    for (size_t k = 0; k < N; k++) {
        for (int i = 0; i < 3; i++) X[k * 3 + i] = pc_rng_uniform(&rng);
        d[k] = 0.3 + 0.5 * sin(2.1 * X[k * 3]) - 0.4 * X[k * 3 + 1] * X[k * 3 + 2];
    }
    pc_sgdreg_param p = {.gamma = 0.01, .eta = 0.05, .epochs = 100, .shuffle = 1};
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(3, 5, N);
    pc_rng r1, r2;
    pc_rng_seed(&r1, 7);
    pc_nn_init_nw(&net, w, 0.0, 1.0, &r1);
    memcpy(w2, w, sizeof w);
    pc_rng_seed(&r1, 8);
    pc_rng_seed(&r2, 8);
    pc_sgdreg_train(&net, w, X, d, N, &p, &r1, ws, rm);
    pc_sgdreg_train(&net, w2, X, d, N, &p, &r2, ws, rm2);
    pc_test_ok(memcmp(w, w2, pc_nn_nparam(&net) * sizeof(double)) == 0 &&
                   memcmp(rm, rm2, sizeof rm) == 0,
               "sgd_same_seed_bit_identical");
    pc_test_range(rm[99] / rm[0], 0.0, 0.5, "sgd_rmse_falls_by_half");
    /* error paths */
    p.gamma = -0.1;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_negative_gamma");
    p.gamma = 1.1;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_gamma_gt_1");
    p.gamma = NAN;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_gamma_nan");
    p.gamma = 0.1;
    p.eta = 0.0;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_eta_zero");
    p.eta = 0.05;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, 0, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_zero_samples");
    pc_test_ok(pc_sgdreg_train(&net, NULL, X, d, N, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_null_w");
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, NULL, ws, NULL) == PC_EINVAL, "sgd_err_shuffle_without_rng");
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N + 1, &p, &r1, ws, NULL) == PC_EINVAL, "sgd_err_workspace_too_small");
    p.eta = 1e300; /* diverges */
    p.shuffle = 0;
    pc_test_ok(pc_sgdreg_train(&net, w, X, d, N, &p, NULL, ws, rm) == PC_ENUMERIC, "sgd_err_divergence_enumeric");
    /* without the RMSE record the divergence is caught as soon (after the
     * epoch where it appears), not only at the end: the observer sees no
     * epoch after it */
    for (int variant = PC_SGDREG_BASELINE; variant <= PC_SGDREG_AVX2; variant++) {
        if (!pc_sgdreg_variant_available(variant)) continue;
        size_t seen = 0;
        pc_nn_init_nw(&net, w, 0.0, 1.0, &r1);
        p.epochs = 100;
        p.observe = count_epochs, p.observe_ctx = &seen;
        int rc = pc_sgdreg_train_variant(variant, &net, w, X, d, N, &p, NULL, ws, NULL);
        p.observe = NULL, p.observe_ctx = NULL;
        pc_test_ok(rc == PC_ENUMERIC && seen < 5, "sgd_divergence_caught_at_once_without_rmse_record_%s "
                   "rc=%d epochs_observed=%zu of 100", variant == PC_SGDREG_AVX2 ? "avx2" : "baseline", rc, seen);
    }
    pc_test_ok(pc_sgdreg_workspace_alloc(3, 0, 5) == NULL, "sgd_err_workspace_zero_size");
    pc_sgdreg_workspace_free(NULL);
    pc_sgdreg_workspace_free(ws);
}

/* ---- initialisation ---- */
static void test_init(void)
{
    pc_nn net;
    pc_nn_shape(&net, 4, 5, 2.0);
    double w[64];
    pc_rng rng;
    pc_rng_seed(&rng, 31415);
    const double lo = 0.0, hi = 1.0, mid = 0.5 * (lo + hi);
    pc_test_ok(pc_nn_init_nw(&net, w, lo, hi, &rng) == PC_OK, "nw_rc");
    /* row norm: 0.7 n_hid^(1/n_in) * (tansig active half-width 2) * 2/(hi-lo) */
    double want = 0.7 * pow(5.0, 0.25) * 2.0 * 2.0 / (hi - lo);
    double worst = 0.0, worstb = 0.0;
    for (size_t j = 0; j < 5; j++) {
        double s = 0.0, a = w[20 + j];
        for (size_t i = 0; i < 4; i++) { s += w[j * 4 + i] * w[j * 4 + i]; a += w[j * 4 + i] * mid; }
        worst = fmax(worst, fabs(sqrt(s) - want));
        /* at the input mid-point the net input is 2*mag*linspace(-1,1)_j*sign(W[j][0]) */
        double lin = -1.0 + 2.0 * (double)j / 4.0;
        double sgn = w[j * 4] > 0 ? 1.0 : -1.0;
        worstb = fmax(worstb, fabs(a - 2.0 * 0.7 * pow(5.0, 0.25) * lin * sgn));
    }
    pc_test_abs(worst, 0.0, 1e-12, "nw_row_norm");
    pc_test_abs(worstb, 0.0, 1e-12, "nw_bias_spread_at_input_midpoint");
    pc_test_range(max_abs(w + 25, 6), 0.0, 1.0, "nw_output_layer_in_unit_range");
    pc_test_ok(pc_nn_init_nw(&net, w, 1.0, 1.0, &rng) == PC_EINVAL, "nw_err_empty_range");
    pc_nn_init_uniform(&net, w, 0.25, &rng);
    pc_test_range(max_abs(w, pc_nn_nparam(&net)), 0.0, 0.25, "uniform_init_range");
    pc_test_ok(pc_nn_init_uniform(&net, w, -1.0, &rng) == PC_EINVAL, "uniform_err_negative");
    pc_test_ok(pc_nn_shape(&net, 0, 3, 2.0) == PC_EINVAL, "nn_err_zero_inputs");
    pc_test_ok(pc_nn_shape(&net, 3, 3, -2.0) == PC_EINVAL, "nn_err_negative_lambda");
    volatile double xa = 0.731; /* volatile: compare with libm's tanh, not the
                                   compiler's correctly rounded constant fold */
    /* eq. (5) at lambda = 2 is tanh; the expression rounds differently by ~ulps */
    pc_test_abs(pc_nn_act(2.0, xa), tanh(xa), 4e-16, "act_lambda2_is_tanh");
    pc_test_abs(pc_nn_act(1.3, xa), tanh(0.5 * 1.3 * xa), 4e-16, "act_matches_tanh_half_lambda");
}

/* ---- the activation of pc_act.h: accuracy, special values, bit agreement ---- */
/* Tolerances in ulps of the exact value (long-double expm1l/tanhl: 64-bit
 * significands, so their own error is ~1/2000 ulp of a double): the analysis of
 * pc_act.h gives expm1 within 1.5 ulp (polynomial, reduction and the final sum)
 * and f = -e/(2+e) within ~3 ulp (e's error counts twice as f -> 1, plus the
 * roundings of 2+e and the quotient). */
#define ACT_EXPM1_ULP 2.0
#define ACT_F_ULP 3.0
/* Against libm (itself within 1 ulp): the two errors add. */
#define ACT_EXPM1_LIBM_ULP (ACT_EXPM1_ULP + 1.0)
#define ACT_F_LIBM_ULP (ACT_F_ULP + 1.0)

/* The ulp of the double nearest to ref (2^-1074 for subnormals and zero). */
static long double ulp_of(long double ref)
{
    int ex;
    frexp((double)ref, &ex);
    long double u = ldexpl(1.0L, ex - 53);
    return ((double)ref == 0.0 || u < 0x1p-1074L) ? 0x1p-1074L : u;
}

/* Error of got in ulps of ref. */
static double ulp_err(double got, long double ref)
{
    return (double)(fabsl((long double)got - ref) / ulp_of(ref));
}

/* Worst errors over dense grids: expm1 on t in [-80, 709.7] (where it does not
 * overflow) plus +-1.2345*2^k down to the subnormals; f on |x| <= 40 and the
 * same powers of two. */
static void test_act(void)
{
    double worst = 0.0, worst_t = 0.0, worst_lib = 0.0;
    for (long k = -2000000; k <= 1774250; k++) {
        const double t = (double)k * 4e-5 + 1.1e-6 * (double)(k % 7);
        const long double ref = expm1l((long double)t);
        if (!isfinite((double)ref)) continue;
        const double got = pc_act_expm1(t), err = ulp_err(got, ref);
        if (err > worst) { worst = err; worst_t = t; }
        worst_lib = fmax(worst_lib, (double)(fabsl((long double)got - expm1(t)) / ulp_of(ref)));
    }
    for (int e2 = -1074; e2 <= 9; e2++)
        for (int sg = -1; sg <= 1; sg += 2) {
            const double t = sg * ldexp(1.2345, e2);
            const double err = ulp_err(pc_act_expm1(t), expm1l((long double)t));
            if (err > worst) { worst = err; worst_t = t; }
        }
    pc_test_ok(worst <= ACT_EXPM1_ULP, "act_expm1_ulp_vs_expm1l got=%.3f at t=%.17g tol=%.1f",
               worst, worst_t, ACT_EXPM1_ULP);
    pc_test_ok(worst_lib <= ACT_EXPM1_LIBM_ULP, "act_expm1_ulp_vs_libm_expm1 got=%.3f tol=%.1f",
               worst_lib, ACT_EXPM1_LIBM_ULP);
    /* f against tanh(lambda |x| / 2) at the same rounded lambda |x|, over
     * |x| <= 40 and the powers of two down to the subnormals */
    static const double lams[3] = {2.0, 1.7, 1.3};
    for (int L = 0; L < 3; L++) {
        const double lam = lams[L];
        double wf = 0.0, wx = 0.0, w0 = 0.0, wlib = 0.0;
        int odd = 1;
        for (long k = -1600000; k <= 1600000; k++) {
            const double x = (double)k * 2.5e-5 + 3.3e-7 * (double)(k % 5);
            const double ax = fabs(x);
            long double ref = tanhl(0.5L * (long double)(lam * ax));
            if (x < 0) ref = -ref;
            const double got = pc_act_eval(lam, x), err = ulp_err(got, ref);
            if (err > wf) { wf = err; wx = x; }
            if (ax < 0.25 && err > w0) w0 = err;
            double lib = tanh(0.5 * (lam * ax));
            if (x < 0) lib = -lib;
            wlib = fmax(wlib, (double)(fabsl((long double)got - lib) / ulp_of(ref)));
            if (pc_act_eval(lam, -x) != -got) odd = 0;
        }
        for (int e2 = -1074; e2 <= 5; e2++) {
            const double x = ldexp(1.2345, e2);
            const double err = ulp_err(pc_act_eval(lam, x), tanhl(0.5L * (long double)(lam * x)));
            if (err > wf) { wf = err; wx = x; }
            if (x < 0.25 && err > w0) w0 = err;
        }
        pc_test_ok(wf <= ACT_F_ULP, "act_f_ulp_vs_tanhl_lambda%.1f got=%.3f at x=%.17g tol=%.1f",
                   lam, wf, wx, ACT_F_ULP);
        pc_test_ok(w0 <= ACT_F_ULP, "act_f_ulp_near_zero_lambda%.1f (|x|<0.25, subnormals) got=%.3f tol=%.1f",
                   lam, w0, ACT_F_ULP);
        pc_test_ok(wlib <= ACT_F_LIBM_ULP, "act_f_ulp_vs_libm_tanh_lambda%.1f got=%.3f tol=%.1f",
                   lam, wlib, ACT_F_LIBM_ULP);
        pc_test_ok(odd, "act_f_odd_bitwise_lambda%.1f", lam);
    }
    /* saturation: f = +-1 exactly once tanh rounds to +-1 (|lambda x|/2 > 19.1) */
    int sat = 1;
    for (double x = 19.07; x <= 1e6; x *= 1.01)
        if (pc_act_eval(2.0, x) != 1.0 || pc_act_eval(2.0, -x) != -1.0) sat = 0;
    pc_test_ok(sat, "act_f_saturates_to_one_exactly");
    /* special values, as documented in pc_act.h */
    pc_test_ok(pc_act_eval(2.0, INFINITY) == 1.0 && pc_act_eval(2.0, -INFINITY) == -1.0,
               "act_f_of_inf_is_pm1");
    pc_test_ok(isnan(pc_act_eval(2.0, NAN)) && isnan(pc_act_expm1(NAN)), "act_nan_gives_nan");
    pc_test_ok(pc_act_eval(2.0, -0.0) == 0.0 && signbit(pc_act_eval(2.0, -0.0)) &&
                   !signbit(pc_act_eval(2.0, 0.0)) && signbit(pc_act_expm1(-0.0)),
               "act_signed_zeros_kept");
    pc_test_ok(pc_act_expm1(-INFINITY) == -1.0 && pc_act_expm1(-800.0) == -1.0 &&
                   pc_act_expm1(INFINITY) == INFINITY && pc_act_expm1(709.8) == INFINITY &&
                   isfinite(pc_act_expm1(709.78)),
               "act_expm1_limits");
    const double sub = 0x1.3p-1060;
    pc_test_ok(pc_act_expm1(sub) == sub && pc_act_expm1(-sub) == -sub, "act_expm1_subnormal_exact");
    /* f is exactly the documented form -e/(2+e), e = pc_act_expm1(-lambda|x|),
     * with the sign of x (pc_act_eval uses a t <= 0 copy of the expm1) */
    int form = 1;
    for (double x = -45.3; x < 45.3; x += 0.00731) {
        const double e = pc_act_expm1(-1.7 * fabs(x));
        if (memcmp(&(double){pc_act_eval(1.7, x)}, &(double){copysign(-e / (2.0 + e), x)}, sizeof(double)))
            form = 0;
    }
    pc_test_ok(form, "act_f_is_the_expm1_form_bitwise");
    /* pc_nn_act is this function (the one every module uses) */
    int same = 1;
    for (double x = -9.7; x < 9.7; x += 0.0137)
        if (pc_nn_act(1.7, x) != pc_act_eval(1.7, x)) same = 0;
    pc_test_ok(same, "act_pc_nn_act_is_pc_act_eval_bitwise");
}

/* ---- LM ---- */
typedef struct { const pc_nn *net; const double *X, *d; size_t n; double *hid; } ff_ctx;
static int ff_fn(void *c, const double *w, double *r, double *J)
{
    ff_ctx *f = c;
    return pc_nn_residual_jacobian(f->net, w, f->X, f->d, f->n, f->hid, r, J);
}
static int atan_fn(void *c, const double *w, double *r, double *J)
{
    (void)c;
    r[0] = atan(w[0]);
    if (J) J[0] = 1.0 / (1.0 + w[0] * w[0]);
    return 0;
}

static void test_lm(void)
{
    pc_nn net;
    pc_nn_shape(&net, 2, 3, 2.0);
    enum { N = 80 };
    const size_t P = pc_nn_nparam(&net);
    double X[N * 2], d[N], wt[16], w[16], w2[16], hid[3], mse[301], mu[301];
    size_t rej[301];
    pc_rng rng;
    pc_rng_seed(&rng, 2718);
    pc_nn_init_uniform(&net, wt, 1.1, &rng);
    for (size_t k = 0; k < 2 * N; k++) X[k] = pc_rng_uniform_range(&rng, -1, 1);
    pc_nn_forward_rows(&net, wt, X, N, d);
    for (size_t p = 0; p < P; p++) w[p] = wt[p] + pc_rng_uniform_range(&rng, -0.3, 0.3);
    memcpy(w2, w, sizeof w);
    ff_ctx c = {&net, X, d, N, hid};
    pc_lm_param par;
    pc_lm_param_default(&par);
    par.epochs = 300;
    pc_lm_workspace *ws = pc_lm_workspace_alloc(N, P, 0);
    pc_lm_record rec = {.mse = mse, .mu = mu, .n_reject = rej};
    int rc = pc_lm_train(ff_fn, &c, N, P, w, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_OK, "lm_rc");
    pc_test_range(mse[rec.n_epochs], 0.0, 1e-12, "lm_recovers_generating_net_mse");
    int mono = 1;
    for (size_t e = 1; e <= rec.n_epochs; e++) if (mse[e] > mse[e - 1]) mono = 0;
    pc_test_ok(mono, "lm_mse_never_rises");
    pc_lm_train(ff_fn, &c, N, P, w2, &par, NULL, NULL, 0, ws, NULL);
    pc_test_ok(memcmp(w, w2, P * sizeof(double)) == 0, "lm_same_start_bit_identical");

    /* mu schedule on r = atan(w) from w = 2: the Gauss-Newton step overshoots, so
     * mu = 1e-3 and 1e-2 are rejected and mu = 0.1 accepted (then mu = 0.01);
     * the next epoch is accepted at once (mu = 0.001). */
    double x = 2.0, m[6], ms[6];
    size_t rj[6];
    pc_lm_workspace *w1 = pc_lm_workspace_alloc(1, 1, 0);
    pc_lm_record r1 = {.mse = ms, .mu = m, .n_reject = rj};
    par.epochs = 2;
    pc_lm_train(atan_fn, NULL, 1, 1, &x, &par, NULL, NULL, 0, w1, &r1);
    pc_test_ok(rj[1] == 2, "lm_mu_epoch1_two_rejections got=%zu want=2", rj[1]);
    pc_test_rel(m[1], 0.01, 1e-12, "lm_mu_rises_after_rejects_then_falls");
    pc_test_ok(rj[2] == 0, "lm_mu_epoch2_no_rejection got=%zu", rj[2]);
    pc_test_rel(m[2], 0.001, 1e-12, "lm_mu_falls_after_accept");
    pc_test_ok(r1.stop == PC_LM_STOP_EPOCHS && r1.n_epochs == 2, "lm_stop_epochs");
    /* the accepted epoch-1 step, by hand: dx = -J r/(J^2 + 0.1) at w = 2 */
    double J0 = 1.0 / 5.0, x1 = 2.0 - J0 * atan(2.0) / (J0 * J0 + 0.1);
    pc_test_rel(ms[1], atan(x1) * atan(x1), 1e-12, "lm_epoch1_step_by_hand");
    /* min_grad stop: at the root atan'=1, grad = |atan(x)| */
    par.epochs = 100;
    x = 2.0;
    pc_lm_train(atan_fn, NULL, 1, 1, &x, &par, NULL, NULL, 0, w1, &r1);
    pc_test_ok(r1.stop == PC_LM_STOP_MIN_GRAD || r1.stop == PC_LM_STOP_GOAL, "lm_stop_min_grad_or_goal got=%d", r1.stop);
    /* error paths */
    par.mu_dec = 1.0;
    pc_test_ok(pc_lm_train(atan_fn, NULL, 1, 1, &x, &par, NULL, NULL, 0, w1, NULL) == PC_EINVAL, "lm_err_mu_dec_1");
    pc_lm_param_default(&par);
    par.mu0 = -1;
    pc_test_ok(pc_lm_train(atan_fn, NULL, 1, 1, &x, &par, NULL, NULL, 0, w1, NULL) == PC_EINVAL, "lm_err_mu0_negative");
    pc_lm_param_default(&par);
    pc_test_ok(pc_lm_train(atan_fn, NULL, 2, 1, &x, &par, NULL, NULL, 0, w1, NULL) == PC_EINVAL, "lm_err_workspace_too_small");
    pc_test_ok(pc_lm_train(atan_fn, NULL, 0, 1, &x, &par, NULL, NULL, 0, w1, NULL) == PC_EINVAL, "lm_err_zero_samples");
    pc_test_ok(pc_lm_train(atan_fn, NULL, 1, 1, &x, &par, atan_fn, NULL, 1, w1, NULL) == PC_EINVAL, "lm_err_no_val_workspace");
    pc_test_ok(pc_lm_workspace_alloc(0, 3, 0) == NULL, "lm_err_alloc_zero");
    pc_lm_workspace_free(NULL);
    pc_lm_workspace_free(w1);
    pc_lm_workspace_free(ws);
}

/* Validation early stopping: train on noisy data from a bigger net, validate on
 * another block; the returned weights are those of the best validation epoch. */
static void test_lm_val(void)
{
    pc_nn net;
    pc_nn_shape(&net, 3, 8, 2.0);
    enum { N = 40, NV = 40 };
    const size_t P = pc_nn_nparam(&net);
    double X[N * 3], d[N], XV[NV * 3], dv[NV], w[64], hid[8], vm[201], mse[201], rv[NV];
    pc_rng rng;
    pc_rng_seed(&rng, 555);
    for (size_t k = 0; k < N * 3; k++) X[k] = pc_rng_uniform(&rng);
    for (size_t k = 0; k < NV * 3; k++) XV[k] = pc_rng_uniform(&rng);
    for (size_t k = 0; k < N; k++) d[k] = sin(3 * X[3 * k]) + 0.3 * pc_rng_gauss(&rng);
    for (size_t k = 0; k < NV; k++) dv[k] = sin(3 * XV[3 * k]) + 0.3 * pc_rng_gauss(&rng);
    pc_nn_init_nw(&net, w, 0, 1, &rng);
    ff_ctx c = {&net, X, d, N, hid}, cv = {&net, XV, dv, NV, hid};
    pc_lm_param par;
    pc_lm_param_default(&par);
    par.epochs = 200;
    pc_lm_workspace *ws = pc_lm_workspace_alloc(N, P, NV);
    pc_lm_record rec = {.mse = mse, .val_mse = vm};
    int rc = pc_lm_train(ff_fn, &c, N, P, w, &par, ff_fn, &cv, NV, ws, &rec);
    pc_test_ok(rc == PC_OK && rec.stop == PC_LM_STOP_VAL_FAIL,
               "lm_val_stops_on_validation got_stop=%d epochs=%zu", rec.stop, rec.n_epochs);
    pc_test_ok(rec.n_epochs == rec.best_epoch + par.max_fail, "lm_val_stops_max_fail_after_best");
    ff_fn(&cv, w, rv, NULL);
    double vbest = 0;
    for (size_t k = 0; k < NV; k++) vbest += rv[k] * rv[k];
    vbest /= NV;
    double vmin = INFINITY;
    for (size_t e = 0; e <= rec.n_epochs; e++) vmin = fmin(vmin, vm[e]);
    pc_test_rel(vbest, vmin, 1e-14, "lm_val_returns_best_validation_weights");
    pc_lm_workspace_free(ws);
}

/* ---- NARX free-run against the recursion written out ---- */
static void test_freerun(void)
{
    enum { NS = 30 };
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 2, 2); /* u(t),u(t-1),u(t-2),y(t-1),y(t-2) */
    pc_nn net;
    pc_nn_shape(&net, 5, 3, 2.0);
    double u[NS], y[NS], w[32], out[NS], row[5], ref[NS];
    pc_rng rng;
    pc_rng_seed(&rng, 8128);
    for (int t = 0; t < NS; t++) { u[t] = pc_rng_uniform(&rng); y[t] = pc_rng_uniform(&rng); }
    pc_nn_init_uniform(&net, w, 0.8, &rng);
    const size_t t0 = 10, n = NS - 10;
    int rc = pc_narx_freerun(&net, w, &tdl, u, y, NS, t0, n, row, out);
    pc_test_ok(rc == PC_OK, "freerun_rc");
    /* the recursion: yh(t) = y(t) for t < t0, then
     * yh(t) = b2 + sum_j v_j tanh(W[j]·(u(t),u(t-1),u(t-2),yh(t-1),yh(t-2)) + b_j) */
    double yh[NS];
    for (size_t t = 0; t < t0; t++) yh[t] = y[t];
    for (size_t t = t0; t < NS; t++) {
        double s = w[3 * 5 + 3 + 3];
        for (int j = 0; j < 3; j++) {
            const double *W = w + 5 * j;
            double a = W[0] * u[t] + W[1] * u[t - 1] + W[2] * u[t - 2] + W[3] * yh[t - 1] +
                       W[4] * yh[t - 2] + w[15 + j];
            s += w[18 + j] * tanh(a);
        }
        yh[t] = s;
        ref[t - t0] = s;
    }
    pc_test_abs(max_absdiff(out, ref, n), 0.0, 1e-14, "freerun_equals_written_recursion");
    /* and it differs from one-step-ahead prediction (the feedback is really its own) */
    double osa[NS];
    pc_narx_predict(&net, w, &tdl, u, y, NS, t0, n, row, osa);
    pc_test_abs(osa[0], out[0], 0.0, "freerun_first_step_equals_one_step_ahead");
    pc_test_ok(max_absdiff(osa, out, n) > 1e-3, "freerun_differs_from_one_step_ahead");
    pc_test_ok(pc_narx_freerun(&net, w, &tdl, u, y, NS, 1, n, row, out) == PC_ESHORT, "freerun_err_short_history");
    pc_test_ok(pc_narx_freerun(&net, w, &tdl, u, y, NS, t0, NS, row, out) == PC_ESHORT, "freerun_err_past_end");
    pc_nn bad;
    pc_nn_shape(&bad, 4, 3, 2.0);
    pc_test_ok(pc_narx_predict(&bad, w, &tdl, u, y, NS, t0, n, row, out) == PC_EINVAL, "narx_err_width_mismatch");
    double Xb[5];
    pc_test_ok(pc_tdl_build(&tdl, u, y, NS, 1, 1, Xb, NULL) == PC_ESHORT, "tdl_err_short");
    pc_test_ok(pc_tdl_build(&tdl, u, NULL, NS, 5, 1, Xb, NULL) == PC_EINVAL, "tdl_err_null_y_with_feedback");
    /* A dead time: first input delay 2 (u(t-2)..u(t-5)); a first delay past
     * the last is refused. */
    pc_tdl dead;
    pc_test_ok(pc_tdl_init(&dead, 2, 5, 0) == PC_OK && pc_tdl_ncols(&dead) == 4 &&
                   pc_tdl_maxdelay(&dead) == 5, "tdl_dead_time_first_delay_2");
    pc_tdl_row(&dead, u, NULL, 7, Xb);
    pc_test_ok(Xb[0] == u[5] && Xb[3] == u[2], "tdl_dead_time_row");
    pc_test_ok(pc_tdl_init(&tdl, 6, 5, 0) == PC_EINVAL, "tdl_err_first_delay_past_last");
}

/* ---- metrics on known answers ---- */
static void test_metrics(void)
{
    const double t[5] = {1, 2, 3, 4, 5}, y[5] = {3, 5, 7, 9, 11}; /* y = 2t + 1 */
    double v, a, b;
    pc_metrics_rmse(t, y, 5, &v);
    pc_test_rel(v, sqrt(18.0), 1e-15, "rmse_known"); /* (t+1)^2: 4,9,16,25,36 */
    pc_metrics_r(t, y, 5, &v);
    pc_test_rel(v, 1.0, 1e-15, "r_perfect_line");
    pc_metrics_linfit(t, y, 5, &a, &b);
    pc_test_rel(a, 2.0, 1e-15, "linfit_slope");
    pc_test_rel(b, 1.0, 1e-15, "linfit_intercept");
    const double t3[3] = {1, 2, 3}, y3[3] = {1, 3, 2};
    /* centred: t (-1,0,1), y (-1,1,0): sty = 1, stt = syy = 2 -> R = 0.5, a = 0.5, b = 1 */
    pc_metrics_r(t3, y3, 3, &v);
    pc_test_rel(v, 0.5, 1e-15, "r_known_half");
    pc_metrics_linfit(t3, y3, 3, &a, &b);
    pc_test_rel(a, 0.5, 1e-15, "linfit_known_slope_half");
    pc_test_rel(b, 1.0, 1e-15, "linfit_known_intercept_one");
    const double yn[3] = {3, 2, 1};
    pc_metrics_r(t3, yn, 3, &v);
    pc_test_rel(v, -1.0, 1e-15, "r_anticorrelated");
    pc_test_ok(pc_metrics_rmse(t, y, 0, &v) == PC_EINVAL, "rmse_err_zero_samples");
    pc_test_ok(pc_metrics_rmse(NULL, y, 5, &v) == PC_EINVAL, "rmse_err_null");
    const double c[3] = {2, 2, 2};
    pc_test_ok(pc_metrics_r(t3, c, 3, &v) == PC_ENUMERIC, "r_err_constant");
    pc_test_ok(pc_metrics_linfit(c, t3, 3, &a, &b) == PC_ENUMERIC, "linfit_err_constant_target");
    pc_test_ok(pc_metrics_r(t3, y3, 1, &v) == PC_EINVAL, "r_err_one_sample");
}

int main(void)
{
    test_ff_fd(2.0);
    test_ff_fd(1.7);
    test_narx_fd();
    test_sgd_hand();
    test_sgd_reference();
    test_sgd_bits();
    test_sgd_misc();
    test_init();
    test_act();
    test_lm();
    test_lm_val();
    test_freerun();
    test_metrics();
    return pc_test_summary();
}
