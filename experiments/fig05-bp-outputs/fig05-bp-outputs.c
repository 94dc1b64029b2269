/* fig05-bp-outputs -- the BP baseline of the paper's section 4.2: a static
 * feed-forward network (one tansig hidden layer, linear output) on the input
 * window u(t)..u(t-R), no output feedback, trained by Levenberg-Marquardt
 * (trainlm semantics) with MATLAB's default early stopping on a validation
 * tail of the training block.  The paper gives neither the input nor the size:
 * R and the hidden size come from select-hyperparameters (training block only).
 * Writes the outputs (Figure 5), the training curve and the Table 1 metrics.
 * usage: fig05-bp-outputs SEED RECORD CHOSEN OUTPREFIX
 *   CHOSEN: key = value file with bp_window (R) and bp_hidden. */
#include "pc_fit.h"
#include "pc_lm.h"
#include "pc_nn.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_tdl.h"
#include "pc_chosen.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <string.h>
#include <stdlib.h>
#include <stdio.h>

/* First target: sample 46, as NARX-R, so every window size is scored on the
 * same targets. */
enum { FIRST_TARGET = PC_PAPER_FIRST_TARGET, EPOCHS = PC_PAPER_BP_EPOCHS, MAX_FAIL = PC_PAPER_BP_MAX_FAIL };

int main(int argc, char **argv)
{
    pc_cli_init("fig05-bp-outputs");
    if (argc != 5) pc_cli_die("usage: fig05-bp-outputs SEED RECORD CHOSEN OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    const char *rec = argv[2], *chosen = argv[3], *prefix = argv[4];
    size_t R, H;
    pc_chosen_bp(chosen, FIRST_TARGET, &R, &H);

    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(rec, "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_tdl tdl;
    pc_nn net;
    if (pc_tdl_init(&tdl, 0, R, 0) || pc_nn_shape(&net, pc_tdl_ncols(&tdl), H, PC_NN_LAMBDA_TANSIG))
        pc_cli_die("invalid network shape");
    const size_t ntr = ds.n_train - FIRST_TARGET, nte = ds.n - ds.n_train;
    const size_t nfit = (size_t)(PC_PROTOCOL_FIT_FRACTION * ntr), nval = ntr - nfit;
    const size_t ncol = pc_tdl_ncols(&tdl), P = pc_nn_nparam(&net), nall = ntr + nte;
    double *X = malloc(nall * ncol * sizeof *X), *d = malloc(nall * sizeof *d);
    double *w = malloc(P * sizeof *w), *out = malloc(nall * sizeof *out);
    double *mse = malloc((EPOCHS + 1) * sizeof *mse), *vmse = malloc((EPOCHS + 1) * sizeof *vmse);
    if (!X || !d || !w || !out || !mse || !vmse) pc_cli_die("out of memory");
    pc_tdl_build(&tdl, ds.u, ds.y, ds.n, FIRST_TARGET, nall, X, d);

    pc_rng rng;
    pc_rng_seed_stream(&rng, seed, PC_STREAM_BP_INIT);
    if (pc_nn_init_nw(&net, w, 0.0, 1.0, &rng)) pc_cli_die("initialisation failed");
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = EPOCHS;
    lp.max_fail = MAX_FAIL;
    pc_lm_record lr;
    memset(&lr, 0, sizeof lr);
    lr.mse = mse;
    lr.val_mse = vmse;
    int rc = pc_fit_ff_lm(&net, &tdl, ds.u, ds.y, ds.n, FIRST_TARGET, nfit, nval, &lp, w, &lr);
    if (rc) pc_cli_die("training failed: %s", pc_strerror(rc));
    pc_nn_forward_rows(&net, w, X, nall, out);
    pc_scores s;
    if (pc_scores_compute(d, out, ntr, nte, &s)) pc_cli_die("metrics failed (constant output?)");

    char path[1024];
    FILE *fp;
    const char *what[] = {"curve", "outputs", "metrics"};
    for (int f = 0; f < 3; f++) {
        pc_cli_pathf(path, sizeof path, "%s-%s.tsv", prefix, what[f]);
        fp = pc_cli_create(path);
        pc_io_provenance(fp, "fig05-bp-outputs");
        fprintf(fp, "# model: BP, inputs u(t)..u(t-%zu), %zu hidden (tansig), linear output; "
                      "Levenberg-Marquardt (trainlm), early stopping max_fail %d\n",
                R, H, MAX_FAIL);
        fprintf(fp, "# record: %s (normalised over all %zu samples; train 1..%zu)\n", rec,
                ds.n, ds.n_train);
        fprintf(fp, "# fit targets: samples %d..%zu; validation tail: %zu..%zu\n",
                FIRST_TARGET + 1, FIRST_TARGET + nfit, FIRST_TARGET + nfit + 1, ds.n_train);
        fprintf(fp, "# seed: %llu (weight stream %d, Nguyen-Widrow)\n",
                (unsigned long long)seed, PC_STREAM_BP_INIT);
        fprintf(fp, "# lm: ran %zu epochs, best validation epoch %zu, stop: %s\n",
                lr.n_epochs, lr.best_epoch, pc_gn_stop_name(lr.stop));
        fprintf(fp, "# lm steps: %zu trials, %zu failed factorisations, %zu epochs in the "
                      "reduced (tridiagonal) form\n", lr.n_trials, lr.n_fail_total, lr.n_reduced);
        if (f == 0) {
            fprintf(fp, "# epoch\tfit_mse\tvalidation_mse\n");
            for (size_t e = 0; e <= lr.n_epochs; e++)
                fprintf(fp, "%zu\t%.10g\t%.10g\n", e, mse[e], vmse[e]);
        } else if (f == 1) {
            fprintf(fp, "# sample\tblock\ttarget\toutput\n");
            for (size_t k = 0; k < nall; k++)
                fprintf(fp, "%zu\t%d\t%.10g\t%.10g\n", FIRST_TARGET + k + 1, k >= ntr, d[k],
                        out[k]);
        } else {
            fprintf(fp, "# evaluation: training = all %zu training targets (fit + validation tail)\n", ntr);
            pc_scores_write(fp, &s);
        }
    }
    pc_dataset_free(&ds);
    free(X), free(d), free(w), free(out), free(mse), free(vmse);
    pc_cli_finish();
    return 0;
}
