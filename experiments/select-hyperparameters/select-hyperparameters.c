/* select-hyperparameters -- chooses what the paper leaves open, looking only at
 * the training block (samples 1..1300) of the canonical record: the NARX-R
 * regularisation ratio gamma, learning rate eta and initialisation, and the BP
 * input window and hidden size.  Each candidate is fitted on the first 80 % of
 * the training targets and scored on the remaining 20 % (the validation tail),
 * with the scaling of eq. (13) re-fitted on the training block alone so that
 * not even the range of the testing block is seen.  The grids are fixed here;
 * the NARX-R gamma grid was widened twice, each time after a review noted that
 * the choice sat on the grid's edge (first {0, 0.1, 0.3}, then {0, 0.1, 0.3,
 * 0.6}, whose choice was 0.6); on the present grid the choice is still 0.6,
 * now inside it.  Each widening, too, looked only at the validation tail.
 * Ties go to the earlier grid entry.
 * usage: select-hyperparameters RECORD TABLE.tsv CHOSEN.txt MACROS.tex */
#include "pc_fit.h"
#include "pc_metrics.h"
#include "pc_narx.h"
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

enum { FIRST_TARGET = PC_PAPER_FIRST_TARGET, NARX_R = PC_PAPER_NARX_R, NARX_Q = PC_PAPER_NARX_Q,
       NARX_HID = PC_PAPER_NARX_HIDDEN, NARX_EPOCHS = PC_PAPER_NARX_EPOCHS };
enum { SELECT_SEED = 1 };

static const double GAMMAS[] = {0.0, 0.1, 0.3, 0.6, 0.8, 0.9};
static const double ETAS[] = {0.001, 0.003, 0.01, 0.03};
static const double INIT_A[] = {0.0, 0.1}; /* 0 = Nguyen-Widrow, a = uniform [-a, a] */
static const size_t BP_WINDOWS[] = {0, 9, 45};
static const size_t BP_HIDDEN[] = {5, 10, 20};

#define N_ELEM(a) (sizeof(a) / sizeof((a)[0]))
/* For the report only: how many candidates lie within this fraction of the
 * best validation RMSE (how flat the criterion is). */
#define NEAR_FRACTION 0.01

int main(int argc, char **argv)
{
    pc_cli_init("select-hyperparameters");
    if (argc != 5) pc_cli_die("usage: select-hyperparameters RECORD TABLE.tsv CHOSEN.txt MACROS.tex");
    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(argv[1], "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    /* From here on only samples 0..n_train-1 are read. */
    if (pc_dataset_refit(&ds, ds.n_train)) pc_cli_die("training block is constant");
    const size_t ntr = ds.n_train - FIRST_TARGET;
    const size_t nfit = (size_t)(PC_PROTOCOL_FIT_FRACTION * ntr), nval = ntr - nfit;
    const size_t tval = FIRST_TARGET + nfit;

    FILE *fp;
    fp = pc_cli_create(argv[2]);
        pc_io_provenance(fp, "select-hyperparameters");
    fprintf(fp, "# record: %s, training block 1..%zu only, rescaled on it\n", argv[1], ds.n_train);
    fprintf(fp, "# fit targets: samples %d..%zu; validation targets: %zu..%zu\n",
            FIRST_TARGET + 1, tval, tval + 1, ds.n_train);
    fprintf(fp, "# NARX-R: %d epochs of eqs. (9)-(12), one-step-ahead validation RMSE;"
                " BP: trainlm with early stopping on the same tail, RMSE at the best epoch\n",
            NARX_EPOCHS);
    fprintf(fp, "# model\tgamma\teta\tinit_a\twindow\thidden\tfit_rmse\tvalidation_rmse\tchosen\n");

    /* ---- NARX-R ---- */
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, NARX_R, NARX_Q);
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), NARX_HID, PC_NN_LAMBDA_TANSIG);
    size_t P = pc_nn_nparam(&net), ncol = pc_tdl_ncols(&tdl);
    double *w = malloc(P * sizeof *w), *curve = malloc(NARX_EPOCHS * sizeof *curve);
    double *row = malloc(ncol * sizeof *row), *pred = malloc(nval * sizeof *pred);
    if (!w || !curve || !row || !pred) pc_cli_die("out of memory");
    double best = INFINITY, bg = 0, be = 0, ba = 0;
    size_t ncfg = N_ELEM(GAMMAS) * N_ELEM(ETAS) * N_ELEM(INIT_A);
    double *vr = malloc(ncfg * sizeof *vr), *fr = malloc(ncfg * sizeof *fr);
    size_t c = 0;
    for (size_t ia = 0; ia < N_ELEM(INIT_A); ia++)
        for (size_t ig = 0; ig < N_ELEM(GAMMAS); ig++)
            for (size_t ie = 0; ie < N_ELEM(ETAS); ie++, c++) {
                pc_rng rng;
                pc_rng_seed_stream(&rng, SELECT_SEED, PC_STREAM_NARX_INIT);
                if (INIT_A[ia] > 0) pc_nn_init_uniform(&net, w, INIT_A[ia], &rng);
                else pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
                pc_sgdreg_param sp;
                pc_sgdreg_param_default(&sp);
                sp.gamma = GAMMAS[ig], sp.eta = ETAS[ie], sp.epochs = NARX_EPOCHS;
                int rc = pc_fit_narx_sgdreg(&net, &tdl, ds.u, ds.y, ds.n_train, FIRST_TARGET,
                                            nfit, &sp, NULL, w, curve);
                double v = INFINITY;
                if (rc == PC_OK) {
                    pc_narx_predict(&net, w, &tdl, ds.u, ds.y, ds.n_train, tval, nval, row, pred);
                    pc_metrics_rmse(ds.y + tval, pred, nval, &v);
                }
                vr[c] = isfinite(v) ? v : INFINITY; /* a diverged run is never chosen */
                fr[c] = rc == PC_OK ? curve[NARX_EPOCHS - 1] : NAN;
                if (vr[c] < best) best = vr[c], bg = GAMMAS[ig], be = ETAS[ie], ba = INIT_A[ia];
            }
    c = 0;
    for (size_t ia = 0; ia < N_ELEM(INIT_A); ia++)
        for (size_t ig = 0; ig < N_ELEM(GAMMAS); ig++)
            for (size_t ie = 0; ie < N_ELEM(ETAS); ie++, c++)
                fprintf(fp, "NARX-R\t%g\t%g\t%g\t%d\t%d\t%.6f\t%.6f\t%d\n", GAMMAS[ig], ETAS[ie],
                        INIT_A[ia], NARX_R, NARX_HID, fr[c], vr[c],
                        GAMMAS[ig] == bg && ETAS[ie] == be && INIT_A[ia] == ba);
    double narx_best = best;

    /* ---- BP ---- */
    best = INFINITY;
    size_t bw = 0, bh = 0, nb = N_ELEM(BP_WINDOWS) * N_ELEM(BP_HIDDEN), ib = 0;
    double *bv = malloc(nb * sizeof *bv), *bf = malloc(nb * sizeof *bf);
    if (!bv || !bf) pc_cli_die("out of memory");
    for (size_t iw = 0; iw < N_ELEM(BP_WINDOWS); iw++)
        for (size_t ih = 0; ih < N_ELEM(BP_HIDDEN); ih++, ib++) {
            pc_tdl bt;
            pc_nn bn;
            pc_tdl_init(&bt, 0, BP_WINDOWS[iw], 0);
            pc_nn_shape(&bn, pc_tdl_ncols(&bt), BP_HIDDEN[ih], PC_NN_LAMBDA_TANSIG);
            size_t bp = pc_nn_nparam(&bn);
            double *bw_ = malloc(bp * sizeof *bw_), *vm = malloc(1001 * sizeof *vm),
                   *fm = malloc(1001 * sizeof *fm);
            if (!bw_ || !vm || !fm) pc_cli_die("out of memory");
            pc_rng rng;
            pc_rng_seed_stream(&rng, SELECT_SEED, PC_STREAM_BP_INIT);
            pc_nn_init_nw(&bn, bw_, 0.0, 1.0, &rng);
            pc_lm_param lp;
            pc_lm_param_default(&lp);
            pc_lm_record lr;
            memset(&lr, 0, sizeof lr);
            lr.val_mse = vm;
            lr.mse = fm;
            int rc = pc_fit_ff_lm(&bn, &bt, ds.u, ds.y, ds.n_train, FIRST_TARGET, nfit, nval,
                                  &lp, bw_, &lr);
            double v = rc == PC_OK ? sqrt(vm[lr.best_epoch]) : INFINITY;
            bv[ib] = isfinite(v) ? v : INFINITY;
            bf[ib] = rc == PC_OK ? sqrt(fm[lr.best_epoch]) : NAN;
            if (bv[ib] < best) best = bv[ib], bw = BP_WINDOWS[iw], bh = BP_HIDDEN[ih];
            free(bw_), free(vm), free(fm);
        }
    ib = 0;
    for (size_t iw = 0; iw < N_ELEM(BP_WINDOWS); iw++)
        for (size_t ih = 0; ih < N_ELEM(BP_HIDDEN); ih++, ib++)
            fprintf(fp, "BP\tNA\tNA\tNA\t%zu\t%zu\t%.6f\t%.6f\t%d\n", BP_WINDOWS[iw],
                    BP_HIDDEN[ih], bf[ib], bv[ib], BP_WINDOWS[iw] == bw && BP_HIDDEN[ih] == bh);
    fprintf(fp, "# chosen: NARX-R gamma %g eta %g init_a %g (validation RMSE %.6f); "
                "BP window %zu hidden %zu (validation RMSE %.6f)\n",
            bg, be, ba, narx_best, bw, bh, best);

    fp = pc_cli_create(argv[3]);
    fprintf(fp, "# chosen by select-hyperparameters on the training block of %s\n", argv[1]);
    fprintf(fp, "narx_gamma = %.17g\nnarx_eta = %.17g\nnarx_init_a = %.17g\n", bg, be, ba);
    fprintf(fp, "bp_window = %zu\nbp_hidden = %zu\n", bw, bh);

    fp = pc_cli_create(argv[4]);
    fprintf(fp, "%% generated by experiments/select-hyperparameters\n");
    pc_io_macrof(fp, "SelNarxGamma", "%g", bg);
    pc_io_macrof(fp, "SelNarxEta", "%g", be);
    pc_io_macro(fp, "SelNarxInit", ba > 0 ? "uniform" : "Nguyen--Widrow");
    pc_io_macrof(fp, "SelNarxInitA", "%g", ba);
    pc_io_macrof(fp, "SelNarxValRmse", "%.4f", narx_best);
    pc_io_macrof(fp, "SelBpWindow", "%zu", bw);
    pc_io_macrof(fp, "SelBpHidden", "%zu", bh);
    pc_io_macrof(fp, "SelBpValRmse", "%.4f", best);
    pc_io_macrof(fp, "SelNarxConfigs", "%zu", ncfg);
    pc_io_macrof(fp, "SelBpConfigs", "%zu", N_ELEM(BP_WINDOWS) * N_ELEM(BP_HIDDEN));
    pc_io_macrof(fp, "SelFitTargets", "%zu", nfit);
    pc_io_macrof(fp, "SelValTargets", "%zu", nval);
    pc_io_macrof(fp, "SelFitPct", "%.0f", 100 * PC_PROTOCOL_FIT_FRACTION);
    pc_io_macrof(fp, "SelValPct", "%.0f", 100 * (1 - PC_PROTOCOL_FIT_FRACTION));
    /* How flat the criterion is: the worst finite validation RMSE and how many
     * candidates lie within 1 % of the best. */
    double worst = 0;
    size_t near = 0;
    for (size_t k = 0; k < ncfg; k++) {
        if (isfinite(vr[k]) && vr[k] > worst) worst = vr[k];
        if (vr[k] <= (1 + NEAR_FRACTION) * narx_best) near++;
    }
    pc_io_macrof(fp, "SelNarxValWorst", "%.4f", worst);
    pc_io_macrof(fp, "SelNearPct", "%g", 100 * NEAR_FRACTION);
    /* The constant predictor (the mean of the fit targets) on the tail: the
     * level a model that learns nothing reaches. */
    double cmean = 0, css = 0;
    for (size_t k = 0; k < nfit; k++) cmean += ds.y[FIRST_TARGET + k] / nfit;
    for (size_t k = 0; k < nval; k++) css += pow(ds.y[tval + k] - cmean, 2);
    pc_io_macrof(fp, "SelConstValRmse", "%.4f", sqrt(css / nval));
    double bpmin = INFINITY, bpmax = 0;
    for (size_t k = 0; k < nb; k++)
        if (isfinite(bv[k])) bpmin = fmin(bpmin, bv[k]), bpmax = fmax(bpmax, bv[k]);
    pc_io_macrof(fp, "SelBpValMin", "%.4f", bpmin);
    pc_io_macrof(fp, "SelBpValMax", "%.4f", bpmax);
    pc_io_macrof(fp, "SelNarxNearBest", "%zu", near);
    /* The gap between validation and fit RMSE (the paper's NARX-R testing over
     * training RMSE is about 2): the largest over the grid and its candidate,
     * the largest among the unregularised (gamma = 0) ones; how far the best
     * Nguyen-Widrow candidate is behind the best; the per-sample weight decay
     * eta 2 gamma / N_w of the chosen setting (eqs. 9-10). */
    double gmax = 0, gzero = 0, nw_best = INFINITY;
    size_t garg = 0;
    c = 0;
    for (size_t ia = 0; ia < N_ELEM(INIT_A); ia++)
        for (size_t ig = 0; ig < N_ELEM(GAMMAS); ig++)
            for (size_t ie = 0; ie < N_ELEM(ETAS); ie++, c++) {
                if (!isfinite(vr[c]) || !(fr[c] > 0)) continue;
                double ratio = vr[c] / fr[c];
                if (ratio > gmax) gmax = ratio, garg = c;
                if (GAMMAS[ig] == 0.0 && ratio > gzero) gzero = ratio;
                if (INIT_A[ia] == 0.0 && vr[c] < nw_best) nw_best = vr[c];
            }
    size_t gi = garg / (N_ELEM(GAMMAS) * N_ELEM(ETAS)), gg = garg / N_ELEM(ETAS) % N_ELEM(GAMMAS),
           ge = garg % N_ELEM(ETAS);
    pc_io_macrof(fp, "SelMaxGapRatio", "%.2f", gmax);
    pc_io_macrof(fp, "SelMaxGapGamma", "%g", GAMMAS[gg]);
    pc_io_macrof(fp, "SelMaxGapEta", "%g", ETAS[ge]);
    pc_io_macro(fp, "SelMaxGapInit", INIT_A[gi] > 0 ? "uniform" : "Nguyen--Widrow");
    pc_io_macrof(fp, "SelGammaZeroMaxGap", "%.2f", gzero);
    pc_io_macrof(fp, "SelNwBestPctWorse", "%.0f", 100 * (nw_best - narx_best) / narx_best);
    double decay = be * 2 * bg / (double)pc_nn_nweight(&net);
    int dexp = decay > 0 ? (int)floor(log10(decay)) : 0;
    pc_io_macrof(fp, "SelDecayPerSample", "$%.1f\\times10^{%d}$", decay > 0 ? decay / pow(10, dexp) : 0.0, dexp);
    /* The grids as lists, and where the chosen gamma and eta lie in theirs. */
    char glist[256], elist[256];
    size_t gk = 0, ek = 0;
    for (size_t i = 0; i < N_ELEM(GAMMAS); i++)
        gk += (size_t)snprintf(glist + gk, sizeof glist - gk, "%s%g", i ? ", " : "", GAMMAS[i]);
    for (size_t i = 0; i < N_ELEM(ETAS); i++)
        ek += (size_t)snprintf(elist + ek, sizeof elist - ek, "%s%g", i ? ", " : "", ETAS[i]);
    pc_io_macro(fp, "SelGammaGrid", glist);
    pc_io_macro(fp, "SelEtaGrid", elist);
    pc_io_macrof(fp, "SelGammaMax", "%g", GAMMAS[N_ELEM(GAMMAS) - 1]);
    pc_io_macro(fp, "SelNarxGammaWhere", bg == GAMMAS[0] || bg == GAMMAS[N_ELEM(GAMMAS) - 1]
                                              ? "on the edge of its grid" : "inside its grid");
    pc_io_macro(fp, "SelNarxEtaWhere", be == ETAS[0] || be == ETAS[N_ELEM(ETAS) - 1]
                                            ? "on the edge of its grid" : "inside its grid");
    /* What the regularisation does to the criterion: the validation RMSE of the
     * chosen eta and initialisation at gamma = 0, and the best at each gamma. */
    c = 0;
    double at_zero = NAN;
    for (size_t ia = 0; ia < N_ELEM(INIT_A); ia++)
        for (size_t ig = 0; ig < N_ELEM(GAMMAS); ig++)
            for (size_t ie = 0; ie < N_ELEM(ETAS); ie++, c++)
                if (GAMMAS[ig] == 0.0 && ETAS[ie] == be && INIT_A[ia] == ba) at_zero = vr[c];
    pc_io_macrof(fp, "SelNarxValRmseGammaZero", "%.4f", at_zero);
    /* BP: how many candidates beat the constant predictor on the tail. */
    size_t bp_beat = 0;
    for (size_t k = 0; k < nb; k++) bp_beat += bv[k] < sqrt(css / nval);
    pc_io_macrof(fp, "SelBpNBeatConst", "%zu", bp_beat);
    pc_io_macrof(fp, "SelBpBestMargin", "%.4f", sqrt(css / nval) - best);
    pc_io_macrof(fp, "ProtoTrainLast", "%zu", ds.n_train);
    pc_io_macrof(fp, "ProtoTestFirst", "%zu", ds.n_train + 1);
    pc_io_macrof(fp, "ProtoTestLast", "%zu", ds.n);
    pc_dataset_free(&ds);
    free(w), free(curve), free(row), free(pred), free(vr), free(fr), free(bv), free(bf);
    pc_cli_finish();
    return 0;
}
