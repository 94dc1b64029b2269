/* pcfit -- fit one of the paper's models (section 4.2) to measured records of
 * your own, with the library code the experiments use: NARX-R (eqs. 5-12), BP,
 * Elman-LM (static or exact Jacobian), a linear ARX baseline, or a polynomial
 * NARX model whose terms FROLS selects (pc_poly.h).  Three ways in:
 *   pcfit [options] RECORD    the paper's protocol on one record: a time-ordered
 *                             split into a training and a testing block, the
 *                             Table 1 metrics (eqs. 14-15) first, the paper's
 *                             defaults (pc_paper.h);
 *   pcfit [options] --estimation FILE... [--validation FILE...]
 *                             system identification on separate records (delay
 *                             lines never cross a record's boundary), a
 *                             measured-data user's defaults;
 *   pcfit search [options] ...  the above over a grid of orders, chosen on the
 *                             estimation data;
 * and pcfit predict -m MODEL RECORD... applies a saved model (pc_model.h).
 * Evaluation one-step, k-step and free run (simulation), optional free-run
 * training (pc_fit_freerun_lm), multi-start, metrics per record and pooled,
 * residual tests (pc_resid.h), a plot by gnuplot.
 *
 * The file reads top to bottom as a run does:
 *   options      the option table (OPTIONS: one row per option, count fields
 *                by offset, the rest by setter), parse_args, resolve_model,
 *                check_config;
 *   records      load_records, fit_scaling, make_segments;
 *   model kinds  the KINDS table (one entry per kind: feedback, defaults of
 *                both modes, its fit function fit_narx, fit_arx, fit_bp,
 *                fit_elman, fit_poly); a new estimator is a row and a
 *                function; model_shape, init_weights, fit_model;
 *   free run     freerun_train; finish_model; fit_starts (--starts, chosen by
 *                estimation_freerun);
 *   evaluation   evaluate (pc_model_predict, the code predict runs), gather;
 *   save         open_outputs (before any training), save_curve, save_predictions,
 *                save_model;
 *   plot         write_plot (gnuplot, no shell);
 *   report       print_metrics, print_outside, print_resid, print_poly,
 *                report;
 *   main         prepare, complete, run_fit, run_search; run_predict with
 *                load_predict_records, parse_initial, print_predict_records. */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_metrics.h"
#include "pc_model.h"
#include "pc_narx.h"
#include "pc_paper.h"
#include "pc_poly.h"
#include "pc_progress.h"
#include "pc_protocol.h"
#include "pc_records.h"
#include "pc_respfit.h"
#include "pc_resid.h"
#include "pc_rng.h"
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAX_RECORDS 64 /* records per set */

enum { INIT_NW, INIT_UNIFORM, INIT_SPECTRAL, INIT_OSCILLATOR };
enum { SET_EST = 0, SET_VAL = 1 };
enum { MODE_ONESTEP = 0, MODE_KSTEP = 1, MODE_FREERUN = 2, N_MODES = 3 };
static const char *const SET_NAME[2] = {"estimation", "validation"};
static const char *const MODE_NAME[N_MODES] = {"onestep", "kstep", "freerun"};

/* Defaults for measured records (--estimation): MATLAB narxnet's input delays
 * 1:2, feedback delays 1:2 and 10 hidden nodes (SysIdentPy's input lags also
 * start at u(t-1)), trainlm's 1000 epochs for the Levenberg-Marquardt fits. */
/* The kinds that feed back the output (one-step and k-step are scored,
 * free-run training applies); the KINDS table below says the same. */
static int has_feedback(int kind)
{
    return kind == PC_MODEL_NARX || kind == PC_MODEL_ARX || kind == PC_MODEL_POLY;
}

/* Free-run early stopping's patience (validation failures allowed): 50, not
 * MATLAB's max_fail of 6, so that it cannot stop before epoch 50.  Measured
 * by bench/freerun_stopping.sh (20 paired runs: fast and slowly varying
 * records, two network sizes, 5 seeds each): against 6 it was better in 8,
 * worse in 1 (by 0.5 %), equal in 11; 6 had stopped before epoch 50 in 9 of
 * the 20 runs, 7 of them on the slowly varying record.  Off (all targets
 * fitted) was better for the small network in all 10 of its runs but worse
 * for the large one in all 10, and diverged on 4 of its 5 slow records. */
enum { FREERUN_PATIENCE = 50 };

/* Lags of the residual tests: MATLAB resid's default M. */
enum { RESID_LAGS = 25 };

/* Polynomial NARX defaults: degree 2 (SysIdentPy's examples), at most 20
 * FROLS steps, the number of terms by BIC (AIC kept a spurious term on
 * Billings' example system in tests/test_poly.c; BIC did not). */
enum { POLY_DEGREE = 2, POLY_MAX_TERMS = 20 };

enum { MEASURED_NK = 1, MEASURED_R = 1, MEASURED_Q = 2, MEASURED_HIDDEN = 10,
       MEASURED_LM_EPOCHS = 1000 };

/* A list of counts given as "0,1,2" (pcfit search's grid). */
#define GRID_MAX 32
typedef struct {
    size_t n;
    size_t v[GRID_MAX];
} grid_list;

/* How pcfit search ranks the configurations: the free-run error of the last
 * 20 % of each estimation record (fitted on the first 80 %), or an
 * information criterion of the one-step residuals of a fit on all of it. */
enum { CRIT_TAIL, CRIT_AIC, CRIT_BIC, CRIT_FPE };

typedef struct {
    int predict;                     /* pcfit predict */
    int search;                      /* pcfit search */
    int kind;                        /* PC_MODEL_* */
    int exact;                       /* elman: exact Jacobian */
    const char *model_name;
    const char *model_arg, *jacobian_arg; /* as given, resolved by check_config */
    const char *incol, *outcol;      /* estimation (and RECORD) columns */
    const char *vincol, *voutcol;    /* validation columns (NULL: incol, outcol) */
    int incol_given, outcol_given;
    size_t ntrain, R, Q, NK, hidden, epochs, first, horizon, fr_epochs, resid_lags;
    int R_given, Q_given, NK_given, gamma_given, eta_given, order_given, es_given, init_given;
    int measured;       /* --estimation mode: the measured-data defaults */
    int readout_ls;     /* elman: least-squares output layer before training */
    double gamma, eta;
    int shuffle, early_stopping, fr_early_stopping, fr_es_given, zero_input, scale_whole;
    int scale_none;     /* --scale none: the data as they are (arx, poly) */
    int scale_given;
    size_t degree, max_terms;   /* poly: FROLS's highest degree and steps */
    size_t starts;              /* --starts N: seeds seed .. seed+N-1 */
    size_t fr_patience;         /* free-run early stopping: validation failures allowed */
    int fr_patience_given;
    /* pcfit search: the grid (lists) and the criterion */
    grid_list g_nk, g_r, g_q, g_hidden, g_degree;
    int criterion;              /* CRIT_TAIL, CRIT_AIC, CRIT_BIC, CRIT_FPE */
    int grid_given, criterion_given;
    int terms_crit;             /* poly: PC_FROLS_* */
    int degree_given, terms_given, max_terms_given;
    int init;
    double init_v[4];
    uint64_t seed;
    const char *out, *model_out, *model_in;
    const char *initial;        /* predict --initial V[,V...]: a free run's initial outputs */
    const char *plot;           /* --plot FILE.pdf */
    const char *curve;          /* --curve FILE: the training curve of the kept fit */
    int save_scaled;            /* --save-scaled: -o on the scaled output, not in its unit */
    const char *record;
    const char *est[MAX_RECORDS], *val[MAX_RECORDS];
    size_t n_est, n_val;
    int stdin_used;
} config;

static void usage(void)
{
    printf(
"usage: pcfit [options] RECORD                        the paper's protocol on one record\n"
"       pcfit [options] --estimation FILE [--estimation FILE ...] [--validation FILE ...]\n"
"       pcfit search [options] --estimation FILE ... [--validation FILE ...]   (or RECORD)\n"
"       pcfit predict -m MODEL [--horizon K] [--initial V,...] [-o FILE] RECORD ...\n"
"Fit a model from an input column to an output column of measured records (tables:\n"
"TSV with '#' lines as pcsim writes, CSV or whitespace columns, with or without a\n"
"header row; CRLF and a UTF-8 byte-order mark are fine; '-' = standard input).\n\n"
"Defaults differ by mode: in RECORD mode they are the paper's (section 4.2); with\n"
"--estimation records they are what a user of measured data expects (MATLAB\n"
"narxnet's delays 1:2 and 10 hidden nodes).  Both are given below as RECORD / measured.\n\n"
"Data\n"
"  --input COL            input column, a name or 1-based number (default u_mm / u)\n"
"  --output COL           output column (default fc_noisy_N / y)\n"
"  --validation-input COL  the input column of the --validation records when it has\n"
"                         another name (e.g. uVal beside uEst in one file; default: --input)\n"
"  --validation-output COL  their output column (default: --output)\n"
"  --train N              RECORD mode: samples 1..N train, the rest test (default %d %%\n"
"                         of the record, %d of %d as the paper)\n"
"  --estimation FILE      an estimation record (repeatable, up to %d; default: none)\n"
"  --validation FILE      a validation record (repeatable, up to %d; default: none)\n"
"  --first-target N       first target sample of each record, 1-based (default: largest\n"
"                         delay + 1; elman: 1); the samples before it are the warm-up\n"
"  --scale S              estimation (default; poly: none): min-max scaling (eq. 13) on the\n"
"                         estimation data only (RECORD mode: the training block);\n"
"                         whole-record: on all the data given (the paper's protocol);\n"
"                         none: the data as they are (arx and poly; FROLS and SysIdentPy\n"
"                         work so: scaling mixes a term with lower-degree ones); the\n"
"                         nrmse rows are then in the output's unit, as rmse\n"
"  --zero-input           replace the input by zeros after scaling (a control: what the\n"
"                         model does without u); off by default\n"
"  Only the columns asked for are read and checked: other columns may be empty or\n"
"  text.  Options take their value as --opt VALUE or --opt=VALUE.\n"
"Model\n"
"  --model M              narx (default), arx, poly, bp, elman or elman-exact; poly is a\n"
"                         polynomial NARX model whose terms FROLS selects (Billings 2013);\n"
"                         or a response estimator fir, fir-ls, oe or auto\n"
"                         (pcfit --model fir --help)\n"
"  --input-delay NK       dead time: the input taps start at u(t-NK) (narx, arx, bp;\n"
"                         MATLAB's nk; default 0 / %d)\n"
"  --in-delays R          input taps u(t-NK)..u(t-NK-R) (narx, arx, bp; default %d / %d)\n"
"  --fb-delays Q          feedback taps y(t-1)..y(t-Q) (narx, arx; default %d / %d)\n"
"  --hidden H             hidden nodes (default narx %d, bp %d, elman %d / all %d)\n"
"  --degree L             poly: highest degree of a term, 1..%d (default %d)\n"
"  --terms C              poly: the number of terms, by bic (default), aic or fpe over\n"
"                         the FROLS steps, or a count N\n"
"  --max-terms N          poly: FROLS steps (default %d, at most the candidates)\n"
"  --init I               initial weights: nw (Nguyen-Widrow, default), uniform:A (on\n"
"                         [-A, A]), spectral:RADIUS[:IN[:OUT]] or\n"
"                         oscillator:PERIOD[:GAIN[:BIAS[:OUT]]] (elman only; defaults\n"
"                         spectral IN 0.01, OUT 0.1; oscillator GAIN 1, BIAS 0.01,\n"
"                         OUT 0.1; PERIOD in samples; see pc_elman.h)\n"
"  --init-uniform A       the same as --init uniform:A\n"
"  --init-readout R       elman: none (default) or ls: after the initialisation, set the\n"
"                         output layer to the least-squares fit of the training targets\n"
"                         on the hidden states (pc_fit_elman_readout)\n"
"  --seed N               seed of the weight initialisation (default 1; sub-streams as\n"
"                         the experiments: narx %d, elman %d, bp %d)\n"
"  --starts N             narx, bp, elman: train N starts, seeds S..S+N-1 of --seed S\n"
"                         (start k is the run with --seed S+k-1), free-run training\n"
"                         included, and keep\n"
"                         the one with the lowest free-run nrmse on the estimation\n"
"                         records (RECORD mode: the training block), never the\n"
"                         validation records (default 1)\n"
"Training\n"
"  --epochs E             epochs (default narx %d, bp %d, elman %d / narx %d, bp and\n"
"                         elman %d; not arx)\n"
"  --gamma G              narx: regularisation ratio of eq. 6, 0..1 (default 0.1)\n"
"  --eta E                narx: learning rate of eqs. 11-12 (default 0.01)\n"
"  --sample-order O       narx: time (default) or shuffle (a fresh order every epoch\n"
"                         from the seed's sub-stream %d)\n"
"  --early-stopping S     bp: on (default; MATLAB's max_fail %d on the last 20 %% of the\n"
"                         training targets) or off (Levenberg-Marquardt on all of them)\n"
"  --jacobian J           elman: static (default, MATLAB's elmannet) or exact (RTRL);\n"
"                         --model elman-exact is --jacobian exact\n"
"  --freerun-epochs N     narx, arx, poly: after the series-parallel fit, up to N epochs of\n"
"                         Levenberg-Marquardt on the free-run (simulation) error of the\n"
"                         estimation records, exact Jacobian through the fed-back\n"
"                         outputs; accepts only improvements (default 0: off)\n"
"  --freerun-early-stopping S  on (default): fit the first 80 %% of each estimation\n"
"                         record's targets and stop once the free-run error of the\n"
"                         last 20 %% has failed to improve P times (--freerun-patience),\n"
"                         keeping its best epoch; off: fit all targets for N epochs\n"
"  --freerun-patience P   validation failures allowed (default %d: no stop before epoch\n"
"                         %d; MATLAB's max_fail is 6, which stopped within the first\n"
"                         tens of epochs on slowly varying records; see\n"
"                         bench/freerun_stopping.sh)\n"
"Structure search (pcfit search: every combination of the lists below is fitted with\n"
"the other options as given, scored on the estimation data only, the ranking printed,\n"
"and the best refitted on all the estimation data and reported as pcfit reports a fit;\n"
"every configuration is scored on the same targets, from the grid's largest delay + 1)\n"
"  --grid-input-delay L   dead times NK to try, a list such as 0,1 (default 0,1)\n"
"  --grid-in-delays L     input delays R (narx, arx, poly, bp; default 0,1,2,4)\n"
"  --grid-fb-delays L     feedback delays Q (narx, arx, poly; default 1,2,3,4)\n"
"  --grid-hidden L        hidden nodes (narx, bp, elman; default 5,10,20)\n"
"  --grid-degree L        poly degrees (default 1,2,3)\n"
"  --criterion C          tail (default): fit on the first 80 %% of each estimation\n"
"                         record's targets, score the free-run nrmse of the last 20 %%;\n"
"                         aic, bic or fpe of the one-step residuals of a fit on all of\n"
"                         them (N ln(RSS/N) + 2P, + P ln N, + N ln((N+P)/(N-P)); P\n"
"                         parameters); ties go to fewer parameters, then fewer taps\n"
"Evaluation and output\n"
"  --horizon K            narx, arx, poly: also score K-step-ahead prediction (default: off)\n"
"  --resid-lags M         lags of the residual tests (default %d, MATLAB resid's)\n"
"  -o FILE                write every target and prediction, in the output's unit\n"
"                         (default: none)\n"
"  --save-scaled          -o writes the targets and predictions on the scaled output\n"
"                         (eq. 13), the scale the metrics rows are computed on, instead\n"
"                         of the output's unit (the paper's Figures 5 and 8-11 plot it)\n"
"  --curve FILE           narx, bp, elman: write the training curve of the kept fit, one\n"
"                         row per epoch: the training RMSE of the gradient descent (narx;\n"
"                         scaled output) or the training MSE and damping mu of\n"
"                         Levenberg-Marquardt (bp, elman; entry 0: the start); the\n"
"                         series-parallel fit's, before any --freerun-epochs (default: none)\n"
"  -m FILE                save the model (training) / the model to apply (predict;\n"
"                         required there); default: none\n"
"  --plot FILE.pdf        draw, with gnuplot, the measured and simulated (free-run) output\n"
"                         of the validation records (of the estimation records when there\n"
"                         are none) as MATLAB's compare does, and the residual tests\n"
"                         with their 95 %% bands\n"
"  --initial V,...        predict: a record without the output column is simulated from\n"
"                         its input alone (the free run) from these Q outputs before the\n"
"                         first target, oldest first, in the output's unit (default: Q\n"
"                         zeros); a record that has the column starts from its measured\n"
"                         outputs, and its metrics are printed as usual\n"
"  --help                 this text\n"
"  --version              the version, the commit it was built from and the OpenBLAS\n"
"                         version and core type in use\n\n"
"stdout: in RECORD mode first the paper's Table 1 rows (train_rmse, test_rmse, train_r,\n"
"test_r and the regression lines output = a*target + b, normalised scale), then rows\n"
"SET_MODE_METRIC: SET estimation or validation (RECORD mode: the training and testing\n"
"blocks), MODE onestep, kstep or freerun (bp and elman: their simulation, as freerun),\n"
"METRIC rmse (output's unit), nrmse (normalised scale), r, fit_pct (100 (1 - |y - yhat|\n"
"/ |y - mean y|), MATLAB's compare); SETk_MODE_METRIC for record k of a set of several;\n"
"validation_input_outside_range and validation_output_outside_range count validation\n"
"samples beyond the estimation range; validation_resid_TEST_{max,band,outside,in_band}\n"
"are the residual tests of the validation records (one-step residuals; bp and elman:\n"
"simulation residuals): Billings and Voon's ee, ue, u2e, u2e2, eeu and MATLAB resid's\n"
"ccf (see pc_resid.h).  Progress of every fit (its epoch, and the\n"
"error of the Levenberg-Marquardt fits) goes to stderr only when it is a terminal.\n"
"Results are bit-reproducible for a given OpenBLAS version, core type (the kernels\n"
"OpenBLAS picks for the CPU, or OPENBLAS_CORETYPE) and OPENBLAS_NUM_THREADS (default\n"
"1); every output file records the three.  pcfit predict prints the validation rows the training run printed for\n"
"the same records (a RECORD-mode testing block continues the training block, which\n"
"a new record cannot).\n",
        (int)(100 * PC_PAPER_TRAIN_FRACTION + 0.5), PC_PAPER_NTRAIN, PC_PAPER_NSAMPLES,
        MAX_RECORDS, MAX_RECORDS, MEASURED_NK, PC_PAPER_NARX_R, MEASURED_R, PC_PAPER_NARX_Q,
        MEASURED_Q, PC_PAPER_NARX_HIDDEN, PC_PAPER_BP_HIDDEN, PC_PAPER_ELMAN_HIDDEN,
        MEASURED_HIDDEN, PC_POLY_MAX_DEGREE, POLY_DEGREE, POLY_MAX_TERMS, PC_STREAM_NARX_INIT, PC_STREAM_ELMAN_INIT, PC_STREAM_BP_INIT,
        PC_PAPER_NARX_EPOCHS, PC_PAPER_BP_EPOCHS, PC_PAPER_ELMAN_EPOCHS, PC_PAPER_NARX_EPOCHS,
        MEASURED_LM_EPOCHS, PC_STREAM_NARX_ORDER, PC_PAPER_BP_MAX_FAIL, FREERUN_PATIENCE,
        FREERUN_PATIENCE, RESID_LAGS);
}

/* ==== options ============================================================= */

/* Where an option may be used. */
enum { IN_TRAINING = 1, IN_PREDICT = 2, ANYWHERE = IN_TRAINING | IN_PREDICT };

/* One option: its name, whether it takes a value, where it may be used, and
 * either a count field (size_t at `field`, in lo..hi, with an optional
 * "given" int at `given`) or a setter. */
typedef struct {
    const char *name;
    int takes_value;
    int where;
    void (*set)(config *c, const char *opt, const char *v);
    size_t field, given;        /* offsetof into config; given 0 = none */
    size_t lo, hi;
} option;

static size_t count_arg(const char *opt, const char *v, size_t lo, size_t hi)
{
    if (!v) pc_cli_die("%s needs a value", opt);
    uint64_t x = pc_cli_u64(opt, v);
    if (x < lo || x > hi) pc_cli_die("%s: must be between %zu and %zu, got %s", opt, lo, hi, v);
    return (size_t)x;
}

/* A value that is one of two words, e.g. on/off. */
static int choice(const char *opt, const char *v, const char *yes, const char *no)
{
    if (!strcmp(v, yes)) return 1;
    if (!strcmp(v, no)) return 0;
    pc_cli_die("%s: '%s' is not %s or %s", opt, v, yes, no);
}

/* --init VALUE: KIND[:X[:Y[:Z]]]. */
static void set_init(config *c, const char *opt, const char *v)
{
    (void)opt;
    char buf[256];
    if (strlen(v) >= sizeof buf) pc_cli_die("--init: '%.40s...' is too long", v);
    strcpy(buf, v);
    char *parts[5];
    size_t n = 0;
    for (char *s = buf;;) {
        if (n == 5) pc_cli_die("--init: '%s' has too many ':' parts", v);
        parts[n++] = s;
        char *col = strchr(s, ':');
        if (!col) break;
        *col = '\0';
        s = col + 1;
    }
    static const char *const KINDS[] = {"nw", "uniform", "spectral", "oscillator"};
    static const size_t MINV[] = {0, 1, 1, 1}, MAXV[] = {0, 1, 3, 4};
    int k = -1;
    for (int i = 0; i < 4; i++)
        if (!strcmp(parts[0], KINDS[i])) k = i;
    if (k < 0) pc_cli_die("--init: '%s' is not nw, uniform:A, spectral:RADIUS[:IN[:OUT]] or "
                          "oscillator:PERIOD[:GAIN[:BIAS[:OUT]]]", v);
    if (n - 1 < MINV[k] || n - 1 > MAXV[k])
        pc_cli_die("--init %s takes %zu to %zu values after ':', got %zu in '%s'", KINDS[k], MINV[k],
                   MAXV[k], n - 1, v);
    c->init = k;
    /* defaults of the optional parts */
    if (k == INIT_SPECTRAL) c->init_v[1] = 0.01, c->init_v[2] = 0.1;
    if (k == INIT_OSCILLATOR) c->init_v[1] = 1.0, c->init_v[2] = 0.01, c->init_v[3] = 0.1;
    for (size_t i = 1; i < n; i++) {
        double x = pc_cli_double("--init", parts[i]);
        int ok = i == 1 ? x > 0 : x >= 0; /* A, RADIUS, PERIOD > 0; GAIN > 0; scales >= 0 */
        if (k == INIT_OSCILLATOR && i == 2) ok = x > 0;
        if (!ok) pc_cli_die("--init: '%s' in '%s' must be %s", parts[i], v, i == 1 || (k == INIT_OSCILLATOR && i == 2) ? "positive" : "non-negative");
        c->init_v[i - 1] = x;
    }
    if (k == INIT_OSCILLATOR && !(c->init_v[0] > 2))
        pc_cli_die("--init oscillator: PERIOD must exceed 2 samples, got %s", parts[1]);
    c->init_given = 1;
}

static void set_init_uniform(config *c, const char *opt, const char *v)
{
    double x = pc_cli_double(opt, v);
    if (!(x > 0)) pc_cli_die("--init-uniform: must be positive, got %s", v);
    c->init = INIT_UNIFORM, c->init_v[0] = x, c->init_given = 1;
}

static void set_init_readout(config *c, const char *opt, const char *v)
{
    (void)opt;
    if (!strcmp(v, "ls")) c->readout_ls = 1;
    else if (strcmp(v, "none")) pc_cli_die("--init-readout: '%s' is neither none nor ls", v);
}

static void set_model(config *c, const char *opt, const char *v) { (void)opt; c->model_arg = v; }
static void set_jacobian(config *c, const char *opt, const char *v) { (void)opt; c->jacobian_arg = v; }
static void set_input(config *c, const char *opt, const char *v) { (void)opt; c->incol = v, c->incol_given = 1; }
static void set_output(config *c, const char *opt, const char *v) { (void)opt; c->outcol = v, c->outcol_given = 1; }
static void set_vinput(config *c, const char *opt, const char *v) { (void)opt; c->vincol = v; }
static void set_voutput(config *c, const char *opt, const char *v) { (void)opt; c->voutcol = v; }
static void set_seed(config *c, const char *opt, const char *v) { c->seed = pc_cli_u64(opt, v); }

static void set_gamma(config *c, const char *opt, const char *v)
{
    c->gamma = pc_cli_double(opt, v), c->gamma_given = 1;
    if (!(c->gamma >= 0 && c->gamma <= 1)) pc_cli_die("--gamma: must lie in [0, 1], got %s", v);
}

static void set_eta(config *c, const char *opt, const char *v)
{
    c->eta = pc_cli_double(opt, v), c->eta_given = 1;
    if (!(c->eta > 0)) pc_cli_die("--eta: must be positive, got %s", v);
}

static void set_order(config *c, const char *opt, const char *v)
{
    c->shuffle = !choice(opt, v, "time", "shuffle"), c->order_given = 1;
}

static void set_es(config *c, const char *opt, const char *v)
{
    c->early_stopping = choice(opt, v, "on", "off"), c->es_given = 1;
}

static void set_fr_es(config *c, const char *opt, const char *v)
{
    c->fr_early_stopping = choice(opt, v, "on", "off"), c->fr_es_given = 1;
}

static void set_scale(config *c, const char *opt, const char *v)
{
    c->scale_whole = c->scale_none = 0;
    c->scale_given = 1;
    if (!strcmp(v, "estimation")) c->scale_whole = 0;
    else if (!strcmp(v, "whole-record")) c->scale_whole = 1;
    else if (!strcmp(v, "none")) c->scale_none = 1;
    else pc_cli_die("%s: '%s' is not estimation or whole-record, nor none", opt, v);
}

/* --terms aic|bic|fpe|N: how FROLS chooses the number of terms. */
static void set_terms(config *c, const char *opt, const char *v)
{
    static const char *const C[] = {"aic", "bic", "fpe"};
    c->terms_given = 1;
    for (int i = 0; i < 3; i++)
        if (!strcmp(v, C[i])) { c->terms_crit = i; return; }
    c->terms_crit = PC_FROLS_FIXED;
    c->max_terms = count_arg(opt, v, 1, 10000);
    c->max_terms_given = 1;
}

static void set_zero_input(config *c, const char *opt, const char *v) { (void)opt, (void)v; c->zero_input = 1; }

static void use_stdin_once(config *c, const char *path)
{
    if (!strcmp(path, "-") && c->stdin_used++) pc_cli_die("standard input ('-') can be read only once");
}

static void set_estimation(config *c, const char *opt, const char *v)
{
    (void)opt;
    if (c->n_est == MAX_RECORDS) pc_cli_die("more than %d %s records", MAX_RECORDS, SET_NAME[SET_EST]);
    use_stdin_once(c, v);
    c->est[c->n_est++] = v;
}

static void set_validation(config *c, const char *opt, const char *v)
{
    (void)opt;
    if (c->n_val == MAX_RECORDS) pc_cli_die("more than %d %s records", MAX_RECORDS, SET_NAME[SET_VAL]);
    use_stdin_once(c, v);
    c->val[c->n_val++] = v;
}

static void set_out(config *c, const char *opt, const char *v) { (void)opt; c->out = v; }
static void set_initial(config *c, const char *opt, const char *v) { (void)opt; c->initial = v; }
static void set_plot(config *c, const char *opt, const char *v) { (void)opt; c->plot = v; }
static void set_curve(config *c, const char *opt, const char *v) { (void)opt; c->curve = v; }
static void set_save_scaled(config *c, const char *opt, const char *v) { (void)opt, (void)v; c->save_scaled = 1; }

/* --grid-...: a comma-separated list of counts. */
static void parse_grid(const char *opt, const char *v, grid_list *g, size_t lo, size_t hi)
{
    char buf[512];
    if (strlen(v) >= sizeof buf) pc_cli_die("%s: '%.40s...' is too long", opt, v);
    strcpy(buf, v);
    g->n = 0;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (g->n == GRID_MAX) pc_cli_die("%s: more than %d values", opt, GRID_MAX);
        size_t x = count_arg(opt, tok, lo, hi);
        for (size_t i = 0; i < g->n; i++)
            if (g->v[i] == x) pc_cli_die("%s: %zu is given twice in '%s'", opt, x, v);
        g->v[g->n++] = x;
    }
    if (g->n == 0 || v[strlen(v) - 1] == ',' || v[0] == ',' || strstr(v, ",,"))
        pc_cli_die("%s: '%s' is not a comma-separated list of counts", opt, v);
}

static void set_grid_nk(config *c, const char *o, const char *v) { parse_grid(o, v, &c->g_nk, 0, 10000), c->grid_given = 1; }
static void set_grid_r(config *c, const char *o, const char *v) { parse_grid(o, v, &c->g_r, 0, 10000), c->grid_given = 1; }
static void set_grid_q(config *c, const char *o, const char *v) { parse_grid(o, v, &c->g_q, 0, 10000), c->grid_given = 1; }
static void set_grid_hidden(config *c, const char *o, const char *v) { parse_grid(o, v, &c->g_hidden, 1, 10000), c->grid_given = 1; }
static void set_grid_degree(config *c, const char *o, const char *v) { parse_grid(o, v, &c->g_degree, 1, PC_POLY_MAX_DEGREE), c->grid_given = 1; }

static void set_criterion(config *c, const char *opt, const char *v)
{
    static const char *const C[] = {"tail", "aic", "bic", "fpe"};
    for (int i = 0; i < 4; i++)
        if (!strcmp(v, C[i])) { c->criterion = i, c->criterion_given = 1; return; }
    pc_cli_die("%s: '%s' is not tail, aic, bic or fpe", opt, v);
}

static void set_m(config *c, const char *opt, const char *v)
{
    (void)opt;
    if (c->predict) c->model_in = v;
    else c->model_out = v;
}

#define COUNT(NAME, WHERE, FIELD, GIVEN, LO, HI) \
    {NAME, 1, WHERE, NULL, offsetof(config, FIELD), GIVEN, LO, HI}
#define SETTER(NAME, ARG, WHERE, FN) {NAME, ARG, WHERE, FN, 0, 0, 0, 0}
static const option OPTIONS[] = {
    SETTER("--model", 1, IN_TRAINING, set_model),
    SETTER("--jacobian", 1, IN_TRAINING, set_jacobian),
    SETTER("--input", 1, ANYWHERE, set_input),
    SETTER("--output", 1, ANYWHERE, set_output),
    SETTER("--validation-input", 1, ANYWHERE, set_vinput),
    SETTER("--validation-output", 1, ANYWHERE, set_voutput),
    COUNT("--train", IN_TRAINING, ntrain, 0, 1, (size_t)-1 / 2),
    COUNT("--first-target", IN_TRAINING, first, 0, 1, (size_t)-1 / 2),
    COUNT("--input-delay", IN_TRAINING, NK, offsetof(config, NK_given), 0, 10000),
    COUNT("--in-delays", IN_TRAINING, R, offsetof(config, R_given), 0, 10000),
    COUNT("--fb-delays", IN_TRAINING, Q, offsetof(config, Q_given), 0, 10000),
    COUNT("--hidden", IN_TRAINING, hidden, 0, 1, 10000),
    COUNT("--degree", IN_TRAINING, degree, offsetof(config, degree_given), 1, PC_POLY_MAX_DEGREE),
    SETTER("--terms", 1, IN_TRAINING, set_terms),
    COUNT("--max-terms", IN_TRAINING, max_terms, offsetof(config, max_terms_given), 1, 10000),
    COUNT("--starts", IN_TRAINING, starts, 0, 1, 10000),
    COUNT("--freerun-patience", IN_TRAINING, fr_patience, offsetof(config, fr_patience_given), 1, 1000000),
    COUNT("--epochs", IN_TRAINING, epochs, 0, 1, 1000000),
    COUNT("--freerun-epochs", IN_TRAINING, fr_epochs, 0, 0, 1000000),
    COUNT("--horizon", ANYWHERE, horizon, 0, 1, (size_t)-1 / 2),
    COUNT("--resid-lags", ANYWHERE, resid_lags, 0, 1, 100000),
    SETTER("--seed", 1, IN_TRAINING, set_seed),
    SETTER("--gamma", 1, IN_TRAINING, set_gamma),
    SETTER("--eta", 1, IN_TRAINING, set_eta),
    SETTER("--init-uniform", 1, IN_TRAINING, set_init_uniform),
    SETTER("--init", 1, IN_TRAINING, set_init),
    SETTER("--sample-order", 1, IN_TRAINING, set_order),
    SETTER("--early-stopping", 1, IN_TRAINING, set_es),
    SETTER("--freerun-early-stopping", 1, IN_TRAINING, set_fr_es),
    SETTER("--scale", 1, IN_TRAINING, set_scale),
    SETTER("--zero-input", 0, IN_TRAINING, set_zero_input),
    SETTER("--init-readout", 1, IN_TRAINING, set_init_readout),
    SETTER("--estimation", 1, IN_TRAINING, set_estimation),
    SETTER("--validation", 1, ANYWHERE, set_validation),
    SETTER("--grid-input-delay", 1, IN_TRAINING, set_grid_nk),
    SETTER("--grid-in-delays", 1, IN_TRAINING, set_grid_r),
    SETTER("--grid-fb-delays", 1, IN_TRAINING, set_grid_q),
    SETTER("--grid-hidden", 1, IN_TRAINING, set_grid_hidden),
    SETTER("--grid-degree", 1, IN_TRAINING, set_grid_degree),
    SETTER("--criterion", 1, IN_TRAINING, set_criterion),
    SETTER("--initial", 1, IN_PREDICT, set_initial),
    SETTER("--plot", 1, ANYWHERE, set_plot),
    SETTER("-o", 1, ANYWHERE, set_out),
    SETTER("--save-scaled", 0, ANYWHERE, set_save_scaled),
    SETTER("--curve", 1, IN_TRAINING, set_curve),
    SETTER("-m", 1, ANYWHERE, set_m),
};
#undef COUNT
#undef SETTER

static const option *find_option(const char *name)
{
    for (size_t i = 0; i < sizeof OPTIONS / sizeof OPTIONS[0]; i++)
        if (!strcmp(OPTIONS[i].name, name)) return &OPTIONS[i];
    return NULL;
}

/* A positional argument: the RECORD, or a record to predict. */
static void positional(config *c, const char *a)
{
    if (c->predict) {
        if (c->n_val == MAX_RECORDS) pc_cli_die("more than %d records", MAX_RECORDS);
        use_stdin_once(c, a);
        c->val[c->n_val++] = a;
    } else if (c->record) {
        pc_cli_die("more than one RECORD given ('%s', '%s')", c->record, a);
    } else {
        use_stdin_once(c, a);
        c->record = a;
    }
}

/* Fill *c from the command line, one option at a time; the checks that
 * involve several options are check_config's. */
static void parse_args(config *c, int argc, char **argv)
{
    memset(c, 0, sizeof *c);
    c->model_name = "narx";
    c->kind = PC_MODEL_NARX;
    c->gamma = 0.1, c->eta = 0.01;
    c->early_stopping = 1;
    c->fr_early_stopping = 1;
    c->seed = 1;
    c->starts = 1;
    c->fr_patience = FREERUN_PATIENCE;
    c->resid_lags = RESID_LAGS;
    c->degree = POLY_DEGREE, c->max_terms = POLY_MAX_TERMS, c->terms_crit = PC_FROLS_BIC;
    int i0 = 1;
    if (argc > 1 && !strcmp(argv[1], "predict")) c->predict = 1, i0 = 2;
    else if (argc > 1 && !strcmp(argv[1], "search")) c->search = 1, i0 = 2;
    /* the documented default grid */
    c->g_nk = (grid_list){2, {0, 1}};
    c->g_r = (grid_list){4, {0, 1, 2, 4}};
    c->g_q = (grid_list){4, {1, 2, 3, 4}};
    c->g_hidden = (grid_list){3, {5, 10, 20}};
    c->g_degree = (grid_list){3, {1, 2, 3}};
    for (int i = i0; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(); exit(0); }
        if (!strcmp(a, "--version")) { pc_io_version(stdout, "pcfit"); exit(0); }
        if (a[0] != '-' || !a[1]) { positional(c, a); continue; }
        /* --name=value, the GNU form, as well as --name value */
        char name[64];
        const char *eq = a[1] == '-' ? strchr(a, '=') : NULL, *v = NULL;
        if (eq) {
            if ((size_t)(eq - a) >= sizeof name) pc_cli_die("unknown option '%.40s...' (see pcfit --help)", a);
            memcpy(name, a, (size_t)(eq - a));
            name[eq - a] = '\0';
            a = name;
            v = eq + 1;
        }
        const option *o = find_option(a);
        if (!o) pc_cli_die("unknown option '%s' (see pcfit --help)", a);
        if (!c->predict && !(o->where & IN_TRAINING))
            pc_cli_die("%s is an option of pcfit predict", a);
        if (c->predict && !(o->where & IN_PREDICT))
            pc_cli_die("%s is a training option; predict takes -m, --validation, --horizon, --input, --output, --initial, --plot, -o and --save-scaled", a);
        if (eq && !o->takes_value) pc_cli_die("%s takes no value (got '%s')", a, v);
        if (eq && !*v) pc_cli_die("%s= needs a value after the '='", a);
        if (o->takes_value && !eq) {
            if (i + 1 >= argc) pc_cli_die("%s needs a value", a);
            v = argv[++i];
        }
        if (o->set) {
            o->set(c, a, v);
        } else {
            *(size_t *)((char *)c + o->field) = count_arg(a, v, o->lo, o->hi);
            if (o->given) *(int *)((char *)c + o->given) = 1;
        }
    }
}

/* The model named by --model and --jacobian. */
static void resolve_model(config *c)
{
    if (c->model_arg) {
        const char *m = c->model_arg;
        c->model_name = m;
        if (!strcmp(m, "narx")) c->kind = PC_MODEL_NARX;
        else if (!strcmp(m, "bp")) c->kind = PC_MODEL_BP;
        else if (!strcmp(m, "elman")) c->kind = PC_MODEL_ELMAN;
        else if (!strcmp(m, "elman-exact")) c->kind = PC_MODEL_ELMAN, c->exact = 1;
        else if (!strcmp(m, "arx")) c->kind = PC_MODEL_ARX;
        else if (!strcmp(m, "poly")) c->kind = PC_MODEL_POLY;
        else pc_cli_die("--model: '%s' is not narx, bp, elman, elman-exact, arx, poly, fir, fir-ls, oe or auto", m);
    }
    if (c->jacobian_arg) {
        const char *jac = c->jacobian_arg;
        if (c->kind != PC_MODEL_ELMAN) pc_cli_die("--jacobian applies to elman only (the model is %s)", c->model_name);
        int exact = !strcmp(jac, "exact");
        if (!exact && strcmp(jac, "static")) pc_cli_die("--jacobian: '%s' is not static or exact", jac);
        if (c->exact && !exact) pc_cli_die("--model elman-exact and --jacobian static contradict each other");
        c->exact = exact;
    }
}

/* The checks that involve more than one option. */
static void check_config(config *c)
{
    if (c->save_scaled && !c->out) pc_cli_die("--save-scaled says how -o writes: it needs -o FILE");
    if (c->predict) {
        if (!c->model_in) pc_cli_die("predict needs -m MODEL (a file saved by pcfit -m)");
        if (c->n_val == 0) pc_cli_die("predict needs at least one RECORD (or --validation FILE)");
        /* predict's records are validation records: their own column names win */
        if (c->vincol) c->incol = c->vincol, c->incol_given = 1;
        if (c->voutcol) c->outcol = c->voutcol, c->outcol_given = 1;
        return;
    }
    const char *outs[3] = {c->out, c->model_out, c->curve};
    pc_cli_outputs_distinct(outs, 3); /* before any work */
    c->measured = c->record == NULL;
    if (!c->incol) c->incol = c->measured ? "u" : "u_mm";
    if (!c->outcol) c->outcol = c->measured ? "y" : "fc_noisy_N";
    if (!c->measured && (c->vincol || c->voutcol))
        pc_cli_die("--validation-input and --validation-output name the columns of --validation "
                   "records; RECORD mode has none");
    if (!c->vincol) c->vincol = c->incol;
    if (!c->voutcol) c->voutcol = c->outcol;
    if (!c->R_given) c->R = c->measured ? MEASURED_R : PC_PAPER_NARX_R;
    if (!c->Q_given) c->Q = c->measured ? MEASURED_Q : PC_PAPER_NARX_Q;
    if (!c->NK_given) c->NK = c->measured ? MEASURED_NK : 0;
    if (c->record && (c->n_est || c->n_val))
        pc_cli_die("give either RECORD (the paper's split) or --estimation/--validation records, not both");
    if (!c->record && !c->n_est) {
        if (c->n_val) pc_cli_die("--validation needs at least one --estimation record");
        pc_cli_die("no RECORD given (see pcfit --help)");
    }
    if (!c->record && c->ntrain) pc_cli_die("--train splits a single RECORD; with --estimation records it has no use");
    resolve_model(c);
    const char *m = c->model_name;
    if (c->init_given && (c->init == INIT_SPECTRAL || c->init == INIT_OSCILLATOR) && c->kind != PC_MODEL_ELMAN)
        pc_cli_die("--init %s applies to elman only (the model is %s)",
                   c->init == INIT_SPECTRAL ? "spectral" : "oscillator", m);
    if (c->readout_ls && c->kind != PC_MODEL_ELMAN) pc_cli_die("--init-readout: only elman has this option");
    if (c->init_given && (c->kind == PC_MODEL_ARX || c->kind == PC_MODEL_POLY))
        pc_cli_die("--init: %s is fitted by least squares, it has no initial weights", m);
    if ((c->degree_given || c->terms_given || c->max_terms_given) && c->kind != PC_MODEL_POLY)
        pc_cli_die("--degree, --terms and --max-terms apply to poly only (the model is %s)", m);
    /* poly works on the data as they are unless told otherwise: min-max
     * scaling turns a term such as y(k-2)^2 into y'(k-2)^2, y'(k-2) and 1, so
     * FROLS needs more terms for the same model (tests/test_pcfit_sysid.sh) */
    if (c->kind == PC_MODEL_POLY && !c->scale_given) c->scale_none = 1;
    if (c->scale_none && c->kind != PC_MODEL_ARX && c->kind != PC_MODEL_POLY)
        pc_cli_die("--scale none applies to arx and poly (the networks' training assumes data scaled "
                   "to [0, 1]; the model is %s)", m);
    /* --hidden and --epochs are ignored by arx and poly (least squares), as
     * they always were by arx */
    if (c->order_given && c->kind != PC_MODEL_NARX) pc_cli_die("--sample-order applies to narx only (the model is %s)", m);
    if (c->es_given && c->kind != PC_MODEL_BP) pc_cli_die("--early-stopping applies to bp only (the model is %s)", m);
    if (c->fr_epochs && !has_feedback(c->kind))
        pc_cli_die("--freerun-epochs applies to narx and arx, and to poly (the model is %s)", m);
    if (c->fr_es_given && !c->fr_epochs) pc_cli_die("--freerun-early-stopping needs --freerun-epochs N");
    if (!c->search && (c->grid_given || c->criterion_given))
        pc_cli_die("the --grid-... options and --criterion are pcfit search's");
    if (c->search && (c->NK_given || c->R_given || c->Q_given || c->hidden || c->degree_given))
        pc_cli_die("pcfit search chooses the delays, hidden size and degree: give them as "
                   "--grid-input-delay, --grid-in-delays, --grid-fb-delays, --grid-hidden, --grid-degree");
    if (c->search && c->first)
        pc_cli_die("pcfit search scores every configuration on the same targets (from the grid's "
                   "largest delay + 1): --first-target has no use");
    if (c->fr_patience_given && !(c->fr_epochs && c->fr_early_stopping))
        pc_cli_die("--freerun-patience needs --freerun-epochs N with --freerun-early-stopping on");
    if (c->starts > 1 && (c->kind == PC_MODEL_ARX || c->kind == PC_MODEL_POLY))
        pc_cli_die("--starts: %s is fitted by least squares, every start would be the same", m);
    if (c->horizon && !has_feedback(c->kind))
        pc_cli_die("--horizon applies to narx and arx, and to poly (the model is %s: its simulation is scored)", m);
    /* Elman's input is u(t), its memory the context layer: no delay lines
     * (--in-delays and --fb-delays are ignored, as they always were). */
    if (c->kind == PC_MODEL_ELMAN && c->NK_given)
        pc_cli_die("--input-delay does not apply to elman (its input is u(t))");
    if (c->kind == PC_MODEL_ELMAN) c->NK = 0;
    if (c->curve && (c->kind == PC_MODEL_ARX || c->kind == PC_MODEL_POLY))
        pc_cli_die("--curve: %s is fitted by least squares in one step, it has no training curve", m);
}

/* ==== records ============================================================= */

/* A record in use: its raw columns and its scaled copies. */
typedef struct {
    pc_record *rec;    /* raw columns (an entry of an array pc_records_scaling takes) */
    double *u, *y;     /* scaled (and, with --zero-input, u = 0) */
} rec_t;

/* A segment of targets of one record in one set, and its predictions. */
typedef struct {
    rec_t *r;
    int set;           /* SET_EST or SET_VAL */
    size_t index;      /* 1-based within its set */
    size_t n_series;   /* samples the segment may read */
    size_t t0, n;      /* targets t0 .. t0+n-1 (0-based) */
    double *pred[N_MODES]; /* predictions (scaled), NULL when the mode is not scored */
    int input_only;    /* predict: the record has no output column (free run only, no target) */
} seg_t;

static void *xmalloc(size_t n, size_t size)
{
    if (size && n > (size_t)-1 / size) pc_cli_die("out of memory");
    void *p = malloc(n && size ? n * size : 1);
    if (!p) pc_cli_die("out of memory");
    return p;
}

static void load(rec_t *r, pc_record *raw, const char *path, const char *incol, const char *outcol)
{
    char err[512];
    memset(r, 0, sizeof *r);
    r->rec = raw;
    if (pc_record_read(path, incol, outcol, raw, err, sizeof err)) pc_cli_die("%s", err);
}

static void scale(rec_t *r, const pc_model *pm)
{
    const size_t n = r->rec->n;
    r->u = malloc(n * sizeof *r->u);
    r->y = malloc(n * sizeof *r->y);
    if (!r->u || !r->y) pc_cli_die("out of memory");
    pc_model_scale(pm, r->rec->u, r->rec->y, n, r->u, r->y);
}

/* ==== the model =========================================================== */

typedef struct {
    int kind, exact;
    pc_tdl tdl;
    pc_nn net;
    pc_elman elman;
    pc_poly poly;           /* poly: its terms (terms below) */
    pc_narx_predictor pred; /* narx, arx, bp, poly */
    size_t P, t0;
    double *w;
    pc_poly_term *terms;    /* poly: the chosen terms */
} model_t;

/* The state of one training run, from the records to the report.  Static in
 * run_fit, so that memory still held when a fatal error exits (pc_cli_die)
 * stays reachable and LeakSanitizer (SAN=1) reports only real leaks. */
typedef struct {
    int single;              /* RECORD mode */
    size_t n_rec;            /* records read (RECORD mode: 1) */
    rec_t *recs;
    pc_record *raw;
    size_t t0, ntrain;       /* first target (0-based); RECORD mode: training block */
    pc_minmax su, sy;        /* the scalings */
    seg_t *seg;              /* RECORD mode: training and testing block; else one per record */
    size_t n_seg;
    pc_narx_segment *es;     /* the estimation targets, as the fitting code takes them */
    size_t n_es, n_targets;
    size_t hidden;
    model_t m;
    pc_model pm;             /* the fitted model: scaling, shape, weights (m.w) */
    pc_progress prog;
    pc_lm_record lrec;
    /* poly: the FROLS outcome (its arrays: m.terms, poly_err, poly_crit, m.w) */
    pc_frols_result poly_res;
    double *poly_err, *poly_crit;
    /* free-run training */
    double fr_initial, fr_final;
    size_t fr_epochs_done, fr_best;
    const char *fr_stop;
    /* multi-start: the start being fitted (0-based), each start's criterion */
    size_t start, n_starts, best_start;
    double *start_crit;
    char label[128];         /* the progress line's text, "start k/N: ..." */
    size_t search_i, search_n; /* pcfit search: the configuration being fitted */
    /* --curve: the training curve of the fit in progress (LM: mse and mu,
     * entries 0..curve_n-1; gradient descent: the RMSE of epochs 1..curve_n
     * in curve_v), and the kept start's copy (curve_keep_*) */
    double *curve_v, *curve_mu, *curve_keep_v, *curve_keep_mu;
    size_t curve_cap, curve_n, curve_keep_n, curve_best, curve_keep_best;
    int curve_stop, curve_keep_stop;
    /* outputs, created before training so that a bad path fails first */
    FILE *out_fp, *model_fp, *plot_fp, *curve_fp;
    char what[2048];         /* one line: what was fitted on what */
} fit_run;

/* A model kind: its name in messages, whether it feeds back the output, its
 * defaults in the paper's protocol and its fit function.  One entry per kind;
 * a new estimator adds an entry and a function. */
typedef struct {
    int kind;
    int feedback;               /* uses y(t-1).. (narx, arx): one-step and k-step are scored */
    size_t hidden, epochs;      /* defaults in RECORD mode, the paper's (0: not used) */
    size_t hidden_measured, epochs_measured; /* defaults with --estimation records */
    const char *progress;       /* what the progress line calls the fit */
    void (*fit)(const config *c, fit_run *r);
} model_kind;


static void model_shape(model_t *m, int kind, const pc_tdl *tdl, size_t hidden, double lambda)
{
    memset(m, 0, sizeof *m);
    m->kind = kind;
    int rc = pc_tdl_init(&m->tdl, tdl->in_first, tdl->in_last, tdl->fb_last);
    if (rc) {
    } else if (kind == PC_MODEL_ELMAN) {
        rc = pc_elman_shape(&m->elman, hidden, lambda);
        m->P = pc_elman_nparam(&m->elman);
    } else {
        if (kind == PC_MODEL_ARX) {
            rc = pc_narx_predictor_arx(&m->pred, &m->tdl);
        } else if (kind == PC_MODEL_POLY) {
            m->pred.n_param = 0; /* the terms, and so P, come from the fit */
        } else {
            rc = pc_nn_shape(&m->net, pc_tdl_ncols(&m->tdl), hidden, lambda);
            if (!rc) rc = pc_narx_predictor_nn(&m->pred, &m->net);
        }
        m->P = m->pred.n_param;
    }
    if (rc) pc_cli_die("invalid model shape: %s", pc_strerror(rc));
    m->w = xmalloc(m->P, sizeof *m->w);
}

static void init_weights(const config *c, model_t *m)
{
    pc_rng rng;
    /* The weight stream of each model is the one the experiments use, so
     * pcfit on a pcsim record with the same seed and settings gives the
     * experiments' numbers exactly. */
    pc_rng_seed_stream(&rng, c->seed, m->kind == PC_MODEL_NARX ? PC_STREAM_NARX_INIT
                                      : m->kind == PC_MODEL_BP ? PC_STREAM_BP_INIT
                                                               : PC_STREAM_ELMAN_INIT);
    int rc = 0;
    const double *v = c->init_v;
    if (m->kind == PC_MODEL_ELMAN) {
        switch (c->init) {
        case INIT_UNIFORM: rc = pc_elman_init_uniform(&m->elman, m->w, v[0], &rng); break;
        case INIT_SPECTRAL: rc = pc_elman_init_spectral(&m->elman, m->w, v[0], v[1], v[2], &rng); break;
        case INIT_OSCILLATOR:
            rc = pc_elman_init_oscillator(&m->elman, m->w, v[0], v[1], v[2], v[3], &rng);
            break;
        default: rc = pc_elman_init_nw(&m->elman, m->w, 0, 1, &rng);
        }
    } else {
        rc = c->init == INIT_UNIFORM ? pc_nn_init_uniform(&m->net, m->w, v[0], &rng)
                                     : pc_nn_init_nw(&m->net, m->w, 0, 1, &rng);
    }
    if (rc) pc_cli_die("weight initialisation failed: %s", pc_strerror(rc));
}

static const model_kind *kind_of(int kind);
static size_t default_epochs(const config *c);

/* What the progress line shows: `what`, prefixed with the start when there
 * are several. */
static const char *label(fit_run *r, const char *what)
{
    char cfg[48] = "", st[48] = "";
    if (r->search_n) snprintf(cfg, sizeof cfg, "configuration %zu/%zu: ", r->search_i + 1, r->search_n);
    if (r->n_starts > 1) snprintf(st, sizeof st, "start %zu/%zu: ", r->start + 1, r->n_starts);
    if (!cfg[0] && !st[0]) return what;
    snprintf(r->label, sizeof r->label, "%s%s%s", cfg, st, what);
    return r->label;
}

/* NARX-R: the regularised gradient descent of eqs. (9)-(12). */
static void fit_narx(const config *c, fit_run *r)
{
    model_t *m = &r->m;
    init_weights(c, m);
    pc_sgdreg_param sp;
    pc_sgdreg_param_default(&sp);
    sp.gamma = c->gamma, sp.eta = c->eta, sp.shuffle = c->shuffle;
    sp.epochs = c->epochs ? c->epochs : default_epochs(c);
    pc_rng order;
    pc_rng_seed_stream(&order, c->seed, PC_STREAM_NARX_ORDER);
    pc_progress_start(&r->prog, label(r, kind_of(m->kind)->progress));
    if (r->prog.tty) sp.observe = pc_progress_sgd_observe, sp.observe_ctx = &r->prog;
    int rc = pc_fit_narx_sgdreg_segments(&m->net, &m->tdl, r->es, r->n_es, &sp,
                                         c->shuffle ? &order : NULL, m->w, r->curve_v);
    pc_progress_end(&r->prog);
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
    r->curve_n = sp.epochs;
}

/* Linear ARX: least squares. */
static void fit_arx(const config *c, fit_run *r)
{
    (void)c;
    int rc = pc_fit_arx_ls_segments(&r->m.tdl, r->es, r->n_es, r->m.w);
    if (rc == PC_ENUMERIC)
        pc_cli_die("least squares failed: the regressor columns are collinear to working "
                   "precision (a constant column, or two equal ones)");
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
}

/* BP: Levenberg-Marquardt, early stopping on the last 20 % of the targets. */
static void fit_bp(const config *c, fit_run *r)
{
    model_t *m = &r->m;
    init_weights(c, m);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = c->epochs ? c->epochs : default_epochs(c);
    const size_t N = r->n_targets;
    size_t n_val = c->early_stopping ? N - (size_t)(PC_PROTOCOL_FIT_FRACTION * (double)N) : 0;
    if (n_val == N) pc_cli_die("too few training targets for early stopping");
    pc_progress_start(&r->prog, label(r, kind_of(m->kind)->progress));
    int rc = pc_fit_ff_lm_segments(&m->net, &m->tdl, r->es, r->n_es, n_val, &lp, m->w, &r->lrec);
    pc_progress_end(&r->prog);
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
}

/* Elman-LM: Levenberg-Marquardt, static or exact Jacobian. */
static void fit_elman(const config *c, fit_run *r)
{
    model_t *m = &r->m;
    init_weights(c, m);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = c->epochs ? c->epochs : default_epochs(c);
    int rc;
    if (c->readout_ls && (rc = pc_fit_elman_readout_segments(&m->elman, r->es, r->n_es, m->w)) != 0)
        pc_cli_die("--init-readout ls: the least-squares output layer failed: %s", pc_strerror(rc));
    pc_progress_start(&r->prog, label(r, kind_of(m->kind)->progress));
    rc = pc_fit_elman_lm_segments(&m->elman, r->es, r->n_es,
                                  c->exact ? PC_ELMAN_JAC_EXACT : PC_ELMAN_JAC_STATIC, &lp, m->w,
                                  &r->lrec);
    pc_progress_end(&r->prog);
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
}

/* Polynomial NARX: FROLS term selection, coefficients by the orthogonal
 * least squares it computes (pc_poly.h). */
static void fit_poly(const config *c, fit_run *r)
{
    model_t *m = &r->m;
    const size_t nc = pc_tdl_ncols(&m->tdl), M = pc_poly_ncandidates(nc, c->degree);
    pc_frols_param p = {c->degree, c->max_terms, c->terms_crit};
    if (M && p.max_terms > M) p.max_terms = M;
    m->terms = xmalloc(p.max_terms, sizeof *m->terms);
    double *err = xmalloc(p.max_terms, sizeof *err), *crit = xmalloc(p.max_terms, sizeof *crit);
    free(m->w);
    m->w = xmalloc(p.max_terms, sizeof *m->w);
    pc_frols_result res = {0, 0, 0, 0, m->terms, err, crit, m->w};
    int rc = pc_frols(&m->tdl, r->es, r->n_es, &p, &res);
    if (rc == PC_ENOMEM && M && M > ((size_t)1 << 28) / (r->n_targets ? r->n_targets : 1))
        pc_cli_die("--model poly: %zu regressors at degree %zu give %zu candidate terms, too many for "
                   "%zu targets in memory; use fewer delays or a lower --degree", nc, c->degree, M,
                   r->n_targets);
    if (rc == PC_ESHORT)
        pc_cli_die("--model poly: %zu targets are too few for %zu FROLS steps (see --max-terms)",
                   r->n_targets, p.max_terms);
    if (rc == PC_ENUMERIC) pc_cli_die("--model poly: the targets are all zero, nothing to fit");
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));
    r->poly_res = res;
    r->poly_err = err, r->poly_crit = crit;
    m->poly = (pc_poly){nc, res.n_terms, m->terms};
    if ((rc = pc_narx_predictor_poly(&m->pred, &m->poly)) != 0) pc_cli_die("poly model: %s", pc_strerror(rc));
    m->P = res.n_terms;
}

static const model_kind KINDS[] = {
    {PC_MODEL_NARX, 1, PC_PAPER_NARX_HIDDEN, PC_PAPER_NARX_EPOCHS, MEASURED_HIDDEN,
     PC_PAPER_NARX_EPOCHS, "NARX-R training", fit_narx},
    {PC_MODEL_ARX, 1, 0, 0, 0, 0, "arx fit", fit_arx},
    {PC_MODEL_BP, 0, PC_PAPER_BP_HIDDEN, PC_PAPER_BP_EPOCHS, MEASURED_HIDDEN, MEASURED_LM_EPOCHS,
     "bp training", fit_bp},
    {PC_MODEL_ELMAN, 0, PC_PAPER_ELMAN_HIDDEN, PC_PAPER_ELMAN_EPOCHS, MEASURED_HIDDEN,
     MEASURED_LM_EPOCHS, "elman training", fit_elman},
    {PC_MODEL_POLY, 1, 0, 0, 0, 0, "poly fit", fit_poly},
};

/* The default hidden size and epochs of the run's kind and mode. */
static size_t default_hidden(const config *c)
{
    const model_kind *k = kind_of(c->kind);
    return c->measured ? k->hidden_measured : k->hidden;
}

static size_t default_epochs(const config *c)
{
    const model_kind *k = kind_of(c->kind);
    return c->measured ? k->epochs_measured : k->epochs;
}

static const model_kind *kind_of(int kind)
{
    for (size_t i = 0; i < sizeof KINDS / sizeof KINDS[0]; i++)
        if (KINDS[i].kind == kind) return &KINDS[i];
    pc_cli_die("internal error: no model kind %d", kind);
}

/* Shape the model and fit it on the estimation segments. */
static void fit_model(const config *c, fit_run *r)
{
    const model_kind *k = kind_of(c->kind);
    r->hidden = c->hidden ? c->hidden : default_hidden(c);
    pc_tdl shape;
    int rc = c->kind == PC_MODEL_ELMAN ? pc_tdl_init(&shape, 0, 0, 0)
                                       : pc_tdl_init(&shape, c->NK, c->NK + c->R, k->feedback ? c->Q : 0);
    if (rc) pc_cli_die("invalid delays");
    free(r->m.w); /* a previous start's */
    model_shape(&r->m, c->kind, &shape, r->hidden, PC_NN_LAMBDA_TANSIG);
    r->m.t0 = r->t0;
    memset(&r->lrec, 0, sizeof r->lrec);
    r->lrec.observe = pc_progress_lm_observe;
    r->lrec.observe_ctx = &r->prog;
    if (r->curve_v && c->kind != PC_MODEL_NARX) r->lrec.mse = r->curve_v, r->lrec.mu = r->curve_mu;
    r->curve_n = 0;
    k->fit(c, r);
    if (r->curve_v && c->kind != PC_MODEL_NARX) {
        r->curve_n = r->lrec.n_epochs + 1, r->curve_best = r->lrec.best_epoch, r->curve_stop = r->lrec.stop;
        /* free-run training records its own epochs, never into the curve */
        r->lrec.mse = r->lrec.mu = NULL;
    }
}

/* ---- records, scaling and segments ---- */

/* Read every record once and fix the targets (RECORD mode: the split). */
static void load_records(const config *c, fit_run *r)
{
    r->single = c->record != NULL;
    r->n_rec = r->single ? 1 : c->n_est + c->n_val;
    r->recs = xmalloc(r->n_rec, sizeof *r->recs);
    r->raw = xmalloc(r->n_rec, sizeof *r->raw);
    if (r->single) load(&r->recs[0], &r->raw[0], c->record, c->incol, c->outcol);
    for (size_t i = 0; i < c->n_est; i++) load(&r->recs[i], &r->raw[i], c->est[i], c->incol, c->outcol);
    for (size_t i = 0; i < c->n_val; i++)
        load(&r->recs[c->n_est + i], &r->raw[c->n_est + i], c->val[i], c->vincol, c->voutcol);

    const int kind = c->kind;
    const size_t last = c->NK + c->R, Q = kind_of(kind)->feedback ? c->Q : 0;
    size_t t0 = kind == PC_MODEL_ELMAN ? 0 : (last > Q ? last : Q);
    if (c->first) {
        if (c->first - 1 < t0) pc_cli_die("--first-target %zu: the delay lines need at least %zu", c->first, t0 + 1);
        t0 = c->first - 1;
    }
    r->t0 = t0;
    if (r->single) {
        const pc_record *rec = r->recs[0].rec;
        size_t ntrain = c->ntrain ? c->ntrain : (size_t)floor(PC_PAPER_TRAIN_FRACTION * (double)rec->n);
        if (ntrain == 0 || ntrain >= rec->n)
            pc_cli_die("%s: %zu samples cannot be split after sample %zu", c->record, rec->n, ntrain);
        if (t0 + 2 > ntrain) pc_cli_die("--train %zu leaves fewer than 2 training targets after %zu delays", ntrain, t0);
        if (rec->n - ntrain < 2) pc_cli_die("fewer than 2 testing samples after --train %zu", ntrain);
        r->ntrain = ntrain;
    } else {
        for (size_t i = 0; i < r->n_rec; i++)
            if (r->recs[i].rec->n < t0 + 2)
                pc_cli_die("%s: %zu samples: %s leaves fewer than 2 targets (the first target is "
                           "sample %zu; see --in-delays, --fb-delays, --first-target)",
                           r->recs[i].rec->path, r->recs[i].rec->n,
                           kind == PC_MODEL_ELMAN ? "--first-target" : "the delay lines' warm-up", t0 + 1);
    }
}

/* Fit the scaling on the estimation data (RECORD mode: the training block) or
 * on all of it, and scale every record. */
static void fit_scaling(const config *c, fit_run *r)
{
    size_t *n_use = xmalloc(r->n_rec, sizeof *n_use);
    size_t n_fit = r->n_rec;
    for (size_t i = 0; i < r->n_rec; i++) n_use[i] = r->recs[i].rec->n;
    if (!c->scale_whole) {
        if (r->single) n_use[0] = r->ntrain;
        else n_fit = c->n_est;
    }
    int which;
    double value;
    int rc = pc_records_scaling(r->raw, n_use, n_fit, c->zero_input, &r->su, &r->sy, &which, &value);
    free(n_use);
    if (rc) {
        char where[600];
        size_t k;
        if (r->single)
            snprintf(where, sizeof where, "%s%s", c->record, c->scale_whole ? "" : " (the training block)");
        else {
            k = (size_t)snprintf(where, sizeof where, "%s", c->scale_whole ? "all the data (" : "the estimation data (");
            for (size_t i = 0; i < n_fit && k < sizeof where; i++)
                k += (size_t)snprintf(where + k, sizeof where - k, "%s%s", i ? ", " : "", r->raw[i].path);
            if (k < sizeof where) snprintf(where + k, sizeof where - k, ")");
        }
        pc_cli_die("column '%s' (%s) is constant (%.10g) over %s: min-max scaling (eq. 13) would "
                   "divide by zero", which == PC_RECORDS_INPUT ? c->incol : c->outcol,
                   which == PC_RECORDS_INPUT ? "input" : "output", value, where);
    }
    if (c->scale_none) {
        /* the identity (the constant-column checks above still apply) */
        r->su = (pc_minmax){0.0, 1.0};
        r->sy = (pc_minmax){0.0, 1.0};
    }
    memset(&r->pm, 0, sizeof r->pm);
    r->pm.su = r->su, r->pm.sy = r->sy, r->pm.zero_input = c->zero_input;
    for (size_t i = 0; i < r->n_rec; i++) scale(&r->recs[i], &r->pm);
}

/* The scored segments (RECORD mode: the two blocks) and the estimation
 * targets the fit sees. */
static void make_segments(const config *c, fit_run *r)
{
    const size_t t0 = r->t0;
    r->n_seg = r->single ? 2 : r->n_rec;
    r->seg = xmalloc(r->n_seg, sizeof *r->seg);
    if (r->single) {
        const size_t n = r->recs[0].rec->n, ntrain = r->ntrain;
        r->seg[0] = (seg_t){&r->recs[0], SET_EST, 1, ntrain, t0, ntrain - t0, {0}, 0};
        r->seg[1] = (seg_t){&r->recs[0], SET_VAL, 1, n, ntrain, n - ntrain, {0}, 0};
    } else {
        for (size_t i = 0; i < r->n_rec; i++) {
            const int set = i < c->n_est ? SET_EST : SET_VAL;
            const size_t idx = set == SET_EST ? i + 1 : i - c->n_est + 1, n = r->recs[i].rec->n;
            r->seg[i] = (seg_t){&r->recs[i], set, idx, n, t0, n - t0, {0}, 0};
        }
    }
    r->n_es = r->single ? 1 : c->n_est;
    r->es = xmalloc(r->n_es, sizeof *r->es);
    for (size_t s = 0; s < r->n_es; s++) {
        const seg_t *g = &r->seg[s];
        r->es[s] = (pc_narx_segment){g->r->u, g->r->y, g->n_series, g->t0, g->n};
    }
    r->n_targets = pc_fit_segments_total(r->es, r->n_es);
}

/* ==== free-run training =================================================== */

/* The free-run NRMSE of the estimation segments at the model's weights. */
static double freerun_nrmse(const model_t *m, const pc_narx_segment *es, size_t n_es)
{
    size_t N = pc_fit_segments_total(es, n_es), off = 0;
    double *t = xmalloc(N, sizeof *t), *y = xmalloc(N, sizeof *y), v;
    for (size_t s = 0; s < n_es; s++) {
        double *work = xmalloc(pc_narx_sim_worklen(&m->pred, PC_NARX_FREERUN, es[s].n), sizeof *work);
        int rc = pc_narx_simulate(&m->pred, m->w, &m->tdl, es[s].u, es[s].y, es[s].n_series, es[s].t0,
                                  es[s].n, PC_NARX_FREERUN, work, y + off);
        free(work);
        if (rc) free(t), free(y), pc_cli_die("simulation failed: %s", pc_strerror(rc));
        memcpy(t + off, es[s].y + es[s].t0, es[s].n * sizeof *t);
        off += es[s].n;
    }
    pc_metrics_rmse(t, y, N, &v);
    free(t), free(y);
    return v;
}

/* Levenberg-Marquardt on the free-run error, from the series-parallel fit
 * (--freerun-epochs); never ends worse than it started. */
static void freerun_train(const config *c, fit_run *r)
{
    model_t *m = &r->m;
    r->fr_initial = r->fr_final = NAN;
    r->fr_epochs_done = r->fr_best = 0;
    r->fr_stop = NULL;
    if (!c->fr_epochs) return;
    r->fr_initial = freerun_nrmse(m, r->es, r->n_es);
    if (!isfinite(r->fr_initial)) {
        r->fr_stop = "not started: the series-parallel model's free run is not finite";
        return;
    }
    const size_t n_es = r->n_es;
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = c->fr_epochs;
    lp.max_fail = c->fr_patience;
    pc_narx_segment *fit = r->es, *tail = NULL;
    size_t n_tail = 0;
    if (c->fr_early_stopping) {
        fit = xmalloc(n_es, sizeof *fit);
        tail = xmalloc(n_es, sizeof *tail);
        n_tail = n_es;
        if (pc_fit_segments_split(r->es, n_es, PC_PROTOCOL_FIT_FRACTION, fit, tail)) {
            free(fit), free(tail);
            pc_cli_die("--freerun-early-stopping on: an estimation record has too few "
                       "targets to keep 20 %% for validation");
        }
    }
    double *w0 = xmalloc(m->P, sizeof *w0);
    memcpy(w0, m->w, m->P * sizeof *w0);
    pc_progress_start(&r->prog, label(r, "free-run training"));
    int rc = pc_fit_freerun_lm(&m->pred, &m->tdl, fit, n_es, tail, n_tail, &lp, m->w, &r->lrec);
    pc_progress_end(&r->prog);
    if (fit != r->es) free(fit);
    free(tail);
    if (rc) free(w0), pc_cli_die("free-run training failed: %s", pc_strerror(rc));
    r->fr_epochs_done = r->lrec.n_epochs;
    r->fr_best = r->lrec.best_epoch;
    r->fr_stop = pc_gn_stop_name(r->lrec.stop);
    r->fr_final = freerun_nrmse(m, r->es, n_es);
    /* LM accepted only decreases of its sum of squares; the metric sums in
     * another order, so guard the last bit as well. */
    if (!(r->fr_final <= r->fr_initial)) {
        memcpy(m->w, w0, m->P * sizeof *w0);
        r->fr_final = r->fr_initial;
        r->fr_stop = "no improvement: the series-parallel weights are kept";
    }
    free(w0);
}

/* The fitted model as pc_model (what -m saves and predict reads). */
static void finish_model(const config *c, fit_run *r)
{
    pc_model *pm = &r->pm;
    const int kind = c->kind;
    pm->kind = kind;
    pm->tdl = r->m.tdl;
    const int linear = kind == PC_MODEL_ARX || kind == PC_MODEL_POLY;
    pm->n_hid = linear ? 0 : r->hidden;
    pm->lambda = linear ? 0.0 : PC_NN_LAMBDA_TANSIG;
    pm->n_terms = kind == PC_MODEL_POLY ? r->m.poly.n_terms : 0;
    pm->terms = kind == PC_MODEL_POLY ? r->m.terms : NULL; /* not owned: freed as m.terms */
    pm->first_target = r->t0;
    snprintf(pm->input_column, sizeof pm->input_column, "%s", c->incol);
    snprintf(pm->output_column, sizeof pm->output_column, "%s", c->outcol);
    pm->n_param = r->m.P;
    pm->w = r->m.w; /* not owned: freed as m.w */
}

/* The multi-start criterion: the free-run (simulation) NRMSE of the fitted
 * model on the estimation records only (RECORD mode: the training block). */
static double estimation_freerun(const config *c, fit_run *r)
{
    finish_model(c, r);
    double *t = xmalloc(r->n_targets, sizeof *t), *y = xmalloc(r->n_targets, sizeof *y), v = NAN;
    size_t off = 0;
    for (size_t s = 0; s < r->n_es; s++) {
        const pc_narx_segment *g = &r->es[s];
        int rc = pc_model_predict(&r->pm, g->u, g->y, g->n_series, g->t0, g->n, PC_NARX_FREERUN, y + off);
        if (rc) free(t), free(y), pc_cli_die("simulation failed: %s", pc_strerror(rc));
        memcpy(t + off, g->y + g->t0, g->n * sizeof *t);
        off += g->n;
    }
    int finite = 1;
    for (size_t i = 0; i < off; i++) finite &= isfinite(y[i]) != 0;
    if (finite) pc_metrics_rmse(t, y, off, &v);
    free(t), free(y);
    return v;
}

/* Fit c->starts starts, seeds seed .. seed+starts-1, each with its free-run
 * training, and keep the one whose estimation free-run NRMSE is lowest (a
 * non-finite one never wins; ties go to the earlier start).  The validation
 * records are never looked at. */
static void fit_starts(const config *c, fit_run *r)
{
    r->n_starts = c->starts;
    r->start_crit = xmalloc(c->starts, sizeof *r->start_crit);
    double *best_w = NULL, best = NAN;
    struct { double initial, final; size_t epochs, best; const char *stop; } fr = {0};
    for (size_t k = 0; k < c->starts; k++) {
        config ck = *c;
        ck.seed = c->seed + k;
        r->start = k;
        fit_model(&ck, r);
        freerun_train(&ck, r);
        if (c->starts == 1) {
            r->start_crit[0] = NAN; /* nothing to choose */
            return;
        }
        const double v = r->start_crit[k] = estimation_freerun(&ck, r);
        if (k == 0 || (isfinite(v) && !(v >= best))) { /* a NAN best loses to any finite v */
            if (!best_w) best_w = xmalloc(r->m.P, sizeof *best_w);
            best = v, r->best_start = k;
            memcpy(best_w, r->m.w, r->m.P * sizeof *best_w);
            if (r->curve_v) { /* the kept start's curve (buffers from open_outputs) */
                memcpy(r->curve_keep_v, r->curve_v, r->curve_n * sizeof *r->curve_v);
                memcpy(r->curve_keep_mu, r->curve_mu, r->curve_n * sizeof *r->curve_mu);
                r->curve_keep_n = r->curve_n, r->curve_keep_best = r->curve_best;
                r->curve_keep_stop = r->curve_stop;
            }
            fr.initial = r->fr_initial, fr.final = r->fr_final, fr.epochs = r->fr_epochs_done;
            fr.best = r->fr_best, fr.stop = r->fr_stop;
        }
    }
    memcpy(r->m.w, best_w, r->m.P * sizeof *best_w);
    if (r->curve_v) {
        memcpy(r->curve_v, r->curve_keep_v, r->curve_keep_n * sizeof *r->curve_v);
        memcpy(r->curve_mu, r->curve_keep_mu, r->curve_keep_n * sizeof *r->curve_mu);
        r->curve_n = r->curve_keep_n, r->curve_best = r->curve_keep_best;
        r->curve_stop = r->curve_keep_stop;
    }
    r->fr_initial = fr.initial, r->fr_final = fr.final, r->fr_epochs_done = fr.epochs;
    r->fr_best = fr.best, r->fr_stop = fr.stop;
    free(best_w);
}

/* ==== evaluation ========================================================== */

/* Predictions of every scored mode for each segment (pc_model_predict, the
 * code pcfit predict runs too); in RECORD mode an Elman network runs on through
 * the testing block from the training block's state (`continuous`), elsewhere
 * every record starts from h = 0 at its t0. */
static void evaluate(const pc_model *pm, seg_t *seg, size_t n_seg, size_t horizon, int continuous)
{
    for (size_t s = 0; s < n_seg; s++)
        for (int k = 0; k < N_MODES; k++) seg[s].pred[k] = NULL;
    const int kind = pm->kind;
    for (size_t s = 0; s < n_seg; s++) {
        seg_t *g = &seg[s];
        if (kind == PC_MODEL_ELMAN && continuous) {
            if (s > 0) continue; /* filled with segment 0 below */
            const size_t n = seg[n_seg - 1].t0 + seg[n_seg - 1].n - g->t0;
            double *out = xmalloc(n, sizeof *out);
            int rc = pc_model_predict(pm, g->r->u, g->r->y, g->r->rec->n, g->t0, n, 0, out);
            if (rc) free(out), pc_cli_die("simulation failed: %s", pc_strerror(rc));
            g->pred[MODE_FREERUN] = out;
            for (size_t j = 1; j < n_seg; j++) {
                seg[j].pred[MODE_FREERUN] = xmalloc(seg[j].n, sizeof(double));
                memcpy(seg[j].pred[MODE_FREERUN], out + (seg[j].t0 - g->t0), seg[j].n * sizeof(double));
            }
            continue;
        }
        /* BP and Elman use no measured output: their simulation is all there
         * is, reported as the free run. */
        const int feedback = kind_of(kind)->feedback && !g->input_only;
        const int modes[N_MODES] = {feedback, feedback && horizon > 0, 1};
        for (int k = 0; k < N_MODES; k++) {
            if (!modes[k]) continue;
            size_t h = k == MODE_ONESTEP ? 1 : k == MODE_KSTEP ? horizon : PC_NARX_FREERUN;
            double *out = xmalloc(g->n, sizeof *out);
            int rc = pc_model_predict(pm, g->r->u, g->r->y, g->n_series, g->t0, g->n, h, out);
            if (rc) free(out), pc_cli_die("prediction failed: %s", pc_strerror(rc));
            g->pred[k] = out;
        }
    }
}

static void free_preds(seg_t *seg, size_t n_seg)
{
    for (size_t s = 0; s < n_seg; s++)
        for (int k = 0; k < N_MODES; k++) free(seg[s].pred[k]), seg[s].pred[k] = NULL;
}

/* Pooled targets and predictions of mode k over the segments of `set`
 * (set < 0: all), or just segment `only` when only != NULL; returns n. */
static size_t gather(const seg_t *seg, size_t n_seg, int set, int k, const seg_t *only,
                     double **t, double **y)
{
    size_t n = 0;
    for (size_t s = 0; s < n_seg; s++)
        if ((only ? &seg[s] == only : set < 0 || seg[s].set == set) && seg[s].pred[k] && !seg[s].input_only)
            n += seg[s].n;
    if (n == 0) return 0;
    *t = xmalloc(n, sizeof **t);
    *y = xmalloc(n, sizeof **y);
    size_t off = 0;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (!(only ? g == only : set < 0 || g->set == set) || !g->pred[k] || g->input_only) continue;
        memcpy(*t + off, g->r->y + g->t0, g->n * sizeof **t);
        memcpy(*y + off, g->pred[k], g->n * sizeof **y);
        off += g->n;
    }
    return n;
}

/* ==== save ================================================================ */

static void check_gnuplot(void);

/* Create the outputs (-o, -m) before anything is fitted, so that a path that
 * cannot be written, or a model that could not be saved, stops the run
 * before the training time is spent. */
static void open_outputs(const config *c, fit_run *r)
{
    if (c->model_out && (strlen(c->incol) > PC_MODEL_NAME_MAX || strlen(c->outcol) > PC_MODEL_NAME_MAX))
        pc_cli_die("-m: a column name longer than %d bytes cannot be saved", PC_MODEL_NAME_MAX);
    if (c->plot) check_gnuplot();
    r->out_fp = c->out ? pc_cli_create(c->out) : NULL;
    r->model_fp = c->model_out ? pc_cli_create(c->model_out) : NULL;
    r->plot_fp = c->plot ? pc_cli_create(c->plot) : NULL;
    r->curve_fp = c->curve ? pc_cli_create(c->curve) : NULL;
    if (c->curve) { /* LM records entries 0..epochs, gradient descent 1..epochs */
        r->curve_cap = (c->epochs ? c->epochs : default_epochs(c)) + 1;
        r->curve_v = xmalloc(r->curve_cap, sizeof *r->curve_v);
        r->curve_mu = xmalloc(r->curve_cap, sizeof *r->curve_mu);
        if (c->starts > 1) {
            r->curve_keep_v = xmalloc(r->curve_cap, sizeof *r->curve_keep_v);
            r->curve_keep_mu = xmalloc(r->curve_cap, sizeof *r->curve_keep_mu);
        }
    }
}

/* The training curve of the kept fit (--curve): the columns of the
 * experiments' curve files (gradient descent: epoch, train_rmse from epoch 1;
 * Levenberg-Marquardt: epoch, train_mse, mu from entry 0, the start). */
static void save_curve(FILE *fp, const config *c, const fit_run *r)
{
    pc_io_provenance(fp, "pcfit");
    fprintf(fp, "# %s\n", r->what);
    if (r->n_starts > 1)
        fprintf(fp, "# the kept start: %zu of %zu (seed %llu)\n", r->best_start + 1, r->n_starts,
                (unsigned long long)(c->seed + r->best_start));
    if (c->fr_epochs)
        fprintf(fp, "# the series-parallel fit, before the free-run training (--freerun-epochs)\n");
    if (c->kind == PC_MODEL_NARX) {
        fprintf(fp, "# gradient descent (eqs. 9-12): %zu epochs; training RMSE on the scaled output\n"
                    "# epoch\ttrain_rmse\n", r->curve_n);
        for (size_t e = 0; e < r->curve_n; e++) fprintf(fp, "%zu\t%.10g\n", e + 1, r->curve_v[e]);
        return;
    }
    fprintf(fp, "# lm: ran %zu, stop: %s; weights of epoch %zu; training MSE on the scaled output\n"
                "# epoch\ttrain_mse\tmu\n", r->curve_n - 1, pc_gn_stop_name(r->curve_stop), r->curve_best);
    for (size_t e = 0; e < r->curve_n; e++)
        fprintf(fp, "%zu\t%.10g\t%.3g\n", e, r->curve_v[e], r->curve_mu[e]);
}

/* Write every target and prediction in the output's unit. */
static void save_predictions(FILE *fp, const seg_t *seg, size_t n_seg, const pc_minmax *sy,
                             const char *what, int scaled)
{
    int have[N_MODES] = {0}, targets = 0;
    for (size_t s = 0; s < n_seg; s++) {
        for (int k = 0; k < N_MODES; k++) have[k] |= seg[s].pred[k] != NULL;
        targets |= !seg[s].input_only;
    }
    pc_io_provenance(fp, "pcfit");
    fprintf(fp, "# %s\n", what);
    fprintf(fp, "# scaling of the output: [%.17g, %.17g]; values below %s\n", sy->min, sy->max,
            scaled ? "on the scaled output (eq. 13), as the metrics rows" : "in the output's unit");
    fprintf(fp, "# set: 0 estimation, 1 validation; record: its number in the set; sample: 1-based in the record\n");
    fprintf(fp, "# set\trecord\tsample%s", targets ? "\ttarget" : "");
    for (int k = 0; k < N_MODES; k++)
        if (have[k]) fprintf(fp, "\t%s", MODE_NAME[k]);
    fputc('\n', fp);
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        for (size_t i = 0; i < g->n; i++) {
            fprintf(fp, "%d\t%zu\t%zu", g->set, g->index, g->t0 + i + 1);
            if (targets)
                fprintf(fp, "\t%.10g", g->input_only ? NAN : scaled ? g->r->y[g->t0 + i] : g->r->rec->y[g->t0 + i]);
            for (int k = 0; k < N_MODES; k++) {
                if (!have[k]) continue;
                double v = g->pred[k] ? g->pred[k][i] : NAN;
                if (!scaled) pc_minmax_invert(sy, &v, 1, &v);
                fprintf(fp, "\t%.10g", v);
            }
            fputc('\n', fp);
        }
    }
}

/* A command line as one printable line (control characters as '?'). */
static char *join_args(int argc, char **argv)
{
    size_t len = 1;
    for (int i = 0; i < argc; i++) len += strlen(argv[i]) + 1;
    char *s = xmalloc(len, 1), *p = s;
    for (int i = 0; i < argc; i++) {
        for (const char *a = argv[i]; *a; a++) *p++ = (unsigned char)*a < 0x20 ? '?' : *a;
        *p++ = i + 1 < argc ? ' ' : '\0';
    }
    if (argc == 0) *p = '\0';
    return s;
}

/* Write the model file with its provenance notes. */
static void save_model(const config *c, const fit_run *r, int argc, char **argv)
{
    char err[512];
    if (pc_model_check(&r->pm, err, sizeof err)) pc_cli_die("-m: the model cannot be saved: %s", err);
    char *cmd = join_args(argc, argv);
    char *n1 = xmalloc(strlen(cmd) + 32, 1);
    sprintf(n1, "command: %s", cmd);
    char n2[256];
    snprintf(n2, sizeof n2, "model: %s%s, seed %llu, %s%s", c->model_name,
             c->kind == PC_MODEL_ELMAN ? (c->exact ? " (exact Jacobian)" : " (static Jacobian)") : "",
             (unsigned long long)c->seed, c->scale_none ? "no scaling (the data as they are)" :
             "scaling fitted on ", c->scale_none ? "" : c->scale_whole ? "all the data given" :
             r->single ? "the training block" : "the estimation records");
    const char *notes[2] = {n1, n2};
    int bad = pc_model_write(r->model_fp, &r->pm, "pcfit", notes, 2);
    free(cmd), free(n1);
    if (bad) pc_cli_die("-m %s: write failed", c->model_out);
}

/* ==== plot ================================================================ */

static int resid_run(const seg_t *seg, size_t n_seg, int set, size_t lags, int feedback,
                     pc_resid_result *res, double *const *curves);

/* Run gnuplot on `script` (no shell), its messages to `errpath`; the exit
 * status, or -1 if it could not be started. */
static int run_gnuplot(const char *script, const char *errpath)
{
    fflush(NULL);
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        int fd = open(errpath ? errpath : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC, 0600);
        int nul = open("/dev/null", O_RDWR);
        if (fd >= 0) dup2(fd, 2);
        if (nul >= 0) dup2(nul, 1), dup2(nul, 0);
        if (script) execlp("gnuplot", "gnuplot", script, (char *)NULL);
        else execlp("gnuplot", "gnuplot", "-e", "set terminal pdfcairo", (char *)NULL);
        _exit(127);
    }
    int st;
    while (waitpid(pid, &st, 0) < 0)
        if (errno != EINTR) return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* --plot needs gnuplot with its pdfcairo terminal: checked before the fit. */
static void check_gnuplot(void)
{
    int rc = run_gnuplot(NULL, NULL);
    if (rc == 127 || rc < 0) pc_cli_die("--plot needs gnuplot, which is not on PATH (Debian: gnuplot-nox)");
    if (rc) pc_cli_die("--plot: gnuplot has no pdfcairo terminal (Debian: gnuplot-nox has it)");
}

/* A scratch folder for the plot's data and script (TMPDIR or /tmp). */
static char *plot_dir(void)
{
    const char *base = getenv("TMPDIR");
    if (!base || !*base) base = "/tmp";
    char *d = xmalloc(strlen(base) + 32, 1);
    sprintf(d, "%s/pcfit-plot-XXXXXX", base);
    if (!mkdtemp(d)) free(d), pc_cli_die("--plot: cannot make a scratch folder in %s: %s", base, strerror(errno));
    return d;
}

static void plot_cleanup(const char *dir)
{
    static const char *const F[] = {"compare.dat", "plot.gp", "plot.pdf", "gnuplot.err", "r0.dat",
                                    "r1.dat", "r2.dat", "r3.dat", "r4.dat", "r5.dat"};
    char path[4096];
    for (size_t i = 0; i < sizeof F / sizeof F[0]; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, F[i]);
        unlink(path);
    }
    rmdir(dir);
}

static FILE *plot_file(const char *dir, const char *name, const char *mode)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, mode);
    if (!fp) pc_cli_die("--plot: cannot write %s: %s", path, strerror(errno));
    return fp;
}

/* The gnuplot script of write_plot: the compare panel and, when the tests
 * ran (rc 0), one panel per residual test. */
static void plot_script(const char *dir, const char *what, int set, double fit, int rc,
                        const pc_resid_result *res, size_t lags)
{
    static const char *const TITLE[PC_RESID_NTESTS] = {
        "phi_ee: residual autocorrelation (also MATLAB resid's)",
        "phi_ue: input-residual cross-correlation",
        "phi_u2'e: squared input and residual",
        "phi_u2'e2: squared input and squared residual",
        "phi_e(eu): residual and residual times input",
        "MATLAB resid: cross-correlation, band from both autocorrelations"};
    FILE *fp = plot_file(dir, "plot.gp", "w");
    char title[600];
    size_t k0 = 0;
    for (const char *p = what; *p && k0 + 2 < sizeof title; p++) {
        if (*p == '"' || *p == '\\') title[k0++] = '\\';
        title[k0++] = *p == '_' ? ' ' : *p;
    }
    title[k0] = '\0';
    fprintf(fp, "set terminal pdfcairo size 21cm,27cm font 'Sans,8'\nset output '%s/plot.pdf'\n", dir);
    fprintf(fp, "set multiplot\nset key top right\nset grid\n");
    fprintf(fp, "set origin 0,0.64\nset size 1,0.36\n");
    char fits[64] = "";
    if (isfinite(fit)) snprintf(fits, sizeof fits, " (fit %.2f %%%%)", fit);
    fprintf(fp, "set title \"%s\\n%s records: measured and simulated (free-run) output, as MATLAB's compare\" noenhanced\n",
            title, set == SET_VAL ? "validation" : "estimation");
    fprintf(fp, "set xlabel 'target (the records one after another)'\nset ylabel 'output'\n");
    fprintf(fp, "plot '%s/compare.dat' using 1:2 with lines lc rgb 'black' title 'measured', "
                "'' using 1:3 with lines lc rgb '#d62728' title 'simulated%s'\n", dir, fits);
    if (rc == 0) {
        fprintf(fp, "set ylabel 'correlation'\nset xlabel 'lag'\nset key off\n");
        for (int k = 0; k < PC_RESID_NTESTS; k++) {
            const double ox = (k % 2) * 0.5, oy = 0.43 - (k / 2) * 0.215;
            fprintf(fp, "set origin %.3f,%.3f\nset size 0.5,0.21\n", ox, oy);
            fprintf(fp, "set title \"%s (%zu of %zu lags outside the 95 %%%% band)\" noenhanced\n", TITLE[k],
                    res->test[k].outside, pc_resid_nlags(k, lags));
            fprintf(fp, "set xrange [%ld:%ld]\n", res->test[k].lag_lo - 1, res->test[k].lag_hi + 1);
            fprintf(fp, "plot '%s/r%d.dat' using 1:2 with impulses lw 3 lc rgb '#1f77b4', %.10g with lines "
                        "dt 2 lc rgb '#d62728', %.10g with lines dt 2 lc rgb '#d62728', 0 with lines lc rgb 'black'\n",
                    dir, k, res->test[k].band, -res->test[k].band);
        }
    } else {
        fprintf(fp, "set origin 0,0.3\nset size 1,0.3\nunset border\nunset tics\nunset xlabel\nunset ylabel\n"
                    "set title 'residual tests: not available (%s)'\nplot [0:1][0:1] NaN notitle\n",
                rc == PC_ESHORT ? "records shorter than --resid-lags + 2" :
                rc == PC_ENUMERIC ? "the predictions are not finite" : "no measured outputs");
    }
    fprintf(fp, "unset multiplot\n");
    if (fclose(fp)) pc_cli_die("--plot: write error in %s", dir);
}

/* The plot of MATLAB's compare (measured and simulated output, the free run,
 * of the validation records, or the estimation records when there are none)
 * and of the residual tests with their 95 % bands, as a PDF written to out. */
static void plot_script(const char *dir, const char *what, int set, double fit, int rc,
                        const pc_resid_result *res, size_t lags);

static void write_plot(FILE *out, const seg_t *seg, size_t n_seg, const pc_minmax *sy, size_t lags,
                       int feedback, const char *what)
{
    int set = SET_EST;
    for (size_t s = 0; s < n_seg; s++)
        if (seg[s].set == SET_VAL) set = SET_VAL;
    char *dir = plot_dir();
    /* compare: one line per target, the records one after another (a blank
     * line between them breaks the curve) */
    FILE *fp = plot_file(dir, "compare.dat", "w");
    size_t x = 0, n_meas = 0;
    double *t = NULL, *y = NULL, fit = NAN;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (g->set != set || !g->pred[MODE_FREERUN]) continue;
        for (size_t i = 0; i < g->n; i++) {
            double v = g->pred[MODE_FREERUN][i];
            pc_minmax_invert(sy, &v, 1, &v);
            if (g->input_only) fprintf(fp, "%zu\tNaN\t%.10g\n", ++x, v);
            else fprintf(fp, "%zu\t%.10g\t%.10g\n", ++x, g->r->rec->y[g->t0 + i], v), n_meas++;
        }
        fputs("\n", fp);
    }
    if (fclose(fp)) pc_cli_die("--plot: write error in %s", dir);
    size_t n_fit = gather(seg, n_seg, set, MODE_FREERUN, NULL, &t, &y);
    if (n_fit) {
        pc_metrics_fit_pct(t, y, n_fit, &fit);
        free(t), free(y);
    }
    /* the residual tests */
    double *curves[PC_RESID_NTESTS];
    for (int k = 0; k < PC_RESID_NTESTS; k++) curves[k] = xmalloc(pc_resid_nlags(k, lags), sizeof **curves);
    pc_resid_result res;
    int rc = n_meas ? resid_run(seg, n_seg, set, lags, feedback, &res, curves) : 1;
    for (int k = 0; k < PC_RESID_NTESTS && rc == 0; k++) {
        char name[16];
        snprintf(name, sizeof name, "r%d.dat", k);
        fp = plot_file(dir, name, "w");
        for (long q = res.test[k].lag_lo; q <= res.test[k].lag_hi; q++)
            fprintf(fp, "%ld\t%.10g\n", q, isfinite(curves[k][q - res.test[k].lag_lo]) ? curves[k][q - res.test[k].lag_lo] : 0.0);
        if (fclose(fp)) pc_cli_die("--plot: write error in %s", dir);
    }
    for (int k = 0; k < PC_RESID_NTESTS; k++) free(curves[k]);
    plot_script(dir, what, set, fit, rc, &res, lags);
    char script[4096], errpath[4096], pdf[4096];
    snprintf(script, sizeof script, "%s/plot.gp", dir);
    snprintf(errpath, sizeof errpath, "%s/gnuplot.err", dir);
    snprintf(pdf, sizeof pdf, "%s/plot.pdf", dir);
    rc = run_gnuplot(script, errpath);
    if (rc) {
        char line[300] = "";
        FILE *ef = fopen(errpath, "r");
        if (ef) {
            while (fgets(line, sizeof line, ef) && strspn(line, " \t\n^") == strlen(line)) {}
            fclose(ef);
        }
        line[strcspn(line, "\n")] = '\0';
        plot_cleanup(dir);
        free(dir);
        pc_cli_die("--plot: gnuplot failed (status %d): %s", rc, line[0] ? line : "no message");
    }
    /* copy the PDF into the pending output (renamed into place at the end) */
    FILE *in = fopen(pdf, "rb");
    if (!in) plot_cleanup(dir), pc_cli_die("--plot: gnuplot wrote no PDF");
    char buf[65536];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, got, out) != got) break;
    fclose(in);
    plot_cleanup(dir);
    free(dir);
}

/* ==== report ============================================================== */

static void row(const char *name, double v, const char *why)
{
    if (isfinite(v)) printf("%s\t%.10g\n", name, v);
    else printf("# %s: not available (%s)\n", name, why);
}

/* Print the SET_MODE_METRIC rows (prefix = "estimation", "validation2", ...). */
static void print_summary(const char *prefix, int k, const double *t, const double *y, size_t n,
                          double range)
{
    pc_metrics_summary s;
    pc_metrics_summarise(t, y, n, range, &s);
    int finite = 1;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(y[i])) finite = 0;
    const char *diverged = "the predictions are not finite: the model diverged";
    char name[96];
    snprintf(name, sizeof name, "%s_%s_rmse", prefix, MODE_NAME[k]);
    row(name, finite ? s.rmse : NAN, diverged);
    snprintf(name, sizeof name, "%s_%s_nrmse", prefix, MODE_NAME[k]);
    row(name, finite ? s.nrmse : NAN, diverged);
    snprintf(name, sizeof name, "%s_%s_r", prefix, MODE_NAME[k]);
    row(name, finite ? s.r : NAN, finite ? "the target or the prediction is constant" : diverged);
    snprintf(name, sizeof name, "%s_%s_fit_pct", prefix, MODE_NAME[k]);
    row(name, finite ? s.fit_pct : NAN, finite ? "the target is constant" : diverged);
}

static void print_metrics(const seg_t *seg, size_t n_seg, double range, int first_set)
{
    for (int set = first_set; set < 2; set++)
        for (int k = 0; k < N_MODES; k++) {
            double *t, *y;
            size_t n = gather(seg, n_seg, set, k, NULL, &t, &y);
            if (!n) continue;
            print_summary(SET_NAME[set], k, t, y, n, range);
            free(t), free(y);
        }
    for (int set = first_set; set < 2; set++) {
        size_t count = 0;
        for (size_t s = 0; s < n_seg; s++) count += seg[s].set == set && !seg[s].input_only;
        if (count < 2) continue;
        for (size_t s = 0; s < n_seg; s++) {
            if (seg[s].set != set || seg[s].input_only) continue;
            char prefix[40];
            snprintf(prefix, sizeof prefix, "%s%zu", SET_NAME[set], seg[s].index);
            for (int k = 0; k < N_MODES; k++) {
                double *t, *y;
                size_t n = gather(seg, n_seg, set, k, &seg[s], &t, &y);
                if (!n) continue;
                print_summary(prefix, k, t, y, n, range);
                free(t), free(y);
            }
        }
    }
}

/* Validation samples outside the scaling's range [0, 1]. */
static void print_outside(const seg_t *seg, size_t n_seg, const pc_minmax *su, const pc_minmax *sy,
                          int zero_input, int single)
{
    /* both scalings the identity (--scale none): no range to be outside of */
    if (su->min == 0.0 && su->max == 1.0 && sy->min == 0.0 && sy->max == 1.0) return;
    size_t nu = 0, ny = 0, n = 0;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (g->set != SET_VAL || g->input_only) continue;
        /* the whole validation record (RECORD mode: the testing block) */
        size_t a = single ? g->t0 : 0, b = g->t0 + g->n;
        if (!zero_input) nu += pc_records_outside(su, g->r->rec->u + a, b - a);
        ny += pc_records_outside(sy, g->r->rec->y + a, b - a);
        n += b - a;
    }
    if (!n) return;
    if (nu || ny)
        printf("# validation samples outside the estimation range: %zu input, %zu output of %zu "
               "(allowed; the model extrapolates there)\n", nu, ny, n);
    printf("validation_input_outside_range\t%zu\nvalidation_output_outside_range\t%zu\n", nu, ny);
}

/* The residual tests (pc_resid.h) of the validation segments: the one-step
 * residuals of a model with feedback (the prediction errors the tests are
 * defined on), the simulation residuals of bp and elman (all they have); the
 * raw input (the tests do not depend on its scaling). */
/* The residual tests of the segments of `set` (with their curves when
 * `curves` is not NULL): 0, PC_ESHORT, PC_ENUMERIC (not finite) or 1 (no
 * segment of the set). */
static int resid_run(const seg_t *seg, size_t n_seg, int set, size_t lags, int feedback,
                     pc_resid_result *res, double *const *curves)
{
    const int k = feedback ? MODE_ONESTEP : MODE_FREERUN;
    size_t n_v = 0;
    for (size_t s = 0; s < n_seg; s++) n_v += seg[s].set == set && seg[s].pred[k] && !seg[s].input_only;
    if (!n_v) return 1;
    pc_resid_series *rs = xmalloc(n_v, sizeof *rs);
    double **e = xmalloc(n_v, sizeof *e);
    size_t j = 0;
    int finite = 1;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (g->set != set || !g->pred[k] || g->input_only) continue;
        e[j] = xmalloc(g->n, sizeof **e);
        for (size_t i = 0; i < g->n; i++) {
            e[j][i] = g->r->y[g->t0 + i] - g->pred[k][i];
            finite &= isfinite(e[j][i]) != 0;
        }
        rs[j] = (pc_resid_series){g->r->rec->u + g->t0, e[j], g->n};
        j++;
    }
    int rc = finite ? pc_resid_compute(rs, n_v, lags, res, curves) : PC_ENUMERIC;
    for (j = 0; j < n_v; j++) free(e[j]);
    free(e), free(rs);
    if (rc == PC_ENOMEM) pc_cli_die("out of memory");
    return rc;
}

static void print_resid(const seg_t *seg, size_t n_seg, size_t lags, int feedback, int single)
{
    pc_resid_result res;
    int rc = resid_run(seg, n_seg, SET_VAL, lags, feedback, &res, NULL);
    if (rc == 1) return; /* no validation segment */
    if (rc) {
        printf("# residual tests: not available (%s)\n", rc == PC_ESHORT ?
               "every validation record is shorter than --resid-lags + 2 targets" :
               rc == PC_ENUMERIC ? "the predictions are not finite" : pc_strerror(rc));
        return;
    }
    printf("# residual tests on the %s %s residuals (%zu targets, lags up to %zu): Billings and "
           "Voon's ee, ue, u2e (u2'e), u2e2 (u2'e2), eeu (e(eu)) and MATLAB resid's ccf; per test "
           "the largest |correlation|, its 95 %% band, the lags outside it (a valid model has "
           "about 5 %% of them outside by chance) and in_band 1 if none is\n",
           single ? "testing block's" : "validation", feedback ? "one-step" : "simulation",
           res.n, lags);
    printf("validation_resid_lags\t%zu\n", lags);
    for (int t = 0; t < PC_RESID_NTESTS; t++) {
        const pc_resid_test *x = &res.test[t];
        const char *nm = pc_resid_name(t);
        char name[64];
        snprintf(name, sizeof name, "validation_resid_%s_max", nm);
        row(name, x->max, "a constant residual or input");
        printf("validation_resid_%s_band\t%.10g\n", nm, x->band);
        printf("validation_resid_%s_outside\t%zu\n", nm, x->outside);
        printf("validation_resid_%s_in_band\t%d\n", nm, isfinite(x->max) && x->outside == 0);
    }
}

/* The FROLS outcome: the terms in the order chosen, their ERR, the criterion
 * after each step, the model's coefficients. */
static void print_poly(const config *c, const fit_run *r)
{
    static const char *const CRIT[] = {"AIC", "BIC", "FPE", "a fixed count"};
    const pc_frols_result *p = &r->poly_res;
    printf("# poly: FROLS (Billings 2013), degree %zu, %zu candidate terms, %zu steps on %zu rows; "
           "%zu terms by %s (scale: %s)\n", c->degree, p->n_candidates, p->n_steps, p->n_rows,
           p->n_terms, CRIT[c->terms_crit], c->scale_none ? "the data's own" : "scaled, eq. 13");
    printf("# step\tterm\tERR\tcriterion\tcoefficient\n");
    for (size_t k = 0; k < p->n_steps; k++) {
        char nm[128];
        pc_poly_term_name(&p->terms[k], &r->m.tdl, nm, sizeof nm);
        if (k < p->n_terms)
            printf("# %zu\t%s\t%.6e\t%.6g\t%.10g\n", k + 1, nm, r->poly_err[k], r->poly_crit[k], r->m.w[k]);
        else
            printf("# %zu\t%s\t%.6e\t%.6g\t(not in the model)\n", k + 1, nm, r->poly_err[k], r->poly_crit[k]);
    }
    printf("poly_terms\t%zu\npoly_candidates\t%zu\n", p->n_terms, p->n_candidates);
}

/* The one-line description of the run (stdout and -o). */
static void describe(const config *c, fit_run *r)
{
    if (r->single)
        snprintf(r->what, sizeof r->what, "pcfit: %s on %s (%s -> %s), %zu training and %zu testing targets",
                 c->model_name, c->record, c->incol, c->outcol, r->seg[0].n, r->seg[1].n);
    else {
        char vcols[600] = "";
        if (c->n_val && (strcmp(c->vincol, c->incol) || strcmp(c->voutcol, c->outcol)))
            snprintf(vcols, sizeof vcols, "; validation %s -> %s", c->vincol, c->voutcol);
        snprintf(r->what, sizeof r->what, "pcfit: %s (%s -> %s%s), %zu estimation record%s (%zu targets), %zu "
                 "validation record%s", c->model_name, c->incol, c->outcol, vcols, c->n_est,
                 c->n_est == 1 ? "" : "s", r->n_targets, c->n_val, c->n_val == 1 ? "" : "s");
    }
}

/* stdout: the paper's rows first in RECORD mode, then the new ones. */
static void report(const config *c, const fit_run *r)
{
    const seg_t *seg = r->seg;
    pc_io_provenance(stdout, "pcfit");
    printf("# %s\n", r->what);
    if (r->single) {
        const int k = kind_of(c->kind)->feedback ? MODE_ONESTEP : MODE_FREERUN;
        double *t, *y;
        gather(seg, r->n_seg, -1, k, NULL, &t, &y);
        pc_scores s;
        int bad = pc_scores_compute(t, y, seg[0].n, seg[1].n, &s);
        free(t), free(y);
        if (bad) pc_cli_die("metrics failed: constant output");
        pc_scores_write(stdout, &s);
    } else {
        for (size_t i = 0; i < r->n_rec; i++)
            printf("# %s%zu = %s (%zu samples, targets %zu..%zu)\n", SET_NAME[seg[i].set], seg[i].index,
                   r->recs[i].rec->path, r->recs[i].rec->n, r->t0 + 1, r->recs[i].rec->n);
    }
    if (c->scale_none)
        printf("# scaling (none): the data as they are; rmse and nrmse both in the output's unit\n");
    else
        printf("# scaling (%s): input [%.10g, %.10g], output [%.10g, %.10g]; rmse in the output's unit, "
               "nrmse on the scaled output\n", c->scale_whole ? "whole-record" : "estimation",
               r->su.min, r->su.max, r->sy.min, r->sy.max);
    printf("# metric\tvalue\n");
    print_metrics(seg, r->n_seg, r->sy.max - r->sy.min, SET_EST);
    print_outside(seg, r->n_seg, &r->su, &r->sy, c->zero_input, r->single);
    print_resid(seg, r->n_seg, c->resid_lags, kind_of(c->kind)->feedback, r->single);
    if (c->kind == PC_MODEL_POLY) print_poly(c, r);
    if (c->fr_epochs) {
        char patience[32];
        snprintf(patience, sizeof patience, "%zu", c->fr_patience);
        printf("# free-run training (Levenberg-Marquardt, exact Jacobian through the fed-back "
               "outputs%s%s): estimation free-run nrmse %.10g -> %.10g; %zu epochs (%s), weights of "
               "epoch %zu\n", c->fr_early_stopping ? ", early stopping on the last 20 % of each "
               "estimation record, patience " : "", c->fr_early_stopping ? patience : "",
               r->fr_initial, r->fr_final, r->fr_epochs_done, r->fr_stop, r->fr_best);
        row("freerun_training_initial_nrmse", r->fr_initial, "the series-parallel model's free run diverged");
        row("freerun_training_final_nrmse", r->fr_final, "the series-parallel model's free run diverged");
        printf("freerun_training_epochs\t%zu\nfreerun_training_best_epoch\t%zu\n", r->fr_epochs_done,
               r->fr_best);
    }
    if (r->n_starts > 1) {
        printf("# %zu starts, seeds %llu..%llu (start k is the run with --seed %llu+k-1), each scored by "
               "its free-run nrmse on the %s only, never on validation data; start %zu kept\n",
               r->n_starts, (unsigned long long)c->seed, (unsigned long long)(c->seed + r->n_starts - 1),
               (unsigned long long)c->seed, r->single ? "training block" : "estimation records",
               r->best_start + 1);
        printf("starts\t%zu\n", r->n_starts);
        for (size_t k = 0; k < r->n_starts; k++) {
            char name[64];
            snprintf(name, sizeof name, "start%zu_estimation_freerun_nrmse", k + 1);
            row(name, r->start_crit[k], "its free run diverged");
        }
        printf("starts_chosen\t%zu\nstarts_chosen_seed\t%llu\n", r->best_start + 1,
               (unsigned long long)(c->seed + r->best_start));
    }
}

static void free_records(rec_t *recs, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        pc_record_free(recs[i].rec);
        free(recs[i].u), free(recs[i].y);
    }
}

/* ==== main ================================================================ */

/* The records read, the outputs created, the scaling fitted, the segments
 * made: everything before the first fit. */
static void prepare(const config *c, fit_run *r)
{
    memset(r, 0, sizeof *r);
    load_records(c, r);
    open_outputs(c, r);
    fit_scaling(c, r);
    make_segments(c, r);
}

/* After the fit: evaluate, save and report; release the run. */
static void complete(const config *c, fit_run *r, int argc, char **argv)
{
    finish_model(c, r);
    evaluate(&r->pm, r->seg, r->n_seg, c->horizon, r->single && c->kind == PC_MODEL_ELMAN);
    describe(c, r);
    if (r->out_fp) save_predictions(r->out_fp, r->seg, r->n_seg, &r->sy, r->what, c->save_scaled);
    if (r->curve_fp) save_curve(r->curve_fp, c, r);
    if (r->model_fp) save_model(c, r, argc, argv);
    report(c, r);
    if (r->plot_fp)
        write_plot(r->plot_fp, r->seg, r->n_seg, &r->sy, c->resid_lags, has_feedback(c->kind), r->what);
    free_preds(r->seg, r->n_seg);
}

static void free_run(fit_run *r)
{
    free_records(r->recs, r->n_rec);
    free(r->recs), free(r->raw), free(r->seg), free(r->es), free(r->m.w), free(r->m.terms);
    free(r->poly_err), free(r->poly_crit), free(r->start_crit);
    free(r->curve_v), free(r->curve_mu), free(r->curve_keep_v), free(r->curve_keep_mu);
}

static int run_fit(const config *c, int argc, char **argv)
{
    static fit_run r; /* static: see fit_run */
    prepare(c, &r);
    fit_starts(c, &r);
    complete(c, &r, argc, argv);
    free_run(&r);
    pc_cli_finish();
    return 0;
}

/* ---- pcfit search ---- */

/* One configuration of the grid and its score. */
typedef struct {
    size_t nk, R, Q, size; /* size: hidden nodes, or poly's degree (0: none) */
    size_t P;              /* parameters of the fit */
    double score;          /* the criterion (lower is better; INFINITY: failed) */
    size_t index;          /* place in the grid */
} search_point;

static const char *const CRIT_NAME[4] = {"tail", "aic", "bic", "fpe"};

/* The grid of the kind: which lists apply. */
static size_t grid_points(const config *c, search_point *pts, size_t max)
{
    const int elman = c->kind == PC_MODEL_ELMAN, poly = c->kind == PC_MODEL_POLY;
    const int fb = has_feedback(c->kind), hid = !(c->kind == PC_MODEL_ARX || poly);
    const grid_list one = {1, {0}};
    const grid_list *nk = elman ? &one : &c->g_nk, *r = elman ? &one : &c->g_r;
    const grid_list *q = fb ? &c->g_q : &one, *sz = hid ? &c->g_hidden : poly ? &c->g_degree : &one;
    size_t n = 0;
    for (size_t a = 0; a < nk->n; a++)
        for (size_t b = 0; b < r->n; b++)
            for (size_t d = 0; d < q->n; d++)
                for (size_t e = 0; e < sz->n; e++) {
                    if (n == max) pc_cli_die("pcfit search: more than %zu configurations", max);
                    pts[n] = (search_point){nk->v[a], r->v[b], q->v[d], sz->v[e], 0, INFINITY, n};
                    n++;
                }
    return n;
}

/* The configuration's settings in a copy of the options. */
static config point_config(const config *c, const search_point *p, size_t t0)
{
    config k = *c;
    k.NK = p->nk, k.R = p->R, k.Q = p->Q;
    if (c->kind == PC_MODEL_POLY) k.degree = p->size;
    else if (c->kind != PC_MODEL_ARX) k.hidden = p->size;
    k.first = t0 + 1;
    return k;
}

/* Score one fitted configuration: the free-run NRMSE of the tails (tail), or
 * N ln(RSS/N) + a penalty in its P parameters of the one-step residuals on
 * the estimation targets (the simulation's for bp and elman). */
static double search_score(const config *k, fit_run *g, const pc_narx_segment *tail, size_t n_tail)
{
    finish_model(k, g);
    const pc_narx_segment *seg = tail ? tail : g->es;
    const size_t n_seg = tail ? n_tail : g->n_es, h = tail || !has_feedback(k->kind) ? PC_NARX_FREERUN : 1;
    size_t N = pc_fit_segments_total(seg, n_seg), off = 0;
    double *y = xmalloc(N, sizeof *y), rss = 0.0;
    for (size_t s = 0; s < n_seg; s++) {
        int rc = pc_model_predict(&g->pm, seg[s].u, seg[s].y, seg[s].n_series, seg[s].t0, seg[s].n, h, y + off);
        if (rc) free(y), pc_cli_die("simulation failed: %s", pc_strerror(rc));
        for (size_t i = 0; i < seg[s].n; i++) {
            const double d = y[off + i] - seg[s].y[seg[s].t0 + i];
            rss += d * d;
        }
        off += seg[s].n;
    }
    free(y);
    if (!isfinite(rss)) return INFINITY;
    const double Nd = (double)N, P = (double)g->m.P;
    if (k->criterion == CRIT_TAIL) return sqrt(rss / Nd);
    const double fit = Nd * log((rss > 1e-300 ? rss : 1e-300) / Nd);
    if (k->criterion == CRIT_AIC) return fit + 2.0 * P;
    if (k->criterion == CRIT_BIC) return fit + P * log(Nd);
    return P < Nd ? fit + Nd * log((Nd + P) / (Nd - P)) : INFINITY;
}

/* Lower score first; on a tie (a larger candidate set from which the same
 * terms were chosen, say) the fewer parameters, then the fewer regressor
 * taps, then the grid's order (qsort is not stable: the index decides). */
static int by_score(const void *a, const void *b)
{
    const search_point *x = a, *y = b;
    if (x->score != y->score) return x->score < y->score ? -1 : 1;
    if (x->P != y->P) return x->P < y->P ? -1 : 1;
    const size_t tx = x->R + x->Q, ty = y->R + y->Q;
    if (tx != ty) return tx < ty ? -1 : 1;
    return x->index < y->index ? -1 : x->index > y->index;
}

/* pcfit search: every configuration of the grid fitted and scored on the
 * estimation data only (the tails of the estimation records, or a criterion
 * of the fit on all of them), the ranking printed, the best refitted on all
 * the estimation data and reported, saved and scored as pcfit would. */
static int run_search(const config *c, int argc, char **argv)
{
    enum { MAX_POINTS = 4096 };
    static search_point pts[MAX_POINTS];
    const size_t n = grid_points(c, pts, MAX_POINTS);
    /* the same targets for all: from the grid's largest delay on */
    size_t t0 = 0;
    for (size_t i = 0; i < n && c->kind != PC_MODEL_ELMAN; i++) {
        const size_t d = pts[i].nk + pts[i].R > pts[i].Q ? pts[i].nk + pts[i].R : pts[i].Q;
        if (d > t0) t0 = d;
    }
    config base = *c;
    base.NK = base.R = base.Q = 0;
    base.first = t0 + 1;
    static fit_run r; /* static: see fit_run */
    prepare(&base, &r);
    pc_narx_segment *fit = NULL, *tail = NULL;
    size_t n_fit_targets = r.n_targets;
    if (c->criterion == CRIT_TAIL) {
        fit = xmalloc(r.n_es, sizeof *fit);
        tail = xmalloc(r.n_es, sizeof *tail);
        if (pc_fit_segments_split(r.es, r.n_es, PC_PROTOCOL_FIT_FRACTION, fit, tail))
            pc_cli_die("pcfit search --criterion tail: an estimation record has too few targets to "
                       "keep its last 20 %% for scoring");
        n_fit_targets = pc_fit_segments_total(fit, r.n_es);
    }
    for (size_t i = 0; i < n; i++) {
        config k = point_config(c, &pts[i], t0);
        fit_run g = r; /* the records, scaling and segments shared; a model of its own */
        memset(&g.m, 0, sizeof g.m);
        g.poly_err = g.poly_crit = g.start_crit = NULL;
        g.out_fp = g.model_fp = NULL;
        g.search_i = i, g.search_n = n;
        if (fit) g.es = fit, g.n_targets = n_fit_targets;
        fit_starts(&k, &g);
        pts[i].P = g.m.P;
        pts[i].score = search_score(&k, &g, tail, tail ? r.n_es : 0);
        free(g.m.w), free(g.m.terms), free(g.poly_err), free(g.poly_crit), free(g.start_crit);
    }
    free(fit), free(tail);
    qsort(pts, n, sizeof *pts, by_score);
    if (!isfinite(pts[0].score)) pc_cli_die("pcfit search: no configuration gave a finite score");
    /* the winner, refitted on all the estimation data */
    config win = point_config(c, &pts[0], t0);
    fit_starts(&win, &r);
    complete(&win, &r, argc, argv);
    const char *size = c->kind == PC_MODEL_POLY ? "degree" : c->kind == PC_MODEL_ARX ? "-" : "hidden";
    printf("# pcfit search: %zu configurations of %s, each fitted %s and scored by %s; every one on "
           "targets %zu.. of each record; lower is better; the first is refitted on all the "
           "estimation data and reported above\n", n, c->model_name,
           c->criterion == CRIT_TAIL ? "on the first 80 % of each estimation record's targets"
                                     : "on all the estimation targets",
           c->criterion == CRIT_TAIL ? "the free-run nrmse of the last 20 % (never the validation records)"
           : c->criterion == CRIT_AIC ? "AIC of the one-step residuals (N ln(RSS/N) + 2P)"
           : c->criterion == CRIT_BIC ? "BIC of the one-step residuals (N ln(RSS/N) + P ln N)"
                                      : "FPE of the one-step residuals (N ln(RSS/N) + N ln((N+P)/(N-P)))",
           t0 + 1);
    printf("# rank\tinput_delay\tin_delays\tfb_delays\t%s\tparameters\t%s\n", size, CRIT_NAME[c->criterion]);
    for (size_t i = 0; i < n; i++)
        printf("# %zu\t%zu\t%zu\t%zu\t%s%zu\t%zu\t%.10g\n", i + 1, pts[i].nk, pts[i].R, pts[i].Q,
               "", pts[i].size, pts[i].P, pts[i].score);
    printf("search_configurations\t%zu\n", n);
    if (c->kind != PC_MODEL_ELMAN)
        printf("search_chosen_input_delay\t%zu\nsearch_chosen_in_delays\t%zu\n", pts[0].nk, pts[0].R);
    if (has_feedback(c->kind)) printf("search_chosen_fb_delays\t%zu\n", pts[0].Q);
    if (c->kind != PC_MODEL_ARX)
        printf("search_chosen_%s\t%zu\n", c->kind == PC_MODEL_POLY ? "degree" : "hidden", pts[0].size);
    row("search_chosen_score", pts[0].score, "not finite");
    free_run(&r);
    pc_cli_finish();
    return 0;
}

/* predict --initial: the model's Q outputs before its first target, oldest
 * first, in the output's unit (zeros without the option). */
static double *parse_initial(const config *c, const pc_model *pm)
{
    const size_t Q = pm->tdl.fb_last;
    double *init = xmalloc(Q ? Q : 1, sizeof *init);
    for (size_t q = 0; q < Q; q++) init[q] = 0.0;
    if (!c->initial) return init;
    if (Q == 0)
        pc_cli_die("--initial: the %s model in %s feeds back no outputs, so a free run needs none",
                   pc_model_kind_name(pm->kind), c->model_in);
    char buf[4096];
    if (strlen(c->initial) >= sizeof buf) pc_cli_die("--initial: the list is too long");
    strcpy(buf, c->initial);
    size_t q = 0;
    for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
        if (q == Q) pc_cli_die("--initial: more than the model's %zu fed-back outputs", Q);
        init[q++] = pc_cli_double("--initial", tok);
    }
    if (q != Q || c->initial[0] == ',' || c->initial[strlen(c->initial) - 1] == ',' || strstr(c->initial, ",,"))
        pc_cli_die("--initial: give the model's %zu outputs before its first target (oldest first, "
                   "comma-separated, in the output's unit), got '%s'", Q, c->initial);
    return init;
}

/* predict's records: each read with its output column when it has one, else
 * as a record of the input alone whose output holds only the free run's
 * history (init); scaled by the model, one segment each.  Returns the number
 * of records of the input alone. */
static size_t load_predict_records(const config *c, const pc_model *pm, const char *incol,
                                   const char *outcol, rec_t *recs, pc_record *raw, seg_t *seg)
{
    const size_t t0 = pm->first_target, Q = pm->tdl.fb_last;
    double *init = parse_initial(c, pm);
    size_t n_input_only = 0;
    for (size_t i = 0; i < c->n_val; i++) {
        char err[512];
        memset(&recs[i], 0, sizeof recs[i]);
        recs[i].rec = &raw[i];
        if (pc_record_read_opt(c->val[i], incol, outcol, 1, &raw[i], err, sizeof err)) pc_cli_die("%s", err);
        const size_t n = raw[i].n;
        if (n < t0 + 2)
            pc_cli_die("%s: %zu samples: the model's first target is sample %zu, which leaves fewer "
                       "than 2 targets", c->val[i], n, t0 + 1);
        const int input_only = raw[i].y == NULL;
        if (input_only) {
            /* no other output sample is read */
            raw[i].y = malloc(n * sizeof *raw[i].y);
            if (!raw[i].y) free(init), pc_cli_die("out of memory");
            for (size_t k = 0; k < n; k++) raw[i].y[k] = NAN;
            for (size_t q = 0; q < Q; q++) raw[i].y[t0 - Q + q] = init[q];
            n_input_only++;
        }
        scale(&recs[i], pm);
        seg[i] = (seg_t){&recs[i], SET_VAL, i + 1, n, t0, n - t0, {0}, input_only};
    }
    free(init);
    if (c->initial && !n_input_only)
        pc_cli_die("--initial: every record has the output column '%s'; its measured outputs are the "
                   "free run's history (--initial is for records of the input alone)", outcol);
    if (c->horizon && n_input_only)
        pc_cli_die("--horizon: a record without the output column '%s' has no measured outputs to "
                   "predict k steps ahead from", outcol);
    return n_input_only;
}

/* The '#' lines naming predict's records, and the count of simulated ones. */
static void print_predict_records(const config *c, const pc_model *pm, const char *outcol,
                                  const seg_t *seg, size_t n_input_only)
{
    const size_t t0 = pm->first_target;
    for (size_t i = 0; i < c->n_val; i++) {
        const size_t n = seg[i].r->rec->n;
        if (seg[i].input_only) {
            char hist[96] = "";
            if (pm->tdl.fb_last)
                snprintf(hist, sizeof hist, ", initial outputs before sample %zu: %s", t0 + 1,
                         c->initial ? c->initial : "0");
            printf("# validation%zu = %s (%zu samples; no column '%s': simulated from the input alone, "
                   "samples %zu..%zu%s)\n", i + 1, c->val[i], n, outcol, t0 + 1, n, hist);
        } else {
            printf("# validation%zu = %s (%zu samples, targets %zu..%zu)\n", i + 1, c->val[i], n, t0 + 1, n);
        }
    }
    if (n_input_only) {
        size_t n_sim = 0;
        for (size_t i = 0; i < c->n_val; i++) n_sim += seg[i].input_only ? seg[i].n : 0;
        printf("simulated_from_input_records\t%zu\nsimulated_from_input_samples\t%zu\n", n_input_only, n_sim);
    }
}

/* pcfit predict: a saved model on new records. */
static int run_predict(const config *c)
{
    char err[512];
    static pc_model pm; /* static: see fit_run */
    static rec_t *recs;
    static pc_record *raw;
    static seg_t *seg;
    if (pc_model_read(c->model_in, &pm, err, sizeof err)) pc_cli_die("%s", err);
    const char *incol = c->incol_given ? c->incol : pm.input_column;
    const char *outcol = c->outcol_given ? c->outcol : pm.output_column;
    if (c->horizon && !kind_of(pm.kind)->feedback)
        pc_cli_die("--horizon applies to narx and arx, and to poly (the model in %s is %s)", c->model_in,
                   pc_model_kind_name(pm.kind));
    recs = xmalloc(c->n_val, sizeof *recs);
    raw = xmalloc(c->n_val, sizeof *raw);
    seg = xmalloc(c->n_val, sizeof *seg);
    const size_t n_input_only = load_predict_records(c, &pm, incol, outcol, recs, raw, seg);
    if (c->plot) check_gnuplot();
    FILE *out_fp = c->out ? pc_cli_create(c->out) : NULL;
    FILE *plot_fp = c->plot ? pc_cli_create(c->plot) : NULL;
    evaluate(&pm, seg, c->n_val, c->horizon, 0);
    char what[2048];
    snprintf(what, sizeof what, "pcfit predict: %s model %s (%s -> %s) on %zu record%s, first target "
             "sample %zu", pc_model_kind_name(pm.kind), c->model_in, incol, outcol, c->n_val,
             c->n_val == 1 ? "" : "s", pm.first_target + 1);
    if (out_fp) save_predictions(out_fp, seg, c->n_val, &pm.sy, what, c->save_scaled);
    pc_io_provenance(stdout, "pcfit predict");
    printf("# %s\n", what);
    print_predict_records(c, &pm, outcol, seg, n_input_only);
    print_metrics(seg, c->n_val, pm.sy.max - pm.sy.min, SET_VAL);
    print_outside(seg, c->n_val, &pm.su, &pm.sy, pm.zero_input, 0);
    print_resid(seg, c->n_val, c->resid_lags, kind_of(pm.kind)->feedback, 0);
    if (plot_fp) write_plot(plot_fp, seg, c->n_val, &pm.sy, c->resid_lags, kind_of(pm.kind)->feedback, what);
    free_preds(seg, c->n_val);
    free_records(recs, c->n_val);
    free(recs), free(raw), free(seg);
    pc_model_free(&pm);
    pc_cli_finish();
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("pcfit");
    if (pc_respfit_requested(argc, argv)) return pc_respfit_main(argc, argv); /* src/cli/pc_respfit.h */
    static config c;
    parse_args(&c, argc, argv);
    check_config(&c);
    return c.predict ? run_predict(&c) : c.search ? run_search(&c, argc, argv) : run_fit(&c, argc, argv);
}
