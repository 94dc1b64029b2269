/* elman-starts -- beyond the paper: can an Elman network learn the
 * stiffness-periodic force at all, and from which start?  The force is mostly a
 * periodic function of time that the irregularity does not explain; a
 * recurrent network started at h(0) = 0 could generate it as an oscillation.
 * Over the 20 seeds of the principled records, Elman-LM (20 tansig hidden,
 * trainlm, 300 epochs) is trained from several starts -- Nguyen-Widrow with the
 * static Jacobian (the paper's Elman-LM as the package reads it) and with the
 * exact one, and an oscillator start (pairs of context units as rotations at
 * the harmonics of the span period L/v, see pc_elman_init_oscillator; unit
 * gain, a bias kick of 0.03) with the exact Jacobian, as it is and with its
 * output layer first fitted by least squares on the training block
 * (pc_fit_elman_readout) -- each with the input u and with u replaced by
 * zeros.  A run "learns the force" when its training and testing R both exceed
 * R_LEARNED; the counts answer how often.  Too slow for make paper: make
 * calibrate runs it and the per-run rows are committed (runs.tsv); make paper
 * turns them into per-seed metrics files and macros, make check re-runs a
 * sample and compares.
 * usage:
 *   elman-starts run START INPUT SEEDS RECORD_TEMPLATE OUT.tsv
 *       START an index into STARTS below, INPUT u|zero
 *   elman-starts report RUNS.tsv OUTDIR MACROS.tex
 *       OUTDIR/START-INPUT-seed-N-metrics.tsv per run (pc_scores format) */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_elman.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_io.h"
#include "pc_lm.h"
#include "pc_paper.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The threshold of "learned": a little below the paper's Elman R (0.70). */
#define R_LEARNED 0.65
/* The zero-input control "fits about as well" when its mean training R is at
 * least this fraction of the runs' with u (the report's wording only). */
#define GO_ON_ALIKE 0.8
enum { N_HID = PC_PAPER_ELMAN_HIDDEN, EPOCHS = PC_PAPER_ELMAN_EPOCHS };

typedef struct {
    const char *name; /* file-name stem and row label */
    const char *init; /* nw, spectral, oscillator */
    double a, b, c;   /* spectral: radius, in, out; oscillator: gain, bias (kick), out */
    int readout;      /* 1: output layer fitted by least squares before training */
    int exact;        /* 0 static Jacobian, 1 exact */
} start;

static const start STARTS[] = {
    {"nw-static", "nw", 0, 0, 0, 0, 0},
    {"nw-exact", "nw", 0, 0, 0, 0, 1},
    {"oscillator-exact", "oscillator", 1.0, 0.03, 0.3, 0, 1},
    {"oscillator-ls-exact", "oscillator", 1.0, 0.03, 0.3, 1, 1},
};
#define N_STARTS (sizeof STARTS / sizeof STARTS[0])

static double span_period_samples(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    return p.L / (p.v_kmh / 3.6) * 100.0; /* the records are sampled at 100 Hz */
}

/* The pcfit options that reproduce a run (the seed added by the caller). */
static void options(const start *st, int zero, char *buf, size_t n)
{
    char init[96];
    if (!strcmp(st->init, "spectral")) snprintf(init, sizeof init, "spectral:%g:%g:%g", st->a, st->b, st->c);
    else if (!strcmp(st->init, "oscillator"))
        snprintf(init, sizeof init, "oscillator:%.10g:%g:%g:%g", span_period_samples(), st->a, st->b, st->c);
    else snprintf(init, sizeof init, "nw");
    snprintf(buf, n, "--model elman --scale whole-record --jacobian %s --init %s --epochs %d%s",
             st->exact ? "exact" : "static", init, EPOCHS, zero ? " --zero-input" : "");
    if (st->readout) snprintf(buf + strlen(buf), n - strlen(buf), " --init-readout ls");
}

static int cmd_run(int argc, char **argv)
{
    if (argc != 7) pc_cli_die("usage: elman-starts run START INPUT SEEDS RECORD_TEMPLATE OUT.tsv");
    uint64_t si = pc_cli_u64("START", argv[2]);
    if (si >= N_STARTS) pc_cli_die("START: %llu is not below %zu", (unsigned long long)si, N_STARTS);
    const start *st = &STARTS[si];
    int zero = !strcmp(argv[3], "zero");
    if (!zero && strcmp(argv[3], "u")) pc_cli_die("INPUT: '%s' is neither u nor zero", argv[3]);
    uint64_t seeds[64];
    size_t ns = pc_cli_seed_list("SEEDS", argv[4], seeds, 64);
    char opts[256];
    options(st, zero, opts, sizeof opts);
    FILE *out = pc_cli_create(argv[6]);
    pc_io_provenance(out, "elman-starts");
    fprintf(out, "# run: start %s, input %s; Elman %d hidden, trainlm %d epochs; records %s\n", st->name,
            argv[3], N_HID, EPOCHS, argv[5]);
    fprintf(out, "# start\tinput\tseed\tpcfit_options\tepochs_run\tstop\ttrain_rmse\ttest_rmse\t"
                 "train_r\ttest_r\ttrain_a\ttrain_b\ttest_a\ttest_b\n");
    pc_elman net;
    pc_elman_shape(&net, N_HID, PC_NN_LAMBDA_TANSIG);
    const size_t P = pc_elman_nparam(&net);
    for (size_t i = 0; i < ns; i++) {
        char path[1024], err[512];
        pc_cli_template(argv[5], seeds[i], path, sizeof path);
        pc_dataset ds;
        if (pc_dataset_load(path, "u_mm", "fc_noisy_N", PC_PROTOCOL_NTRAIN, &ds, err, sizeof err))
            pc_cli_die("%s", err);
        if (zero) memset(ds.u, 0, ds.n * sizeof *ds.u);
        double *w = malloc(P * sizeof *w), *y = malloc(ds.n * sizeof *y);
        pc_elman_workspace *ws = pc_elman_workspace_alloc(N_HID, ds.n);
        if (!w || !y || !ws) pc_cli_die("out of memory");
        pc_rng rng;
        pc_rng_seed_stream(&rng, seeds[i], PC_STREAM_ELMAN_INIT);
        int rc;
        if (!strcmp(st->init, "spectral")) rc = pc_elman_init_spectral(&net, w, st->a, st->b, st->c, &rng);
        else if (!strcmp(st->init, "oscillator"))
            rc = pc_elman_init_oscillator(&net, w, span_period_samples(), st->a, st->b, st->c, &rng);
        else rc = pc_elman_init_nw(&net, w, 0.0, 1.0, &rng);
        if (rc) pc_cli_die("initialisation failed: %s", pc_strerror(rc));
        if (st->readout && (rc = pc_fit_elman_readout(&net, ds.u, ds.y, ds.n_train, w)) != 0)
            pc_cli_die("seed %llu: least-squares output layer failed: %s", (unsigned long long)seeds[i],
                       pc_strerror(rc));
        pc_lm_param lp;
        pc_lm_param_default(&lp);
        lp.epochs = EPOCHS;
        pc_lm_record lr = {0};
        rc = pc_fit_elman_lm(&net, ds.u, ds.y, ds.n_train,
                             st->exact ? PC_ELMAN_JAC_EXACT : PC_ELMAN_JAC_STATIC, &lp, w, &lr);
        if (rc) pc_cli_die("seed %llu: training failed: %s", (unsigned long long)seeds[i], pc_strerror(rc));
        pc_elman_forward(&net, w, ds.u, ds.n, NULL, ws, y, NULL);
        pc_scores s;
        if (pc_scores_compute(ds.y, y, ds.n_train, ds.n - ds.n_train, &s))
            pc_cli_die("seed %llu: the trained network's output is constant", (unsigned long long)seeds[i]);
        fprintf(out, "%s\t%s\t%llu\t%s\t%zu\t%s\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n",
                st->name, argv[3], (unsigned long long)seeds[i], opts, lr.n_epochs,
                pc_gn_stop_name(lr.stop), s.train_rmse, s.test_rmse, s.train_r, s.test_r, s.train_a,
                s.train_b, s.test_a, s.test_b);
        fflush(out);
        pc_elman_workspace_free(ws);
        free(w), free(y);
        pc_dataset_free(&ds);
    }
    pc_cli_finish();
    return 0;
}

/* One row of runs.tsv. */
typedef struct {
    char start[32], input[8], stop[32];
    uint64_t seed;
    size_t epochs;
    pc_scores s;
} run_row;

/* A mean for the text with two decimals: no "-0.00". */
static double r2(double x) { return fabs(x) < 0.005 ? 0.0 : x; }

static int cmp_size(const void *a, const void *b)
{
    size_t x = *(const size_t *)a, y = *(const size_t *)b;
    return x < y ? -1 : x > y;
}

static int cmd_report(int argc, char **argv)
{
    if (argc != 5) pc_cli_die("usage: elman-starts report RUNS.tsv OUTDIR MACROS.tex");
    FILE *in = fopen(argv[2], "r");
    if (!in) pc_cli_die("%s: cannot open", argv[2]);
    run_row *rows = NULL;
    size_t nr = 0, cap = 0, lineno = 0;
    char *line = NULL, commit[64] = "unknown";
    size_t lcap = 0;
    while (getline(&line, &lcap, in) != -1) {
        lineno++;
        /* The commit the committed runs were made at (their provenance). */
        if (sscanf(line, "# commit: %63s", commit) == 1) continue;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[16];
        if (pc_cli_split_tabs(line, f, 16) != 14) pc_cli_die("%s: line %zu: expected 14 tab-separated fields", argv[2], lineno);
        if (nr == cap) {
            cap = cap ? 2 * cap : 256;
            rows = realloc(rows, cap * sizeof *rows);
            if (!rows) pc_cli_die("out of memory");
        }
        run_row *r = &rows[nr++];
        memset(r, 0, sizeof *r);
        snprintf(r->start, sizeof r->start, "%s", f[0]);
        snprintf(r->input, sizeof r->input, "%s", f[1]);
        r->seed = pc_cli_u64("seed", f[2]);
        r->epochs = (size_t)pc_cli_u64("epochs_run", f[4]);
        snprintf(r->stop, sizeof r->stop, "%s", f[5]);
        double *v[8] = {&r->s.train_rmse, &r->s.test_rmse, &r->s.train_r, &r->s.test_r,
                        &r->s.train_a, &r->s.train_b, &r->s.test_a, &r->s.test_b};
        for (int k = 0; k < 8; k++) *v[k] = pc_cli_double("metric", f[6 + k]);
    }
    if (ferror(in) || !feof(in)) pc_cli_die("%s: read error or out of memory", argv[2]);
    free(line);
    fclose(in);
    for (size_t i = 0; i < nr; i++) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s-%s-seed-%llu-metrics.tsv", argv[3], rows[i].start,
                 rows[i].input, (unsigned long long)rows[i].seed);
        FILE *fp = pc_cli_create(path);
        fprintf(fp, "# from %s (committed; written by make calibrate): start %s, input %s, seed %llu\n",
                argv[2], rows[i].start, rows[i].input, (unsigned long long)rows[i].seed);
        pc_scores_write(fp, &rows[i].s);
    }
    FILE *mac = pc_cli_create(argv[4]);
    fprintf(mac, "%% generated by elman-starts report from %s\n", argv[2]);
    pc_io_macrof(mac, "ElmanStartsRLearned", "%.2f", R_LEARNED);
    pc_io_macro(mac, "ElmanStartsCommit", commit);
    pc_io_macrof(mac, "ElmanStartsEpochs", "%d", EPOCHS);
    static const char *const INPUTS[2] = {"u", "zero"};
    /* The start that learns the force most often with u, and the others: the
     * most runs any of them learns it in (either input), and their runs with u
     * that learn it, in all. */
    size_t learned[N_STARTS][2] = {{0}}, best_start = 0;
    for (size_t i = 0; i < nr; i++)
        for (size_t s = 0; s < N_STARTS; s++)
            if (!strcmp(rows[i].start, STARTS[s].name))
                learned[s][strcmp(rows[i].input, "u") != 0] +=
                    rows[i].s.train_r > R_LEARNED && rows[i].s.test_r > R_LEARNED;
    for (size_t s = 1; s < N_STARTS; s++)
        if (learned[s][0] > learned[best_start][0]) best_start = s;
    size_t others_max = 0, others_u = 0;
    for (size_t s = 0; s < N_STARTS; s++) {
        if (s == best_start) continue;
        others_u += learned[s][0];
        for (int in_ = 0; in_ < 2; in_++)
            if (learned[s][in_] > others_max) others_max = learned[s][in_];
    }
    pc_io_macro(mac, "ElmanStartsBestStart", STARTS[best_start].name);
    pc_io_macrof(mac, "ElmanStartsOthersMaxLearned", "%zu", others_max);
    pc_io_macrof(mac, "ElmanStartsOthersULearned", "%zu", others_u);
    for (size_t s = 0; s < N_STARTS; s++)
        for (int in_ = 0; in_ < 2; in_++) {
            size_t n = 0, learned = 0, n_limit = 0, n_mumax = 0, n_mingrad = 0, ep[1024];
            double mtr = 0, mte = 0, best_te = -1, best_tr = -1;
            for (size_t i = 0; i < nr; i++) {
                if (strcmp(rows[i].start, STARTS[s].name) || strcmp(rows[i].input, INPUTS[in_])) continue;
                if (n < 1024) ep[n] = rows[i].epochs;
                n++;
                n_limit += !strcmp(rows[i].stop, pc_gn_stop_name(PC_GN_STOP_EPOCHS));
                n_mumax += !strcmp(rows[i].stop, pc_gn_stop_name(PC_GN_STOP_MU_MAX));
                n_mingrad += !strcmp(rows[i].stop, pc_gn_stop_name(PC_GN_STOP_MIN_GRAD));
                best_tr = fmax(best_tr, rows[i].s.train_r);
                learned += rows[i].s.train_r > R_LEARNED && rows[i].s.test_r > R_LEARNED;
                mtr += rows[i].s.train_r, mte += rows[i].s.test_r;
                best_te = fmax(best_te, rows[i].s.test_r);
            }
            if (!n) continue;
            char stem[64], name[128];
            size_t k = 0;
            int up = 1;
            for (const char *c = STARTS[s].name; *c && k + 1 < sizeof stem; c++) {
                if (*c == '-') { up = 1; continue; }
                stem[k++] = up ? (char)(*c - 32 * (*c >= 'a' && *c <= 'z')) : *c;
                up = 0;
            }
            stem[k] = '\0';
            const char *IN = in_ ? "Zero" : "U";
#define M(what, ...) (snprintf(name, sizeof name, "ElmanStarts%s%s%s", stem, IN, what), \
                      pc_io_macrof(mac, name, __VA_ARGS__))
            M("N", "%zu", n);
            M("Learned", "%zu", learned);
            M("TrainR", "%.2f", r2(mtr / (double)n));
            M("TestR", "%.2f", r2(mte / (double)n));
            M("BestTestR", "%.2f", best_te);
            M("BestTrainR", "%.2f", best_tr);
            M("NEpochLimit", "%zu", n_limit);
            M("NMuMax", "%zu", n_mumax);
            M("NMinGrad", "%zu", n_mingrad);
            size_t m = n < 1024 ? n : 1024;
            qsort(ep, m, sizeof ep[0], cmp_size);
            M("MedianEpochs", "%g", m % 2 ? (double)ep[m / 2] : 0.5 * (double)(ep[m / 2 - 1] + ep[m / 2]));
            /* The zero-input control of the runs with u that go on to the
             * epoch limit: the same seeds, the same initial weights (the start
             * does not depend on the data) and settings, u replaced by zeros;
             * their mean training and testing R with u and with zeros, and on
             * how many of those seeds the zero-input run fits the training
             * block at least as well (training R). */
            if (!in_) {
                size_t ng = 0, nz_ge = 0;
                double gu_tr = 0, gu_te = 0, gz_tr = 0, gz_te = 0;
                for (size_t i = 0; i < nr; i++) {
                    if (strcmp(rows[i].start, STARTS[s].name) || strcmp(rows[i].input, "u") ||
                        strcmp(rows[i].stop, pc_gn_stop_name(PC_GN_STOP_EPOCHS)))
                        continue;
                    const run_row *z = NULL;
                    for (size_t j = 0; j < nr && !z; j++)
                        if (!strcmp(rows[j].start, rows[i].start) && !strcmp(rows[j].input, "zero") &&
                            rows[j].seed == rows[i].seed)
                            z = &rows[j];
                    if (!z) pc_cli_die("%s: start %s seed %llu: no zero-input run to pair with", argv[2],
                                       rows[i].start, (unsigned long long)rows[i].seed);
                    ng++;
                    gu_tr += rows[i].s.train_r, gu_te += rows[i].s.test_r;
                    gz_tr += z->s.train_r, gz_te += z->s.test_r;
                    nz_ge += z->s.train_r >= rows[i].s.train_r;
                }
                M("GoOnN", "%zu", ng);
                if (ng) {
                    M("GoOnTrainR", "%.2f", r2(gu_tr / (double)ng));
                    M("GoOnTestR", "%.2f", r2(gu_te / (double)ng));
                    M("GoOnZeroTrainR", "%.2f", r2(gz_tr / (double)ng));
                    M("GoOnZeroTestR", "%.2f", r2(gz_te / (double)ng));
                    M("GoOnZeroAtLeast", "%zu", nz_ge);
                    /* The report's wording: "about as well as" when the
                     * zero-input runs reach at least GO_ON_ALIKE of the mean
                     * training R of the runs with u, "less well than" below. */
                    M("GoOnZeroVerdict", "%s", gz_tr >= GO_ON_ALIKE * gu_tr ? "about as well as" : "less well than");
                }
            }
#undef M
        }
    pc_cli_finish();
    free(rows);
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("elman-starts");
    if (argc >= 2 && !strcmp(argv[1], "run")) return cmd_run(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "report")) return cmd_report(argc, argv);
    pc_cli_die("usage: elman-starts run|report ...");
}
