/* response-estimation -- beyond the paper: how well one record identifies the
 * true response of the contact force to the irregularity, for each estimator
 * of src/sysid/pc_sysid.h, scored against the simulator's ground truth (the kernel
 * of eqs. (1)-(4) averaged over the span phases, h-bar, src/sim/pc_kernel.c).
 *
 * A record of length LEN is what `pcsim --duration LEN --seed S
 * --irregularity-amplitude A --noise L` writes: the irregularity from seed S's
 * stream (pc_data_irregularity), the force as the run with no irregularity
 * (pc_sim_run) plus the increment the irregularity causes (the deviation
 * system chained through the simulator's one-sample maps, pc_sim_sample_map,
 * from the deviation of pcsim's starting equilibrium; exact because RK4 is
 * linear in the state and u), the noise from seed S's noise stream
 * (pc_data_add_noise, relative form).  So a shorter record of a seed is the
 * start of a longer one, as with pcsim, and the cells of one seed share its
 * draws.  The estimators see the record as a user's pcfit would: 2 s of
 * warm-up, the periodic part removed jointly with the response on all
 * harmonics of 1 / (stiffness period) up to 20 Hz, 200 lags, least squares on
 * 50, the regularised FIR with zero static gain (kernel chosen by marginal
 * likelihood), output error up to nf = 6, BIC choice, 95 % variance-share
 * intervals from 2000 draws.  No setting depends on the truth or the cell.
 *
 * usage:
 *   response-estimation grid CONFIG LEN_S SEED_FIRST SEED_LAST CELLS OUT.tsv
 *       CONFIG: paper, or a parameter file (pcsim --params form)
 *       CELLS: all (noise 0, 0.01, 0.05 x amplitude 0.5, 2, 10 mm) or a list
 *       NOISE:AMP,...  -- one row per cell, seed and estimator
 *   response-estimation record CONFIG LEN_S SEED AMP NOISE OUT.tsv
 *       the record as the grid builds it (t_s u_mm fc_N fc_noisy_N), for the
 *       test against pcsim
 *   response-estimation summary TARGETS.tsv OTHER.par OUT.tsv TARGETS_OUT.tsv MACROS.tex FIG.tsv TABLE.tex RUNS.tsv...
 *       per cell and estimator: the median and 10-90 % range of the errors,
 *       the coverage and width of the share intervals; each target of
 *       TARGETS.tsv against the best estimator and the criterion's choice */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_fir.h"
#include "pc_harmonic.h"
#include "pc_io.h"
#include "pc_kernel.h"
#include "pc_lti.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_stream.h"
#include "pc_sysid.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    RATE = 100,        /* the paper's sampling rate (Hz) */
    SUBSTEPS = 100,    /* pcsim's RK4 sub-steps per sample */
    WARMUP = 200,      /* the first target: the 200 lags need 2 s; the warm-up rule may
                          move it later (pc_sysid_warmup) */
    LAGS = 200,        /* 2 s of response: the error is scored over these lags */
    LS_LAGS = 50,      /* the least-squares baseline (0.5 s) */
    TRUTH_LAGS = 1000, /* 10 s of h-bar for |H| (the slowest mode decays as e^{-2t}) */
    OE_MAX_NF = 6,
    N_DRAW = 2000,
    N_HYPER = 40,      /* hyper-parameter draws of the regularised FIR's interval */
    OE_HORIZON = 50 * 200, /* samples of the output-error response the warm-up rule reads */
    MAX_CELLS = 16
};
static const double F_MAX = 20.0;   /* Hz: the periodic harmonics and the |H| band */
static const double F_STEP = 0.05;  /* Hz: the |H| grid */
static const double LEVEL = 0.95;
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
static const double NOISES[3] = {0, 0.01, 0.05};
static const double AMPS[3] = {0.5, 2, 10};

/* The estimators scored, the fourth being the criterion's choice.
 * Diagnostics: choice-bic, the choice by BIC instead of the criterion (the
 * package's criterion before generalised cross-validation), on every record;
 * tc-seq, the regularised FIR with the periodic part removed from the output
 * before the fit (sequentially), on the 5 %, 0.5 mm cells; choice-w2, the
 * choice with the fixed 2 s warm-up instead of the warm-up rule, and
 * choice-ss, the choice on the same record without its start (the force
 * without irregularity taken from its periodic steady state, the increment
 * from rest), both on the 20 s noise-free 0.5 mm cell: what the start from
 * equilibrium leaves in the first targets. */
enum { E_LS = 0, E_TC = 1, E_OE = 2, E_CHOICE = 3, E_CHOICE_BIC = 4, E_TC_SEQ = 5, E_CHOICE_W2 = 6,
       E_CHOICE_SS = 7, N_EST = 8 };
static const char *const EST_NAME[N_EST] = {"fir-ls", "tc", "oe", "choice", "choice-bic", "tc-seq", "choice-w2",
                                            "choice-ss"};
/* Pre-roll of the steady-state baseline of choice-ss: at least this many
 * seconds, a whole number of stiffness periods (the start has decayed by
 * e^-29 on the second configuration's slowest mode). */
enum { PREROLL_S = 30 };

typedef struct {
    double noise, amp;
} cell_t;

/* ---- the configuration and its truth ---- */

typedef struct {
    pc_sim_params p;
    char name[64];         /* "paper", or the parameter file's base name */
    pc_kernel truth;       /* h-bar over TRUTH_LAGS lags */
    double hnorm;          /* ||h-bar|| over LAGS lags */
    size_t n_freq;         /* |H| grid 0 .. F_MAX */
    double *Hbar;          /* |H-bar| on it */
    double *cosk, *sink;   /* n_freq x LAGS: cos and sin of 2 pi f_i k / RATE */
    double Hnorm;
    double freqs[256];     /* periodic harmonics */
    size_t n_f;
    pc_kernel_phases ph;   /* the distinct phases of the sample grid */
    double *maps;          /* 42 per phase: Phi (36), Gamma (6) */
    double *kt;            /* k at each phase */
} config_t;

static void config_load(config_t *c, const char *spec)
{
    memset(c, 0, sizeof *c);
    pc_sim_params_default(&c->p);
    snprintf(c->name, sizeof c->name, "paper");
    if (strcmp(spec, "paper")) {
        char err[512];
        if (pc_sim_params_read(spec, &c->p, err, sizeof err)) pc_cli_die("%s", err);
        const char *b = strrchr(spec, '/');
        snprintf(c->name, sizeof c->name, "%s", b ? b + 1 : spec);
        char *dot = strrchr(c->name, '.');
        if (dot && dot != c->name) *dot = '\0';
    }
    const char *why;
    if (pc_sim_params_check(&c->p, &why)) pc_cli_die("%s: %s", spec, why);
    if (pc_kernel_plan(&c->p, RATE, 0, PC_KERNEL_MAX_PHASES, &c->ph) || !c->ph.on_grid)
        pc_cli_die("%s: the stiffness period is not a whole number of samples over a few periods", spec);
    if (pc_kernel_compute(&c->p, &c->ph, RATE, SUBSTEPS, TRUTH_LAGS, 0, &c->truth))
        pc_cli_die("%s: the ground truth failed", spec);
    double s = 0;
    for (size_t l = 0; l < LAGS; l++) s += c->truth.mean[l] * c->truth.mean[l];
    c->hnorm = sqrt(s);
    c->n_freq = (size_t)floor(F_MAX / F_STEP + 0.5) + 1;
    c->Hbar = malloc(c->n_freq * sizeof *c->Hbar);
    if (!c->Hbar) pc_cli_die("out of memory");
    s = 0;
    for (size_t i = 0; i < c->n_freq; i++) {
        double re, im;
        pc_sysid_fir_freqresp(c->truth.mean, TRUTH_LAGS, i * F_STEP / RATE, &re, &im);
        c->Hbar[i] = hypot(re, im);
        s += c->Hbar[i] * c->Hbar[i];
    }
    c->Hnorm = sqrt(s);
    c->cosk = malloc(c->n_freq * LAGS * sizeof *c->cosk);
    c->sink = malloc(c->n_freq * LAGS * sizeof *c->sink);
    if (!c->cosk || !c->sink) pc_cli_die("out of memory");
    for (size_t i = 0; i < c->n_freq; i++)
        for (size_t k = 0; k < LAGS; k++) {
            double ph = 2 * M_PI * fmod(i * F_STEP / RATE * (double)k, 1.0);
            c->cosk[i * LAGS + k] = cos(ph), c->sink[i * LAGS + k] = sin(ph);
        }
    const double f0 = 1.0 / c->ph.period_s;
    if (pc_harmonic_freqs(&f0, 1, F_MAX, RATE, c->freqs, 256, &c->n_f))
        pc_cli_die("%s: too many periodic harmonics", spec);
    const size_t np = c->ph.n;
    c->maps = malloc(np * 42 * sizeof *c->maps);
    c->kt = malloc(np * sizeof *c->kt);
    if (!c->maps || !c->kt) pc_cli_die("out of memory");
    for (size_t j = 0; j < np; j++) {
        const double t0 = pc_kernel_phase_time(&c->ph, RATE, j);
        if (pc_sim_sample_map(&c->p, t0, RATE, SUBSTEPS, c->maps + 42 * j, c->maps + 42 * j + 36))
            pc_cli_die("the one-sample map failed");
        c->kt[j] = pc_sim_stiffness(&c->p, t0);
    }
}

static void config_free(config_t *c)
{
    pc_kernel_free(&c->truth);
    free(c->Hbar), free(c->maps), free(c->kt), free(c->cosk), free(c->sink);
}

/* The force increment dF (N) the irregularity u_m (m) causes in a pcsim run:
 * the deviation system from the difference between pcsim's starting
 * equilibrium (which depends on u[0]: z = F/k - u[0], ...) and the run
 * without irregularity, chained through the one-sample maps. */
static void increment_from(const config_t *c, const double *u_m, size_t n, const double *x0, double *dF)
{
    double x[6], y[6];
    memcpy(x, x0, sizeof x);
    const size_t np = c->ph.n;
    for (size_t i = 0; i < n; i++) {
        const size_t ph = i % np;
        dF[i] = c->kt[ph] * (x[0] + u_m[i]);
        const double *Phi = c->maps + 42 * ph, *Gam = Phi + 36;
        for (int a = 0; a < 6; a++) {
            double s = Gam[a] * u_m[i];
            for (int b = 0; b < 6; b++) s += Phi[a * 6 + b] * x[b];
            y[a] = s;
        }
        memcpy(x, y, sizeof x);
    }
}

static void increment(const config_t *c, const double *u_m, size_t n, double *dF)
{
    const double x0[6] = {-u_m[0], -u_m[0], -u_m[0], 0, 0, 0};
    increment_from(c, u_m, n, x0, dF);
}

/* ---- one record, every estimator ---- */

typedef struct {
    double rel, freq, lo, point, hi;
} score_t;

static double rel_err(const config_t *c, const double *h, size_t q)
{
    double s = 0;
    for (size_t l = 0; l < LAGS; l++) {
        double d = (l < q ? h[l] : 0.0) - c->truth.mean[l];
        s += d * d;
    }
    return sqrt(s) / c->hnorm;
}

/* The error of h by segment of lags: lag 0 (the instant gain, signed, relative
 * to the truth's), lags 1 .. SEG_LOBE (the lobe, 10-200 ms) and SEG_LOBE + 1 ..
 * LAGS - 1 (the tail, to 2 s), each relative to the truth's norm over the
 * same lags. */
#define SEG_LOBE 20
static void seg_err(const config_t *c, const double *h, size_t q, double *h0, double *lobe, double *tail)
{
    const double *m = c->truth.mean;
    double s[2] = {0, 0}, t[2] = {0, 0};
    for (size_t l = 1; l < LAGS; l++) {
        double d = (l < q ? h[l] : 0.0) - m[l];
        int k = l > SEG_LOBE;
        s[k] += d * d, t[k] += m[l] * m[l];
    }
    *h0 = (h[0] - m[0]) / m[0];
    *lobe = sqrt(s[0] / t[0]), *tail = sqrt(s[1] / t[1]);
}

static double freq_err(const config_t *c, const double *h, size_t q, const pc_oe_model *oe)
{
    double s = 0;
    for (size_t i = 0; i < c->n_freq; i++) {
        double re = 0, im = 0;
        if (oe) pc_oe_freqresp(oe, i * F_STEP / RATE, &re, &im);
        else
            for (size_t k = 0; k < q; k++) /* the FIR's DTFT from the tables */
                re += h[k] * c->cosk[i * LAGS + k], im -= h[k] * c->sink[i * LAGS + k];
        double d = hypot(re, im) - c->Hbar[i];
        s += d * d;
    }
    return sqrt(s) / c->Hnorm;
}

static void write_header(FILE *fp)
{
    fprintf(fp, "# config\tlen_s\tnoise\tamp_mm\tseed\testimator\trel_err\tfreq_err\tshare_lo\t"
                "share\tshare_hi\tshare_true\tchosen\ttc_kernel\ttc_lambda\ttc_df\toe_nb\toe_nf\twarmup_s\t"
                "h0_err\tlobe_err\ttail_err\n");
}

/* One row: estimator name, the model `which` of r scored on the record. */
static void write_row(FILE *out, const config_t *c, double len, const cell_t *cl, uint64_t seed,
                      const char *name, const pc_sysid_result *r, int which, int chosen, double share_true,
                      size_t t0)
{
    const size_t q = which == PC_SYSID_FIR_LS ? LS_LAGS : LAGS;
    const pc_sysid_share *sh = &r->share[which];
    double e0, e1, e2;
    seg_err(c, r->h[which], q, &e0, &e1, &e2);
    fprintf(out, "%s\t%g\t%g\t%g\t%llu\t%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%s\t%s\t%.6g\t%.4g\t%zu\t%zu\t%g\t%.6g\t%.6g\t%.6g\n",
            c->name, len, cl->noise, cl->amp, (unsigned long long)seed, name, rel_err(c, r->h[which], q),
            freq_err(c, r->h[which], q, which == PC_SYSID_OE ? &r->oe : NULL), sh->lower, sh->point, sh->upper,
            share_true, pc_sysid_name(chosen), r->tc.kernel == PC_TC_KERNEL_FREE0 ? "free0" : "tc",
            r->tc.lambda, r->tc.df, r->have[PC_SYSID_OE] ? r->oe.nb : 0, r->have[PC_SYSID_OE] ? r->oe.nf : 0,
            (double)t0 / RATE, e0, e1, e2);
}

/* The true share over the targets t0 .. n-1: the variance of the exact
 * increment over the output's (st's syy). */
static double true_share(const double *dF, size_t n, size_t t0, const pc_fir_stats *st)
{
    double m = 0, v = 0;
    for (size_t t = t0; t < n; t++) m += dF[t];
    m /= (double)(n - t0);
    for (size_t t = t0; t < n; t++) v += (dF[t] - m) * (dF[t] - m);
    return v / st->syy;
}

/* The statistics from t0 and every estimator on them. */
static void fit(const config_t *c, const double *u_mm, const double *y, size_t n, size_t t0, int mode,
                const pc_sysid_options *o, uint64_t seed, pc_fir_stats *st, pc_sysid_result *r)
{
    int rc = pc_fir_stats_compute(u_mm, y, n, t0, c->freqs, c->n_f, RATE, mode, st);
    if (rc) pc_cli_die("statistics failed: %s", pc_strerror(rc));
    rc = pc_sysid_estimate(st, o, r);
    if (rc) pc_cli_die("seed %llu: the regularised FIR failed: %s", (unsigned long long)seed, pc_strerror(rc));
}

/* The warm-up rule's next first target after a fit (at most half the record). */
static size_t next_warmup(const pc_sysid_result *r, size_t n)
{
    size_t w = 0;
    if (pc_sysid_warmup(r, r->choice, PC_SYSID_WARMUP_DECAY, OE_HORIZON, &w)) pc_cli_die("the warm-up rule failed");
    if (w < WARMUP) w = WARMUP;
    return w > n / 2 ? n / 2 : w;
}

/* Build the record (u_mm, y) of a cell from the shared baseline. */
static void make_record(const config_t *c, const double *y0, size_t n, uint64_t seed, double amp,
                        double noise, double *u_mm, double *u_m, double *dF, double *fc, double *y)
{
    pc_rng r;
    pc_rng_seed_stream(&r, seed, PC_STREAM_IRREGULARITY);
    pc_data_irregularity(&r, amp, n, u_mm);
    for (size_t i = 0; i < n; i++) u_m[i] = 1e-3 * u_mm[i];
    increment(c, u_m, n, dF);
    for (size_t i = 0; i < n; i++) fc[i] = y0[i] + dF[i];
    pc_rng_seed_stream(&r, seed, PC_STREAM_NOISE);
    if (pc_data_add_noise(&r, noise, PC_NOISE_RELATIVE, fc, n, y)) pc_cli_die("noise failed");
}

static size_t parse_cells(const char *spec, cell_t *cells)
{
    size_t n = 0;
    if (!strcmp(spec, "all")) {
        for (int a = 0; a < 3; a++)
            for (int k = 0; k < 3; k++) cells[n++] = (cell_t){NOISES[k], AMPS[a]};
        return n;
    }
    char buf[512];
    if (strlen(spec) >= sizeof buf) pc_cli_die("CELLS too long");
    strcpy(buf, spec);
    for (char *tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        char *colon = strchr(tok, ':');
        if (!colon || n == MAX_CELLS) pc_cli_die("CELLS: '%s' is not NOISE:AMP", tok);
        *colon = '\0';
        cells[n].noise = pc_cli_double("noise", tok);
        cells[n].amp = pc_cli_double("amplitude", colon + 1);
        n++;
    }
    return n;
}

static int grid_main(int argc, char **argv)
{
    if (argc != 8) pc_cli_die("usage: response-estimation grid CONFIG LEN_S SEED_FIRST SEED_LAST CELLS OUT.tsv");
    config_t c;
    config_load(&c, argv[2]);
    const double len = pc_cli_double("LEN_S", argv[3]);
    const uint64_t s1 = pc_cli_u64("SEED_FIRST", argv[4]), s2 = pc_cli_u64("SEED_LAST", argv[5]);
    cell_t cells[MAX_CELLS];
    const size_t n_cells = parse_cells(argv[6], cells);
    const size_t n = (size_t)floor(len * RATE + 0.5);
    if (n <= WARMUP + 2 * LAGS || s2 < s1) pc_cli_die("LEN_S or the seeds make no grid");
    double *zero = calloc(n, sizeof *zero), *y0 = malloc(n * sizeof *y0);
    double *u_mm = malloc(n * sizeof *u_mm), *u_m = malloc(n * sizeof *u_m), *dF = malloc(n * sizeof *dF);
    double *fc = malloc(n * sizeof *fc), *y = malloc(n * sizeof *y);
    if (!zero || !y0 || !u_mm || !u_m || !dF || !fc || !y) pc_cli_die("out of memory");
    if (pc_sim_run(&c.p, zero, n, RATE, SUBSTEPS, y0, NULL)) pc_cli_die("the baseline run failed");
    /* choice-ss's baseline: the run after a pre-roll of whole stiffness periods */
    double *y0ss = NULL;
    for (size_t ci = 0; ci < n_cells; ci++)
        if (cells[ci].noise == 0 && cells[ci].amp == 0.5 && len == 20 && !y0ss) {
            const size_t np = c.ph.n, pre = (PREROLL_S * RATE + np - 1) / np * np;
            double *z2 = calloc(pre + n, sizeof *z2), *y2 = malloc((pre + n) * sizeof *y2);
            y0ss = malloc(n * sizeof *y0ss);
            if (!z2 || !y2 || !y0ss) pc_cli_die("out of memory");
            if (pc_sim_run(&c.p, z2, pre + n, RATE, SUBSTEPS, y2, NULL)) pc_cli_die("the baseline run failed");
            memcpy(y0ss, y2 + pre, n * sizeof *y0ss);
            free(z2), free(y2);
        }
    pc_fir_stats st;
    pc_sysid_result res, seq;
    if (pc_fir_stats_init(&st, LAGS) || pc_sysid_result_init(&res, LAGS) || pc_sysid_result_init(&seq, LAGS))
        pc_cli_die("out of memory");
    pc_sysid_options opt;
    pc_sysid_options_default(&opt);
    opt.lags = LAGS, opt.ls_lags = LS_LAGS, opt.kernel = PC_TC_KERNEL_AUTO, opt.zero_gain = 1;
    opt.oe_max_nf = OE_MAX_NF, opt.n_draw = N_DRAW, opt.n_hyper = N_HYPER, opt.level = LEVEL;

    FILE *out = pc_cli_create(argv[7]);
    pc_io_provenance(out, "response-estimation");
    fprintf(out, "# config %s, %g s records (%zu samples), targets from sample %d or the warm-up rule's "
                 "(warmup_s), %d lags (least squares %d), %zu periodic harmonics of %.6g Hz up to %g Hz, "
                 "truth over %zu phases\n",
            c.name, len, n, WARMUP + 1, LAGS, LS_LAGS, c.n_f, 1.0 / c.ph.period_s, F_MAX, c.ph.n);
    write_header(out);
    for (uint64_t seed = s1; seed <= s2; seed++) {
        for (size_t ci = 0; ci < n_cells; ci++) {
            const cell_t *cl = &cells[ci];
            make_record(&c, y0, n, seed, cl->amp, cl->noise, u_mm, u_m, dF, fc, y);
            opt.seed = seed;
            /* The warm-up rule: from the lags' 2 s, then from the decay of the
             * chosen model's response, refitted and repeated once. */
            size_t t0 = WARMUP;
            fit(&c, u_mm, y, n, t0, PC_FIR_JOINT, &opt, seed, &st, &res);
            if (cl->noise == 0 && cl->amp == 0.5 && len == 20)
                write_row(out, &c, len, cl, seed, EST_NAME[E_CHOICE_W2], &res, res.choice, res.choice,
                          true_share(dF, n, t0, &st), t0);
            for (int it = 0; it < 2; it++) {
                const size_t w = next_warmup(&res, n);
                if (w <= t0) break;
                t0 = w;
                fit(&c, u_mm, y, n, t0, PC_FIR_JOINT, &opt, seed, &st, &res);
            }
            const double share_true = true_share(dF, n, t0, &st);
            for (int e = 0; e <= E_CHOICE_BIC; e++) {
                const int bic_oe = res.have[PC_SYSID_OE] && res.bic[PC_SYSID_OE] < res.bic[PC_SYSID_TC];
                const int which = e == E_CHOICE ? res.choice : e == E_CHOICE_BIC ? (bic_oe ? PC_SYSID_OE : PC_SYSID_TC) : e;
                if (!res.have[which]) {
                    fprintf(out, "# %s %g %g %g %llu %s: not fitted (%s)\n", c.name, len, cl->noise, cl->amp,
                            (unsigned long long)seed, EST_NAME[e], pc_strerror(res.err[which]));
                    continue;
                }
                write_row(out, &c, len, cl, seed, EST_NAME[e], &res, which, e == E_CHOICE_BIC ? which : res.choice,
                          share_true, t0);
            }
            if (cl->noise == 0 && cl->amp == 0.5 && len == 20) {
                /* The record without its start: the steady-state baseline
                 * (the phase of sample 0 unchanged), the increment from rest. */
                double x0[6] = {0};
                increment_from(&c, u_m, n, x0, dF);
                for (size_t i = 0; i < n; i++) fc[i] = y0ss[i] + dF[i];
                pc_rng r;
                pc_rng_seed_stream(&r, seed, PC_STREAM_NOISE);
                if (pc_data_add_noise(&r, cl->noise, PC_NOISE_RELATIVE, fc, n, y)) pc_cli_die("noise failed");
                fit(&c, u_mm, y, n, WARMUP, PC_FIR_JOINT, &opt, seed, &st, &seq);
                write_row(out, &c, len, cl, seed, EST_NAME[E_CHOICE_SS], &seq, seq.choice, seq.choice,
                          true_share(dF, n, WARMUP, &st), WARMUP);
            }
            if (cl->noise == 0.05 && cl->amp == 0.5) {
                /* The same regularised FIR on sequential statistics. */
                pc_sysid_options os = opt;
                os.ls_lags = 0, os.oe_max_nf = 0, os.n_draw = 0; /* its point estimate only */
                fit(&c, u_mm, y, n, t0, PC_FIR_SEQUENTIAL, &os, seed, &st, &seq);
                write_row(out, &c, len, cl, seed, EST_NAME[E_TC_SEQ], &seq, PC_SYSID_TC, PC_SYSID_TC, share_true, t0);
            }
        }
    }
    pc_fir_stats_free(&st);
    pc_sysid_result_free(&res);
    pc_sysid_result_free(&seq);
    free(zero), free(y0), free(y0ss), free(u_mm), free(u_m), free(dF), free(fc), free(y);
    config_free(&c);
    pc_cli_finish();
    return 0;
}

static int record_main(int argc, char **argv)
{
    if (argc != 8) pc_cli_die("usage: response-estimation record CONFIG LEN_S SEED AMP NOISE OUT.tsv");
    config_t c;
    config_load(&c, argv[2]);
    const size_t n = (size_t)floor(pc_cli_double("LEN_S", argv[3]) * RATE + 0.5);
    const uint64_t seed = pc_cli_u64("SEED", argv[4]);
    const double amp = pc_cli_double("AMP", argv[5]), noise = pc_cli_double("NOISE", argv[6]);
    double *zero = calloc(n, sizeof *zero), *y0 = malloc(n * sizeof *y0);
    double *u_mm = malloc(n * sizeof *u_mm), *u_m = malloc(n * sizeof *u_m), *dF = malloc(n * sizeof *dF);
    double *fc = malloc(n * sizeof *fc), *y = malloc(n * sizeof *y);
    if (!n || !zero || !y0 || !u_mm || !u_m || !dF || !fc || !y) pc_cli_die("out of memory");
    if (pc_sim_run(&c.p, zero, n, RATE, SUBSTEPS, y0, NULL)) pc_cli_die("the baseline run failed");
    make_record(&c, y0, n, seed, amp, noise, u_mm, u_m, dF, fc, y);
    FILE *out = pc_cli_create(argv[7]);
    fprintf(out, "# t_s\tu_mm\tfc_N\tfc_noisy_N\n");
    for (size_t i = 0; i < n; i++)
        fprintf(out, "%.6f\t%.9g\t%.10g\t%.10g\n", (double)i / RATE, u_mm[i], fc[i], y[i]);
    free(zero), free(y0), free(u_mm), free(u_m), free(dF), free(fc), free(y);
    config_free(&c);
    pc_cli_finish();
    return 0;
}

/* ---- summary ---- */

typedef struct {
    char config[160], est[16];
    double len, noise, amp, rel, freq, lo, share, hi, truth, warmup, h0, lobe, tail;
    int oe_chosen, free0, oe_nf;
} row_t;

static int cmp_row(const void *a, const void *b)
{
    const row_t *x = a, *y = b;
    int c = strcmp(x->config, y->config);
    if (c) return c;
    if (x->len != y->len) return x->len < y->len ? -1 : 1;
    if (x->noise != y->noise) return x->noise < y->noise ? -1 : 1;
    if (x->amp != y->amp) return x->amp < y->amp ? -1 : 1;
    int ex = 0, ey = 0;
    for (int e = 0; e < N_EST; e++) ex += e * !strcmp(x->est, EST_NAME[e]), ey += e * !strcmp(y->est, EST_NAME[e]);
    return ex - ey;
}

static int same_group(const row_t *a, const row_t *b)
{
    return !strcmp(a->config, b->config) && a->len == b->len && a->noise == b->noise &&
           a->amp == b->amp && !strcmp(a->est, b->est);
}

static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Quantile (type 7) of x[n], sorted in place. */
static double quant(double *x, size_t n, double pr)
{
    qsort(x, n, sizeof *x, cmp_dbl);
    double pos = pr * (double)(n - 1);
    size_t i = (size_t)floor(pos);
    if (i + 1 >= n) return x[n - 1];
    return x[i] + (pos - (double)i) * (x[i + 1] - x[i]);
}

/* One cell and estimator. */
typedef struct {
    char config[160], est[16];
    double len, noise, amp;
    size_t n, n_cover, n_oe, n_free0, n_first;
    double rel_med, rel_q10, rel_q90, freq_med, freq_q10, freq_q90, width_med, truth_med, cover;
    double spread, post_sd;  /* sd over seeds of the share's point; median (hi - lo) / (2 z) */
    double z_rms, z_mean;    /* rms and mean over seeds of (point - truth) / ((hi - lo) / (2 z)) */
    size_t n_above;          /* seeds whose truth lies above the interval */
    double warm_med, warm_max; /* the warm-up (s): median and largest */
    double h0_sd, h0_absmed;   /* lag 0's relative error: rms over seeds, median of |.| */
    double lobe_med, tail_med; /* the lobe's and the tail's relative errors: medians */
} group_t;

static group_t *find_group(group_t *g, size_t ng, const char *config, double len, double noise,
                           double amp, const char *est)
{
    for (size_t i = 0; i < ng; i++)
        if (!strcmp(g[i].config, config) && g[i].len == len && g[i].noise == noise && g[i].amp == amp &&
            !strcmp(g[i].est, est))
            return &g[i];
    return NULL;
}

/* The cells of the report's table (results/response-estimation-table.tex). */
typedef struct {
    double len, noise, amp;
    const char *label, *tex;
} table_cell;
static const table_cell TABLE_CELLS[] = {
    {20, 0.05, 0.5, "20 s, 5 \\%, 0.5 mm (the paper's record)", "PaperCell"},
    {100, 0.05, 0.5, "100 s, 5 \\%, 0.5 mm", "HundredFive"},
    {600, 0.05, 0.5, "600 s, 5 \\%, 0.5 mm", "SixHundredFive"},
    {600, 0.01, 0.5, "600 s, 1 \\%, 0.5 mm", "SixHundredOne"},
    {20, 0.05, 10, "20 s, 5 \\%, 10 mm", "TwentyTenMm"},
    {20, 0, 0.5, "20 s, noise-free, 0.5 mm", "NoiseFree"},
};
enum { N_TABLE = sizeof TABLE_CELLS / sizeof TABLE_CELLS[0] };

/* "median (q10--q90)" of the relative error into buf. */
static const char *med_range(const group_t *G, char *buf, size_t cap)
{
    if (!G) snprintf(buf, cap, "--");
    else snprintf(buf, cap, "%.3f (%.3f--%.3f)", G->rel_med, G->rel_q10, G->rel_q90);
    return buf;
}

/* The body rows of the report's table: per configuration and cell, the
 * seeds, each estimator's median relative error with its 10-90 % range, the
 * choice's |H| error and its share interval's coverage. */
static void write_table(const char *path, group_t *g, size_t ng)
{
    FILE *fp = pc_cli_create(path);
    fprintf(fp, "%% generated by experiments/response-estimation (summary): the body rows of a booktabs "
                "table with the columns\n%% cell & seeds & FIR-LS (50 lags) & TC & OE & the criterion's "
                "choice & the choice's |H| error & the choice's share-interval coverage (%%)\n%% "
                "(errors: median relative error over lags 0-2 s, 10-90 %% range in parentheses; |H|: "
                "the median relative error over 0-20 Hz)\n");
    static const char *const CFG[2] = {"paper", "other"};
    static const char *const CFG_LABEL[2] = {"the paper's pantograph and catenary",
                                             "the second configuration (\\texttt{other.par})"};
    for (int k = 0; k < 2; k++) {
        if (k) fprintf(fp, "\\midrule\n");
        fprintf(fp, "\\multicolumn{8}{@{}l}{\\emph{%s}}\\\\\n", CFG_LABEL[k]);
        for (int t = 0; t < N_TABLE; t++) {
            const table_cell *c = &TABLE_CELLS[t];
            const group_t *G[4];
            for (int e = 0; e <= E_CHOICE; e++) G[e] = find_group(g, ng, CFG[k], c->len, c->noise, c->amp, EST_NAME[e]);
            if (!G[E_CHOICE]) pc_cli_die("table: no cell %s %g s %g %g mm in the runs", CFG[k], c->len, c->noise, c->amp);
            char b[4][64];
            fputs(c->label, fp);
            fprintf(fp, " & %zu & %s & %s & %s & %s & %.3f & %.0f\\\\\n", G[E_CHOICE]->n, med_range(G[0], b[0], 64),
                    med_range(G[1], b[1], 64), med_range(G[2], b[2], 64), med_range(G[3], b[3], 64),
                    G[E_CHOICE]->freq_med, 100 * G[E_CHOICE]->cover);
        }
    }
}

/* A field that is a number or "nan" (an estimate without an interval). */
static double double_or_nan(const char *name, const char *v)
{
    return !strcmp(v, "nan") ? NAN : pc_cli_double(name, v);
}

static int summary_main(int argc, char **argv)
{
    if (argc < 10)
        pc_cli_die("usage: response-estimation summary TARGETS.tsv OTHER.par OUT.tsv TARGETS_OUT.tsv MACROS.tex FIG.tsv TABLE.tex RUNS.tsv...");
    size_t cap = 4096, nr = 0;
    row_t *rows = malloc(cap * sizeof *rows);
    if (!rows) pc_cli_die("out of memory");
    for (int a = 9; a < argc; a++) {
        FILE *fp = fopen(argv[a], "r");
        if (!fp) pc_cli_die("%s: cannot open", argv[a]);
        char line[4096];
        size_t ln = 0;
        while (fgets(line, sizeof line, fp)) {
            ln++;
            if (line[0] == '#' || line[0] == '\n') continue;
            char *f[23];
            if (pc_cli_split_tabs(line, f, 23) != 22) pc_cli_die("%s: line %zu: expected 22 fields", argv[a], ln);
            if (nr == cap) {
                row_t *t = realloc(rows, 2 * cap * sizeof *rows);
                if (!t) pc_cli_die("out of memory");
                rows = t, cap *= 2;
            }
            row_t *r = &rows[nr++];
            snprintf(r->config, sizeof r->config, "%s", f[0]);
            snprintf(r->est, sizeof r->est, "%s", f[5]);
            r->len = pc_cli_double("len", f[1]), r->noise = pc_cli_double("noise", f[2]);
            r->amp = pc_cli_double("amp", f[3]), r->rel = pc_cli_double("rel_err", f[6]);
            r->freq = pc_cli_double("freq_err", f[7]), r->lo = double_or_nan("share_lo", f[8]);
            r->share = pc_cli_double("share", f[9]), r->hi = double_or_nan("share_hi", f[10]);
            r->truth = pc_cli_double("share_true", f[11]);
            r->oe_chosen = !strcmp(f[12], "oe"), r->free0 = !strcmp(f[13], "free0");
            r->oe_nf = (int)pc_cli_u64("oe_nf", f[17]);
            r->warmup = pc_cli_double("warmup_s", f[18]);
            r->h0 = pc_cli_double("h0_err", f[19]), r->lobe = pc_cli_double("lobe_err", f[20]);
            r->tail = pc_cli_double("tail_err", f[21]);
        }
        fclose(fp);
    }
    if (!nr) pc_cli_die("no runs");
    qsort(rows, nr, sizeof *rows, cmp_row);
    group_t *g = malloc(nr * sizeof *g);
    double *buf = malloc(nr * sizeof *buf);
    if (!g || !buf) pc_cli_die("out of memory");
    size_t ng = 0;
    for (size_t i = 0; i < nr;) {
        size_t j = i;
        while (j < nr && same_group(&rows[i], &rows[j])) j++;
        group_t *G = &g[ng++];
        memset(G, 0, sizeof *G);
        snprintf(G->config, sizeof G->config, "%s", rows[i].config);
        snprintf(G->est, sizeof G->est, "%s", rows[i].est);
        G->len = rows[i].len, G->noise = rows[i].noise, G->amp = rows[i].amp, G->n = j - i;
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].rel;
        G->rel_med = quant(buf, G->n, 0.5), G->rel_q10 = quant(buf, G->n, 0.1), G->rel_q90 = quant(buf, G->n, 0.9);
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].freq;
        G->freq_med = quant(buf, G->n, 0.5), G->freq_q10 = quant(buf, G->n, 0.1), G->freq_q90 = quant(buf, G->n, 0.9);
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].hi - rows[k].lo;
        G->width_med = quant(buf, G->n, 0.5);
        double ss = 0;
        for (size_t k = i; k < j; k++) buf[k - i] = fabs(rows[k].h0), ss += rows[k].h0 * rows[k].h0;
        G->h0_absmed = quant(buf, G->n, 0.5), G->h0_sd = sqrt(ss / (double)G->n);
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].lobe;
        G->lobe_med = quant(buf, G->n, 0.5);
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].tail;
        G->tail_med = quant(buf, G->n, 0.5);
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].truth;
        G->truth_med = quant(buf, G->n, 0.5);
        /* the spread of the point over the seeds against the intervals' own
         * scale: the half-width over the normal quantile of the level */
        double mu = 0, var = 0;
        for (size_t k = i; k < j; k++) mu += rows[k].share;
        mu /= (double)G->n;
        for (size_t k = i; k < j; k++) var += (rows[k].share - mu) * (rows[k].share - mu);
        G->spread = G->n > 1 ? sqrt(var / (double)(G->n - 1)) : NAN;
        for (size_t k = i; k < j; k++) buf[k - i] = (rows[k].hi - rows[k].lo) / (2 * 1.959963984540054);
        G->post_sd = quant(buf, G->n, 0.5);
        double zz = 0, zs = 0;
        for (size_t k = i; k < j; k++) {
            const double sdk = (rows[k].hi - rows[k].lo) / (2 * 1.959963984540054), z = (rows[k].share - rows[k].truth) / sdk;
            zz += z * z, zs += z;
            G->n_above += rows[k].truth > rows[k].hi;
        }
        G->z_rms = sqrt(zz / (double)G->n), G->z_mean = zs / (double)G->n;
        for (size_t k = i; k < j; k++) buf[k - i] = rows[k].warmup;
        G->warm_med = quant(buf, G->n, 0.5), G->warm_max = buf[G->n - 1];
        int have_int = 1;
        for (size_t k = i; k < j; k++) have_int &= !isnan(rows[k].lo);
        for (size_t k = i; k < j; k++) {
            G->n_cover += rows[k].lo <= rows[k].truth && rows[k].truth <= rows[k].hi;
            G->n_oe += rows[k].oe_chosen, G->n_free0 += rows[k].free0;
            G->n_first += rows[k].oe_nf == 1;
        }
        G->cover = have_int ? (double)G->n_cover / (double)G->n : NAN;
        i = j;
    }
    FILE *out = pc_cli_create(argv[4]);
    pc_io_provenance(out, "response-estimation summary");
    fprintf(out, "# per cell and estimator over its seeds: the relative error of the impulse response "
                 "over lags 0-2 s (median, 10 and 90 %% quantiles), of |H| over 0-%g Hz, and the 95 %% "
                 "variance-share interval's coverage of the true share and median width; n_oe: records "
                 "on which the criterion chose the output-error model; n_free0: on which the marginal "
                 "likelihood freed lag 0; share_spread: the sd over seeds of the share's point, "
                 "share_sd_median: the median of the intervals' half-width over 1.96; n_oe_first_order: "
                 "records whose output-error model has one pole; share_z_rms: the rms over seeds of "
                 "(point - truth) / (half-width / 1.96), about 1 for calibrated intervals; warmup: the "
                 "warm-up rule's first target (s), median and largest; choice-bic: the choice by BIC; "
                 "tc-seq: the periodic part removed sequentially; choice-w2: the choice with the fixed 2 s "
                 "warm-up; choice-ss: the choice on the record without its start\n", F_MAX);
    fprintf(out, "# config\tlen_s\tnoise\tamp_mm\testimator\tn\trel_median\trel_q10\trel_q90\t"
                 "freq_median\tfreq_q10\tfreq_q90\tn_cover\tcoverage\twidth_median\tshare_true_median\t"
                 "n_oe\tn_free0\tshare_spread\tshare_sd_median\tn_oe_first_order\tshare_z_rms\tshare_z_mean\t"
                 "n_truth_above\twarmup_median_s\twarmup_max_s\n");
    for (size_t i = 0; i < ng; i++) {
        const group_t *G = &g[i];
        fprintf(out, "%s\t%g\t%g\t%g\t%s\t%zu\t%.5g\t%.5g\t%.5g\t%.5g\t%.5g\t%.5g\t%zu\t%.4g\t%.5g\t%.5g\t%zu\t%zu\t%.5g\t%.5g\t%zu\t%.3f\t%.3f\t%zu\t%g\t%g\n",
                G->config, G->len, G->noise, G->amp, G->est, G->n, G->rel_med, G->rel_q10, G->rel_q90,
                G->freq_med, G->freq_q10, G->freq_q90, G->n_cover, G->cover, G->width_med, G->truth_med,
                G->n_oe, G->n_free0, G->spread, G->post_sd, G->n_first, G->z_rms, G->z_mean, G->n_above,
                G->warm_med, G->warm_max);
    }
    /* The figure's table: one block per noise level and estimator (gnuplot
     * index = 4 noise + estimator), the paper's pantograph at 0.5 mm. */
    FILE *fig = pc_cli_create(argv[5 + 2]);
    pc_io_provenance(fig, "response-estimation summary");
    fprintf(fig, "# blocks: noise 0, 0.01, 0.05 x estimator fir-ls, tc, oe, choice (index 4 k + e); "
                 "the paper's configuration at 0.5 mm\n# len_s\trel_median\trel_q10\trel_q90\n");
    for (int k = 0; k < 3; k++)
        for (int e = 0; e <= E_CHOICE; e++) {
            fprintf(fig, "# noise %g, %s\n", NOISES[k], EST_NAME[e]);
            for (int l = 0; l < 3; l++) {
                static const double LENS[3] = {20, 100, 600};
                const group_t *G = find_group(g, ng, "paper", LENS[l], NOISES[k], 0.5, EST_NAME[e]);
                if (G) fprintf(fig, "%g\t%.5g\t%.5g\t%.5g\n", G->len, G->rel_med, G->rel_q10, G->rel_q90);
            }
            fprintf(fig, "\n\n");
        }
    /* Targets: name config len noise amp metric bound expected macro */
    FILE *tf = fopen(argv[2], "r");
    if (!tf) pc_cli_die("%s: cannot open", argv[2]);
    FILE *to = pc_cli_create(argv[5]), *mac = pc_cli_create(argv[6]);
    pc_io_provenance(to, "response-estimation summary");
    fprintf(to, "# each target of %s: the best estimator's value (smallest error, or for coverage "
                "the criterion's choice) and the criterion's choice's; met: the best value satisfies "
                "the bound\n# name\tmetric\tbound\tbest_estimator\tbest\tchoice\tn_seeds\tmet\texpected\n", argv[2]);
    fprintf(mac, "%% generated by experiments/response-estimation (summary)\n");
    char line[2048];
    size_t ln = 0, n_met = 0, n_t = 0;
    while (fgets(line, sizeof line, tf)) {
        ln++;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[12];
        if (pc_cli_split_tabs(line, f, 12) != 9) pc_cli_die("%s: line %zu: expected 9 fields", argv[2], ln);
        const char *name = f[0], *config = f[1], *metric = f[5], *expected = f[7], *macro = f[8];
        const double len = pc_cli_double("len", f[2]), noise = pc_cli_double("noise", f[3]);
        const double amp = pc_cli_double("amp", f[4]), bound = pc_cli_double("bound", f[6]);
        const int cov = !strcmp(metric, "coverage");
        if (!cov && strcmp(metric, "rel_median") && strcmp(metric, "freq_median"))
            pc_cli_die("%s: line %zu: unknown metric '%s'", argv[2], ln, metric);
        double best = INFINITY, choice = NAN;
        const char *best_est = "";
        size_t n_seeds = 0;
        for (int e = 0; e < N_EST; e++) {
            const group_t *G = find_group(g, ng, config, len, noise, amp, EST_NAME[e]);
            if (!G) continue;
            const double v = cov ? G->cover : !strcmp(metric, "rel_median") ? G->rel_med : G->freq_med;
            if (e == E_CHOICE) choice = v, n_seeds = G->n;
            if (!cov && e <= E_CHOICE && e != E_LS && v < best) best = v, best_est = EST_NAME[e];
        }
        if (cov) best = choice, best_est = "choice";
        if (!n_seeds) pc_cli_die("target %s: no such cell in the runs", name);
        const int met = cov ? best >= bound : best <= bound;
        n_met += met, n_t++;
        fprintf(to, "%s\t%s\t%g\t%s\t%.4g\t%.4g\t%zu\t%s\t%s\n", name, metric, bound, best_est, best,
                choice, n_seeds, met ? "yes" : "no", expected);
        char mn[96];
        snprintf(mn, sizeof mn, "RE%sBest", macro);
        pc_io_macrof(mac, mn, cov ? "%.0f" : "%.3f", cov ? 100 * best : best);
        snprintf(mn, sizeof mn, "RE%sChoice", macro);
        pc_io_macrof(mac, mn, cov ? "%.0f" : "%.3f", cov ? 100 * choice : choice);
        snprintf(mn, sizeof mn, "RE%sEstimator", macro);
        pc_io_macro(mac, mn, best_est);
        snprintf(mn, sizeof mn, "RE%sBound", macro);
        pc_io_macrof(mac, mn, cov ? "%.0f" : "%g", cov ? 100 * bound : bound);
        snprintf(mn, sizeof mn, "RE%sMet", macro);
        pc_io_macro(mac, mn, met ? "met" : "not met");
    }
    fclose(tf);
    pc_io_macrof(mac, "RETargetsMet", "%zu", n_met);
    pc_io_macrof(mac, "RETargets", "%zu", n_t);
    /* The paper's cell, every estimator. */
    /* Joint against sequential removal of the periodic part (the regularised
     * FIR), at 5 %, 0.5 mm. */
    static const double SEQ_LEN[3] = {20, 100, 600};
    static const char *const SEQ_TEX[3] = {"Twenty", "Hundred", "SixHundred"};
    for (int k = 0; k < 3; k++) {
        const group_t *J = find_group(g, ng, "paper", SEQ_LEN[k], 0.05, 0.5, "tc");
        const group_t *Q = find_group(g, ng, "paper", SEQ_LEN[k], 0.05, 0.5, "tc-seq");
        if (!J || !Q) continue;
        char mn[64];
        snprintf(mn, sizeof mn, "REJoint%s", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%.3f", J->rel_med);
        snprintf(mn, sizeof mn, "RESequential%s", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%.3f", Q->rel_med);
    }
    static const char *const TEX[N_EST] = {"LS", "TC", "OE", "Choice", "ChoiceBIC", "TCSeq", "ChoiceWarmTwo",
                                           "ChoiceSteady"};
    for (int e = 0; e < N_EST; e++) {
        const group_t *G = find_group(g, ng, "paper", 20, 0.05, 0.5, EST_NAME[e]);
        if (!G) continue;
        char mn[64];
        snprintf(mn, sizeof mn, "REPaper%sMedian", TEX[e]);
        pc_io_macrof(mac, mn, "%.3f", G->rel_med);
        snprintf(mn, sizeof mn, "REPaper%sQten", TEX[e]);
        pc_io_macrof(mac, mn, "%.3f", G->rel_q10);
        snprintf(mn, sizeof mn, "REPaper%sQninety", TEX[e]);
        pc_io_macrof(mac, mn, "%.3f", G->rel_q90);
        snprintf(mn, sizeof mn, "REPaper%sSeeds", TEX[e]);
        pc_io_macrof(mac, mn, "%zu", G->n);
        if (e == E_CHOICE) pc_io_macrof(mac, "REPaperChoiceOE", "%zu", G->n_oe);
        if (e == E_TC) pc_io_macrof(mac, "REPaperTCFreeZero", "%zu", G->n_free0);
        if (e == E_TC) pc_io_macrof(mac, "REPaperShareTruePct", "%.2f", 100 * G->truth_med);
    }
    /* The criterion's choice by segment of lags (lag 0, the lobe to 200 ms, the
     * tail to 2 s), in every cell of the table, the paper's configuration. */
    for (size_t k = 0; k < sizeof TABLE_CELLS / sizeof *TABLE_CELLS; k++) {
        const table_cell *T = &TABLE_CELLS[k];
        const group_t *G = find_group(g, ng, "paper", T->len, T->noise, T->amp, "choice");
        if (!G) continue;
        char mn[64];
        snprintf(mn, sizeof mn, "RE%sHZeroRmsPct", T->tex);
        pc_io_macrof(mac, mn, "%.0f", 100 * G->h0_sd);
        snprintf(mn, sizeof mn, "RE%sHZeroMedPct", T->tex);
        pc_io_macrof(mac, mn, "%.0f", 100 * G->h0_absmed);
        snprintf(mn, sizeof mn, "RE%sLobeMedian", T->tex);
        pc_io_macrof(mac, mn, "%.2f", G->lobe_med);
        snprintf(mn, sizeof mn, "RE%sTailMedian", T->tex);
        pc_io_macrof(mac, mn, "%.2f", G->tail_med);
    }
    pc_io_macrof(mac, "RELobeEndMs", "%d", SEG_LOBE * 1000 / (int)RATE);
    pc_io_macrof(mac, "RELobeStartMs", "%d", 1000 / (int)RATE);
    pc_io_macrof(mac, "RETcLags", "%d", (int)LAGS);
    pc_io_macrof(mac, "RELsLags", "%d", (int)LS_LAGS);
    pc_io_macrof(mac, "REScoreS", "%g", (double)LAGS / RATE);
    /* The share intervals beyond the 5 %, 0.5 mm cells: the criterion's
     * choice on every noisy cell of the paper's configuration, the cell of
     * the lowest coverage and how many cells fall below 90 %. */
    {
        const group_t *W = NULL;
        size_t cells = 0, below = 0;
        for (size_t i = 0; i < ng; i++) {
            const group_t *G = &g[i];
            if (strcmp(G->config, "paper") || strcmp(G->est, "choice") || G->noise <= 0 || !G->n) continue;
            cells++;
            double cov = (double)G->n_cover / (double)G->n;
            below += cov < 0.9;
            if (!W || cov < (double)W->n_cover / (double)W->n) W = G;
        }
        if (W) {
            pc_io_macrof(mac, "RECoverNoisyCells", "%zu", cells);
            pc_io_macrof(mac, "RECoverBelowCells", "%zu", below);
            pc_io_macrof(mac, "RECoverWorstCount", "%zu", W->n_cover);
            pc_io_macrof(mac, "RECoverWorstSeeds", "%zu", W->n);
            pc_io_macrof(mac, "RECoverWorstCell", "%g\\,s, %g\\,\\%%, %g\\,mm", W->len, 100 * W->noise, W->amp);
        }
    }
    /* The share intervals' scale against the spread of the points, 5 %, 0.5 mm */
    for (int k = 0; k < 3; k++) {
        const group_t *G = find_group(g, ng, "paper", SEQ_LEN[k], 0.05, 0.5, "choice");
        if (!G) continue;
        char mn[64];
        snprintf(mn, sizeof mn, "REShareSpread%s", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%.2f", 100 * G->spread / G->truth_med);
        snprintf(mn, sizeof mn, "REShareSd%s", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%.2f", 100 * G->post_sd / G->truth_med);
        snprintf(mn, sizeof mn, "RECover%sCount", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%zu", G->n_cover);
        snprintf(mn, sizeof mn, "RECover%sSeeds", SEQ_TEX[k]);
        pc_io_macrof(mac, mn, "%zu", G->n);
    }
    /* The output-error orders at 5 %: records with a first-order denominator;
     * and the noise-free 20 s cell with the long warm-up */
    for (int k = 0; k < 2; k++)
        for (int l = 0; l < 3; l++) {
            const char *cf = k ? "other" : "paper";
            const group_t *G = find_group(g, ng, cf, SEQ_LEN[l], 0.05, 0.5, "oe");
            if (!G) continue;
            char mn[64];
            snprintf(mn, sizeof mn, "REFirstOrder%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n_first);
            snprintf(mn, sizeof mn, "REOE%s%sSeeds", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n);
        }
    /* The noise-free 20 s cell: the warm-up rule against the fixed 2 s */
    for (int k = 0; k < 2; k++) {
        const char *cf = k ? "other" : "paper";
        const group_t *G = find_group(g, ng, cf, 20, 0, 0.5, "choice-w2");
        const group_t *H = find_group(g, ng, cf, 20, 0, 0.5, "choice");
        if (!G || !H) continue;
        char mn[64];
        snprintf(mn, sizeof mn, "RENoiseFreeWarmTwo%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%.3f", G->rel_med);
        snprintf(mn, sizeof mn, "RENoiseFreeRule%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%.3f", H->rel_med);
        snprintf(mn, sizeof mn, "RENoiseFreeWarmup%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%.2f", H->warm_med);
        snprintf(mn, sizeof mn, "RENoiseFreeWarmupMax%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%.2f", H->warm_max);
        const group_t *S = find_group(g, ng, cf, 20, 0, 0.5, "choice-ss");
        if (S) {
            snprintf(mn, sizeof mn, "RENoiseFreeSteady%s", k ? "Other" : "Paper");
            pc_io_macrof(mac, mn, "%.3f", S->rel_med);
        }
    }
    {
        const group_t *G = find_group(g, ng, "other", 100, 0, 0.5, "choice");
        if (G) pc_io_macrof(mac, "RENoiseFreeHundredOther", "%.3f", G->rel_med);
    }
    /* The warm-up rule over every cell of a configuration: records whose
     * warm-up it moved beyond 2 s, and the largest */
    for (int k = 0; k < 2; k++) {
        const char *cf = k ? "other" : "paper";
        size_t moved = 0, all = 0;
        double wmax = 0;
        for (size_t i = 0; i < nr; i++)
            if (!strcmp(rows[i].config, cf) && !strcmp(rows[i].est, "choice")) {
                all++, moved += rows[i].warmup > WARMUP / (double)RATE + 1e-9;
                wmax = fmax(wmax, rows[i].warmup);
            }
        char mn[64];
        snprintf(mn, sizeof mn, "REWarmupMoved%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%zu", moved);
        snprintf(mn, sizeof mn, "REWarmupRecords%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%zu", all);
        snprintf(mn, sizeof mn, "REWarmupMax%s", k ? "Other" : "Paper");
        pc_io_macrof(mac, mn, "%.2f", wmax);
    }
    /* The criterion (GCV) against BIC on the cells of the table: the
     * choice's median error and how often each picks the output-error model */
    for (int k = 0; k < 2; k++)
        for (int t = 0; t < N_TABLE; t++) {
            const char *cf = k ? "other" : "paper";
            const table_cell *tc = &TABLE_CELLS[t];
            const group_t *G = find_group(g, ng, cf, tc->len, tc->noise, tc->amp, "choice");
            const group_t *B = find_group(g, ng, cf, tc->len, tc->noise, tc->amp, "choice-bic");
            if (!G || !B) continue;
            char mn[96];
            snprintf(mn, sizeof mn, "RE%s%sChoiceMedian", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%.3f", G->rel_med);
            snprintf(mn, sizeof mn, "RE%s%sChoiceOE", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%zu", G->n_oe);
            snprintf(mn, sizeof mn, "RE%s%sBICMedian", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%.3f", B->rel_med);
            snprintf(mn, sizeof mn, "RE%s%sBICOE", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%zu", B->n_oe);
            snprintf(mn, sizeof mn, "RE%s%sBICFreq", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%.3f", B->freq_med);
            snprintf(mn, sizeof mn, "RE%s%sChoiceFreq", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%.3f", G->freq_med);
            snprintf(mn, sizeof mn, "RE%s%sSeeds", k ? "Other" : "Paper", tc->tex);
            pc_io_macrof(mac, mn, "%zu", G->n);
        }
    /* Cells on which GCV's choice errs less than BIC's, more, or the same */
    {
        size_t better = 0, worse = 0, same = 0;
        for (size_t i = 0; i < ng; i++) {
            if (strcmp(g[i].est, "choice")) continue;
            const group_t *B = find_group(g, ng, g[i].config, g[i].len, g[i].noise, g[i].amp, "choice-bic");
            if (!B) continue;
            if (fabs(g[i].rel_med - B->rel_med) <= 1e-4 * B->rel_med) same++;
            else if (g[i].rel_med < B->rel_med) better++;
            else worse++;
        }
        pc_io_macrof(mac, "RECriterionBetterCells", "%zu", better);
        pc_io_macrof(mac, "RECriterionWorseCells", "%zu", worse);
        pc_io_macrof(mac, "RECriterionSameCells", "%zu", same);
        pc_io_macrof(mac, "RECriterionCells", "%zu", better + worse + same);
    }
    /* The calibration of the share intervals at 5 %, 0.5 mm */
    for (int k = 0; k < 2; k++)
        for (int l = 0; l < 3; l++) {
            const char *cf = k ? "other" : "paper";
            const group_t *G = find_group(g, ng, cf, SEQ_LEN[l], 0.05, 0.5, "choice");
            if (!G) continue;
            char mn[64];
            snprintf(mn, sizeof mn, "REZrms%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%.2f", G->z_rms);
            snprintf(mn, sizeof mn, "REZmean%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%.2f", G->z_mean);
            snprintf(mn, sizeof mn, "RETruthAbove%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n_above);
            snprintf(mn, sizeof mn, "REMisses%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n - G->n_cover);
            snprintf(mn, sizeof mn, "RECoverCount%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n_cover);
            snprintf(mn, sizeof mn, "RECoverSeeds%s%s", k ? "Other" : "Paper", SEQ_TEX[l]);
            pc_io_macrof(mac, mn, "%zu", G->n);
        }
    write_table(argv[8], g, ng);
    /* How often the criterion chose the output-error model, over every cell */
    size_t n_choice = 0, n_oe = 0;
    for (size_t i = 0; i < ng; i++)
        if (!strcmp(g[i].est, "choice")) n_choice += g[i].n, n_oe += g[i].n_oe;
    pc_io_macrof(mac, "REChoiceOE", "%zu", n_oe);
    pc_io_macrof(mac, "REChoiceAll", "%zu", n_choice);
    /* The truth of each configuration: the share of h-bar's energy beyond
     * the 2 s window, and the slowest mode (the pantograph on the mean spring) */
    for (int k = 0; k < 2; k++) {
        config_t c;
        config_load(&c, k ? argv[3] : "paper");
        double in = 0, outside = 0;
        for (size_t l = 0; l < TRUTH_LAGS; l++) {
            const double v = c.truth.mean[l] * c.truth.mean[l];
            if (l < LAGS) in += v; else outside += v;
        }
        pc_lti s2;
        size_t nm;
        double fm[3], zeta[3];
        pc_lti_model(&c.p, pc_sim_mean_stiffness(&c.p), &s2);
        if (pc_lti_modes(&s2, &nm, fm, zeta, NULL, NULL) || nm == 0) pc_cli_die("modes failed");
        const char *pre = k ? "Other" : "Paper";
        char mn[64];
        snprintf(mn, sizeof mn, "RETail%sPct", pre);
        pc_io_macrof(mac, mn, "%.2f", 100 * outside / (in + outside));
        /* The kernel's variation over the span phases: for a white input the
         * share of the exact increment's variance that h-bar leaves out */
        double var_sd = 0;
        for (size_t l = 0; l < TRUTH_LAGS; l++) var_sd += c.truth.sd[l] * c.truth.sd[l];
        snprintf(mn, sizeof mn, "REKernelVariation%sPct", pre);
        pc_io_macrof(mac, mn, "%.2f", 100 * var_sd / (in + outside + var_sd));
        snprintf(mn, sizeof mn, "RESlowMode%sHz", pre);
        pc_io_macrof(mac, mn, "%.2f", fm[0]);
        snprintf(mn, sizeof mn, "RESlowMode%sZeta", pre);
        pc_io_macrof(mac, mn, "%.3f", zeta[0]);
        snprintf(mn, sizeof mn, "REMinZeta%s", pre);
        double zmin = zeta[0];
        for (size_t j = 1; j < nm; j++) zmin = fmin(zmin, zeta[j]);
        pc_io_macrof(mac, mn, "%.3f", zmin);
        snprintf(mn, sizeof mn, "REDecayTwoS%sPct", pre);
        pc_io_macrof(mac, mn, "%.1f", 100 * exp(-2 * M_PI * fm[0] * zeta[0] * 2.0));
        config_free(&c);
    }
    free(rows), free(g), free(buf);
    pc_cli_finish();
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("response-estimation");
    if (argc >= 2 && !strcmp(argv[1], "grid")) return grid_main(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "record")) return record_main(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "summary")) return summary_main(argc, argv);
    pc_cli_die("usage: response-estimation grid|record|summary ...");
}
