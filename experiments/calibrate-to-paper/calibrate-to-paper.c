/* calibrate-to-paper -- CALIBRATION, not the principled reproduction: which
 * settings of what the paper leaves open yield its published Table 1?  Unlike
 * every other experiment this one looks at the testing block: its objective is
 * the distance of the mean over the search seeds (1-5) of each model's four
 * Table 1 metrics to the paper's values, in units of each entry's tolerance,
 *     D = sqrt( sum_k ((mean_k - paper_k) / tol_k)^2 ),
 * so D <= 1 means every entry lies within its tolerance.  Its results never
 * feed the principled column of Table 1; make paper confirms the chosen
 * settings on all 20 seeds (15 of them never searched) through pcsim and pcfit.
 *
 * The search, in stages (make calibrate runs them; see rules.mk):
 *   screen  NARX-R, a small grid, at every data reading (noise level and form)
 *           of READINGS below: the readings are ranked by NARX-R's best D;
 *   full    at the best three readings and the adopted one (5 %, relative):
 *           NARX-R's full grid, BP's grid, and (at the best reading and the
 *           adopted one) Elman-LM's grid;
 *   choose  the data reading shared by all three models (the paper had one
 *           data set) minimising the sum of the three models' best D over the
 *           readings all three were run at, and each model's best setting
 *           there; per-model readings are reported beside it.
 * The grids are the arrays below; the epoch counts are checkpoints of one
 * run (the weights after E epochs of a longer run are those of an E-epoch run).
 *
 * usage:
 *   calibrate-to-paper run MODEL STAGE LEVEL FORM SEEDS RECORD_TEMPLATE OUT.tsv
 *       MODEL narx|bp|elman, STAGE screen|full, FORM relative|mean,
 *       RECORD_TEMPLATE a pcsim record path with '@' for the seed
 *   calibrate-to-paper rank SCREEN.tsv... > READINGS (best first)
 *   calibrate-to-paper choose PAPER.tsv CHOSEN.tsv SEARCH.tsv RUN.tsv...
 *   calibrate-to-paper report PAPER.tsv CHOSEN.tsv SEARCH.tsv MACROS.tex */
#include "pc_cli.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_lm.h"
#include "pc_narx.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the search space ---------------------------------------------------- */

/* Data readings of "a white Gaussian noise of which the amplitude is 5 % of the
 * contact force": the level as a standard deviation (a peak-to-sigma reading of
 * 5 % gives the lower levels) and the form (of the instantaneous force, or of
 * its mean). */
static const double LEVELS[] = {0.03, 0.035, 0.04, 0.045, 0.05};
static const char *const FORMS[] = {"relative", "mean"};

/* NARX-R (eqs. 9-12; structure fixed by the paper: 45/45 taps, 17 hidden). */
static const double SCREEN_GAMMA[] = {0.0, 0.05};
static const double SCREEN_ETA[] = {0.01};
static const double SCREEN_INIT[] = {0.1, 0.3}; /* uniform on [-a, a]; 0 = Nguyen-Widrow */
static const double FULL_GAMMA[] = {0.0, 0.01, 0.05, 0.1};
static const double FULL_ETA[] = {0.003, 0.01, 0.03};
static const double FULL_INIT[] = {0.0, 0.1, 0.2, 0.3};
static const int ORDERS[] = {0, 1}; /* time order, shuffled */
static const size_t NARX_EPOCHS[] = {500, 1000};

/* BP: input window u(t)..u(t-R), hidden nodes, early stopping (MATLAB's
 * max_fail 6 on the last 20 % of the training targets) on or off. */
static const size_t BP_WINDOW[] = {5, 10, 20};
static const size_t BP_HIDDEN[] = {5, 10};
static const size_t BP_EPOCHS_ES_OFF[] = {10, 30, 100, 300};
enum { BP_EPOCHS_ES_ON = 1000 };

/* Elman-LM (20 hidden, trainlm): the start and the Jacobian. */
typedef struct {
    const char *init; /* nw, spectral, oscillator */
    double a, b, c;   /* spectral: radius, in, out; oscillator: gain, in, out */
    int exact;        /* 0 static (elmannet's staticderiv), 1 exact (RTRL) */
} elman_start;
static const elman_start ELMAN_STARTS[] = {
    {"nw", 0, 0, 0, 0},
    {"nw", 0, 0, 0, 1},
    {"spectral", 1.0, 0.01, 0.1, 1},
    {"oscillator", 1.0, 0.003, 0.3, 0},
    {"oscillator", 1.0, 0.003, 0.3, 1},
    {"oscillator", 1.0, 0.03, 0.01, 1},
    {"oscillator", 1.005, 0.03, 0.01, 1},
};
static const size_t ELMAN_EPOCHS[] = {100, 300};

#define N_ELEM(a) (sizeof(a) / sizeof((a)[0]))

/* The protocol of Table 1 (as the principled experiments): NARX-R and BP
 * targets from sample 46, Elman run over the whole record from h(0) = 0. */
enum { FIRST_TARGET = 45, NARX_R = 45, NARX_Q = 45, NARX_HID = 17, ELMAN_HID = 20 };

/* ---- one evaluation ------------------------------------------------------- */

typedef struct {
    FILE *out;
    const char *model, *form;
    double level;
    uint64_t seed;
} sink;

static void emit(const sink *k, const char *opts, size_t epochs, const pc_scores *s)
{
    fprintf(k->out, "%s\t%g\t%s\t%s --epochs %zu\t%llu\t%.10g\t%.10g\t%.10g\t%.10g\n", k->model,
            k->level, k->form, opts, epochs, (unsigned long long)k->seed, s->train_rmse,
            s->test_rmse, s->train_r, s->test_r);
}

/* NARX-R: one run of max(NARX_EPOCHS) epochs, scored after each checkpoint. */
static void run_narx(const sink *k, const pc_dataset *ds, double gamma, double eta,
                     double init_a, int shuffle)
{
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, NARX_R, NARX_Q);
    pc_nn_init(&net, pc_tdl_ncols(&tdl), NARX_HID, PC_NN_LAMBDA_TANSIG);
    const size_t t0 = pc_tdl_maxdelay(&tdl), ntr = ds->n_train - t0, nte = ds->n - ds->n_train;
    double *w = malloc(pc_nn_nparam(&net) * sizeof *w), *row = malloc(net.n_in * sizeof *row);
    double *out = malloc((ntr + nte) * sizeof *out);
    if (!w || !row || !out) pc_cli_die("out of memory");
    pc_rng rng, order;
    pc_rng_seed_stream(&rng, k->seed, PC_STREAM_NARX_INIT);
    pc_rng_seed_stream(&order, k->seed, PC_STREAM_NARX_ORDER);
    if (init_a > 0) pc_nn_init_uniform(&net, w, init_a, &rng);
    else pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
    char opts[256];
    char init[32];
    if (init_a > 0) snprintf(init, sizeof init, "uniform:%g", init_a);
    else snprintf(init, sizeof init, "nw");
    snprintf(opts, sizeof opts, "--model narx --scale whole-record --gamma %g --eta %g --init %s "
             "--sample-order %s", gamma, eta, init, shuffle ? "shuffle" : "time");
    size_t done = 0;
    for (size_t c = 0; c < N_ELEM(NARX_EPOCHS); c++) {
        pc_sgdreg_param sp;
        pc_sgdreg_param_default(&sp);
        sp.gamma = gamma, sp.eta = eta, sp.shuffle = shuffle;
        sp.epochs = NARX_EPOCHS[c] - done;
        int rc = pc_fit_narx_sgdreg(&net, &tdl, ds->u, ds->y, ds->n, t0, ntr, &sp,
                                    shuffle ? &order : NULL, w, NULL);
        done = NARX_EPOCHS[c];
        pc_scores s = {0};
        if (rc == PC_OK) rc = pc_narx_predict(&net, w, &tdl, ds->u, ds->y, ds->n, t0, ntr + nte, row, out);
        if (rc == PC_OK) rc = pc_scores_compute(ds->y + t0, out, ntr, nte, &s);
        if (rc != PC_OK) { /* diverged or constant: a candidate that is never chosen */
            s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
            emit(k, opts, NARX_EPOCHS[c], &s);
            break;
        }
        emit(k, opts, NARX_EPOCHS[c], &s);
    }
    free(w), free(row), free(out);
}

/* An LM observer that scores the weights at the checkpoint epochs. */
typedef struct {
    const size_t *epochs;
    size_t n_epochs;
    int (*score)(void *ctx, const double *w, pc_scores *s);
    void *ctx;
    const sink *k;
    const char *opts;
    size_t next;      /* next checkpoint index */
    double *w_last;   /* weights at the last epoch seen */
    size_t p, last;   /* parameters, last epoch seen */
} checkpoints;

static int observe(void *ctx, size_t epoch, const double *w, double mse)
{
    (void)mse;
    checkpoints *c = ctx;
    memcpy(c->w_last, w, c->p * sizeof *w);
    c->last = epoch;
    while (c->next < c->n_epochs && c->epochs[c->next] == epoch) {
        pc_scores s;
        if (c->score(c->ctx, w, &s)) s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
        emit(c->k, c->opts, c->epochs[c->next], &s);
        c->next++;
    }
    return 0;
}

/* After training stopped early (mu_max, min_grad): the remaining checkpoints
 * are the final weights, as a run with that epoch limit would return them. */
static void finish_checkpoints(checkpoints *c)
{
    while (c->next < c->n_epochs) {
        pc_scores s;
        if (c->score(c->ctx, c->w_last, &s)) s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
        emit(c->k, c->opts, c->epochs[c->next], &s);
        c->next++;
    }
}

typedef struct {
    const pc_nn *net;
    const double *X, *d;
    size_t ntr, nte;
    double *out;
} bp_ctx;

static int bp_score(void *ctx, const double *w, pc_scores *s)
{
    bp_ctx *b = ctx;
    pc_nn_forward_rows(b->net, w, b->X, b->ntr + b->nte, b->out);
    return pc_scores_compute(b->d, b->out, b->ntr, b->nte, s);
}

static void run_bp(const sink *k, const pc_dataset *ds, size_t window, size_t hidden, int es)
{
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, window, 0);
    pc_nn_init(&net, pc_tdl_ncols(&tdl), hidden, PC_NN_LAMBDA_TANSIG);
    const size_t ntr = ds->n_train - FIRST_TARGET, nte = ds->n - ds->n_train, nall = ntr + nte;
    const size_t nfit = es ? (size_t)(PC_PROTOCOL_FIT_FRACTION * (double)ntr) : ntr;
    const size_t ncol = pc_tdl_ncols(&tdl), P = pc_nn_nparam(&net);
    double *X = malloc(nall * ncol * sizeof *X), *d = malloc(nall * sizeof *d);
    double *w = malloc(P * sizeof *w), *out = malloc(nall * sizeof *out), *wl = malloc(P * sizeof *wl);
    if (!X || !d || !w || !out || !wl) pc_cli_die("out of memory");
    pc_tdl_build(&tdl, ds->u, ds->y, ds->n, FIRST_TARGET, nall, X, d);
    pc_rng rng;
    pc_rng_seed_stream(&rng, k->seed, PC_STREAM_BP_INIT);
    pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
    char opts[256];
    snprintf(opts, sizeof opts, "--model bp --scale whole-record --first-target %d --in-delays %zu "
             "--hidden %zu --early-stopping %s", FIRST_TARGET + 1, window, hidden, es ? "on" : "off");
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    bp_ctx bc = {&net, X, d, ntr, nte, out};
    if (es) {
        lp.epochs = BP_EPOCHS_ES_ON;
        int rc = pc_fit_ff_lm(&net, &tdl, ds->u, ds->y, ds->n, FIRST_TARGET, nfit, ntr - nfit, &lp, w, NULL);
        pc_scores s;
        if (rc || bp_score(&bc, w, &s)) s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
        emit(k, opts, BP_EPOCHS_ES_ON, &s);
    } else {
        lp.epochs = BP_EPOCHS_ES_OFF[N_ELEM(BP_EPOCHS_ES_OFF) - 1];
        checkpoints c = {BP_EPOCHS_ES_OFF, N_ELEM(BP_EPOCHS_ES_OFF), bp_score, &bc, k, opts, 0, wl, P, 0};
        pc_lm_record lr = {.observe = observe, .observe_ctx = &c};
        memcpy(wl, w, P * sizeof *w);
        pc_fit_ff_lm(&net, &tdl, ds->u, ds->y, ds->n, FIRST_TARGET, nfit, 0, &lp, w, &lr);
        finish_checkpoints(&c);
    }
    free(X), free(d), free(w), free(out), free(wl);
}

typedef struct {
    const pc_elman *net;
    const pc_dataset *ds;
    pc_elman_workspace *ws;
    double *out;
} elman_ctx;

static int elman_score(void *ctx, const double *w, pc_scores *s)
{
    elman_ctx *e = ctx;
    pc_elman_forward(e->net, w, e->ds->u, e->ds->n, NULL, e->ws, e->out, NULL);
    return pc_scores_compute(e->ds->y, e->out, e->ds->n_train, e->ds->n - e->ds->n_train, s);
}

/* The oscillator's base period in samples: the span period L/v at the
 * records' 100 Hz (from the simulator's parameters, not from the data). */
static double span_period_samples(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    return p.L / (p.v_kmh / 3.6) * 100.0;
}

static void run_elman(const sink *k, const pc_dataset *ds, const elman_start *st)
{
    pc_elman net;
    pc_elman_init(&net, ELMAN_HID, PC_NN_LAMBDA_TANSIG);
    const size_t P = pc_elman_nparam(&net);
    double *w = malloc(P * sizeof *w), *wl = malloc(P * sizeof *wl), *out = malloc(ds->n * sizeof *out);
    pc_elman_workspace *ws = pc_elman_workspace_alloc(ELMAN_HID, ds->n);
    if (!w || !wl || !out || !ws) pc_cli_die("out of memory");
    pc_rng rng;
    pc_rng_seed_stream(&rng, k->seed, PC_STREAM_ELMAN_INIT);
    char init[96];
    int rc;
    if (!strcmp(st->init, "spectral")) {
        rc = pc_elman_init_spectral(&net, w, st->a, st->b, st->c, &rng);
        snprintf(init, sizeof init, "spectral:%g:%g:%g", st->a, st->b, st->c);
    } else if (!strcmp(st->init, "oscillator")) {
        const double period = span_period_samples();
        rc = pc_elman_init_oscillator(&net, w, period, st->a, st->b, st->c, &rng);
        snprintf(init, sizeof init, "oscillator:%.10g:%g:%g:%g", period, st->a, st->b, st->c);
    } else {
        rc = pc_elman_init_nw(&net, w, 0.0, 1.0, &rng);
        snprintf(init, sizeof init, "nw");
    }
    if (rc) pc_cli_die("Elman initialisation failed: %s", pc_strerror(rc));
    char opts[256];
    snprintf(opts, sizeof opts, "--model elman --scale whole-record --jacobian %s --init %s",
             st->exact ? "exact" : "static", init);
    elman_ctx ec = {&net, ds, ws, out};
    checkpoints c = {ELMAN_EPOCHS, N_ELEM(ELMAN_EPOCHS), elman_score, &ec, k, opts, 0, wl, P, 0};
    pc_lm_record lr = {.observe = observe, .observe_ctx = &c};
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = ELMAN_EPOCHS[N_ELEM(ELMAN_EPOCHS) - 1];
    memcpy(wl, w, P * sizeof *w);
    pc_fit_elman_lm(&net, ds->u, ds->y, ds->n_train,
                    st->exact ? PC_ELMAN_JAC_EXACT : PC_ELMAN_JAC_STATIC, &lp, w, &lr);
    finish_checkpoints(&c);
    pc_elman_workspace_free(ws);
    free(w), free(wl), free(out);
}

static int cmd_run(int argc, char **argv)
{
    if (argc != 9)
        pc_cli_die("usage: calibrate-to-paper run MODEL STAGE LEVEL FORM SEEDS RECORD_TEMPLATE OUT.tsv");
    const char *model = argv[2], *stage = argv[3], *form = argv[5];
    const double level = pc_cli_double("LEVEL", argv[4]);
    int full = !strcmp(stage, "full");
    if (!full && strcmp(stage, "screen")) pc_cli_die("STAGE: '%s' is neither screen nor full", stage);
    if (strcmp(model, "narx") && strcmp(model, "bp") && strcmp(model, "elman"))
        pc_cli_die("MODEL: '%s' is not narx, bp or elman", model);
    if (!full && strcmp(model, "narx")) pc_cli_die("only narx has a screen stage");
    uint64_t seeds[64];
    size_t ns = pc_cli_seed_list("SEEDS", argv[6], seeds, 64);
    FILE *out = pc_cli_create(argv[8]);
    pc_io_provenance(out, "calibrate-to-paper");
    fprintf(out, "# CALIBRATION run (looks at the testing block): model %s, stage %s, noise %g %s, "
                 "seeds %s, records %s\n", model, stage, level, form, argv[6], argv[7]);
    fprintf(out, "# model\tlevel\tform\tpcfit_options\tseed\ttrain_rmse\ttest_rmse\ttrain_r\ttest_r\n");
    for (size_t i = 0; i < ns; i++) {
        char path[1024], err[512];
        pc_cli_template(argv[7], seeds[i], path, sizeof path);
        pc_dataset ds;
        if (pc_dataset_load(path, "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
            pc_cli_die("%s", err);
        sink k = {out, !strcmp(model, "narx") ? "NARX-R" : !strcmp(model, "bp") ? "BP" : "Elman-LM",
                  form, level, seeds[i]};
        if (!strcmp(model, "narx")) {
            const double *G = full ? FULL_GAMMA : SCREEN_GAMMA, *E = full ? FULL_ETA : SCREEN_ETA,
                         *A = full ? FULL_INIT : SCREEN_INIT;
            size_t nG = full ? N_ELEM(FULL_GAMMA) : N_ELEM(SCREEN_GAMMA);
            size_t nE = full ? N_ELEM(FULL_ETA) : N_ELEM(SCREEN_ETA);
            size_t nA = full ? N_ELEM(FULL_INIT) : N_ELEM(SCREEN_INIT);
            for (size_t a = 0; a < nA; a++)
                for (size_t g = 0; g < nG; g++)
                    for (size_t e = 0; e < nE; e++)
                        for (size_t o = 0; o < N_ELEM(ORDERS); o++)
                            run_narx(&k, &ds, G[g], E[e], A[a], ORDERS[o]);
        } else if (!strcmp(model, "bp")) {
            for (size_t wi = 0; wi < N_ELEM(BP_WINDOW); wi++)
                for (size_t h = 0; h < N_ELEM(BP_HIDDEN); h++)
                    for (int es = 1; es >= 0; es--) run_bp(&k, &ds, BP_WINDOW[wi], BP_HIDDEN[h], es);
        } else {
            for (size_t s = 0; s < N_ELEM(ELMAN_STARTS); s++) run_elman(&k, &ds, &ELMAN_STARTS[s]);
        }
        fflush(out);
        pc_dataset_free(&ds);
    }
    pc_cli_finish();
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("calibrate-to-paper");
    if (argc < 2) pc_cli_die("usage: calibrate-to-paper run|rank|choose|report ...");
    if (!strcmp(argv[1], "run")) return cmd_run(argc, argv);
    pc_cli_die("unknown command '%s' (run, rank, choose, report)", argv[1]);
}
