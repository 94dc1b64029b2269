/* input-ablation -- does NARX-R use the irregularity at all?  The same model,
 * taps, training (eqs. 9-12, the selected gamma/eta/initialisation, 500 epochs)
 * and seed as fig07-narx-training, but the input is replaced by an independent
 * draw from the irregularity's distribution, which carries no information about
 * the force.  If its Table 1 metrics equal NARX-R's, the paper's correlation
 * comes from the fed-back force, not from u.
 * usage: input-ablation SEED RECORD CHOSEN OUTPREFIX (writes OUTPREFIX-metrics.tsv) */
#include "pc_data.h"
#include "pc_fit.h"
#include "pc_narx.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_chosen.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <stdlib.h>
#include <stdio.h>

enum { R_DELAYS = PC_PAPER_NARX_R, Q_DELAYS = PC_PAPER_NARX_Q, N_HID = PC_PAPER_NARX_HIDDEN,
       EPOCHS = PC_PAPER_NARX_EPOCHS };
/* Weights from NARX-R's stream (identical initial weights); the replacement
 * input from a stream of its own. */

int main(int argc, char **argv)
{
    pc_cli_init("input-ablation");
    if (argc != 5) pc_cli_die("usage: input-ablation SEED RECORD CHOSEN OUTPREFIX");
    uint64_t seed = pc_cli_u64("SEED", argv[1]);
    const char *chosen = argv[3];
    pc_sgdreg_param sp;
    double init_a;
    pc_chosen_narx(chosen, EPOCHS, &sp, &init_a);
    char err[512];
    pc_dataset ds;
    if (pc_dataset_load(argv[2], "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
        pc_cli_die("%s", err);
    pc_rng rng;
    pc_rng_seed_stream(&rng, seed, PC_STREAM_ABLATION_INPUT);
    pc_data_irregularity(&rng, 0.5, ds.n, ds.u); /* then rescaled to [0, 1] like u */
    pc_minmax s;
    if (pc_minmax_fit(ds.u, ds.n, &s)) pc_cli_die("constant replacement input");
    pc_minmax_apply(&s, ds.u, ds.n, ds.u);

    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, R_DELAYS, Q_DELAYS);
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), N_HID, PC_NN_LAMBDA_TANSIG);
    const size_t t0 = pc_tdl_maxdelay(&tdl), ntr = ds.n_train - t0, nte = ds.n - ds.n_train;
    double *w = malloc(pc_nn_nparam(&net) * sizeof *w), *row = malloc(net.n_in * sizeof *row),
           *out = malloc((ntr + nte) * sizeof *out);
    if (!w || !row || !out) pc_cli_die("out of memory");
    pc_rng_seed_stream(&rng, seed, PC_STREAM_NARX_INIT);
    if (init_a > 0) pc_nn_init_uniform(&net, w, init_a, &rng);
    else pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
    int rc = pc_fit_narx_sgdreg(&net, &tdl, ds.u, ds.y, ds.n, t0, ntr, &sp, NULL, w, NULL);
    if (rc) pc_cli_die("training failed: %s", pc_strerror(rc));
    if ((rc = pc_narx_predict(&net, w, &tdl, ds.u, ds.y, ds.n, t0, ntr + nte, row, out)))
        pc_cli_die("evaluation failed: %s", pc_strerror(rc));
    pc_scores sc;
    if (pc_scores_compute(ds.y + t0, out, ntr, nte, &sc)) pc_cli_die("metrics failed");
    char path[1024];
    snprintf(path, sizeof path, "%s-metrics.tsv", argv[4]);
    FILE *fp;
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "input-ablation");
    fprintf(fp, "# model: NARX-R as fig07-narx-training, input replaced by an independent "
                  "uniform draw (stream %d); gamma %g eta %g init_a %g\n",
            PC_STREAM_ABLATION_INPUT, sp.gamma, sp.eta, init_a);
    fprintf(fp, "# record: %s; seed %llu; evaluation one-step-ahead\n", argv[2],
            (unsigned long long)seed);
    pc_scores_write(fp, &sc);
    pc_dataset_free(&ds);
    free(w), free(row), free(out);
    pc_cli_finish();
    return 0;
}
