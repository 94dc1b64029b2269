/* pcfit -- fit one of the paper's models (section 4.2) to a paired record of
 * your own: NARX-R (eqs. 5-12), BP, Elman-LM (static or exact Jacobian) or a
 * linear ARX baseline, with the paper's protocol (min-max scaling over the
 * whole record, eq. 13; a time-ordered split into a training and a testing
 * block) and its metrics (eqs. 14-15).  The same library code as the
 * experiments.  Prints the Table 1 metrics; -o writes the outputs. */
#include "pc_fit.h"
#include "pc_narx.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_table.h"
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include <stdio.h>

static void usage(void)
{
    printf("usage: pcfit [options] RECORD\n"
           "Fit a model from an input column to an output column of RECORD (a table\n"
           "with '#' comment lines, the last naming the columns, e.g. pcsim output).\n\n"
           "  --model M          narx (default), bp, elman, elman-exact or arx\n"
           "  --input COL        input column (default u_mm)\n"
           "  --output COL       output column (default fc_noisy_N)\n"
           "  --train N          samples 1..N train, the rest test (default 65 %% of the record,\n"
           "                     1300 of 2000 as the paper)\n"
           "  --in-delays R      input taps u(t)..u(t-R) (narx, bp, arx; default 45)\n"
           "  --fb-delays Q      feedback taps y(t-1)..y(t-Q) (narx, arx; default 45)\n"
           "  --hidden H         hidden nodes (default narx 17, bp 10, elman 20)\n"
           "  --epochs E         epochs (default narx 500, bp 1000 with early stopping, elman 300)\n"
           "  --gamma G          NARX-R regularisation ratio of eq. 6, 0..1 (default 0.1)\n"
           "  --eta E            NARX-R learning rate (default 0.01)\n"
           "  --init-uniform A   initial weights uniform on [-A, A] (default: Nguyen-Widrow)\n"
           "  --seed N           seed of the weight initialisation (default 1; sub-stream as\n"
           "                     the experiments: 3 narx, 5 bp, 4 elman)\n"
           "  --first-target N   first target sample (1-based; default: largest delay + 1)\n"
           "  -o FILE            write sample, block, target, output (normalised) to FILE\n"
           "  --help             this text\n"
           "Metrics are printed on the normalised scale: train/test RMSE and R, and the\n"
           "least-squares line output = a*target + b.  Results are bit-reproducible for a\n"
           "given OPENBLAS_NUM_THREADS (the experiments use 1).\n");
}

static size_t count_arg(const char *opt, const char *v, size_t lo, size_t hi)
{
    if (!v) pc_cli_die("%s needs a value", opt);
    uint64_t x = pc_cli_u64(opt, v);
    if (x < lo || x > hi) pc_cli_die("%s: must be between %zu and %zu, got %s", opt, lo, hi, v);
    return (size_t)x;
}

int main(int argc, char **argv)
{
    pc_cli_init("pcfit");
    const char *model = "narx", *incol = "u_mm", *outcol = "fc_noisy_N", *out = NULL, *rec = NULL;
    size_t ntrain = 0, R = 45, Q = 45, hidden = 0, epochs = 0, first = 0;
    double gamma = 0.1, eta = 0.01, init_a = 0;
    uint64_t seed = 1;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(); return 0; }
        else if (!strcmp(a, "--model")) { if (!v) pc_cli_die("--model needs a value"); model = v; i++; }
        else if (!strcmp(a, "--input")) { if (!v) pc_cli_die("--input needs a value"); incol = v; i++; }
        else if (!strcmp(a, "--output")) { if (!v) pc_cli_die("--output needs a value"); outcol = v; i++; }
        else if (!strcmp(a, "--train")) { ntrain = count_arg(a, v, 1, (size_t)-1 / 2); i++; }
        else if (!strcmp(a, "--first-target")) { first = count_arg(a, v, 1, (size_t)-1 / 2); i++; }
        else if (!strcmp(a, "--in-delays")) { R = count_arg(a, v, 0, 10000); i++; }
        else if (!strcmp(a, "--fb-delays")) { Q = count_arg(a, v, 0, 10000); i++; }
        else if (!strcmp(a, "--hidden")) { hidden = count_arg(a, v, 1, 10000); i++; }
        else if (!strcmp(a, "--epochs")) { epochs = count_arg(a, v, 1, 1000000); i++; }
        else if (!strcmp(a, "--seed")) { if (!v) pc_cli_die("--seed needs a value"); seed = pc_cli_u64(a, v); i++; }
        else if (!strcmp(a, "--gamma")) {
            if (!v) pc_cli_die("--gamma needs a value");
            gamma = pc_cli_double(a, v), i++;
            if (!(gamma >= 0 && gamma <= 1)) pc_cli_die("--gamma: must lie in [0, 1], got %s", v);
        } else if (!strcmp(a, "--eta")) {
            if (!v) pc_cli_die("--eta needs a value");
            eta = pc_cli_double(a, v), i++;
            if (!(eta > 0)) pc_cli_die("--eta: must be positive, got %s", v);
        } else if (!strcmp(a, "--init-uniform")) {
            if (!v) pc_cli_die("--init-uniform needs a value");
            init_a = pc_cli_double(a, v), i++;
            if (!(init_a > 0)) pc_cli_die("--init-uniform: must be positive, got %s", v);
        } else if (!strcmp(a, "-o")) { if (!v) pc_cli_die("-o needs a value"); out = v; i++; }
        else if (a[0] == '-' && a[1]) pc_cli_die("unknown option '%s' (see pcfit --help)", a);
        else if (rec) pc_cli_die("more than one RECORD given ('%s', '%s')", rec, a);
        else rec = a;
    }
    if (!rec) pc_cli_die("no RECORD given (see pcfit --help)");
    int kind = !strcmp(model, "narx") ? 0 : !strcmp(model, "bp") ? 1 : !strcmp(model, "elman") ? 2
             : !strcmp(model, "elman-exact") ? 3 : !strcmp(model, "arx") ? 4 : -1;
    if (kind < 0) pc_cli_die("--model: '%s' is not narx, bp, elman, elman-exact or arx", model);

    char err[512];
    pc_table probe; /* the record's length decides the default split */
    if (pc_table_read(rec, &probe, err, sizeof err)) pc_cli_die("%s", err);
    size_t nrec = probe.nrow;
    pc_table_free(&probe);
    if (!ntrain) ntrain = (size_t)floor(0.65 * nrec);
    pc_dataset ds;
    if (pc_dataset_load(rec, incol, outcol, ntrain, &ds, err, sizeof err)) pc_cli_die("%s", err);
    if (kind == 1) Q = 0;
    size_t t0 = kind >= 2 && kind <= 3 ? 0 : (R > Q ? R : Q);
    if (first) {
        if (first - 1 < t0) pc_cli_die("--first-target %zu: the delay lines need at least %zu", first, t0 + 1);
        t0 = first - 1;
    }
    if (t0 + 2 > ds.n_train) pc_cli_die("--train %zu leaves fewer than 2 training targets after %zu delays", ds.n_train, t0);
    if (ds.n - ds.n_train < 2) pc_cli_die("fewer than 2 testing samples after --train %zu", ds.n_train);
    const size_t ntr = ds.n_train - t0, nte = ds.n - ds.n_train;
    double *yhat = malloc((ntr + nte) * sizeof *yhat);
    if (!yhat) pc_cli_die("out of memory");
    /* The weight stream of each model is the one the experiments use, so
     * pcfit on a pcsim record with the same seed and settings gives the
     * experiments' numbers exactly. */
    pc_rng rng;
    pc_rng_seed_stream(&rng, seed, kind == 0 ? PC_STREAM_NARX_INIT
                                   : kind == 1 ? PC_STREAM_BP_INIT : PC_STREAM_ELMAN_INIT);
    int rc = 0;
    if (kind == 0 || kind == 1) {
        pc_tdl tdl;
        pc_nn net;
        pc_tdl_init(&tdl, 0, R, Q);
        pc_nn_init(&net, pc_tdl_ncols(&tdl), hidden ? hidden : (kind == 0 ? 17 : 10), 2.0);
        double *w = malloc(pc_nn_nparam(&net) * sizeof *w), *row = malloc(net.n_in * sizeof *row);
        if (!w || !row) pc_cli_die("out of memory");
        rc = init_a > 0 ? pc_nn_init_uniform(&net, w, init_a, &rng) : pc_nn_init_nw(&net, w, 0, 1, &rng);
        if (kind == 0) {
            pc_sgdreg_param sp;
            pc_sgdreg_param_default(&sp);
            sp.gamma = gamma, sp.eta = eta, sp.epochs = epochs ? epochs : 500;
            if (!rc) rc = pc_fit_narx_sgdreg(&net, &tdl, ds.u, ds.y, ds.n, t0, ntr, &sp, NULL, w, NULL);
            if (!rc) rc = pc_narx_predict(&net, w, &tdl, ds.u, ds.y, ds.n, t0, ntr + nte, row, yhat);
        } else {
            pc_lm_param lp;
            pc_lm_param_default(&lp);
            lp.epochs = epochs ? epochs : 1000;
            size_t nfit = (size_t)(PC_PROTOCOL_FIT_FRACTION * ntr);
            if (!rc) rc = pc_fit_ff_lm(&net, &tdl, ds.u, ds.y, ds.n, t0, nfit, ntr - nfit, &lp, w, NULL);
            if (!rc) rc = pc_narx_predict(&net, w, &tdl, ds.u, ds.y, ds.n, t0, ntr + nte, row, yhat);
        }
        free(w), free(row);
    } else if (kind == 4) {
        pc_tdl tdl;
        pc_tdl_init(&tdl, 0, R, Q);
        double *beta = malloc((pc_tdl_ncols(&tdl) + 1) * sizeof *beta);
        if (!beta) pc_cli_die("out of memory");
        rc = pc_fit_arx_ls(&tdl, ds.u, ds.y, ds.n, t0, ntr, beta);
        if (!rc) rc = pc_fit_arx_predict(&tdl, beta, ds.u, ds.y, ds.n, t0, ntr + nte, yhat);
        free(beta);
    } else {
        pc_elman net;
        pc_elman_init(&net, hidden ? hidden : 20, 2.0);
        double *w = malloc(pc_elman_nparam(&net) * sizeof *w);
        pc_elman_workspace *ws = pc_elman_workspace_alloc(net.n_hid, ds.n);
        if (!w || !ws) pc_cli_die("out of memory");
        rc = init_a > 0 ? pc_elman_init_uniform(&net, w, init_a, &rng) : pc_elman_init_nw(&net, w, 0, 1, &rng);
        pc_lm_param lp;
        pc_lm_param_default(&lp);
        lp.epochs = epochs ? epochs : 300;
        if (!rc) rc = pc_fit_elman_lm(&net, ds.u, ds.y, ntr, kind == 2 ? PC_ELMAN_JAC_STATIC : PC_ELMAN_JAC_EXACT, &lp, w, NULL);
        if (!rc) rc = pc_elman_forward(&net, w, ds.u, ds.n, NULL, ws, yhat, NULL);
        pc_elman_workspace_free(ws);
        free(w);
    }
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
    pc_scores s;
    if (pc_scores_compute(ds.y + t0, yhat, ntr, nte, &s)) pc_cli_die("metrics failed: constant output");
    if (out) {
        FILE *fp;
        fp = pc_cli_create(out);
        pc_io_provenance(fp, "pcfit");
        fprintf(fp, "# record: %s (%s -> %s), model %s, train 1..%zu, seed %llu\n", rec, incol,
                outcol, model, ds.n_train, (unsigned long long)seed);
        fprintf(fp, "# scaling: input [%.10g, %.10g], output [%.10g, %.10g]\n", ds.su.min, ds.su.max,
                ds.sy.min, ds.sy.max);
        fprintf(fp, "# sample\tblock\ttarget\toutput\n");
        for (size_t k = 0; k < ntr + nte; k++)
            fprintf(fp, "%zu\t%d\t%.10g\t%.10g\n", t0 + k + 1, k >= ntr, ds.y[t0 + k], yhat[k]);
    }
    printf("# pcfit: %s on %s (%s -> %s), %zu training and %zu testing targets\n", model, rec,
           incol, outcol, ntr, nte);
    pc_scores_write(stdout, &s);
    pc_dataset_free(&ds);
    free(yhat);
    pc_cli_finish();
    return 0;
}
