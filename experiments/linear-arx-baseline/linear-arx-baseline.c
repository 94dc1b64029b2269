/* linear-arx-baseline -- the system-identification baseline a reviewer asks for
 * first: a linear ARX model with exactly NARX-R's taps (u(t)..u(t-45),
 * y(t-1)..y(t-45)) and an intercept, fitted by least squares on the training
 * targets 46..1300 (pc_fit_arx_ls: QR, LAPACK dgels), scored
 * one-step-ahead like Table 1.  If it matches NARX-R, the nonlinearity is not
 * what makes NARX-R work.
 * usage: linear-arx-baseline SEED RECORD OUTPREFIX  (writes OUTPREFIX-metrics.tsv) */
#include "pc_fit.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_tdl.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <stdlib.h>
#include <stdio.h>

enum { R_DELAYS = PC_PAPER_NARX_R, Q_DELAYS = PC_PAPER_NARX_Q };

int main(int argc, char **argv)
{
    pc_cli_init("linear-arx-baseline");
    if (argc != 4) pc_cli_die("usage: linear-arx-baseline SEED RECORD OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(argv[2], "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, R_DELAYS, Q_DELAYS);
    const size_t t0 = pc_tdl_maxdelay(&tdl), ntr = ds.n_train - t0, nte = ds.n - ds.n_train;
    const size_t nall = ntr + nte;
    double *beta = malloc((pc_tdl_ncols(&tdl) + 1) * sizeof *beta), *out = malloc(nall * sizeof *out);
    if (!beta || !out) pc_cli_die("out of memory");
    int rc = pc_fit_arx_ls(&tdl, ds.u, ds.y, ds.n, t0, ntr, beta);
    if (rc) pc_cli_die("least squares failed: %s", pc_strerror(rc));
    pc_fit_arx_predict(&tdl, beta, ds.u, ds.y, ds.n, t0, nall, out);
    pc_scores s;
    if (pc_scores_compute(ds.y + t0, out, ntr, nte, &s)) pc_cli_die("metrics failed");
    char path[1024];
    snprintf(path, sizeof path, "%s-metrics.tsv", argv[3]);
    FILE *fp;
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "linear-arx-baseline");
    fprintf(fp, "# model: linear ARX, taps u(t)..u(t-%d), y(t-1)..y(t-%d), intercept; least squares\n",
            R_DELAYS, Q_DELAYS);
    fprintf(fp, "# record: %s; seed %llu; evaluation one-step-ahead\n", argv[2],
            (unsigned long long)seed);
    pc_scores_write(fp, &s);
    pc_dataset_free(&ds);
    free(beta), free(out);
    pc_cli_finish();
    return 0;
}
