/* harmonic-time -- beyond the paper: how far does time alone go?  A least-squares
 * fit of the normalised force on the harmonics of half the span frequency,
 * v/(2L), which include the span harmonics (the even ones) and, for the paper's
 * L = 60 m and L1 = 8 m, the dropper frequency v/L1 (the 15th): no irregularity,
 * no fed-back force, only the sample index.  The frequencies come from the
 * line's geometry and speed (the simulator's parameters, pc_sim_params_default)
 * and the sampling rate, never from the data.  Fitted on the training targets;
 * the number of harmonics K is chosen on the validation tail of the training
 * block (first 80 % of its targets fitted, the rest scored), then refitted on
 * all training targets; scored like Table 1.
 * usage: harmonic-time SEED RECORD OUTPREFIX  (writes OUTPREFIX-metrics.tsv) */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_metrics.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_sim.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

/* Targets as Table 1: samples 46..1300 train, 1301..2000 test. */
enum { FIRST_TARGET = PC_PAPER_FIRST_TARGET, K_MAX = 40 };
static const double PI = 3.14159265358979323846;
static const double RATE_HZ = PC_PAPER_RATE_HZ; /* the records' sampling rate (pcsim's default) */

/* Design row of sample index t: 1, cos(k w t), sin(k w t) for k = 1..K. */
static void row(double w0, size_t K, size_t t, double *x)
{
    x[0] = 1.0;
    for (size_t k = 1; k <= K; k++) {
        x[2 * k - 1] = cos(w0 * (double)k * (double)t);
        x[2 * k] = sin(w0 * (double)k * (double)t);
    }
}

/* Fit K harmonics on targets [a, b) and predict targets [a, c) into out. */
static int fit_predict(double w0, size_t K, const double *y, size_t a, size_t b, size_t c,
                       double *X, double *beta, double *out)
{
    const size_t p = 2 * K + 1;
    for (size_t t = a; t < b; t++) row(w0, K, t, X + (t - a) * p);
    int rc = pc_fit_ls(X, b - a, p, y + a, beta);
    if (rc) return rc;
    double x[2 * K_MAX + 1];
    for (size_t t = a; t < c; t++) {
        row(w0, K, t, x);
        double s = 0.0;
        for (size_t j = 0; j < p; j++) s += beta[j] * x[j];
        out[t - a] = s;
    }
    return PC_OK;
}

int main(int argc, char **argv)
{
    pc_cli_init("harmonic-time");
    if (argc != 4) pc_cli_die("usage: harmonic-time SEED RECORD OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(argv[2], "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_sim_params sp;
    pc_sim_params_default(&sp);
    const double v = sp.v_kmh / 3.6;                  /* m/s */
    const double w0 = 2.0 * PI * v / (2.0 * sp.L) / RATE_HZ; /* rad per sample */
    const size_t ntr = ds.n_train - FIRST_TARGET, nte = ds.n - ds.n_train;
    const size_t nfit = (size_t)(PC_PROTOCOL_FIT_FRACTION * (double)ntr), nval = ntr - nfit;
    double *X = malloc(ntr * (2 * K_MAX + 1) * sizeof *X), *beta = malloc((2 * K_MAX + 1) * sizeof *beta);
    double *out = malloc(ds.n * sizeof *out), *vr = malloc((K_MAX + 1) * sizeof *vr);
    if (!X || !beta || !out || !vr) pc_cli_die("out of memory");
    /* K on the validation tail (targets FIRST_TARGET+nfit .. n_train-1). */
    size_t best_k = 0;
    double best = INFINITY;
    for (size_t K = 0; K <= K_MAX; K++) {
        vr[K] = INFINITY;
        if (fit_predict(w0, K, ds.y, FIRST_TARGET, FIRST_TARGET + nfit, ds.n_train, X, beta, out))
            continue;
        pc_metrics_rmse(ds.y + FIRST_TARGET + nfit, out + nfit, nval, &vr[K]);
        if (vr[K] < best) best = vr[K], best_k = K;
    }
    int rc = fit_predict(w0, best_k, ds.y, FIRST_TARGET, ds.n_train, ds.n, X, beta, out);
    if (rc) pc_cli_die("least squares failed: %s", pc_strerror(rc));
    pc_scores s;
    if (pc_scores_compute(ds.y + FIRST_TARGET, out, ntr, nte, &s)) pc_cli_die("metrics failed");
    char path[1024];
    snprintf(path, sizeof path, "%s-metrics.tsv", argv[3]);
    FILE *fp = pc_cli_create(path);
    pc_io_provenance(fp, "harmonic-time");
    fprintf(fp, "# model: least squares on 1, cos(k w t), sin(k w t), k = 1..K, w = 2 pi v/(2L)/rate"
                " = %.10g rad/sample (period %.6g samples); no input, no feedback\n",
            w0, 2.0 * PI / w0);
    fprintf(fp, "# K = %zu harmonics, chosen on the validation tail (targets %zu..%zu; RMSE %.6f)"
                " of K = 0..%d, fitted on targets %d..%zu\n",
            best_k, FIRST_TARGET + nfit + 1, ds.n_train, best, K_MAX, FIRST_TARGET + 1,
            FIRST_TARGET + nfit);
    fprintf(fp, "# record: %s; seed %llu; evaluation: the fitted function of time\n", argv[2],
            (unsigned long long)seed);
    fprintf(fp, "# harmonics\t%zu\n", best_k);
    pc_scores_write(fp, &s);
    pc_cli_finish();
    pc_dataset_free(&ds);
    free(X), free(beta), free(out), free(vr);
    return 0;
}
