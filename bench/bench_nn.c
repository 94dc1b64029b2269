/* bench_nn.c -- speed of the neural-network core at the paper's sizes: NARX-R
 * training by eqs. (9)-(12) (91-17-1, 1255 samples, 500 epochs; with and without
 * the per-epoch RMSE record, and the baseline code variant alone), and one
 * Levenberg-Marquardt epoch of the Elman (20 hidden, 1300 samples; static and
 * exact Jacobians) and BP (46-10-1, 1255 samples) baselines, each beside its
 * floor from the same run: the Jacobian and J'J (cblas_dsyrk) on the same J.
 * The target for the static Elman epoch is 1.5 dsyrk + the Jacobian (the
 * _over_1.5dsyrk_plus_jacobian line at most 1).
 * Prints "bench NAME VALUE UNIT" lines. */
#include "bench_common.h"
#include "pc_elman.h"
#include "pc_lm.h"
#include "pc_nn.h"
#include "pc_sgdreg.h"
#include <cblas.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* LM epochs timed per variant; the per-epoch time is the mean over them, the
 * best of LM_REPS runs from the same start.  The pieces (the Jacobian call,
 * cblas_dsyrk on that Jacobian) are the best of PIECE_REPS calls. */
#define LM_EPOCHS 5
#define LM_REPS 3
#define PIECE_REPS 10

static int bench_sgd(const double *X, const double *d, size_t n)
{
    pc_nn net;
    pc_nn_shape(&net, 91, 17, PC_NN_LAMBDA_TANSIG);
    double *w = malloc(pc_nn_nparam(&net) * sizeof *w), *w0 = malloc(pc_nn_nparam(&net) * sizeof *w);
    pc_sgdreg_param p;
    pc_sgdreg_param_default(&p);
    double *rm = malloc(p.epochs * sizeof *rm);
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(91, 17, n);
    pc_rng rng;
    pc_rng_seed(&rng, 1);
    if (!w || !w0 || !rm || !ws || pc_nn_init_nw(&net, w0, 0.0, 1.0, &rng)) return 1;
    memcpy(w, w0, pc_nn_nparam(&net) * sizeof *w);
    double t = bench_now();
    int rc = pc_sgdreg_train(&net, w, X, d, n, &p, NULL, ws, rm);
    double wall = bench_now() - t;
    memcpy(w, w0, pc_nn_nparam(&net) * sizeof *w);
    t = bench_now();
    rc |= pc_sgdreg_train(&net, w, X, d, n, &p, NULL, ws, NULL);
    double wall_nr = bench_now() - t;
    /* the baseline (SSE2) variant, for machines without AVX2: same work, same bits */
    memcpy(w, w0, pc_nn_nparam(&net) * sizeof *w);
    t = bench_now();
    rc |= pc_sgdreg_train_variant(PC_SGDREG_BASELINE, &net, w, X, d, n, &p, NULL, ws, NULL);
    double wall_base = bench_now() - t;
    if (rc) return 1;
    printf("bench narx_sgd_train_wall %.4f s\n", wall);
    printf("bench narx_sgd_train_wall_no_rmse_record %.4f s\n", wall_nr);
    printf("bench narx_sgd_ns_per_update %.1f ns\n", 1e9 * wall_nr / ((double)n * (double)p.epochs));
    printf("bench narx_sgd_rmse_record_share %.2f 1\n", (wall - wall_nr) / wall);
    printf("bench narx_sgd_ns_per_update_baseline_variant %.1f ns\n",
           1e9 * wall_base / ((double)n * (double)p.epochs));
    printf("bench narx_sgd_final_train_rmse %.5f 1\n", rm[p.epochs - 1]);
    free(w); free(w0); free(rm);
    pc_sgdreg_workspace_free(ws);
    return 0;
}

/* One LM benchmark: the epoch time, the trials an epoch, and, from the same
 * run, the two pieces every epoch must pay (the Jacobian and J'J by dsyrk)
 * with the ratio of the epoch to the target 1.5 dsyrk + Jacobian. */
static int time_lm(pc_lm_fn fn, void *ctx, size_t n, size_t P, double *w, const char *name)
{
    pc_lm_param par;
    pc_lm_param_default(&par);
    par.epochs = LM_EPOCHS;
    pc_lm_workspace *ws = pc_lm_workspace_alloc(n, P, 0);
    double *w0 = malloc(P * sizeof *w0), *r = malloc(n * sizeof *r), *J = malloc(n * P * sizeof *J),
           *A = malloc(P * P * sizeof *A);
    pc_lm_record rec = {0};
    if (!ws || !w0 || !r || !J || !A) return 1;
    memcpy(w0, w, P * sizeof *w);
    double best = 1e300, trials = 0.0;
    for (int rep = 0; rep < LM_REPS; rep++) {
        memcpy(w, w0, P * sizeof *w);
        memset(&rec, 0, sizeof rec);
        double t = bench_now();
        int rc = pc_lm_train(fn, ctx, n, P, w, &par, NULL, NULL, 0, ws, &rec);
        double per = (bench_now() - t) / (double)rec.n_epochs;
        if (rc || rec.n_epochs == 0) return 1;
        if (per < best) best = per;
#ifdef PC_GN_MAX_TRIALS
        trials = (double)rec.n_trials / (double)rec.n_epochs;
#endif
    }
    double tjac = 1e300, tsyrk = 1e300;
    for (int rep = 0; rep < PIECE_REPS; rep++) {
        double t = bench_now();
        if (fn(ctx, w0, r, J)) return 1;
        t = bench_now() - t;
        if (t < tjac) tjac = t;
    }
    for (int rep = 0; rep < PIECE_REPS; rep++) {
        double t = bench_now();
        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, (int)P, (int)n, 1.0, J, (int)P, 0.0,
                    A, (int)P);
        t = bench_now() - t;
        if (t < tsyrk) tsyrk = t;
    }
    printf("bench %s %.5f s\n", name, best);
    if (trials > 0.0) printf("bench %s_trials_per_epoch %.2f 1\n", name, trials);
    printf("bench %s_jacobian %.5f s\n", name, tjac);
    printf("bench %s_dsyrk %.5f s\n", name, tsyrk);
    printf("bench %s_over_1.5dsyrk_plus_jacobian %.3f 1\n", name, best / (1.5 * tsyrk + tjac));
    pc_lm_workspace_free(ws);
    free(w0), free(r), free(J), free(A);
    return 0;
}

static int bench_elman(const double *u, const double *y, int mode, const char *name)
{
    pc_elman net;
    pc_elman_shape(&net, 20, PC_NN_LAMBDA_TANSIG);
    const size_t P = pc_elman_nparam(&net);
    double *w = malloc(P * sizeof *w);
    pc_elman_workspace *ews = pc_elman_workspace_alloc(20, BENCH_NS);
    pc_rng rng;
    pc_rng_seed(&rng, 2);
    if (!w || !ews || pc_elman_init_nw(&net, w, 0.0, 1.0, &rng)) return 1;
    pc_elman_lm_ctx c = {&net, u, y, BENCH_NS, NULL, mode, ews};
    int rc = time_lm(pc_elman_lm_fn, &c, BENCH_NS, P, w, name);
    free(w);
    pc_elman_workspace_free(ews);
    return rc;
}

static int bench_bp(const double *u, const double *y)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, BENCH_R, 0);
    const size_t t0 = BENCH_R, n = BENCH_NS - t0, nc = pc_tdl_ncols(&tdl);
    pc_nn net;
    pc_nn_shape(&net, nc, 10, PC_NN_LAMBDA_TANSIG);
    const size_t P = pc_nn_nparam(&net);
    double *X = malloc(n * nc * sizeof *X), *d = malloc(n * sizeof *d), *w = malloc(P * sizeof *w);
    double hid[10];
    pc_rng rng;
    pc_rng_seed(&rng, 3);
    if (!X || !d || !w || pc_tdl_build(&tdl, u, y, BENCH_NS, t0, n, X, d) ||
        pc_nn_init_nw(&net, w, 0.0, 1.0, &rng))
        return 1;
    pc_nn_lm_ctx c = {&net, X, d, n, hid};
    int rc = time_lm(pc_nn_lm_fn, &c, n, P, w, "bp_lm_epoch");
    free(X); free(d); free(w);
    return rc;
}

int main(void)
{
    double *X, *d, *u, *y;
    size_t n = bench_narx_rows(&X, &d, &u, &y);
    if (n == 0) { fprintf(stderr, "bench_nn: out of memory\n"); return 1; }
    const char *thr = getenv("OPENBLAS_NUM_THREADS");
    printf("bench openblas_num_threads %s 1\n", thr ? thr : "unset");
    int rc = bench_sgd(X, d, n);
    rc |= bench_elman(u, y, PC_ELMAN_JAC_STATIC, "elman_lm_epoch_static");
    rc |= bench_elman(u, y, PC_ELMAN_JAC_EXACT, "elman_lm_epoch_exact");
    rc |= bench_bp(u, y);
    free(X); free(d); free(u); free(y);
    if (rc) fprintf(stderr, "bench_nn: a benchmark failed\n");
    return rc ? 1 : 0;
}
