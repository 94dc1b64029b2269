/* pcfit -- fit one of the paper's models (section 4.2) to measured records of
 * your own, with the library code the experiments use: NARX-R (eqs. 5-12), BP,
 * Elman-LM (static or exact Jacobian) or a linear ARX baseline.  Two ways in:
 *   pcfit [options] RECORD    the paper's protocol on one record: a time-ordered
 *                             split into a training and a testing block, the
 *                             Table 1 metrics (eqs. 14-15) first;
 *   pcfit [options] --estimation FILE... [--validation FILE...]
 *                             system identification on separate records (delay
 *                             lines never cross a record's boundary);
 * and pcfit predict -m MODEL RECORD... applies a saved model (pc_model.h).
 * Evaluation one-step, k-step and free run (simulation), optional free-run
 * training (pc_fit_freerun_lm), metrics per record and pooled. */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_metrics.h"
#include "pc_model.h"
#include "pc_narx.h"
#include "pc_progress.h"
#include "pc_protocol.h"
#include "pc_records.h"
#include "pc_rng.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_RECORDS 64 /* records per set */

enum { INIT_NW, INIT_UNIFORM, INIT_SPECTRAL, INIT_OSCILLATOR };
enum { SET_EST = 0, SET_VAL = 1 };
enum { MODE_ONESTEP = 0, MODE_KSTEP = 1, MODE_FREERUN = 2, N_MODES = 3 };
static const char *const SET_NAME[2] = {"estimation", "validation"};
static const char *const MODE_NAME[N_MODES] = {"onestep", "kstep", "freerun"};

typedef struct {
    int predict;                     /* pcfit predict */
    int kind;                        /* PC_MODEL_* */
    int exact;                       /* elman: exact Jacobian */
    int jacobian_given;
    const char *model_name;
    const char *incol, *outcol;
    int incol_given, outcol_given;
    size_t ntrain, R, Q, hidden, epochs, first, horizon, fr_epochs;
    int R_given, Q_given, gamma_given, eta_given, order_given, es_given, init_given;
    int readout_ls;     /* elman: least-squares output layer before training */
    double gamma, eta;
    int shuffle, early_stopping, fr_early_stopping, fr_es_given, zero_input, scale_whole;
    int init;
    double init_v[4];
    uint64_t seed;
    const char *out, *model_out, *model_in;
    const char *record;
    const char *est[MAX_RECORDS], *val[MAX_RECORDS];
    size_t n_est, n_val;
} config;

static void usage(void)
{
    printf(
"usage: pcfit [options] RECORD                        the paper's protocol on one record\n"
"       pcfit [options] --estimation FILE [--estimation FILE ...] [--validation FILE ...]\n"
"       pcfit predict -m MODEL [--horizon K] [-o FILE] RECORD ...\n"
"Fit a model from an input column to an output column of measured records (tables:\n"
"TSV with '#' lines as pcsim writes, CSV or whitespace columns, with or without a\n"
"header row; CRLF and a UTF-8 byte-order mark are fine; '-' = standard input).\n\n"
"Data\n"
"  --input COL            input column, a name or 1-based number (default u_mm)\n"
"  --output COL           output column (default fc_noisy_N)\n"
"  --train N              RECORD mode: samples 1..N train, the rest test (default 65 %%\n"
"                         of the record, 1300 of 2000 as the paper)\n"
"  --estimation FILE      an estimation record (repeatable, up to %d; default: none)\n"
"  --validation FILE      a validation record (repeatable, up to %d; default: none)\n"
"  --first-target N       first target sample of each record, 1-based (default: largest\n"
"                         delay + 1; elman: 1); the samples before it are the warm-up\n"
"  --scale S              estimation (default): min-max scaling (eq. 13) fitted on the\n"
"                         estimation data only (RECORD mode: the training block);\n"
"                         whole-record: on all the data given (the paper's protocol)\n"
"  --zero-input           replace the input by zeros after scaling (a control: what the\n"
"                         model does without u); off by default\n"
"Model\n"
"  --model M              narx (default), arx, bp, elman or elman-exact\n"
"  --in-delays R          input taps u(t)..u(t-R) (narx, arx, bp; default 45)\n"
"  --fb-delays Q          feedback taps y(t-1)..y(t-Q) (narx, arx; default 45)\n"
"  --hidden H             hidden nodes (default narx 17, bp 10, elman 20)\n"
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
"Training\n"
"  --epochs E             epochs (default narx 500, bp 1000, elman 300; not arx)\n"
"  --gamma G              narx: regularisation ratio of eq. 6, 0..1 (default 0.1)\n"
"  --eta E                narx: learning rate of eqs. 11-12 (default 0.01)\n"
"  --sample-order O       narx: time (default) or shuffle (a fresh order every epoch\n"
"                         from the seed's sub-stream %d)\n"
"  --early-stopping S     bp: on (default; MATLAB's max_fail 6 on the last 20 %% of the\n"
"                         training targets) or off (Levenberg-Marquardt on all of them)\n"
"  --jacobian J           elman: static (default, MATLAB's elmannet) or exact (RTRL);\n"
"                         --model elman-exact is --jacobian exact\n"
"  --freerun-epochs N     narx, arx: after the series-parallel fit, up to N epochs of\n"
"                         Levenberg-Marquardt on the free-run (simulation) error of the\n"
"                         estimation records, exact Jacobian through the fed-back\n"
"                         outputs; accepts only improvements (default 0: off)\n"
"  --freerun-early-stopping S  on (default): fit the first 80 %% of each estimation\n"
"                         record's targets and stop once the free-run error of the\n"
"                         last 20 %% has failed to improve 6 times (MATLAB's max_fail),\n"
"                         keeping its best epoch; off: fit all targets for N epochs\n"
"Evaluation and output\n"
"  --horizon K            narx, arx: also score K-step-ahead prediction (default: off)\n"
"  -o FILE                write every target and prediction, in the output's unit\n"
"                         (default: none)\n"
"  -m FILE                save the model (training) / the model to apply (predict;\n"
"                         required there); default: none\n"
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
"samples beyond the estimation range.  Progress of every fit (its epoch, and the\n"
"error of the Levenberg-Marquardt fits) goes to stderr only when it is a terminal.\n"
"Results are bit-reproducible for a given OpenBLAS version, core type (the kernels\n"
"OpenBLAS picks for the CPU, or OPENBLAS_CORETYPE) and OPENBLAS_NUM_THREADS (default\n"
"1); every output file records the three.  pcfit predict prints the validation rows the training run printed for\n"
"the same records (a RECORD-mode testing block continues the training block, which\n"
"a new record cannot).\n",
        MAX_RECORDS, MAX_RECORDS, PC_STREAM_NARX_INIT, PC_STREAM_ELMAN_INIT, PC_STREAM_BP_INIT,
        PC_STREAM_NARX_ORDER);
}

static size_t count_arg(const char *opt, const char *v, size_t lo, size_t hi)
{
    if (!v) pc_cli_die("%s needs a value", opt);
    uint64_t x = pc_cli_u64(opt, v);
    if (x < lo || x > hi) pc_cli_die("%s: must be between %zu and %zu, got %s", opt, lo, hi, v);
    return (size_t)x;
}

/* --init VALUE: KIND[:X[:Y[:Z]]]. */
static void parse_init(config *c, const char *v)
{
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

static void parse(config *c, int argc, char **argv)
{
    memset(c, 0, sizeof *c);
    c->model_name = "narx";
    c->kind = PC_MODEL_NARX;
    c->incol = "u_mm";
    c->outcol = "fc_noisy_N";
    c->R = 45, c->Q = 45;
    c->gamma = 0.1, c->eta = 0.01;
    c->early_stopping = 1;
    c->fr_early_stopping = 1;
    c->seed = 1;
    int i0 = 1;
    if (argc > 1 && !strcmp(argv[1], "predict")) c->predict = 1, i0 = 2;
    const char *model_arg = NULL, *jac = NULL;
    int stdin_used = 0;
    for (int i = i0; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define NEEDV() do { if (!v) pc_cli_die("%s needs a value", a); i++; } while (0)
#define TRAINING_ONLY() do { if (c->predict) pc_cli_die("%s is a training option; predict takes -m, --validation, --horizon, --input, --output and -o", a); } while (0)
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { usage(); exit(0); }
        else if (!strcmp(a, "--version")) { pc_io_version(stdout, "pcfit"); exit(0); }
        else if (!strcmp(a, "--model")) { TRAINING_ONLY(); NEEDV(); model_arg = v; }
        else if (!strcmp(a, "--jacobian")) { TRAINING_ONLY(); NEEDV(); jac = v; }
        else if (!strcmp(a, "--input")) { NEEDV(); c->incol = v; c->incol_given = 1; }
        else if (!strcmp(a, "--output")) { NEEDV(); c->outcol = v; c->outcol_given = 1; }
        else if (!strcmp(a, "--train")) { TRAINING_ONLY(); c->ntrain = count_arg(a, v, 1, (size_t)-1 / 2); i++; }
        else if (!strcmp(a, "--first-target")) { TRAINING_ONLY(); c->first = count_arg(a, v, 1, (size_t)-1 / 2); i++; }
        else if (!strcmp(a, "--in-delays")) { TRAINING_ONLY(); c->R = count_arg(a, v, 0, 10000); c->R_given = 1; i++; }
        else if (!strcmp(a, "--fb-delays")) { TRAINING_ONLY(); c->Q = count_arg(a, v, 0, 10000); c->Q_given = 1; i++; }
        else if (!strcmp(a, "--hidden")) { TRAINING_ONLY(); c->hidden = count_arg(a, v, 1, 10000); i++; }
        else if (!strcmp(a, "--epochs")) { TRAINING_ONLY(); c->epochs = count_arg(a, v, 1, 1000000); i++; }
        else if (!strcmp(a, "--freerun-epochs")) { TRAINING_ONLY(); c->fr_epochs = count_arg(a, v, 0, 1000000); i++; }
        else if (!strcmp(a, "--horizon")) { c->horizon = count_arg(a, v, 1, (size_t)-1 / 2); i++; }
        else if (!strcmp(a, "--seed")) { TRAINING_ONLY(); NEEDV(); c->seed = pc_cli_u64(a, v); }
        else if (!strcmp(a, "--gamma")) {
            TRAINING_ONLY(); NEEDV();
            c->gamma = pc_cli_double(a, v), c->gamma_given = 1;
            if (!(c->gamma >= 0 && c->gamma <= 1)) pc_cli_die("--gamma: must lie in [0, 1], got %s", v);
        } else if (!strcmp(a, "--eta")) {
            TRAINING_ONLY(); NEEDV();
            c->eta = pc_cli_double(a, v), c->eta_given = 1;
            if (!(c->eta > 0)) pc_cli_die("--eta: must be positive, got %s", v);
        } else if (!strcmp(a, "--init-uniform")) {
            TRAINING_ONLY(); NEEDV();
            double x = pc_cli_double(a, v);
            if (!(x > 0)) pc_cli_die("--init-uniform: must be positive, got %s", v);
            c->init = INIT_UNIFORM, c->init_v[0] = x, c->init_given = 1;
        } else if (!strcmp(a, "--init")) { TRAINING_ONLY(); NEEDV(); parse_init(c, v); }
        else if (!strcmp(a, "--sample-order")) {
            TRAINING_ONLY(); NEEDV();
            if (!strcmp(v, "time")) c->shuffle = 0;
            else if (!strcmp(v, "shuffle")) c->shuffle = 1;
            else pc_cli_die("--sample-order: '%s' is not time or shuffle", v);
            c->order_given = 1;
        } else if (!strcmp(a, "--early-stopping")) {
            TRAINING_ONLY(); NEEDV();
            if (!strcmp(v, "on")) c->early_stopping = 1;
            else if (!strcmp(v, "off")) c->early_stopping = 0;
            else pc_cli_die("--early-stopping: '%s' is not on or off", v);
            c->es_given = 1;
        } else if (!strcmp(a, "--freerun-early-stopping")) {
            TRAINING_ONLY(); NEEDV();
            if (!strcmp(v, "on")) c->fr_early_stopping = 1;
            else if (!strcmp(v, "off")) c->fr_early_stopping = 0;
            else pc_cli_die("--freerun-early-stopping: '%s' is not on or off", v);
            c->fr_es_given = 1;
        } else if (!strcmp(a, "--scale")) {
            TRAINING_ONLY(); NEEDV();
            if (!strcmp(v, "estimation")) c->scale_whole = 0;
            else if (!strcmp(v, "whole-record")) c->scale_whole = 1;
            else pc_cli_die("--scale: '%s' is not estimation or whole-record", v);
        } else if (!strcmp(a, "--zero-input")) { TRAINING_ONLY(); c->zero_input = 1; }
        else if (!strcmp(a, "--init-readout")) {
            TRAINING_ONLY();
            if (!v) pc_cli_die("--init-readout needs a value");
            if (!strcmp(v, "ls")) c->readout_ls = 1;
            else if (strcmp(v, "none")) pc_cli_die("--init-readout: '%s' is neither none nor ls", v);
            i++;
        }
        else if (!strcmp(a, "--estimation") || !strcmp(a, "--validation")) {
            NEEDV();
            int val = a[2] == 'v';
            if (!val) TRAINING_ONLY();
            size_t *n = val ? &c->n_val : &c->n_est;
            if (*n == MAX_RECORDS) pc_cli_die("more than %d %s records", MAX_RECORDS, SET_NAME[val]);
            if (!strcmp(v, "-") && stdin_used++) pc_cli_die("standard input ('-') can be read only once");
            (val ? c->val : c->est)[(*n)++] = v;
        } else if (!strcmp(a, "-o")) { NEEDV(); c->out = v; }
        else if (!strcmp(a, "-m")) { NEEDV(); if (c->predict) c->model_in = v; else c->model_out = v; }
        else if (a[0] == '-' && a[1]) pc_cli_die("unknown option '%s' (see pcfit --help)", a);
        else if (c->predict) {
            if (c->n_val == MAX_RECORDS) pc_cli_die("more than %d records", MAX_RECORDS);
            if (!strcmp(a, "-") && stdin_used++) pc_cli_die("standard input ('-') can be read only once");
            c->val[c->n_val++] = a;
        } else if (c->record) pc_cli_die("more than one RECORD given ('%s', '%s')", c->record, a);
        else {
            if (!strcmp(a, "-") && stdin_used++) pc_cli_die("standard input ('-') can be read only once");
            c->record = a;
        }
#undef NEEDV
#undef TRAINING_ONLY
    }
    if (c->predict) {
        if (!c->model_in) pc_cli_die("predict needs -m MODEL (a file saved by pcfit -m)");
        if (c->n_val == 0) pc_cli_die("predict needs at least one RECORD (or --validation FILE)");
        return;
    }
    if (c->record && (c->n_est || c->n_val))
        pc_cli_die("give either RECORD (the paper's split) or --estimation/--validation records, not both");
    if (!c->record && !c->n_est) {
        if (c->n_val) pc_cli_die("--validation needs at least one --estimation record");
        pc_cli_die("no RECORD given (see pcfit --help)");
    }
    if (!c->record && c->ntrain) pc_cli_die("--train splits a single RECORD; with --estimation records it has no use");
    if (model_arg) {
        c->model_name = model_arg;
        if (!strcmp(model_arg, "narx")) c->kind = PC_MODEL_NARX;
        else if (!strcmp(model_arg, "bp")) c->kind = PC_MODEL_BP;
        else if (!strcmp(model_arg, "elman")) c->kind = PC_MODEL_ELMAN;
        else if (!strcmp(model_arg, "elman-exact")) c->kind = PC_MODEL_ELMAN, c->exact = 1;
        else if (!strcmp(model_arg, "arx")) c->kind = PC_MODEL_ARX;
        else pc_cli_die("--model: '%s' is not narx, bp, elman, elman-exact or arx", model_arg);
    }
    if (jac) {
        if (c->kind != PC_MODEL_ELMAN) pc_cli_die("--jacobian applies to elman only (the model is %s)", c->model_name);
        int exact = !strcmp(jac, "exact");
        if (!exact && strcmp(jac, "static")) pc_cli_die("--jacobian: '%s' is not static or exact", jac);
        if (c->exact && !exact) pc_cli_die("--model elman-exact and --jacobian static contradict each other");
        c->exact = exact;
    }
    const char *m = c->model_name;
    if (c->init_given && (c->init == INIT_SPECTRAL || c->init == INIT_OSCILLATOR) && c->kind != PC_MODEL_ELMAN)
        pc_cli_die("--init %s applies to elman only (the model is %s)",
                   c->init == INIT_SPECTRAL ? "spectral" : "oscillator", m);
    if (c->readout_ls && c->kind != PC_MODEL_ELMAN) pc_cli_die("--init-readout: only elman has this option");
    if (c->init_given && c->kind == PC_MODEL_ARX) pc_cli_die("--init: arx is fitted by least squares, it has no initial weights");
    if (c->order_given && c->kind != PC_MODEL_NARX) pc_cli_die("--sample-order applies to narx only (the model is %s)", m);
    if (c->es_given && c->kind != PC_MODEL_BP) pc_cli_die("--early-stopping applies to bp only (the model is %s)", m);
    if (c->fr_epochs && c->kind != PC_MODEL_NARX && c->kind != PC_MODEL_ARX)
        pc_cli_die("--freerun-epochs applies to narx and arx (the model is %s)", m);
    if (c->fr_es_given && !c->fr_epochs) pc_cli_die("--freerun-early-stopping needs --freerun-epochs N");
    if (c->horizon && c->kind != PC_MODEL_NARX && c->kind != PC_MODEL_ARX)
        pc_cli_die("--horizon applies to narx and arx (the model is %s: its simulation is scored)", m);
}

/* ---- data ---- */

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
} seg_t;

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

static void *xmalloc(size_t n, size_t size)
{
    if (size && n > (size_t)-1 / size) pc_cli_die("out of memory");
    void *p = malloc(n && size ? n * size : 1);
    if (!p) pc_cli_die("out of memory");
    return p;
}

/* ---- the model ---- */

typedef struct {
    int kind, exact;
    pc_tdl tdl;
    pc_nn net;
    pc_elman elman;
    pc_narx_predictor pred; /* narx, arx, bp */
    size_t P, t0;
    double *w;
} model_t;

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
        } else {
            rc = pc_nn_shape(&m->net, pc_tdl_ncols(&m->tdl), hidden, lambda);
            if (!rc) rc = pc_narx_predictor_nn(&m->pred, &m->net);
        }
        m->P = m->pred.n_param;
    }
    if (rc) pc_cli_die("invalid model shape: %s", pc_strerror(rc));
    m->w = xmalloc(m->P, sizeof *m->w);
}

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
        const int feedback = kind == PC_MODEL_NARX || kind == PC_MODEL_ARX;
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
        if ((only ? &seg[s] == only : set < 0 || seg[s].set == set) && seg[s].pred[k]) n += seg[s].n;
    if (n == 0) return 0;
    *t = xmalloc(n, sizeof **t);
    *y = xmalloc(n, sizeof **y);
    size_t off = 0;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (!(only ? g == only : set < 0 || g->set == set) || !g->pred[k]) continue;
        memcpy(*t + off, g->r->y + g->t0, g->n * sizeof **t);
        memcpy(*y + off, g->pred[k], g->n * sizeof **y);
        off += g->n;
    }
    return n;
}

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
        for (size_t s = 0; s < n_seg; s++) count += seg[s].set == set;
        if (count < 2) continue;
        for (size_t s = 0; s < n_seg; s++) {
            if (seg[s].set != set) continue;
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
    size_t nu = 0, ny = 0, n = 0;
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        if (g->set != SET_VAL) continue;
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

/* Write every target and prediction in the output's unit. */
static void write_outputs(const char *path, const seg_t *seg, size_t n_seg, const pc_minmax *sy,
                          const char *what)
{
    int have[N_MODES] = {0};
    for (size_t s = 0; s < n_seg; s++)
        for (int k = 0; k < N_MODES; k++) have[k] |= seg[s].pred[k] != NULL;
    FILE *fp = pc_cli_create(path);
    pc_io_provenance(fp, "pcfit");
    fprintf(fp, "# %s\n", what);
    fprintf(fp, "# scaling of the output: [%.17g, %.17g]; values below in the output's unit\n", sy->min, sy->max);
    fprintf(fp, "# set: 0 estimation, 1 validation; record: its number in the set; sample: 1-based in the record\n");
    fprintf(fp, "# set\trecord\tsample\ttarget");
    for (int k = 0; k < N_MODES; k++)
        if (have[k]) fprintf(fp, "\t%s", MODE_NAME[k]);
    fputc('\n', fp);
    for (size_t s = 0; s < n_seg; s++) {
        const seg_t *g = &seg[s];
        for (size_t i = 0; i < g->n; i++) {
            fprintf(fp, "%d\t%zu\t%zu\t%.10g", g->set, g->index, g->t0 + i + 1, g->r->rec->y[g->t0 + i]);
            for (int k = 0; k < N_MODES; k++) {
                if (!have[k]) continue;
                double v = g->pred[k] ? g->pred[k][i] : NAN;
                pc_minmax_invert(sy, &v, 1, &v);
                fprintf(fp, "\t%.10g", v);
            }
            fputc('\n', fp);
        }
    }
}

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

/* ---- pcfit predict ---- */

/* The long-lived state of a run is static, so that memory still held when a
 * fatal error exits (pc_cli_die) stays reachable and LeakSanitizer (SAN=1)
 * reports only real leaks. */
static int predict_main(const config *c)
{
    char err[512];
    static pc_model pm;
    static rec_t *recs;
    static pc_record *raw;
    static seg_t *seg;
    if (pc_model_read(c->model_in, &pm, err, sizeof err)) pc_cli_die("%s", err);
    const char *incol = c->incol_given ? c->incol : pm.input_column;
    const char *outcol = c->outcol_given ? c->outcol : pm.output_column;
    if (c->horizon && pm.kind != PC_MODEL_NARX && pm.kind != PC_MODEL_ARX)
        pc_cli_die("--horizon applies to narx and arx (the model in %s is %s)", c->model_in,
                   pc_model_kind_name(pm.kind));
    const size_t t0 = pm.first_target;
    recs = xmalloc(c->n_val, sizeof *recs);
    raw = xmalloc(c->n_val, sizeof *raw);
    seg = xmalloc(c->n_val, sizeof *seg);
    for (size_t i = 0; i < c->n_val; i++) {
        load(&recs[i], &raw[i], c->val[i], incol, outcol);
        if (recs[i].rec->n < t0 + 2)
            pc_cli_die("%s: %zu samples: the model's first target is sample %zu, which leaves fewer "
                       "than 2 targets", c->val[i], recs[i].rec->n, t0 + 1);
        scale(&recs[i], &pm);
        seg[i] = (seg_t){&recs[i], SET_VAL, i + 1, recs[i].rec->n, t0, recs[i].rec->n - t0, {0}};
    }
    evaluate(&pm, seg, c->n_val, c->horizon, 0);
    char what[2048];
    snprintf(what, sizeof what, "pcfit predict: %s model %s (%s -> %s) on %zu record%s, first target "
             "sample %zu", pc_model_kind_name(pm.kind), c->model_in, incol, outcol, c->n_val,
             c->n_val == 1 ? "" : "s", t0 + 1);
    if (c->out) write_outputs(c->out, seg, c->n_val, &pm.sy, what);
    pc_io_provenance(stdout, "pcfit predict");
    printf("# %s\n", what);
    for (size_t i = 0; i < c->n_val; i++)
        printf("# validation%zu = %s (%zu samples, targets %zu..%zu)\n", i + 1, c->val[i],
               recs[i].rec->n, t0 + 1, recs[i].rec->n);
    print_metrics(seg, c->n_val, pm.sy.max - pm.sy.min, SET_VAL);
    print_outside(seg, c->n_val, &pm.su, &pm.sy, pm.zero_input, 0);
    free_preds(seg, c->n_val);
    for (size_t i = 0; i < c->n_val; i++) {
        pc_record_free(recs[i].rec);
        free(recs[i].u), free(recs[i].y);
    }
    free(recs), free(raw), free(seg);
    pc_model_free(&pm);
    pc_cli_finish();
    return 0;
}

/* ---- training ---- */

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

int main(int argc, char **argv)
{
    pc_cli_init("pcfit");
    config c;
    parse(&c, argc, argv);
    if (c.predict) return predict_main(&c);
    const int single = c.record != NULL;
    const int kind = c.kind;
    char err[512];

    /* Records: each file read once. */
    const size_t n_rec = single ? 1 : c.n_est + c.n_val;
    static rec_t *recs; /* static: see predict_main */
    static pc_record *raw;
    static seg_t *seg;
    static pc_narx_segment *es;
    static model_t m;
    recs = xmalloc(n_rec, sizeof *recs);
    raw = xmalloc(n_rec, sizeof *raw);
    if (single) load(&recs[0], &raw[0], c.record, c.incol, c.outcol);
    for (size_t i = 0; i < c.n_est; i++) load(&recs[i], &raw[i], c.est[i], c.incol, c.outcol);
    for (size_t i = 0; i < c.n_val; i++)
        load(&recs[c.n_est + i], &raw[c.n_est + i], c.val[i], c.incol, c.outcol);

    /* Targets. */
    const size_t R = c.R, Q = kind == PC_MODEL_BP || kind == PC_MODEL_ELMAN ? 0 : c.Q;
    size_t t0 = kind == PC_MODEL_ELMAN ? 0 : (R > Q ? R : Q);
    if (c.first) {
        if (c.first - 1 < t0) pc_cli_die("--first-target %zu: the delay lines need at least %zu", c.first, t0 + 1);
        t0 = c.first - 1;
    }
    size_t ntrain = 0;
    if (single) {
        const pc_record *r = recs[0].rec;
        ntrain = c.ntrain ? c.ntrain : (size_t)floor(0.65 * (double)r->n);
        if (ntrain == 0 || ntrain >= r->n)
            pc_cli_die("%s: %zu samples cannot be split after sample %zu", c.record, r->n, ntrain);
        if (t0 + 2 > ntrain) pc_cli_die("--train %zu leaves fewer than 2 training targets after %zu delays", ntrain, t0);
        if (r->n - ntrain < 2) pc_cli_die("fewer than 2 testing samples after --train %zu", ntrain);
    } else {
        for (size_t i = 0; i < n_rec; i++)
            if (recs[i].rec->n < t0 + 2)
                pc_cli_die("%s: %zu samples: %s leaves fewer than 2 targets (the first target is "
                           "sample %zu; see --in-delays, --fb-delays, --first-target)",
                           recs[i].rec->path, recs[i].rec->n,
                           kind == PC_MODEL_ELMAN ? "--first-target" : "the delay lines' warm-up", t0 + 1);
    }

    /* Scaling: the estimation data (RECORD mode: the training block) or all. */
    pc_minmax su, sy;
    {
        size_t *n_use = xmalloc(n_rec, sizeof *n_use);
        size_t n_fit = n_rec;
        for (size_t i = 0; i < n_rec; i++) n_use[i] = recs[i].rec->n;
        if (!c.scale_whole) {
            if (single) n_use[0] = ntrain;
            else n_fit = c.n_est;
        }
        int which;
        double value;
        int rc = pc_records_scaling(raw, n_use, n_fit, c.zero_input, &su, &sy, &which, &value);
        free(n_use);
        if (rc) {
            char where[600];
            size_t k;
            if (single)
                snprintf(where, sizeof where, "%s%s", c.record, c.scale_whole ? "" : " (the training block)");
            else {
                k = (size_t)snprintf(where, sizeof where, "%s", c.scale_whole ? "all the data (" : "the estimation data (");
                for (size_t i = 0; i < n_fit && k < sizeof where; i++)
                    k += (size_t)snprintf(where + k, sizeof where - k, "%s%s", i ? ", " : "", raw[i].path);
                if (k < sizeof where) snprintf(where + k, sizeof where - k, ")");
            }
            pc_cli_die("column '%s' (%s) is constant (%.10g) over %s: min-max scaling (eq. 13) would "
                       "divide by zero", which == PC_RECORDS_INPUT ? c.incol : c.outcol,
                       which == PC_RECORDS_INPUT ? "input" : "output", value, where);
        }
    }
    static pc_model pm; /* the fitted model: its scaling now, the rest after the fit */
    memset(&pm, 0, sizeof pm);
    pm.su = su, pm.sy = sy, pm.zero_input = c.zero_input;
    for (size_t i = 0; i < n_rec; i++) scale(&recs[i], &pm);

    /* Segments. */
    const size_t n_seg = single ? 2 : n_rec;
    seg = xmalloc(n_seg, sizeof *seg);
    if (single) {
        const size_t n = recs[0].rec->n;
        seg[0] = (seg_t){&recs[0], SET_EST, 1, ntrain, t0, ntrain - t0, {0}};
        seg[1] = (seg_t){&recs[0], SET_VAL, 1, n, ntrain, n - ntrain, {0}};
    } else {
        for (size_t i = 0; i < n_rec; i++) {
            const int set = i < c.n_est ? SET_EST : SET_VAL;
            const size_t idx = set == SET_EST ? i + 1 : i - c.n_est + 1;
            seg[i] = (seg_t){&recs[i], set, idx, recs[i].rec->n, t0, recs[i].rec->n - t0, {0}};
        }
    }
    const size_t n_es = single ? 1 : c.n_est;
    es = xmalloc(n_es, sizeof *es);
    for (size_t s = 0; s < n_es; s++)
        es[s] = (pc_narx_segment){seg[s].r->u, seg[s].r->y, seg[s].n_series, seg[s].t0, seg[s].n};
    const size_t n_targets = pc_fit_segments_total(es, n_es);

    /* Fit. */
    const size_t hidden = c.hidden ? c.hidden : kind == PC_MODEL_NARX ? 17 : kind == PC_MODEL_BP ? 10 : 20;
    pc_tdl shape;
    if (pc_tdl_init(&shape, 0, kind == PC_MODEL_ELMAN ? 0 : R, Q)) pc_cli_die("invalid delays");
    model_shape(&m, kind, &shape, hidden, PC_NN_LAMBDA_TANSIG);
    m.t0 = t0;
    pc_progress prog;
    pc_lm_record lrec;
    memset(&lrec, 0, sizeof lrec);
    lrec.observe = pc_progress_lm_observe;
    lrec.observe_ctx = &prog;
    int rc = 0;
    if (kind == PC_MODEL_NARX) {
        init_weights(&c, &m);
        pc_sgdreg_param sp;
        pc_sgdreg_param_default(&sp);
        sp.gamma = c.gamma, sp.eta = c.eta, sp.epochs = c.epochs ? c.epochs : 500, sp.shuffle = c.shuffle;
        pc_rng order;
        pc_rng_seed_stream(&order, c.seed, PC_STREAM_NARX_ORDER);
        pc_progress_start(&prog, "NARX-R training");
        if (prog.tty) sp.observe = pc_progress_sgd_observe, sp.observe_ctx = &prog;
        rc = pc_fit_narx_sgdreg_segments(&m.net, &m.tdl, es, n_es, &sp, c.shuffle ? &order : NULL, m.w, NULL);
        pc_progress_end(&prog);
    } else if (kind == PC_MODEL_ARX) {
        rc = pc_fit_arx_ls_segments(&m.tdl, es, n_es, m.w);
        if (rc == PC_ENUMERIC)
            pc_cli_die("least squares failed: the normal equations are not positive definite "
                       "(collinear or constant regressor columns)");
    } else if (kind == PC_MODEL_BP) {
        init_weights(&c, &m);
        pc_lm_param lp;
        pc_lm_param_default(&lp);
        lp.epochs = c.epochs ? c.epochs : 1000;
        size_t n_val = c.early_stopping ? n_targets - (size_t)(PC_PROTOCOL_FIT_FRACTION * (double)n_targets) : 0;
        if (n_val == n_targets) pc_cli_die("too few training targets for early stopping");
        pc_progress_start(&prog, "bp training");
        rc = pc_fit_ff_lm_segments(&m.net, &m.tdl, es, n_es, n_val, &lp, m.w, &lrec);
        pc_progress_end(&prog);
    } else {
        init_weights(&c, &m);
        pc_lm_param lp;
        pc_lm_param_default(&lp);
        lp.epochs = c.epochs ? c.epochs : 300;
        if (c.readout_ls && (rc = pc_fit_elman_readout_segments(&m.elman, es, n_es, m.w)) != 0)
            pc_cli_die("--init-readout ls: the least-squares output layer failed: %s", pc_strerror(rc));
        pc_progress_start(&prog, "elman training");
        rc = pc_fit_elman_lm_segments(&m.elman, es, n_es, c.exact ? PC_ELMAN_JAC_EXACT : PC_ELMAN_JAC_STATIC,
                                      &lp, m.w, &lrec);
        pc_progress_end(&prog);
    }
    if (rc) pc_cli_die("fitting failed: %s", pc_strerror(rc));

    /* Free-run training from the series-parallel fit. */
    double fr_initial = NAN, fr_final = NAN;
    size_t fr_epochs_done = 0, fr_best = 0;
    const char *fr_stop = NULL;
    if (c.fr_epochs) {
        fr_initial = freerun_nrmse(&m, es, n_es);
        if (!isfinite(fr_initial)) {
            fr_stop = "not started: the series-parallel model's free run is not finite";
        } else {
            pc_lm_param lp;
            pc_lm_param_default(&lp);
            lp.epochs = c.fr_epochs;
            pc_narx_segment *fit = es, *tail = NULL;
            size_t n_tail = 0;
            if (c.fr_early_stopping) {
                fit = xmalloc(n_es, sizeof *fit);
                tail = xmalloc(n_es, sizeof *tail);
                n_tail = n_es;
                if (pc_fit_segments_split(es, n_es, PC_PROTOCOL_FIT_FRACTION, fit, tail)) {
                    free(fit), free(tail);
                    pc_cli_die("--freerun-early-stopping on: an estimation record has too few "
                               "targets to keep 20 %% for validation");
                }
            }
            double *w0 = xmalloc(m.P, sizeof *w0);
            memcpy(w0, m.w, m.P * sizeof *w0);
            pc_progress_start(&prog, "free-run training");
            rc = pc_fit_freerun_lm(&m.pred, &m.tdl, fit, n_es, tail, n_tail, &lp, m.w, &lrec);
            pc_progress_end(&prog);
            if (fit != es) free(fit);
            free(tail);
            if (rc) free(w0), pc_cli_die("free-run training failed: %s", pc_strerror(rc));
            fr_epochs_done = lrec.n_epochs;
            fr_best = lrec.best_epoch;
            fr_stop = pc_gn_stop_name(lrec.stop);
            fr_final = freerun_nrmse(&m, es, n_es);
            /* LM accepted only decreases of its sum of squares; the metric
             * sums in another order, so guard the last bit as well. */
            if (!(fr_final <= fr_initial)) {
                memcpy(m.w, w0, m.P * sizeof *w0);
                fr_final = fr_initial;
                fr_stop = "no improvement: the series-parallel weights are kept";
            }
            free(w0);
        }
    }

    /* The fitted model (saved by -m), and its predictions: pc_model_predict,
     * the code pcfit predict runs. */
    pm.kind = kind;
    pm.tdl = m.tdl;
    pm.n_hid = kind == PC_MODEL_ARX ? 0 : hidden;
    pm.lambda = kind == PC_MODEL_ARX ? 0.0 : PC_NN_LAMBDA_TANSIG;
    pm.first_target = t0;
    snprintf(pm.input_column, sizeof pm.input_column, "%s", c.incol);
    snprintf(pm.output_column, sizeof pm.output_column, "%s", c.outcol);
    pm.n_param = m.P;
    pm.w = m.w; /* not owned: freed as m.w */
    evaluate(&pm, seg, n_seg, c.horizon, single && kind == PC_MODEL_ELMAN);
    const double range = sy.max - sy.min;
    char what[2048];
    if (single)
        snprintf(what, sizeof what, "pcfit: %s on %s (%s -> %s), %zu training and %zu testing targets",
                 c.model_name, c.record, c.incol, c.outcol, seg[0].n, seg[1].n);
    else
        snprintf(what, sizeof what, "pcfit: %s (%s -> %s), %zu estimation record%s (%zu targets), %zu "
                 "validation record%s", c.model_name, c.incol, c.outcol, c.n_est, c.n_est == 1 ? "" : "s",
                 n_targets, c.n_val, c.n_val == 1 ? "" : "s");

    /* Outputs: the predictions file and the model. */
    if (c.out) write_outputs(c.out, seg, n_seg, &sy, what);
    if (c.model_out) {
        if (strlen(c.incol) > PC_MODEL_NAME_MAX || strlen(c.outcol) > PC_MODEL_NAME_MAX)
            pc_cli_die("-m: a column name longer than %d bytes cannot be saved", PC_MODEL_NAME_MAX);
        if (pc_model_check(&pm, err, sizeof err)) pc_cli_die("-m: the model cannot be saved: %s", err);
        char *cmd = join_args(argc, argv);
        char *n1 = xmalloc(strlen(cmd) + 32, 1);
        sprintf(n1, "command: %s", cmd);
        char n2[256];
        snprintf(n2, sizeof n2, "model: %s%s, seed %llu, scaling fitted on %s", c.model_name,
                 kind == PC_MODEL_ELMAN ? (c.exact ? " (exact Jacobian)" : " (static Jacobian)") : "",
                 (unsigned long long)c.seed, c.scale_whole ? "all the data given" :
                 single ? "the training block" : "the estimation records");
        const char *notes[2] = {n1, n2};
        FILE *fp = pc_cli_create(c.model_out);
        int bad = pc_model_write(fp, &pm, "pcfit", notes, 2);
        free(cmd), free(n1);
        if (bad) pc_cli_die("-m %s: write failed", c.model_out);
    }

    /* stdout: the provenance lines, the paper's rows first in RECORD mode,
     * then the new ones. */
    pc_io_provenance(stdout, "pcfit");
    printf("# %s\n", what);
    if (single) {
        const int k = kind == PC_MODEL_NARX || kind == PC_MODEL_ARX ? MODE_ONESTEP : MODE_FREERUN;
        double *t, *y;
        gather(seg, n_seg, -1, k, NULL, &t, &y);
        pc_scores s;
        int bad = pc_scores_compute(t, y, seg[0].n, seg[1].n, &s);
        free(t), free(y);
        if (bad) pc_cli_die("metrics failed: constant output");
        pc_scores_write(stdout, &s);
    } else {
        for (size_t i = 0; i < n_rec; i++)
            printf("# %s%zu = %s (%zu samples, targets %zu..%zu)\n", SET_NAME[seg[i].set], seg[i].index,
                   recs[i].rec->path, recs[i].rec->n, t0 + 1, recs[i].rec->n);
    }
    printf("# scaling (%s): input [%.10g, %.10g], output [%.10g, %.10g]; rmse in the output's unit, "
           "nrmse on the scaled output\n", c.scale_whole ? "whole-record" : "estimation",
           su.min, su.max, sy.min, sy.max);
    printf("# metric\tvalue\n");
    print_metrics(seg, n_seg, range, SET_EST);
    print_outside(seg, n_seg, &su, &sy, c.zero_input, single);
    if (c.fr_epochs) {
        printf("# free-run training (Levenberg-Marquardt, exact Jacobian through the fed-back "
               "outputs%s): estimation free-run nrmse %.10g -> %.10g; %zu epochs (%s), weights of "
               "epoch %zu\n", c.fr_early_stopping ? ", early stopping on the last 20 % of each "
               "estimation record" : "", fr_initial, fr_final, fr_epochs_done, fr_stop, fr_best);
        row("freerun_training_initial_nrmse", fr_initial, "the series-parallel model's free run diverged");
        row("freerun_training_final_nrmse", fr_final, "the series-parallel model's free run diverged");
        printf("freerun_training_epochs\t%zu\nfreerun_training_best_epoch\t%zu\n", fr_epochs_done, fr_best);
    }

    free_preds(seg, n_seg);
    for (size_t i = 0; i < n_rec; i++) {
        pc_record_free(recs[i].rec);
        free(recs[i].u), free(recs[i].y);
    }
    free(recs), free(raw), free(seg), free(es), free(m.w);
    pc_cli_finish();
    return 0;
}
