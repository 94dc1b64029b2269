/* pc_respfit.c -- pcfit's response estimators, `pcfit --model fir|fir-ls|oe|auto`
 * (see pc_respfit.h): options, records, the statistics of pc_fir.h, the
 * estimators of pc_sysid.h, the response file and the summary rows.  Kept out
 * of src/tools/pcfit.c, which only dispatches here, so that the network
 * models' tool and this one change apart. */
#define _POSIX_C_SOURCE 200809L
#include "pc_respfit.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_fir.h"
#include "pc_harmonic.h"
#include "pc_io.h"
#include "pc_oe.h"
#include "pc_records.h"
#include "pc_sim.h"
#include "pc_sysid.h"
#include "pc_tc.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RF_MAX_RECORDS 64 /* records per set, as pcfit's other models */

/* A count option's value in [lo, hi], or die naming the option. */
static size_t rf_count(const char *opt, const char *v, size_t lo, size_t hi)
{
    if (!v) pc_cli_die("%s needs a value", opt);
    uint64_t x = pc_cli_u64(opt, v);
    if (x < lo || x > hi) pc_cli_die("%s: must be between %zu and %zu, got %s", opt, lo, hi, v);
    return (size_t)x;
}

static void *rf_malloc(size_t n, size_t size)
{
    if (size && n > (size_t)-1 / size) pc_cli_die("out of memory");
    void *p = malloc(n && size ? n * size : 1);
    if (!p) pc_cli_die("out of memory");
    return p;
}

/* A summary row, or a comment saying why it has no value. */
static void rf_row(const char *name, double v, const char *why)
{
    if (isfinite(v)) printf("%s\t%.10g\n", name, v);
    else printf("# %s: not available (%s)\n", name, why);
}

typedef struct {
    const char *model;          /* fir, fir-ls, oe, auto */
    const char *incol, *outcol;
    const char *record;
    const char *est[RF_MAX_RECORDS], *val[RF_MAX_RECORDS];
    size_t n_est, n_val;
    size_t lags, ls_lags, first, oe_max, draws;
    int ls_given, first_given, first_auto;
    size_t hyper;
    const char *periodic;       /* NULL: from a pcsim header when there is one, else none */
    double fmax, rate, level;
    int rate_given, sequential, zero_gain, kernel;
    uint64_t seed;
    const char *out;
} rconfig;

static int is_response_model(const char *m)
{
    return !strcmp(m, "fir") || !strcmp(m, "fir-ls") || !strcmp(m, "oe") || !strcmp(m, "auto");
}

/* pcfit is asked for a response model (the last --model wins, as in parse). */
int pc_respfit_requested(int argc, char **argv)
{
    int r = 0;
    for (int i = 1; i + 1 < argc; i++)
        if (!strcmp(argv[i], "--model")) r = is_response_model(argv[i + 1]);
    return r;
}

static void response_usage(void)
{
    printf(
"usage: pcfit --model fir|fir-ls|oe|auto [options] RECORD | --estimation FILE ... [--validation FILE ...]\n"
"Estimate the impulse response h (output units per input unit and lag) from the\n"
"input column to the output column of measured records, with a periodic part of\n"
"the output (for a pantograph, the force the catenary's periodic stiffness\n"
"excites) removed by least squares on the cosines and sines of every harmonic of\n"
"given fundamentals, jointly with the response (the Frisch-Waugh-Lovell\n"
"projection of the periodic regressors out of the output and the lagged inputs).\n"
"A single RECORD is used whole (after the first target); several --estimation\n"
"records are pooled, each with a periodic part of its own.\n\n"
"Models\n"
"  fir     the FIR regularised by the TC (first-order stable spline) kernel, prior\n"
"          h ~ N(0, c P), P_ij = lambda^max(i,j), hyper-parameters (c, lambda, sigma^2)\n"
"          by maximum marginal likelihood (Pillonetto & De Nicolao, Automatica 46,\n"
"          2010; Chen, Ohlsson & Ljung, Automatica 48, 2012; MATLAB's impulseest);\n"
"          the estimate is the posterior mean, the band its pointwise posterior range\n"
"          with the hyper-parameters integrated out (their Laplace approximation;\n"
"          MacKay, Neural Computation 4, 1992)\n"
"  fir-ls  least squares on --lags lags (the baseline), band from its covariance\n"
"  oe      the output-error model B(q)/F(q), b_0 .. b_{nb-1} (lag 0 included),\n"
"          orders nf = 1 .. --oe-max-order with nb = nf or nf + 1 by BIC, started\n"
"          from the regularised FIR, Levenberg-Marquardt with the poles kept inside\n"
"          the unit circle (Ljung, System Identification, 1999, ch. 4 and 10)\n"
"  auto    the criterion's choice between fir and oe: the smaller prediction error\n"
"          estimated by generalised cross-validation, n RSS / (n - k)^2 (Golub, Heath &\n"
"          Wahba, Technometrics 21, 1979), k the trace of the regularised FIR's hat\n"
"          matrix or oe's parameter count\n"
"All four are fitted every time and printed; the model picks what -o writes and\n"
"the variance_share rows.\n\n"
"Options\n"
"  --input COL, --output COL   columns, names or 1-based numbers (default u_mm, fc_noisy_N)\n"
"  --lags N                    lags 0 .. N-1 of the response (default 200)\n"
"  --ls-lags N                 lags of the least squares when the model is not fir-ls\n"
"                              (default 50, at most --lags; fir-ls uses --lags)\n"
"  --first-target N|auto       first target sample, 1-based (default --lags: the first\n"
"                              with every lag); the samples before it are the warm-up.\n"
"                              auto, for records that start from rest (as pcsim's, from\n"
"                              the static equilibrium): fit from --lags, then from where\n"
"                              the chosen model's response beyond lag 0 has decayed below\n"
"                              2 %% of its peak (the start transient decays with it), fit\n"
"                              again and repeat once; at most half the shortest record\n"
"  --periodic LIST             none; pcsim (the fundamental 1 / stiffness period =\n"
"                              v / lcm(L, L1) of the record's '# param' lines, as pcsim\n"
"                              writes them); f:F1[,F2...] fundamentals in Hz;\n"
"                              T:T1[,T2...] periods in s (default: pcsim when the record\n"
"                              has the header, else none)\n"
"  --periodic-max-hz F         harmonics up to F Hz, and below the Nyquist frequency\n"
"                              (default 20, the EN 50367 contact-force band)\n"
"  --periodic-removal R        joint (default) or sequential (from the output alone,\n"
"                              before the response is fitted)\n"
"  --rate HZ                   sampling rate (default: the record's '# rate_hz' line;\n"
"                              without one, 1, lags then in samples)\n"
"  --zero-gain on|off          impose a zero static gain: sum of the lags = 0 (fir) and\n"
"                              B(1) = 0 (oe); for a pantograph, no spring holds the frame\n"
"                              to the car body, so a constant wire offset changes no\n"
"                              force (default off)\n"
"  --kernel K                  tc, free0 (lag 0 uncorrelated, its own variance) or auto\n"
"                              (the larger maximised marginal likelihood; default)\n"
"  --oe-max-order N            largest nf of the output-error search, 1..%d (default 6;\n"
"                              0: no output-error model)\n"
"  --draws N, --level L        posterior draws of the variance share (default 2000) and\n"
"                              the level of its interval and of the bands (default 0.95)\n"
"  --hyper-draws N             fir: draws of its hyper-parameters the share's draws are\n"
"                              spread over (default 40; 0: held at their estimate)\n"
"  --seed N                    seed of the draws (default 1)\n"
"  -o FILE                     write the model's response: lag_s h lower upper\n\n"
"stdout: rows NAME VALUE: the model and the criterion's choice, the regularised FIR's\n"
"hyper-parameters and effective parameters, the output-error orders, GCV and BIC\n"
"per estimator, first_target, and variance_share (with _lower, _upper): the share of the output's\n"
"variance over the targets that the response to the centred input explains, the\n"
"interval from the estimator's posterior (the least squares' is biased upward: under\n"
"a flat prior h'Sh is); per estimator as share_ESTIMATOR; with --validation records,\n"
"validation_rmse and validation_explained (1 - RSS / the output's non-periodic sum\n"
"of squares, the response fitted on the estimation records).\n",
        PC_OE_MAX_ORDER - 1);
}

static void rparse(rconfig *c, int argc, char **argv)
{
    memset(c, 0, sizeof *c);
    c->model = "fir", c->incol = "u_mm", c->outcol = "fc_noisy_N";
    c->lags = 200, c->ls_lags = 50, c->oe_max = 6, c->draws = 2000, c->hyper = 40;
    c->fmax = 20, c->rate = 1, c->level = 0.95, c->kernel = PC_TC_KERNEL_AUTO, c->seed = 1;
    int stdin_used = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
#define RNEEDV() do { if (!v) pc_cli_die("%s needs a value", a); i++; } while (0)
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) { response_usage(); exit(0); }
        else if (!strcmp(a, "--model")) { RNEEDV(); c->model = v; }
        else if (!strcmp(a, "--input")) { RNEEDV(); c->incol = v; }
        else if (!strcmp(a, "--output")) { RNEEDV(); c->outcol = v; }
        else if (!strcmp(a, "--lags")) { c->lags = rf_count(a, v, 1, 100000); i++; }
        else if (!strcmp(a, "--ls-lags")) { c->ls_lags = rf_count(a, v, 1, 100000); c->ls_given = 1; i++; }
        else if (!strcmp(a, "--first-target") && v && !strcmp(v, "auto")) { c->first_auto = 1; c->first_given = 0; i++; }
        else if (!strcmp(a, "--first-target")) { c->first = rf_count(a, v, 1, (size_t)-1 / 2); c->first_given = 1; c->first_auto = 0; i++; }
        else if (!strcmp(a, "--oe-max-order")) { c->oe_max = rf_count(a, v, 0, PC_OE_MAX_ORDER - 1); i++; }
        else if (!strcmp(a, "--draws")) { c->draws = rf_count(a, v, 0, 10000000); i++; }
        else if (!strcmp(a, "--hyper-draws")) { c->hyper = rf_count(a, v, 0, 100000); i++; }
        else if (!strcmp(a, "--seed")) { RNEEDV(); c->seed = pc_cli_u64(a, v); }
        else if (!strcmp(a, "--periodic")) { RNEEDV(); c->periodic = v; }
        else if (!strcmp(a, "--periodic-max-hz")) {
            RNEEDV();
            c->fmax = pc_cli_double(a, v);
            if (!(c->fmax > 0)) pc_cli_die("--periodic-max-hz: must be positive, got %s", v);
        } else if (!strcmp(a, "--rate")) {
            RNEEDV();
            c->rate = pc_cli_double(a, v), c->rate_given = 1;
            if (!(c->rate > 0)) pc_cli_die("--rate: must be positive, got %s", v);
        } else if (!strcmp(a, "--level")) {
            RNEEDV();
            c->level = pc_cli_double(a, v);
            if (!(c->level > 0 && c->level < 1)) pc_cli_die("--level: must lie strictly between 0 and 1, got %s", v);
        } else if (!strcmp(a, "--periodic-removal")) {
            RNEEDV();
            if (!strcmp(v, "joint")) c->sequential = 0;
            else if (!strcmp(v, "sequential")) c->sequential = 1;
            else pc_cli_die("--periodic-removal: '%s' is not joint or sequential", v);
        } else if (!strcmp(a, "--zero-gain")) {
            RNEEDV();
            if (!strcmp(v, "on")) c->zero_gain = 1;
            else if (!strcmp(v, "off")) c->zero_gain = 0;
            else pc_cli_die("--zero-gain: '%s' is not on or off", v);
        } else if (!strcmp(a, "--kernel")) {
            RNEEDV();
            if (!strcmp(v, "tc")) c->kernel = PC_TC_KERNEL_TC;
            else if (!strcmp(v, "free0")) c->kernel = PC_TC_KERNEL_FREE0;
            else if (!strcmp(v, "auto")) c->kernel = PC_TC_KERNEL_AUTO;
            else pc_cli_die("--kernel: '%s' is not tc, free0 or auto", v);
        } else if (!strcmp(a, "--estimation") || !strcmp(a, "--validation")) {
            RNEEDV();
            int val = a[2] == 'v';
            size_t *n = val ? &c->n_val : &c->n_est;
            if (*n == RF_MAX_RECORDS) pc_cli_die("more than %d %s records", RF_MAX_RECORDS, val ? "validation" : "estimation");
            if (!strcmp(v, "-") && stdin_used++) pc_cli_die("standard input ('-') can be read only once");
            (val ? c->val : c->est)[(*n)++] = v;
        } else if (!strcmp(a, "-o")) { RNEEDV(); c->out = v; }
        else if (a[0] == '-' && a[1])
            pc_cli_die("unknown option '%s' for the response models (see pcfit --model fir --help)", a);
        else if (c->record) pc_cli_die("more than one RECORD given ('%s', '%s')", c->record, a);
        else {
            if (!strcmp(a, "-") && stdin_used++) pc_cli_die("standard input ('-') can be read only once");
            c->record = a;
        }
#undef RNEEDV
    }
    if (!is_response_model(c->model)) pc_cli_die("--model: '%s' is not fir, fir-ls, oe or auto", c->model);
    if (c->record && (c->n_est || c->n_val))
        pc_cli_die("give either RECORD or --estimation/--validation records, not both");
    if (!c->record && !c->n_est) {
        if (c->n_val) pc_cli_die("--validation needs at least one --estimation record");
        pc_cli_die("no RECORD given (see pcfit --model fir --help)");
    }
    if (!strcmp(c->model, "fir-ls")) {
        if (c->ls_given && c->ls_lags != c->lags) pc_cli_die("--ls-lags: fir-ls fits --lags lags");
        c->ls_lags = c->lags;
    } else if (c->ls_lags > c->lags) {
        if (c->ls_given) pc_cli_die("--ls-lags %zu exceeds --lags %zu", c->ls_lags, c->lags);
        c->ls_lags = c->lags;
    }
    if (!strcmp(c->model, "oe") && c->oe_max == 0) pc_cli_die("--model oe needs --oe-max-order of at least 1");
    if (c->zero_gain && c->lags < 2) pc_cli_die("--zero-gain on needs at least 2 lags");
    if (c->first_given && c->first < c->lags)
        pc_cli_die("--first-target %zu: the %zu lags need at least sample %zu", c->first, c->lags, c->lags);
}

/* The '# param NAME = VALUE' and '# rate_hz = R' lines of a pcsim record.
 * Returns 1 when it has the parameters pc_sim_stiffness_period needs. */
static int pcsim_header(const char *path, pc_sim_params *p, double *rate, int *have_rate)
{
    *have_rate = 0;
    if (!strcmp(path, "-")) return 0;
    FILE *fp = fopen(path, "r");
    if (!fp) return 0;
    pc_sim_params_default(p);
    char line[1024], name[64];
    double v;
    int seen = 0;
    while (fgets(line, sizeof line, fp)) {
        if (line[0] != '#') break;
        if (sscanf(line, "# param %63s = %lf", name, &v) == 2) {
            if (pc_sim_param_set(p, name, v) == PC_OK) seen |= !strcmp(name, "v") ? 1 : !strcmp(name, "L") ? 2 : !strcmp(name, "L1") ? 4 : 0;
        } else if (sscanf(line, "# rate_hz = %lf", &v) == 1 && v > 0 && isfinite(v))
            *rate = v, *have_rate = 1;
    }
    fclose(fp);
    return seen == 7;
}

/* The fundamentals of --periodic for one record into f0 (at most 64). */
static size_t periodic_fundamentals(const rconfig *c, const char *path, double *f0, const char **how)
{
    pc_sim_params p;
    double r;
    int hr;
    const char *spec = c->periodic;
    const int has_header = pcsim_header(path, &p, &r, &hr);
    if (!spec) spec = has_header ? "pcsim" : "none";
    if (!strcmp(spec, "none")) {
        *how = "none";
        return 0;
    }
    if (!strcmp(spec, "pcsim")) {
        if (!has_header)
            pc_cli_die("%s: --periodic pcsim needs the record's '# param v', 'L' and 'L1' lines (a file "
                       "pcsim wrote)", path);
        double T;
        if (pc_sim_stiffness_period(&p, &T))
            pc_cli_die("%s: L / L1 = %g / %g is not a ratio of integers: the stiffness has no period "
                       "(give --periodic f:%g,%g)", path, p.L, p.L1, p.v_kmh / 3.6 / p.L, p.v_kmh / 3.6 / p.L1);
        f0[0] = 1.0 / T;
        *how = "pcsim";
        return 1;
    }
    if ((spec[0] != 'f' && spec[0] != 'T') || spec[1] != ':')
        pc_cli_die("--periodic: '%s' is not none, pcsim, f:HZ[,HZ...] or T:S[,S...]", spec);
    char buf[1024];
    if (strlen(spec) >= sizeof buf) pc_cli_die("--periodic: '%.40s...' is too long", spec);
    strcpy(buf, spec + 2);
    size_t n = 0;
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (n == 64) pc_cli_die("--periodic: more than 64 fundamentals");
        double x = pc_cli_double("--periodic", tok);
        if (!(x > 0)) pc_cli_die("--periodic: '%s' must be positive", tok);
        f0[n++] = spec[0] == 'f' ? x : 1.0 / x;
    }
    if (!n) pc_cli_die("--periodic: '%s' lists no value", spec);
    *how = spec[0] == 'f' ? "frequencies" : "periods";
    return n;
}

/* Standard normal quantile by bisection on erfc (for the bands' level). */
static double normal_quantile(double pr)
{
    double lo = -40, hi = 40;
    for (int i = 0; i < 200; i++) {
        double mid = 0.5 * (lo + hi);
        if (0.5 * erfc(-mid / sqrt(2.0)) < pr) lo = mid; else hi = mid;
    }
    return 0.5 * (lo + hi);
}

/* Statistics of one record into st (initialised for the lags). */
static void record_stats(const rconfig *c, const pc_record *r, size_t t0, pc_fir_stats *st,
                         size_t *n_harm, double *rate_used, const char **how)
{
    double f0[64], f[4096], rate = c->rate, hr;
    pc_sim_params p;
    int have_rate = 0;
    pcsim_header(r->path, &p, &hr, &have_rate);
    if (!c->rate_given && have_rate) rate = hr;
    const size_t nf0 = periodic_fundamentals(c, r->path, f0, how);
    size_t nf = 0;
    if (nf0) {
        if (!c->rate_given && !have_rate)
            pc_cli_die("%s: periodic frequencies in Hz need the sampling rate: give --rate", r->path);
        int rc = pc_harmonic_freqs(f0, nf0, c->fmax, rate, f, 4096, &nf);
        if (rc == PC_ESHORT) pc_cli_die("%s: more than 4096 periodic harmonics below %g Hz", r->path, c->fmax);
        if (rc) pc_cli_die("%s: the periodic fundamentals are not usable", r->path);
    }
    if (r->n < t0 + 1 || r->n - t0 <= pc_harmonic_nreg(nf) + c->lags)
        pc_cli_die("%s: %zu samples: %zu lags from sample %zu and %zu periodic regressors need more "
                   "(see --lags, --first-target, --periodic-max-hz)", r->path, r->n, c->lags, t0 + 1,
                   pc_harmonic_nreg(nf));
    int rc = pc_fir_stats_compute(r->u, r->y, r->n, t0, f, nf, rate, c->sequential ? PC_FIR_SEQUENTIAL : PC_FIR_JOINT, st);
    if (rc == PC_ENUMERIC)
        pc_cli_die("%s: the periodic regressors are collinear over the targets (two harmonics closer than "
                   "one over the record's length, or one at 0 Hz)", r->path);
    if (rc) pc_cli_die("%s: the statistics failed: %s", r->path, pc_strerror(rc));
    *n_harm = nf;
    *rate_used = rate;
}

/* The estimation records' statistics from target t0, pooled into st. */
static void pooled_stats(const rconfig *c, const pc_record *recs, size_t n_est, size_t t0, pc_fir_stats *st,
                         pc_fir_stats *one, size_t *n_harm, double *rate, const char **how)
{
    double rate0 = 0;
    memset(st->A, 0, st->p * st->p * sizeof *st->A), memset(st->S, 0, st->p * st->p * sizeof *st->S);
    memset(st->b, 0, st->p * sizeof *st->b);
    st->yy = st->syy = 0, st->n = st->n_eff = st->n_rec = 0;
    for (size_t i = 0; i < n_est; i++) {
        record_stats(c, &recs[i], t0, one, n_harm, rate, how);
        if (i && *rate != rate0) pc_cli_die("%s: sampled at %g Hz, the first record at %g Hz", recs[i].path, *rate, rate0);
        rate0 = *rate;
        if (pc_fir_stats_add(st, one)) pc_cli_die("the estimation records' statistics do not add up");
    }
}

int pc_respfit_main(int argc, char **argv)
{
    static rconfig c;
    rparse(&c, argc, argv);
    const size_t n_est = c.record ? 1 : c.n_est, n_rec = n_est + c.n_val;
    static pc_record *recs;
    recs = rf_malloc(n_rec, sizeof *recs);
    memset(recs, 0, n_rec * sizeof *recs);
    char err[512];
    for (size_t i = 0; i < n_rec; i++) {
        const char *path = c.record ? c.record : i < n_est ? c.est[i] : c.val[i - n_est];
        if (pc_record_read(path, c.incol, c.outcol, &recs[i], err, sizeof err)) pc_cli_die("%s", err);
    }
    size_t t0 = (c.first_given ? c.first : c.lags) - 1;
    static pc_fir_stats st, one;
    if (pc_fir_stats_init(&st, c.lags) || pc_fir_stats_init(&one, c.lags)) pc_cli_die("out of memory");
    size_t n_harm = 0;
    double rate = c.rate;
    const char *how = "none";
    pooled_stats(&c, recs, n_est, t0, &st, &one, &n_harm, &rate, &how);
    pc_sysid_options o;
    pc_sysid_options_default(&o);
    o.lags = c.lags, o.ls_lags = c.ls_lags, o.kernel = c.kernel, o.zero_gain = c.zero_gain;
    o.oe_max_nf = c.oe_max, o.n_draw = c.draws, o.n_hyper = c.hyper, o.level = c.level, o.seed = c.seed;
    static pc_sysid_result res;
    if (pc_sysid_result_init(&res, c.lags)) pc_cli_die("out of memory");
    int rc = pc_sysid_estimate(&st, &o, &res);
    if (rc) pc_cli_die("the regularised FIR failed: %s", pc_strerror(rc));
    if (c.first_auto) {
        /* The warm-up rule (pc_sysid_warmup): refit from where the chosen
         * model's response has decayed, and once more from the refit's. */
        size_t shortest = recs[0].n;
        for (size_t i = 1; i < n_est; i++) shortest = recs[i].n < shortest ? recs[i].n : shortest;
        for (int it = 0; it < 2; it++) {
            size_t w = 0;
            if (pc_sysid_warmup(&res, res.choice, PC_SYSID_WARMUP_DECAY, 50 * c.lags, &w))
                pc_cli_die("the warm-up rule failed");
            if (w > shortest / 2) w = shortest / 2;
            if (w <= t0) break;
            t0 = w;
            pooled_stats(&c, recs, n_est, t0, &st, &one, &n_harm, &rate, &how);
            rc = pc_sysid_estimate(&st, &o, &res);
            if (rc) pc_cli_die("the regularised FIR failed: %s", pc_strerror(rc));
        }
    }
    const int which = !strcmp(c.model, "fir-ls") ? PC_SYSID_FIR_LS : !strcmp(c.model, "fir") ? PC_SYSID_TC
                      : !strcmp(c.model, "oe") ? PC_SYSID_OE : res.choice;
    if (!res.have[which])
        pc_cli_die("the %s model could not be fitted: %s", pc_sysid_name(which), pc_strerror(res.err[which]));
    const size_t qm = which == PC_SYSID_FIR_LS ? c.ls_lags : c.lags;
    const double z = normal_quantile(0.5 * (1 + c.level));
    if (c.out) {
        FILE *fp = pc_cli_create(c.out);
        pc_io_provenance(fp, "pcfit");
        fprintf(fp, "# impulse response of %s (%s -> %s), model %s, %zu lags at %g Hz; lower/upper: the "
                    "pointwise %g %% band (h +- %.4f sd)\n", recs[0].path, c.incol, c.outcol,
                pc_sysid_name(which), qm, rate, 100 * c.level, z);
        fprintf(fp, "# lag_s\th\tlower\tupper\n");
        for (size_t k = 0; k < qm; k++) {
            const double h = res.h[which][k], s = res.sd[which][k];
            fprintf(fp, "%.10g\t%.10g\t%.10g\t%.10g\n", (double)k / rate, h, h - z * s, h + z * s);
        }
    }
    printf("# pcfit: %s (%s -> %s), %zu estimation record%s, %zu targets from sample %zu, %zu lags at %g Hz, "
           "periodic part: %s (%zu harmonics up to %g Hz, removed %s)\n", c.model, c.incol, c.outcol, n_est,
           n_est == 1 ? "" : "s", st.n, t0 + 1, c.lags, rate, how, n_harm, c.fmax,
           c.sequential ? "sequentially" : "jointly");
    printf("# metric\tvalue\n");
    printf("model\t%s\nestimate\t%s\ncriterion_choice\t%s\n", c.model, pc_sysid_name(which), pc_sysid_name(res.choice));
    printf("targets\t%zu\nfirst_target\t%zu\nperiodic_regressors\t%zu\n", st.n, t0 + 1, st.m);
    const double sh_tot = st.syy > 0 ? 1 - st.yy / st.syy : NAN;
    rf_row("periodic_share", sh_tot, "the output is constant");
    printf("tc_kernel\t%s\n", res.tc.kernel == PC_TC_KERNEL_FREE0 ? "free0" : "tc");
    printf("tc_c\t%.6g\ntc_lambda\t%.6g\n", res.tc.c, res.tc.lambda);
    if (res.tc.kernel == PC_TC_KERNEL_FREE0) printf("tc_eta\t%.6g\n", res.tc.eta);
    printf("tc_sigma2\t%.6g\ntc_df\t%.4f\ntc_neg2loglik\t%.10g\n", res.tc.sigma2, res.tc.df, res.tc.neg2ll);
    if (res.tc.at_bound) printf("# the marginal-likelihood optimum lies on the search box (pc_tc.h)\n");
    if (res.have[PC_SYSID_OE]) {
        printf("oe_nb\t%zu\noe_nf\t%zu\noe_tail\t%.3g\n", res.oe.nb, res.oe.nf, res.oe.tail);
        if (res.oe.tail > 1e-3)
            printf("# the output-error model's response beyond %zu lags carries %.1f %% of its energy, which "
                   "its criterion does not see: consider more --lags\n", c.lags, 100 * res.oe.tail);
    } else if (c.oe_max)
        printf("# oe: not fitted (%s)\n", pc_strerror(res.err[PC_SYSID_OE]));
    if (!res.have[PC_SYSID_FIR_LS]) printf("# fir-ls: not fitted (%s)\n", pc_strerror(res.err[PC_SYSID_FIR_LS]));
    for (int e = 0; e < PC_SYSID_N; e++) {
        if (!res.have[e]) continue;
        const char *nm = pc_sysid_name(e);
        printf("gcv_%s\t%.10g\nbic_%s\t%.10g\n", nm, res.gcv[e], nm, res.bic[e]);
        printf("share_%s\t%.6g\nshare_%s_lower\t%.6g\nshare_%s_upper\t%.6g\n", nm, res.share[e].point, nm,
               res.share[e].lower, nm, res.share[e].upper);
    }
    double gain = 0;
    for (size_t k = 0; k < qm; k++) gain += res.h[which][k];
    printf("h0\t%.6g\nstatic_gain\t%.6g\n", res.h[which][0], gain);
    printf("variance_share\t%.6g\nvariance_share_lower\t%.6g\nvariance_share_upper\t%.6g\n",
           res.share[which].point, res.share[which].lower, res.share[which].upper);
    /* Validation: the response fitted here on each validation record's own
     * statistics (its periodic part removed there). */
    double rss = 0, yy = 0;
    size_t nv = 0;
    for (size_t i = n_est; i < n_rec; i++) {
        size_t nh;
        double rv;
        const char *hw;
        record_stats(&c, &recs[i], t0, &one, &nh, &rv, &hw);
        if (rv != rate) pc_cli_die("%s: sampled at %g Hz, the estimation records at %g Hz", recs[i].path, rv, rate);
        rss += pc_fir_rss(&one, qm, res.h[which]), yy += one.yy, nv += one.n;
    }
    if (nv) {
        printf("validation_rmse\t%.10g\n", sqrt(rss / (double)nv));
        rf_row("validation_explained", yy > 0 ? 1 - rss / yy : NAN, "the validation output is periodic only");
    }
    pc_sysid_result_free(&res);
    pc_fir_stats_free(&st), pc_fir_stats_free(&one);
    for (size_t i = 0; i < n_rec; i++) pc_record_free(&recs[i]);
    free(recs);
    pc_cli_finish();
    return 0;
}
