/* fig07-narx-training -- NARX-R, the paper's method (section 3): a NARX network
 * with input taps u(t)..u(t-45), fed-back measured outputs y(t-1)..y(t-45) and
 * 17 tansig hidden nodes, trained by the regularised per-sample gradient
 * descent of eqs. (6)-(12) for 500 epochs; one seed per run.  Writes the
 * training curve (Figure 7), the one-step-ahead and free-run outputs (Figures 9
 * and 11) and the Table 1 metrics of both evaluations.
 * usage: fig07-narx-training SEED RECORD CHOSEN OUTPREFIX
 *   CHOSEN: key = value file of select-hyperparameters (narx_gamma, narx_eta,
 *   narx_init_a: 0 = Nguyen-Widrow, a > 0 = uniform on [-a, a]). */
#include "pc_fit.h"
#include "pc_narx.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sgdreg.h"
#include "pc_chosen.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <string.h>
#include <stdlib.h>
#include <stdio.h>

/* The paper's structure (section 4.2). */
enum { R_DELAYS = PC_PAPER_NARX_R, Q_DELAYS = PC_PAPER_NARX_Q, N_HID = PC_PAPER_NARX_HIDDEN,
       EPOCHS = PC_PAPER_NARX_EPOCHS };

int main(int argc, char **argv)
{
    pc_cli_init("fig07-narx-training");
    if (argc != 5) pc_cli_die("usage: fig07-narx-training SEED RECORD CHOSEN OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    const char *rec = argv[2], *chosen = argv[3], *prefix = argv[4];
    pc_sgdreg_param sp;
    double init_a;
    pc_chosen_narx(chosen, EPOCHS, &sp, &init_a);

    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(rec, "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_tdl tdl;
    pc_nn net;
    if (pc_tdl_init(&tdl, 0, R_DELAYS, Q_DELAYS) ||
        pc_nn_shape(&net, pc_tdl_ncols(&tdl), N_HID, PC_NN_LAMBDA_TANSIG))
        pc_cli_die("invalid network shape");
    const size_t t0 = pc_tdl_maxdelay(&tdl);        /* first target: sample 46 */
    const size_t ntr = ds.n_train - t0, nte = ds.n - ds.n_train;
    const size_t ncol = pc_tdl_ncols(&tdl), P = pc_nn_nparam(&net);
    double *w = malloc(P * sizeof *w), *curve = malloc(EPOCHS * sizeof *curve);
    double *row = malloc(ncol * sizeof *row);
    double *sp_out = malloc((ntr + nte) * sizeof *sp_out);
    double *fr_out = malloc((ntr + nte) * sizeof *fr_out);
    if (!w || !curve || !row || !sp_out || !fr_out) pc_cli_die("out of memory");

    pc_rng rng;
    pc_rng_seed_stream(&rng, seed, PC_STREAM_NARX_INIT);
    int rc = init_a > 0 ? pc_nn_init_uniform(&net, w, init_a, &rng)
                        : pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
    if (rc) pc_cli_die("initialisation failed: %s", pc_strerror(rc));
    rc = pc_fit_narx_sgdreg(&net, &tdl, ds.u, ds.y, ds.n, t0, ntr, &sp, NULL, w, curve);
    if (rc) pc_cli_die("training failed: %s", pc_strerror(rc));

    /* Series-parallel (one-step-ahead) outputs for every target t0..n-1, and
     * free-run outputs: over the training block from the measured history
     * before t0, over the testing block from the measured history before it. */
    if ((rc = pc_narx_predict(&net, w, &tdl, ds.u, ds.y, ds.n, t0, ntr + nte, row, sp_out)) ||
        (rc = pc_narx_freerun(&net, w, &tdl, ds.u, ds.y, ds.n, t0, ntr, row, fr_out)) ||
        (rc = pc_narx_freerun(&net, w, &tdl, ds.u, ds.y, ds.n, ds.n_train, nte, row, fr_out + ntr)))
        pc_cli_die("evaluation failed: %s", pc_strerror(rc));
    pc_scores s_sp, s_fr;
    if (pc_scores_compute(ds.y + t0, sp_out, ntr, nte, &s_sp) ||
        pc_scores_compute(ds.y + t0, fr_out, ntr, nte, &s_fr))
        pc_cli_die("metrics failed (constant output?)");

    char path[1024];
    FILE *fp;
    const char *what[] = {"curve", "outputs", "metrics", "freerun-metrics"};
    for (int f = 0; f < 4; f++) {
        pc_cli_pathf(path, sizeof path, "%s-%s.tsv", prefix, what[f]);
        fp = pc_cli_create(path);
        pc_io_provenance(fp, "fig07-narx-training");
        fprintf(fp, "# model: NARX-R, input delays 0..%d, feedback delays 1..%d, %d hidden "
                      "(tansig), linear output; eqs. (9)-(12), %d epochs, time order\n",
                R_DELAYS, Q_DELAYS, N_HID, EPOCHS);
        fprintf(fp, "# record: %s (normalised over all %zu samples; train 1..%zu)\n", rec,
                ds.n, ds.n_train);
        fprintf(fp, "# seed: %llu (weight stream %d)\n# gamma: %.6g\n# eta: %.6g\n"
                      "# init: %s %.6g\n",
                (unsigned long long)seed, PC_STREAM_NARX_INIT, sp.gamma, sp.eta,
                init_a > 0 ? "uniform" : "nguyen-widrow", init_a);
        if (f == 0) {
            fprintf(fp, "# epoch\ttrain_rmse\n");
            for (size_t e = 0; e < EPOCHS; e++) fprintf(fp, "%zu\t%.10g\n", e + 1, curve[e]);
        } else if (f == 1) {
            fprintf(fp, "# sample\tblock\ttarget\toutput\tfreerun\n");
            for (size_t k = 0; k < ntr + nte; k++)
                fprintf(fp, "%zu\t%d\t%.10g\t%.10g\t%.10g\n", t0 + k + 1, k >= ntr,
                        ds.y[t0 + k], sp_out[k], fr_out[k]);
        } else {
            fprintf(fp, "# evaluation: %s\n",
                    f == 2 ? "one-step-ahead (series-parallel), as Table 1"
                           : "free run (closed loop) from the measured history");
            pc_scores_write(fp, f == 2 ? &s_sp : &s_fr);
        }
    }
    pc_cli_pathf(path, sizeof path, "%s-macros.tex", prefix);
    fp = pc_cli_create(path);
    fprintf(fp, "%% generated by fig07-narx-training, seed %llu\n", (unsigned long long)seed);
    pc_io_macrof(fp, "NarxInDelays", "%d", R_DELAYS);
    pc_io_macrof(fp, "NarxFbDelays", "%d", Q_DELAYS);
    pc_io_macrof(fp, "NarxInputs", "%zu", ncol);
    pc_io_macrof(fp, "NarxHidden", "%d", N_HID);
    pc_io_macrof(fp, "NarxLambda", "%g", net.lambda);
    pc_io_macrof(fp, "NarxEpochs", "%d", EPOCHS);
    pc_io_macrof(fp, "NarxParams", "%zu", P);
    pc_io_macrof(fp, "NarxWeights", "%zu", pc_nn_nweight(&net));
    pc_io_macrof(fp, "NarxTrainTargets", "%zu", ntr);
    pc_io_macrof(fp, "NarxTestTargets", "%zu", nte);
    pc_io_macrof(fp, "NarxFirstTarget", "%zu", t0 + 1);
    pc_io_macrof(fp, "NarxFinalTrainRmse", "%.4f", curve[EPOCHS - 1]);
    pc_dataset_free(&ds);
    free(w), free(curve), free(row), free(sp_out), free(fr_out);
    pc_cli_finish();
    return 0;
}
