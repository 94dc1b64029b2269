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
 *   full    at the best two readings and the adopted one (5 %, relative):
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
 *   calibrate-to-paper report PAPER.tsv CHOSEN.tsv SEARCH.tsv MACROS.tex
 *   calibrate-to-paper figdata PREDICTIONS.tsv OUTPUTS.tsv
 *       make paper's calibrated runs for the figures: a RECORD-mode pcfit -o
 *       file written with --save-scaled (the scaled output the metrics rows
 *       are computed on) as the outputs file the principled figures read
 *       (sample, block, target, output; output is the prediction Table 1
 *       scores: one-step-ahead where the model has it, else the simulation) */
#include "pc_cli.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_lm.h"
#include "pc_narx.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_table.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the search space ---------------------------------------------------- */

/* Data readings of "a white Gaussian noise of which the amplitude is 5 % of the
 * contact force": the level as a standard deviation (a peak-to-sigma reading of
 * 5 % gives the lower levels) and the form (of the instantaneous force, or of
 * its mean). */
/* (The readings are listed in rules.mk, CAL_LEVELS and CAL_FORMS: Make runs
 * one job per reading.) */

/* NARX-R (eqs. 9-12; structure fixed by the paper: 45/45 taps, 17 hidden). */
static const double SCREEN_GAMMA[] = {0.0, 0.05};
static const double SCREEN_ETA[] = {0.01};
static const double SCREEN_INIT[] = {0.1, 0.3}; /* uniform on [-a, a]; 0 = Nguyen-Widrow */
static const double FULL_GAMMA[] = {0.0, 0.01, 0.05, 0.1};
static const double FULL_ETA[] = {0.01, 0.03};
static const double FULL_INIT[] = {0.0, 0.1, 0.2, 0.3};
static const int ORDERS[] = {0, 1}; /* time order, shuffled */
static const size_t NARX_EPOCHS[] = {500, 1000};

/* BP: input window u(t)..u(t-R), hidden nodes, early stopping (MATLAB's
 * max_fail 6 on the last 20 % of the training targets) on or off. */
static const size_t BP_WINDOW[] = {5, 10, 20};
static const size_t BP_HIDDEN[] = {5, 10};
static const size_t BP_EPOCHS_ES_OFF[] = {10, 30, 100, 300};
enum { BP_EPOCHS_ES_ON = PC_PAPER_BP_EPOCHS };

/* Elman-LM (20 hidden, trainlm): the start, the output layer fitted by least
 * squares on the training block before training or not, and the Jacobian. */
typedef struct {
    const char *init; /* nw, spectral, oscillator */
    double a, b, c;   /* spectral: radius, in, out; oscillator: gain, bias, out */
    int readout;      /* 1: pc_fit_elman_readout after the initialisation */
    int exact;        /* 0 static (elmannet's staticderiv), 1 exact (RTRL) */
} elman_start;
static const elman_start ELMAN_STARTS[] = {
    {"nw", 0, 0, 0, 0, 0},
    {"nw", 0, 0, 0, 0, 1},
    {"nw", 0, 0, 0, 1, 1},
    {"spectral", 1.0, 0.01, 0.1, 0, 1},
    {"oscillator", 1.0, 0.03, 0.3, 0, 1},
    {"oscillator", 1.0, 0.03, 0.3, 1, 0},
    {"oscillator", 1.0, 0.03, 0.3, 1, 1},
    {"oscillator", 1.0, 0.01, 0.3, 1, 1},
};
static const size_t ELMAN_EPOCHS[] = {25, 50, 100, 300};

#define N_ELEM(a) (sizeof(a) / sizeof((a)[0]))

/* The protocol of Table 1 (as the principled experiments): NARX-R and BP
 * targets from sample 46, Elman run over the whole record from h(0) = 0. */
enum { FIRST_TARGET = PC_PAPER_FIRST_TARGET, NARX_R = PC_PAPER_NARX_R, NARX_Q = PC_PAPER_NARX_Q,
       NARX_HID = PC_PAPER_NARX_HIDDEN, ELMAN_HID = PC_PAPER_ELMAN_HIDDEN };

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

/* NARX-R: one run of max(NARX_EPOCHS) epochs, scored at each checkpoint by
 * the trainer's observer. */
typedef struct {
    const sink *k;
    const char *opts;
    const pc_dataset *ds;
    const pc_nn *net;
    const pc_tdl *tdl;
    double *row, *out;
    size_t next, t0, ntr, nte;
} narx_checkpoints;

static int narx_observe(void *ctx, size_t epochs_done, const double *w)
{
    narx_checkpoints *c = ctx;
    if (c->next >= N_ELEM(NARX_EPOCHS) || NARX_EPOCHS[c->next] != epochs_done) return 0;
    pc_scores s = {0};
    int rc = pc_narx_predict(c->net, w, c->tdl, c->ds->u, c->ds->y, c->ds->n, c->t0, c->ntr + c->nte,
                             c->row, c->out);
    if (rc == PC_OK) rc = pc_scores_compute(c->ds->y + c->t0, c->out, c->ntr, c->nte, &s);
    if (rc != PC_OK) s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
    emit(c->k, c->opts, epochs_done, &s);
    c->next++;
    return 0;
}

static void run_narx(const sink *k, const pc_dataset *ds, double gamma, double eta,
                     double init_a, int shuffle)
{
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, NARX_R, NARX_Q);
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), NARX_HID, PC_NN_LAMBDA_TANSIG);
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
    narx_checkpoints c = {k, opts, ds, &net, &tdl, row, out, 0, t0, ntr, nte};
    pc_sgdreg_param sp;
    pc_sgdreg_param_default(&sp);
    sp.gamma = gamma, sp.eta = eta, sp.shuffle = shuffle;
    sp.epochs = NARX_EPOCHS[N_ELEM(NARX_EPOCHS) - 1];
    sp.observe = narx_observe;
    sp.observe_ctx = &c;
    pc_fit_narx_sgdreg(&net, &tdl, ds->u, ds->y, ds->n, t0, ntr, &sp, shuffle ? &order : NULL, w, NULL);
    /* A run that diverged (PC_ENUMERIC) stops early: its remaining
     * checkpoints are candidates that are never chosen. */
    while (c.next < N_ELEM(NARX_EPOCHS)) {
        pc_scores s = {0};
        s.train_rmse = s.test_rmse = s.train_r = s.test_r = NAN;
        emit(k, opts, NARX_EPOCHS[c.next++], &s);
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
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), hidden, PC_NN_LAMBDA_TANSIG);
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
    pc_elman_shape(&net, ELMAN_HID, PC_NN_LAMBDA_TANSIG);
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
    if (st->readout && (rc = pc_fit_elman_readout(&net, ds->u, ds->y, ds->n_train, w)) != 0)
        pc_cli_die("least-squares output layer failed: %s", pc_strerror(rc));
    char opts[256];
    snprintf(opts, sizeof opts, "--model elman --scale whole-record --jacobian %s --init %s%s",
             st->exact ? "exact" : "static", init, st->readout ? " --init-readout ls" : "");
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

/* ---- aggregation ------------------------------------------------------------ */

static const char *const MODELS[3] = {"BP", "Elman-LM", "NARX-R"};
static const char *const METRIC[4] = {"train_rmse", "test_rmse", "train_r", "test_r"};
static const char *const METRIC_STEM[4] = {"TrainRmse", "TestRmse", "TrainR", "TestR"};


/* One per-seed row of a run file. */
typedef struct {
    char model[16], form[16], opts[256];
    double level;
    uint64_t seed;
    double m[4];
} row;

/* A configuration at a reading: its rows' mean over the seeds. */
typedef struct {
    char model[16], form[16], opts[256];
    double level;
    size_t n;            /* seeds */
    double mean[4], sd[4];
    double dist;         /* D, or INFINITY when a seed failed */
    double entry[4];     /* |mean - paper| / tol per entry */
} group;

/* The paper's values and tolerances of the three models (paper-table1.tsv). */
static double PAPER[3][4], TOL[3][4];

static int model_index(const char *m)
{
    for (int i = 0; i < 3; i++)
        if (!strcmp(m, MODELS[i])) return i;
    return -1;
}

static void read_paper(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char line[2048];
    int seen = 0;
    size_t lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[10];
        /* The same shape table1-model-comparison requires. */
        if (pc_cli_split_tabs(line, f, 10) != 8)
            pc_cli_die("%s: line %zu: expected 8 tab-separated fields", path, lineno);
        int m = model_index(f[0]);
        for (int k = 0; m >= 0 && k < 4; k++)
            if (!strcmp(f[1], METRIC[k])) {
                PAPER[m][k] = pc_cli_double("paper value", f[2]);
                TOL[m][k] = pc_cli_double("tolerance", f[3]);
                seen++;
            }
    }
    fclose(fp);
    if (seen != 12) pc_cli_die("%s: expected the 12 Table 1 entries, found %d", path, seen);
}

/* Rows of the same configuration and seed met twice (a screen configuration
 * that the full grid repeats) must agree to the last digit: keep one. */
static size_t dedup(row *r, size_t n)
{
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        size_t q = 0;
        while (q < k && !(r[q].seed == r[i].seed && r[q].level == r[i].level &&
                          !strcmp(r[q].model, r[i].model) && !strcmp(r[q].form, r[i].form) &&
                          !strcmp(r[q].opts, r[i].opts)))
            q++;
        if (q < k) {
            for (int m = 0; m < 4; m++)
                if (!(r[q].m[m] == r[i].m[m]) && !(isnan(r[q].m[m]) && isnan(r[i].m[m])))
                    pc_cli_die("%s %s seed %llu: two runs of one configuration differ (%s)", r[i].model,
                               r[i].opts, (unsigned long long)r[i].seed, METRIC[m]);
            continue;
        }
        r[k++] = r[i];
    }
    return k;
}

static row *read_rows(int nfiles, char **files, size_t *nrow)
{
    row *r = NULL;
    size_t n = 0, cap = 0;
    for (int i = 0; i < nfiles; i++) {
        FILE *fp = fopen(files[i], "r");
        if (!fp) pc_cli_die("%s: cannot open", files[i]);
        char line[4096];
        size_t lineno = 0;
        while (fgets(line, sizeof line, fp)) {
            lineno++;
            if (line[0] == '#' || line[0] == '\n') continue;
            char *f[12];
            if (pc_cli_split_tabs(line, f, 12) != 9)
                pc_cli_die("%s: line %zu: expected 9 tab-separated fields", files[i], lineno);
            if (n == cap) {
                cap = cap ? 2 * cap : 4096;
                r = realloc(r, cap * sizeof *r);
                if (!r) pc_cli_die("out of memory");
            }
            row *x = &r[n++];
            snprintf(x->model, sizeof x->model, "%s", f[0]);
            if (model_index(x->model) < 0) pc_cli_die("%s: line %zu: unknown model", files[i], lineno);
            x->level = pc_cli_double("level", f[1]);
            snprintf(x->form, sizeof x->form, "%s", f[2]);
            snprintf(x->opts, sizeof x->opts, "%s", f[3]);
            x->seed = pc_cli_u64("seed", f[4]);
            for (int k = 0; k < 4; k++)
                x->m[k] = !strcmp(f[5 + k], "nan") || !strcmp(f[5 + k], "-nan") ? NAN
                                                                                 : pc_cli_double("metric", f[5 + k]);
        }
        fclose(fp);
    }
    *nrow = dedup(r, n);
    return r;
}

static int same_group(const row *a, const group *g)
{
    return !strcmp(a->model, g->model) && a->level == g->level && !strcmp(a->form, g->form) &&
           !strcmp(a->opts, g->opts);
}

/* Group rows by (model, reading, options), in first-seen order; D from the
 * paper's values.  Duplicate seeds of one group are an error. */
static group *aggregate(const row *r, size_t nr, size_t *ngroup)
{
    group *g = NULL;
    size_t n = 0, cap = 0;
    for (size_t i = 0; i < nr; i++) {
        size_t j = n;
        for (size_t q = n; q-- > 0;)
            if (same_group(&r[i], &g[q])) { j = q; break; }
        if (j == n) {
            if (n == cap) {
                cap = cap ? 2 * cap : 1024;
                g = realloc(g, cap * sizeof *g);
                if (!g) pc_cli_die("out of memory");
            }
            memset(&g[n], 0, sizeof g[n]);
            snprintf(g[n].model, sizeof g[n].model, "%s", r[i].model);
            snprintf(g[n].form, sizeof g[n].form, "%s", r[i].form);
            snprintf(g[n].opts, sizeof g[n].opts, "%s", r[i].opts);
            g[n].level = r[i].level;
            n++;
        }
        g[j].n++;
        for (int k = 0; k < 4; k++) g[j].mean[k] += r[i].m[k];
    }
    for (size_t j = 0; j < n; j++) {
        int m = model_index(g[j].model);
        double d2 = 0;
        for (int k = 0; k < 4; k++) {
            g[j].mean[k] /= (double)g[j].n;
            double q = 0;
            for (size_t i = 0; i < nr; i++)
                if (same_group(&r[i], &g[j])) q += (r[i].m[k] - g[j].mean[k]) * (r[i].m[k] - g[j].mean[k]);
            g[j].sd[k] = g[j].n > 1 ? sqrt(q / (double)(g[j].n - 1)) : 0.0;
            g[j].entry[k] = fabs(g[j].mean[k] - PAPER[m][k]) / TOL[m][k];
            d2 += g[j].entry[k] * g[j].entry[k];
        }
        g[j].dist = isfinite(d2) ? sqrt(d2) : INFINITY;
    }
    *ngroup = n;
    return g;
}

/* The readings present among groups of `model`, with that model's best D. */
typedef struct {
    double level;
    char form[16];
    double best[3];      /* best D per model (INFINITY: not run) */
    size_t arg[3];       /* its group */
} reading;

static size_t readings(const group *g, size_t ng, reading *rd, size_t max)
{
    size_t n = 0;
    for (size_t j = 0; j < ng; j++) {
        size_t i = 0;
        while (i < n && !(rd[i].level == g[j].level && !strcmp(rd[i].form, g[j].form))) i++;
        if (i == n) {
            if (n == max) pc_cli_die("more than %zu readings", max);
            rd[n].level = g[j].level;
            snprintf(rd[n].form, sizeof rd[n].form, "%s", g[j].form);
            for (int m = 0; m < 3; m++) rd[n].best[m] = INFINITY, rd[n].arg[m] = (size_t)-1;
            n++;
        }
        int m = model_index(g[j].model);
        if (g[j].dist < rd[i].best[m]) rd[i].best[m] = g[j].dist, rd[i].arg[m] = j;
    }
    return n;
}

static int cmd_rank(int argc, char **argv)
{
    if (argc < 4) pc_cli_die("usage: calibrate-to-paper rank PAPER.tsv SCREEN.tsv...");
    read_paper(argv[2]);
    size_t nr, ng;
    row *r = read_rows(argc - 3, argv + 3, &nr);
    group *g = aggregate(r, nr, &ng);
    reading rd[64];
    size_t n = readings(g, ng, rd, 64);
    /* Best NARX-R D first (a selection sort keeps ties in first-seen order). */
    for (size_t i = 0; i < n; i++) {
        size_t b = i;
        for (size_t j = i + 1; j < n; j++)
            if (rd[j].best[2] < rd[b].best[2]) b = j;
        reading t = rd[i]; rd[i] = rd[b]; rd[b] = t;
        printf("%g\t%s\t%.6f\n", rd[i].level, rd[i].form, rd[i].best[2]);
    }
    free(r), free(g);
    return 0;
}

static void write_group(FILE *fp, const group *g, const char *what)
{
    fprintf(fp, "%s\t%s\t%g\t%s\t%s\t%zu", what, g->model, g->level, g->form, g->opts, g->n);
    for (int k = 0; k < 4; k++) fprintf(fp, "\t%.6f\t%.6f", g->mean[k], g->sd[k]);
    fprintf(fp, "\t%.4f\n", g->dist);
}

static void sim_options(const group *g, char *buf, size_t n)
{
    snprintf(buf, n, "--noise %g --noise-form %s", g->level, g->form);
}

static int cmd_choose(int argc, char **argv)
{
    if (argc < 6) pc_cli_die("usage: calibrate-to-paper choose PAPER.tsv CHOSEN.tsv SEARCH.tsv RUN.tsv...");
    read_paper(argv[2]);
    size_t nr, ng;
    row *r = read_rows(argc - 5, argv + 5, &nr);
    group *g = aggregate(r, nr, &ng);
    reading rd[64];
    size_t n = readings(g, ng, rd, 64);
    /* The shared reading: smallest sum of the three best D among the readings
     * at which all three models were searched. */
    size_t shared = (size_t)-1;
    double best_sum = INFINITY;
    for (size_t i = 0; i < n; i++) {
        double s = rd[i].best[0] + rd[i].best[1] + rd[i].best[2];
        if (s < best_sum) best_sum = s, shared = i;
    }
    if (shared == (size_t)-1) pc_cli_die("no reading at which all three models have a finite D");
    FILE *ch = pc_cli_create(argv[3]);
    pc_io_provenance(ch, "calibrate-to-paper");
    fprintf(ch, "# CALIBRATED settings (chosen by looking at the testing block of %zu search seeds;\n"
                "# never used by the principled column).  One data reading shared by the three models:\n"
                "# noise %g %s, sum of D %.4f.  make paper runs, for each model and seed N,\n"
                "#   pcsim PCSIM_OPTIONS --seed N -o REC;  pcfit PCFIT_OPTIONS --seed N REC\n",
            g[rd[shared].arg[2]].n, rd[shared].level, rd[shared].form, best_sum);
    fprintf(ch, "model\tpcsim_options\tpcfit_options\n");
    for (int m = 0; m < 3; m++) {
        const group *c = &g[rd[shared].arg[m]];
        char so[128];
        sim_options(c, so, sizeof so);
        fprintf(ch, "%s\t%s\t%s\n", MODELS[m], so, c->opts);
    }
    FILE *se = pc_cli_create(argv[4]);
    pc_io_provenance(se, "calibrate-to-paper");
    fprintf(se, "# CALIBRATION search (looks at the testing block): every configuration's mean and sd\n"
                "# over the search seeds, and D = sqrt(sum ((mean - paper)/tol)^2); 'seed' rows: the\n"
                "# chosen configurations per seed (make check compares them with make paper's runs)\n");
    fprintf(se, "# kind\tmodel\tlevel\tform\tpcfit_options\tn_seeds");
    for (int k = 0; k < 4; k++) fprintf(se, "\t%s_mean\t%s_sd", METRIC[k], METRIC[k]);
    fprintf(se, "\tD\n");
    for (size_t j = 0; j < ng; j++) {
        int chosen = 0, model_best = 0;
        for (int m = 0; m < 3; m++) chosen |= rd[shared].arg[m] == j;
        for (size_t i = 0; i < n; i++)
            for (int m = 0; m < 3; m++) model_best |= rd[i].arg[m] == j;
        write_group(se, &g[j], chosen ? "chosen" : model_best ? "best-at-reading" : "config");
    }
    for (int m = 0; m < 3; m++) {
        const group *c = &g[rd[shared].arg[m]];
        for (size_t i = 0; i < nr; i++)
            if (same_group(&r[i], c))
                fprintf(se, "seed\t%s\t%g\t%s\t%s\t%llu\t%.10g\t%.10g\t%.10g\t%.10g\n", c->model,
                        c->level, c->form, c->opts, (unsigned long long)r[i].seed, r[i].m[0], r[i].m[1],
                        r[i].m[2], r[i].m[3]);
    }
    pc_cli_finish();
    free(r), free(g);
    return 0;
}

/* A string typeset in \texttt: TeX's special characters escaped, and "--"
 * kept as two hyphens. */
static void tex_tt(const char *s, char *out, size_t n)
{
    size_t k = 0;
    for (; *s && k + 8 < n; s++) {
        if (*s == '_' || *s == '%' || *s == '#' || *s == '&') out[k++] = '\\', out[k++] = *s;
        else if (*s == '-' && s[1] == '-') { memcpy(out + k, "-{}-", 4); k += 4; s++; }
        else out[k++] = *s;
    }
    out[k] = '\0';
}

/* The value of option `opt` in an options string ("" if absent). */
static void option(const char *opts, const char *opt, char *out, size_t n)
{
    out[0] = '\0';
    const char *p = strstr(opts, opt);
    if (!p) return;
    p += strlen(opt);
    while (*p == ' ') p++;
    size_t len = strcspn(p, " ");
    snprintf(out, n, "%.*s", (int)len, p);
}

static int cmd_report(int argc, char **argv)
{
    if (argc != 6) pc_cli_die("usage: calibrate-to-paper report PAPER.tsv CHOSEN.tsv SEARCH.tsv MACROS.tex");
    read_paper(argv[2]);
    /* chosen.tsv: the three rows and the wall time of the run that made it. */
    FILE *fp = fopen(argv[3], "r");
    if (!fp) pc_cli_die("%s: cannot open", argv[3]);
    char line[4096], sim[3][256] = {{0}}, fit[3][512] = {{0}};
    long wall = -1;
    while (fgets(line, sizeof line, fp)) {
        if (sscanf(line, "# make calibrate wall time: %ld s", &wall) == 1) continue;
        if (line[0] == '#') continue;
        char *f[4];
        if (pc_cli_split_tabs(line, f, 4) != 3) continue;
        int m = model_index(f[0]);
        if (m < 0) continue;
        snprintf(sim[m], sizeof sim[m], "%s", f[1]);
        snprintf(fit[m], sizeof fit[m], "%s", f[2]);
    }
    fclose(fp);
    for (int m = 0; m < 3; m++)
        if (!fit[m][0]) pc_cli_die("%s: no row for %s", argv[3], MODELS[m]);
    for (int m = 1; m < 3; m++)
        if (strcmp(sim[m], sim[0])) pc_cli_die("%s: the models' data readings differ", argv[3]);
    /* search.tsv: aggregated configurations. */
    fp = fopen(argv[4], "r");
    if (!fp) pc_cli_die("%s: cannot open", argv[4]);
    size_t nconf[3] = {0, 0, 0}, nread = 0, n_search_seeds = 0;
    double level_lo = INFINITY, level_hi = -INFINITY;
    double levels[64];
    char forms[64][16];
    double best_entry[3][4], chosen_d[3] = {NAN, NAN, NAN}, model_best[3] = {INFINITY, INFINITY, INFINITY};
    char model_best_form[3][16] = {"", "", ""};
    double model_best_level[3] = {0, 0, 0}, model_best_at_shared[3];
    size_t n_all_within[3] = {0, 0, 0};
    for (int m = 0; m < 3; m++)
        for (int k = 0; k < 4; k++) best_entry[m][k] = INFINITY;
    /* Elman-LM by kind of start: Nguyen-Widrow (any Jacobian, any output
     * layer), and the oscillator start with its output layer fitted by least
     * squares, static and exact Jacobian: how many configurations, their
     * smallest D, how many with all four entries within. */
    static const char *const FAM[3] = {"Nw", "OscLsStatic", "OscLsExact"};
    size_t fam_n[3] = {0, 0, 0}, fam_within[3] = {0, 0, 0};
    double fam_min[3] = {INFINITY, INFINITY, INFINITY};
    while (fgets(line, sizeof line, fp)) {
        if (line[0] == '#') continue;
        char *f[20];
        size_t nf = pc_cli_split_tabs(line, f, 20);
        if (nf < 6 || !strcmp(f[0], "seed")) continue;
        if (nf != 15) pc_cli_die("%s: a configuration row without 15 fields", argv[4]);
        int m = model_index(f[1]);
        if (m < 0) pc_cli_die("%s: unknown model '%s'", argv[4], f[1]);
        double level = pc_cli_double("level", f[2]);
        level_lo = fmin(level_lo, level), level_hi = fmax(level_hi, level);
        nconf[m]++;
        size_t i = 0;
        while (i < nread && !(levels[i] == level && !strcmp(forms[i], f[3]))) i++;
        if (i == nread && nread < 64) levels[nread] = level, snprintf(forms[nread], 16, "%s", f[3]), nread++;
        double mean[4], d = strcmp(f[14], "inf") ? pc_cli_double("D", f[14]) : INFINITY;
        int within = 0;
        for (int k = 0; k < 4; k++) {
            mean[k] = strcmp(f[6 + 2 * k], "nan") && strcmp(f[6 + 2 * k], "-nan") ? pc_cli_double("mean", f[6 + 2 * k]) : NAN;
            double ek = fabs(mean[k] - PAPER[m][k]) / TOL[m][k];
            if (ek < best_entry[m][k]) best_entry[m][k] = ek;
            within += ek <= 1.0;
        }
        n_all_within[m] += within == 4;
        if (!strcmp(MODELS[m], "Elman-LM")) {
            char init[64], ro[16], jac[16];
            option(f[4], "--init ", init, sizeof init);
            init[strcspn(init, ":")] = '\0';
            option(f[4], "--init-readout", ro, sizeof ro);
            option(f[4], "--jacobian", jac, sizeof jac);
            int fam = !strcmp(init, "nw") ? 0
                    : !strcmp(init, "oscillator") && !strcmp(ro, "ls") ? (!strcmp(jac, "static") ? 1 : 2)
                    : -1;
            if (fam >= 0) fam_n[fam]++, fam_within[fam] += within == 4, fam_min[fam] = fmin(fam_min[fam], d);
        }
        if (!strcmp(f[0], "chosen")) chosen_d[m] = d, n_search_seeds = (size_t)pc_cli_u64("n_seeds", f[5]);
        if (d < model_best[m]) {
            model_best[m] = d;
            model_best_level[m] = level;
            snprintf(model_best_form[m], sizeof model_best_form[m], "%s", f[3]);
        }
    }
    fclose(fp);
    for (int m = 0; m < 3; m++) {
        if (isnan(chosen_d[m])) pc_cli_die("%s: no chosen row for %s", argv[4], MODELS[m]);
        model_best_at_shared[m] = chosen_d[m];
    }
    static const char *const STEM[3] = {"Bp", "Elman", "Narx"};
    FILE *mac = pc_cli_create(argv[5]);
    fprintf(mac, "%% generated by calibrate-to-paper report from %s and %s\n", argv[3], argv[4]);
    char buf[1024], v[64];
    option(sim[0], "--noise", v, sizeof v);
    pc_io_macrof(mac, "CalNoisePct", "%g", 100 * pc_cli_double("--noise", v));
    option(sim[0], "--noise-form", v, sizeof v);
    pc_io_macro(mac, "CalNoiseForm", v);
    tex_tt(sim[0], buf, sizeof buf);
    pc_io_macro(mac, "CalSimOptions", buf);
    pc_io_macrof(mac, "CalNReadings", "%zu", nread);
    pc_io_macrof(mac, "CalLevelLoPct", "%g", 100 * level_lo);
    pc_io_macrof(mac, "CalLevelHiPct", "%g", 100 * level_hi);
    /* The grids of this program, as the text lists them. */
    char list[256];
    size_t k = 0;
    for (size_t i = 0; i < N_ELEM(NARX_EPOCHS); i++)
        k += (size_t)snprintf(list + k, sizeof list - k, "%s%zu", i ? ", " : "", NARX_EPOCHS[i]);
    pc_io_macro(mac, "CalNarxEpochGrid", list);
    k = 0;
    for (size_t i = 0; i < N_ELEM(ELMAN_EPOCHS); i++)
        k += (size_t)snprintf(list + k, sizeof list - k, "%s%zu", i ? ", " : "", ELMAN_EPOCHS[i]);
    pc_io_macro(mac, "CalElmanEpochGrid", list);
    pc_io_macrof(mac, "CalNSearchSeeds", "%zu", n_search_seeds);
    pc_io_macrof(mac, "CalWallMin", "%.0f", wall >= 0 ? (double)wall / 60.0 : NAN);
    double sum = 0;
    for (int m = 0; m < 3; m++) {
        char name[96];
        sum += chosen_d[m];
        tex_tt(fit[m], buf, sizeof buf);
        snprintf(name, sizeof name, "Cal%sOptions", STEM[m]);
        pc_io_macro(mac, name, buf);
        snprintf(name, sizeof name, "Cal%sD", STEM[m]);
        pc_io_macrof(mac, name, "%.2f", chosen_d[m]);
        snprintf(name, sizeof name, "Cal%sNConfigs", STEM[m]);
        pc_io_macrof(mac, name, "%zu", nconf[m]);
        snprintf(name, sizeof name, "Cal%sNAllWithin", STEM[m]);
        pc_io_macrof(mac, name, "%zu", n_all_within[m]);
        /* The chosen options one by one, for the text. */
        static const struct { const char *opt, *stem; } OPT[] = {
            {"--epochs", "Epochs"}, {"--in-delays", "Window"}, {"--hidden", "Hidden"},
            {"--gamma", "Gamma"}, {"--eta", "Eta"}, {"--sample-order", "Order"},
            {"--early-stopping", "EarlyStopping"}, {"--jacobian", "Jacobian"}};
        for (size_t q = 0; q < sizeof OPT / sizeof OPT[0]; q++) {
            option(fit[m], OPT[q].opt, v, sizeof v);
            if (!v[0]) continue;
            snprintf(name, sizeof name, "Cal%s%s", STEM[m], OPT[q].stem);
            pc_io_macro(mac, name, v);
        }
        snprintf(name, sizeof name, "Cal%sOwnD", STEM[m]);
        pc_io_macrof(mac, name, "%.2f", model_best[m]);
        snprintf(name, sizeof name, "Cal%sOwnNoisePct", STEM[m]);
        pc_io_macrof(mac, name, "%g", 100 * model_best_level[m]);
        snprintf(name, sizeof name, "Cal%sOwnNoiseForm", STEM[m]);
        pc_io_macro(mac, name, model_best_form[m]);
        snprintf(name, sizeof name, "Cal%sOwnGain", STEM[m]);
        pc_io_macrof(mac, name, "%.2f", model_best_at_shared[m] - model_best[m]);
        for (int k = 0; k < 4; k++) {
            snprintf(name, sizeof name, "Cal%s%sBestEntry", STEM[m], METRIC_STEM[k]);
            pc_io_macrof(mac, name, "%.2f", best_entry[m][k]);
        }
    }
    pc_io_macrof(mac, "CalSumD", "%.2f", sum);
    for (int q = 0; q < 3; q++) {
        char name[96];
        snprintf(name, sizeof name, "CalElman%sNConfigs", FAM[q]);
        pc_io_macrof(mac, name, "%zu", fam_n[q]);
        snprintf(name, sizeof name, "CalElman%sMinD", FAM[q]);
        pc_io_macrof(mac, name, "%.2f", fam_min[q]);
        snprintf(name, sizeof name, "CalElman%sNAllWithin", FAM[q]);
        pc_io_macrof(mac, name, "%zu", fam_within[q]);
    }
    pc_cli_finish();
    return 0;
}

/* figdata: pcfit's predictions of one calibrated run as a figure's outputs
 * file.  The values are copied as printed (%.10g both ways), so that the
 * figure's lines and R are those of the run's metrics rows. */
static int cmd_figdata(int argc, char **argv)
{
    if (argc != 4) pc_cli_die("usage: calibrate-to-paper figdata PREDICTIONS.tsv OUTPUTS.tsv");
    const char *in = argv[2];
    pc_table t;
    char err[512];
    if (pc_table_read(in, &t, err, sizeof err)) pc_cli_die("%s", err);
    /* only the scaled file (pcfit's default unit would plot newtons); its
     * header (pcfit's provenance and what was fitted) is kept, the
     * predictions file itself being a temporary one */
    FILE *chk = fopen(in, "r");
    if (!chk) pc_cli_die("%s: cannot open", in);
    static char head[64][1024];
    size_t nhead = 0;
    char line[4096];
    int scaled = 0;
    while (fgets(line, sizeof line, chk) && line[0] == '#') {
        if (strstr(line, "# scaling of the output:") && strstr(line, "on the scaled output")) scaled = 1;
        line[strcspn(line, "\r\n")] = '\0';
        if (nhead < 64) snprintf(head[nhead++], sizeof head[0], "%s", line + 1);
    }
    fclose(chk);
    if (!scaled) pc_cli_die("%s: not a pcfit -o file on the scaled output (give pcfit --save-scaled)", in);
    long cset = pc_table_column(&t, "set"), csam = pc_table_column(&t, "sample"),
         ctar = pc_table_column(&t, "target"), cone = pc_table_column(&t, "onestep"),
         cfree = pc_table_column(&t, "freerun");
    long cout = cone >= 0 ? cone : cfree;
    if (cset < 0 || csam < 0 || ctar < 0 || cout < 0)
        pc_cli_die("%s: needs the columns set, sample, target and onestep or freerun", in);
    FILE *fp = pc_cli_create(argv[3]);
    pc_io_provenance(fp, "calibrate-to-paper figdata");
    fprintf(fp, "# CALIBRATED run (settings chosen by looking at the testing block); the predictions\n"
                "# of pcfit --save-scaled -o (block = its set: 0 training, 1 testing; output = its %s\n"
                "# column, the one the metrics rows score), whose header was:\n", cone >= 0 ? "onestep" : "freerun");
    for (size_t i = 0; i + 1 < nhead; i++) fprintf(fp, "#  %s\n", head[i]); /* the last: its columns */
    fprintf(fp, "# sample\tblock\ttarget\toutput\n");
    int seen_test = 0;
    for (size_t i = 0; i < t.nrow; i++) {
        const double *row = t.data + i * t.ncol, b = row[cset];
        if (b != 0.0 && b != 1.0) pc_cli_die("%s: line %zu: set must be 0 or 1", in, t.line[i]);
        if (b == 0.0 && seen_test) pc_cli_die("%s: line %zu: a training row after the testing block", in, t.line[i]);
        seen_test |= b == 1.0;
        fprintf(fp, "%.0f\t%d\t%.10g\t%.10g\n", row[csam], (int)b, row[ctar], row[cout]);
    }
    pc_table_free(&t);
    pc_cli_finish();
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("calibrate-to-paper");
    if (argc >= 2 && !strcmp(argv[1], "report")) return cmd_report(argc, argv);
    if (argc < 2) pc_cli_die("usage: calibrate-to-paper run|rank|choose|report|figdata ...");
    if (!strcmp(argv[1], "run")) return cmd_run(argc, argv);
    if (!strcmp(argv[1], "rank")) return cmd_rank(argc, argv);
    if (!strcmp(argv[1], "choose")) return cmd_choose(argc, argv);
    if (!strcmp(argv[1], "figdata")) return cmd_figdata(argc, argv);
    pc_cli_die("unknown command '%s' (run, rank, choose, report, figdata)", argv[1]);
}
