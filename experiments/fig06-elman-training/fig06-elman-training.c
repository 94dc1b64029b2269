/* fig06-elman-training -- the Elman-LM baseline of the paper's section 4.2: an
 * Elman network (input u(t), 20 tansig hidden nodes whose previous state is the
 * context, linear output) trained by Levenberg-Marquardt (trainlm semantics) for
 * at most 300 epochs on the training block, with the Jacobian either in MATLAB
 * elmannet's static approximation ("static", the faithful reading) or exact
 * through time ("exact").  Writes the training curve (Figure 6), the outputs
 * (Figures 8 and 10) and the Table 1 metrics.
 * usage: fig06-elman-training SEED RECORD static|exact OUTPREFIX */
#include "pc_elman.h"
#include "pc_fit.h"
#include "pc_gn.h"
#include "pc_lm.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include <stdio.h>

enum { N_HID = PC_PAPER_ELMAN_HIDDEN, EPOCHS = PC_PAPER_ELMAN_EPOCHS };
/* The weight stream (PC_STREAM_ELMAN_INIT) is the same for both Jacobians,
 * so the two variants start from identical weights. */

int main(int argc, char **argv)
{
    pc_cli_init("fig06-elman-training");
    if (argc != 5) pc_cli_die("usage: fig06-elman-training SEED RECORD static|exact OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    const char *rec = argv[2], *prefix = argv[4];
    int mode;
    if (strcmp(argv[3], "static") == 0) mode = PC_ELMAN_JAC_STATIC;
    else if (strcmp(argv[3], "exact") == 0) mode = PC_ELMAN_JAC_EXACT;
    else pc_cli_die("JACOBIAN: '%s' is neither 'static' nor 'exact'", argv[3]);

    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(rec, "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_elman net;
    if (pc_elman_shape(&net, N_HID, PC_NN_LAMBDA_TANSIG)) pc_cli_die("invalid network shape");
    const size_t P = pc_elman_nparam(&net), ntr = ds.n_train, nte = ds.n - ds.n_train;
    double *w = malloc(P * sizeof *w), *out = malloc(ds.n * sizeof *out);
    double *mse = malloc((EPOCHS + 1) * sizeof *mse), *mu = malloc((EPOCHS + 1) * sizeof *mu),
           *grad = malloc((EPOCHS + 1) * sizeof *grad);
    pc_elman_workspace *ews = pc_elman_workspace_alloc(N_HID, ds.n);
    if (!w || !out || !mse || !mu || !grad || !ews) pc_cli_die("out of memory");

    pc_rng rng;
    pc_rng_seed_stream(&rng, seed, PC_STREAM_ELMAN_INIT);
    if (pc_elman_init_nw(&net, w, 0.0, 1.0, &rng)) pc_cli_die("initialisation failed");
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = EPOCHS;
    pc_lm_record lr;
    memset(&lr, 0, sizeof lr);
    lr.mse = mse;
    lr.mu = mu;
    lr.grad = grad;
    int rc = pc_fit_elman_lm(&net, ds.u, ds.y, ntr, mode, &lp, w, &lr);
    if (rc) pc_cli_die("training failed: %s", pc_strerror(rc));

    /* Outputs over the whole record from h(0) = 0: the testing block continues
     * from the state the training block ends in, as the network runs on. */
    pc_elman_forward(&net, w, ds.u, ds.n, NULL, ews, out, NULL);
    pc_scores s;
    if (pc_scores_compute(ds.y, out, ntr, nte, &s)) pc_cli_die("metrics failed (constant output?)");

    /* The stop reason as the report typesets it. */
    const char *stop_tex = lr.stop == PC_LM_STOP_EPOCHS ? "the epoch limit"
                         : lr.stop == PC_LM_STOP_GOAL ? "the goal"
                         : lr.stop == PC_LM_STOP_MIN_GRAD ? "min\\_grad"
                         : lr.stop == PC_LM_STOP_MU_MAX ? "$\\mu_\\mathrm{max}$"
                         : pc_gn_stop_name(lr.stop);
    char path[1024];
    FILE *fp;
    const char *what[] = {"curve", "outputs", "metrics"};
    for (int f = 0; f < 3; f++) {
        pc_cli_pathf(path, sizeof path, "%s-%s.tsv", prefix, what[f]);
        fp = pc_cli_create(path);
        pc_io_provenance(fp, "fig06-elman-training");
        fprintf(fp, "# model: Elman, input u(t), %d hidden (tansig), context h(t-1), "
                      "linear output; Levenberg-Marquardt (trainlm), %s Jacobian\n",
                N_HID, argv[3]);
        fprintf(fp, "# record: %s (normalised over all %zu samples; train 1..%zu)\n", rec,
                ds.n, ds.n_train);
        fprintf(fp, "# seed: %llu (weight stream %d, Nguyen-Widrow)\n",
                (unsigned long long)seed, PC_STREAM_ELMAN_INIT);
        fprintf(fp, "# lm: mu0 %g, dec %g, inc %g, max %g, min_grad %g, epochs %d; "
                      "ran %zu, stop: %s\n",
                lp.mu0, lp.mu_dec, lp.mu_inc, lp.mu_max, lp.min_grad, EPOCHS, lr.n_epochs,
                pc_gn_stop_name(lr.stop));
        fprintf(fp, "# lm steps: %zu trials, %zu failed factorisations, %zu epochs in the "
                      "reduced (tridiagonal) form\n", lr.n_trials, lr.n_fail_total, lr.n_reduced);
        if (f == 0) {
            fprintf(fp, "# epoch\ttrain_mse\tmu\n");
            for (size_t e = 0; e <= lr.n_epochs; e++)
                fprintf(fp, "%zu\t%.10g\t%.3g\n", e, mse[e], mu[e]);
        } else if (f == 1) {
            fprintf(fp, "# sample\tblock\ttarget\toutput\n");
            for (size_t k = 0; k < ds.n; k++)
                fprintf(fp, "%zu\t%d\t%.10g\t%.10g\n", k + 1, k >= ntr, ds.y[k], out[k]);
        } else {
            fprintf(fp, "# evaluation: network run over the whole record from h(0) = 0\n");
            pc_scores_write(fp, &s);
        }
    }
    pc_cli_pathf(path, sizeof path, "%s-macros.tex", prefix);
    fp = pc_cli_create(path);
    const char *pre = mode == PC_ELMAN_JAC_STATIC ? "ElmanStatic" : "ElmanExact";
    char name[64];
    fprintf(fp, "%% generated by fig06-elman-training, seed %llu, %s Jacobian\n",
            (unsigned long long)seed, argv[3]);
    pc_io_macrof(fp, mode == PC_ELMAN_JAC_STATIC ? "ElmanHidden" : "ElmanExactHidden", "%d", N_HID);
    pc_io_macrof(fp, mode == PC_ELMAN_JAC_STATIC ? "ElmanEpochs" : "ElmanExactEpochs", "%d", EPOCHS);
    pc_io_macrof(fp, mode == PC_ELMAN_JAC_STATIC ? "ElmanParams" : "ElmanExactParams", "%zu", P);
    if (mode == PC_ELMAN_JAC_STATIC) { /* trainlm's schedule, for the report */
        pc_io_macrof(fp, "LmMuZero", "%g", lp.mu0);
        pc_io_macrof(fp, "LmMuDec", "%g", lp.mu_dec);
        pc_io_macrof(fp, "LmMuInc", "%g", lp.mu_inc);
        pc_io_macrof(fp, "LmMuMaxExp", "%.0f", log10(lp.mu_max));
        pc_io_macrof(fp, "LmCholTrials", "%d", PC_GN_CHOL_TRIALS);
        pc_io_macrof(fp, "LmMinGradExp", "%.0f", log10(lp.min_grad));
        pc_io_macrof(fp, "ProtoTrainSamples", "%zu", ntr);
    }
    snprintf(name, sizeof name, "%sEpochsRun", pre);
    pc_io_macrof(fp, name, "%zu", lr.n_epochs);
    snprintf(name, sizeof name, "%sStop", pre);
    pc_io_macro(fp, name, stop_tex);
    snprintf(name, sizeof name, "%sInitMse", pre);
    pc_io_macrof(fp, name, "%.3f", mse[0]);
    double gmax = 0;
    for (size_t e = 0; e <= lr.n_epochs; e++)
        if (isfinite(grad[e]) && grad[e] > gmax) gmax = grad[e];
    snprintf(name, sizeof name, "%sMaxGrad", pre);
    int gexp = gmax > 0 ? (int)floor(log10(gmax)) : 0;
    pc_io_macrof(fp, name, "$%.1f\\times10^{%d}$", gmax > 0 ? gmax / pow(10, gexp) : 0.0, gexp);
    snprintf(name, sizeof name, "%sFinalMse", pre);
    pc_io_macrof(fp, name, "%.4f", mse[lr.n_epochs]);
    pc_elman_workspace_free(ews);
    pc_dataset_free(&ds);
    free(w), free(out), free(mse), free(mu), free(grad);
    pc_cli_finish();
    return 0;
}
