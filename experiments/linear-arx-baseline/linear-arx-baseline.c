/* linear-arx-baseline -- the system-identification baseline a reviewer asks for
 * first: a linear ARX model with exactly NARX-R's taps (u(t)..u(t-45),
 * y(t-1)..y(t-45)) and an intercept, fitted by least squares on the training
 * targets 46..1300 (normal equations: cblas_dsyrk, LAPACK dposv), scored
 * one-step-ahead like Table 1.  If it matches NARX-R, the nonlinearity is not
 * what makes NARX-R work.
 * usage: linear-arx-baseline SEED RECORD OUTPREFIX  (writes OUTPREFIX-metrics.tsv) */
#include "pc_narx.h"
#include "pc_protocol.h"
#include "pc_tdl.h"
#include "tools/pc_cli.h"
#include <cblas.h>
#include <string.h>

void dposv_(const char *uplo, const int *n, const int *nrhs, double *a, const int *lda,
            double *b, const int *ldb, int *info);

enum { R_DELAYS = 45, Q_DELAYS = 45 };

int main(int argc, char **argv)
{
    pc_cli_prog = "linear-arx-baseline";
    if (argc != 4) pc_cli_die("usage: linear-arx-baseline SEED RECORD OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(argv[2], "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, R_DELAYS, Q_DELAYS);
    const size_t t0 = pc_tdl_maxdelay(&tdl), ntr = ds.n_train - t0, nte = ds.n - ds.n_train;
    const size_t nall = ntr + nte, nc = pc_tdl_ncols(&tdl), p = nc + 1; /* + intercept */
    double *X = malloc(nall * p * sizeof *X), *d = malloc(nall * sizeof *d),
           *A = calloc(p * p, sizeof *A), *b = calloc(p, sizeof *b), *out = malloc(nall * sizeof *out),
           *row = malloc(nc * sizeof *row);
    if (!X || !d || !A || !b || !out || !row) pc_cli_die("out of memory");
    for (size_t k = 0; k < nall; k++) {
        pc_tdl_row(&tdl, ds.u, ds.y, t0 + k, row);
        memcpy(X + k * p, row, nc * sizeof *row);
        X[k * p + nc] = 1.0;
        d[k] = ds.y[t0 + k];
    }
    cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, (int)p, (int)ntr, 1.0, X, (int)p, 0.0, A, (int)p);
    cblas_dgemv(CblasRowMajor, CblasTrans, (int)ntr, (int)p, 1.0, X, (int)p, d, 1, 0.0, b, 1);
    /* Row-major upper = column-major lower for LAPACK. */
    int n = (int)p, one = 1, info;
    dposv_("L", &n, &one, A, &n, b, &n, &info);
    if (info != 0) pc_cli_die("normal equations not positive definite (info %d)", info);
    cblas_dgemv(CblasRowMajor, CblasNoTrans, (int)nall, (int)p, 1.0, X, (int)p, b, 1, 0.0, out, 1);
    pc_scores s;
    if (pc_scores_compute(d, out, ntr, nte, &s)) pc_cli_die("metrics failed");
    char path[1024];
    snprintf(path, sizeof path, "%s-metrics.tsv", argv[3]);
    pc_out o;
    pc_cli_open(&o, path);
    pc_io_provenance(o.fp, "linear-arx-baseline");
    fprintf(o.fp, "# model: linear ARX, taps u(t)..u(t-%d), y(t-1)..y(t-%d), intercept; least squares\n",
            R_DELAYS, Q_DELAYS);
    fprintf(o.fp, "# record: %s; seed %llu; evaluation one-step-ahead\n", argv[2],
            (unsigned long long)seed);
    pc_scores_write(o.fp, &s);
    pc_cli_commit(&o, path);
    pc_dataset_free(&ds);
    free(X), free(d), free(A), free(b), free(out), free(row);
    return 0;
}
