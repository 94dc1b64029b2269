/* rounding-sensitivity -- beyond the paper: what the BLAS kernels change in
 * Table 1 (RMSE eq. 14, R eq. 15, over the seeds).  OpenBLAS picks its kernels
 * by CPU at run time (or as OPENBLAS_CORETYPE says); kernels of different core
 * types sum in different orders, so the last bits of J'J, of a Jacobian
 * product or of a forward pass differ, and an iterative fit may follow another
 * path.  make rounding reruns Table 1's principled column (the selection, BP,
 * Elman-LM, NARX-R), its calibrated column and the exact-Jacobian Elman-LM row
 * under several core types; this program collects those runs and compares
 * them: per entry, the largest difference between kernels of the seed mean and
 * of a single run beside the spread over seeds; whether every status and
 * ordering claim is the same; and the single runs whose outcome (stop reason,
 * or the judgement of the run against the paper's tolerance) changes.  It
 * checks the reproducibility contract (tolerance.tsv) against what it measures.
 * usage:
 *   rounding-sensitivity collect OUT.tsv CORE SEEDS [select=CHOSEN]
 *       COLUMN:MODEL=TEMPLATE...   (TEMPLATE: a metrics file, '@' = the seed)
 *   rounding-sensitivity report PAPER.tsv RUNS.tsv TOLERANCE.tsv OUT.tsv
 *       CHANGES.tsv MACROS.tex ROWS.tex */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_scores.h"
#include "pc_stats.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_SEEDS 100
#define MAX_CORES 8
#define MAX_GROUPS 16
#define MAX_RUNS 8192

static const char *const METRICS[4] = {"train_rmse", "test_rmse", "train_r", "test_r"};
static const char *const METRIC_TEX[4] = {"training RMSE", "testing RMSE", "training $R$", "testing $R$"};
static const char *const METRIC_STEM[4] = {"TrainRmse", "TestRmse", "TrainR", "TestR"};

/* ---- collect ---------------------------------------------------------------- */

/* The provenance core, the LM line's epochs and stop reason of one metrics file. */
static void header_info(const char *path, char *core, size_t nc, char *epochs, size_t ne,
                        char *stop, size_t ns)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    snprintf(core, nc, "unknown");
    snprintf(epochs, ne, "NA");
    snprintf(stop, ns, "NA");
    char *line = NULL;
    size_t cap = 0, len = 0;
    int got;
    while ((got = pc_io_getline(fp, &line, &cap, &len)) == 1) {
        if (line[0] != '#') continue;
        line[strcspn(line, "\n")] = '\0';
        const char *p;
        if (!strncmp(line, "# openblas_core: ", 17)) snprintf(core, nc, "%s", line + 17);
        /* "# lm: ... ran N[ epochs]..., stop: REASON" (fig05, fig06) */
        if (!strncmp(line, "# lm:", 5) && (p = strstr(line, " ran ")) != NULL) {
            snprintf(epochs, ne, "%.*s", (int)strspn(p + 5, "0123456789"), p + 5);
            const char *s = strstr(line, "stop: ");
            if (s) snprintf(stop, ns, "%s", s + 6);
        }
    }
    if (got < 0) pc_cli_die("%s: read error", path);
    free(line);
    fclose(fp);
}

static int cmd_collect(int argc, char **argv)
{
    if (argc < 6) pc_cli_die("usage: rounding-sensitivity collect OUT.tsv CORE SEEDS [select=CHOSEN] COLUMN:MODEL=TEMPLATE...");
    const char *core = argv[3];
    static uint64_t seeds[MAX_SEEDS];
    size_t ns = pc_cli_seed_list("SEEDS", argv[4], seeds, MAX_SEEDS);
    FILE *o = pc_cli_create(argv[2]);
    pc_io_provenance(o, "rounding-sensitivity");
    fprintf(o, "# core: the OpenBLAS core type each run used (OPENBLAS_CORETYPE; checked against the\n"
               "# run's own provenance line); epochs and stop: the LM line of the run's file (NA: none);\n"
               "# the selection's row: its chosen settings, in the stop field\n");
    fprintf(o, "# core\tcolumn\tmodel\tseed\tepochs\tstop\ttrain_rmse\ttest_rmse\ttrain_r\ttest_r\n");
    for (int a = 5; a < argc; a++) {
        if (!strncmp(argv[a], "select=", 7)) {
            const char *path = argv[a] + 7;
            FILE *fp = fopen(path, "r");
            if (!fp) pc_cli_die("%s: cannot open", path);
            char line[512], settings[2048] = "";
            while (fgets(line, sizeof line, fp)) {
                if (line[0] == '#' || line[0] == '\n') continue;
                line[strcspn(line, "\n")] = '\0';
                for (char *c = line; *c; c++)
                    if (*c == ' ' || *c == '\t') memmove(c, c + 1, strlen(c)), c--;
                size_t k = strlen(settings);
                snprintf(settings + k, sizeof settings - k, "%s%s", k ? ";" : "", line);
            }
            fclose(fp);
            fprintf(o, "%s\tprincipled\tselection\t1\tNA\t%s\tNA\tNA\tNA\tNA\n", core, settings);
            continue;
        }
        char *eq = strchr(argv[a], '='), *colon = strchr(argv[a], ':');
        if (!eq || !colon || colon > eq) pc_cli_die("'%s' is not COLUMN:MODEL=TEMPLATE", argv[a]);
        for (size_t s = 0; s < ns; s++) {
            char path[1024], err[512], rcore[64], epochs[32], stop[128];
            pc_cli_template(eq + 1, seeds[s], path, sizeof path);
            header_info(path, rcore, sizeof rcore, epochs, sizeof epochs, stop, sizeof stop);
            if (strcmp(rcore, core))
                pc_cli_die("%s: OpenBLAS ran core %s, not the %s asked for (OPENBLAS_CORETYPE=%s): "
                           "this CPU lacks it; choose another with RS_CORES", path, rcore, core, core);
            pc_scores sc;
            if (pc_scores_read(path, &sc, err, sizeof err)) pc_cli_die("%s", err);
            fprintf(o, "%s\t%.*s\t%.*s\t%llu\t%s\t%s\t%.10g\t%.10g\t%.10g\t%.10g\n", core,
                    (int)(colon - argv[a]), argv[a], (int)(eq - colon - 1), colon + 1,
                    (unsigned long long)seeds[s], epochs, stop, sc.train_rmse, sc.test_rmse,
                    sc.train_r, sc.test_r);
        }
    }
    pc_cli_finish();
    return 0;
}

/* ---- report ----------------------------------------------------------------- */

typedef struct {
    char core[32], column[16], model[32], epochs[16], stop[1024];
    uint64_t seed;
    double m[4];
} run_t;

static run_t R[MAX_RUNS];
static size_t nR;
static char cores[MAX_CORES][32];
static size_t nC;

typedef struct {
    char column[16], model[32];
    uint64_t seeds[MAX_SEEDS];
    size_t ns;
    int idx[MAX_CORES][MAX_SEEDS]; /* run index per core and seed, -1 if missing */
    int kind;                      /* stated in tolerance.tsv: ROBUST, DRIFTING, DEPENDENT */
    char reason[512];
} group_t;

static group_t G[MAX_GROUPS];
static size_t nG;

typedef struct {
    char model[32], metric[32];
    double paper, tol;
} paper_t;
static paper_t P[64];
static size_t nP;

/* The classes of runs the contract states (tolerance.tsv): rounding-robust
 * runs agree between core types within tol_run, drifting ones within
 * tol_drift, rounding-dependent ones are compared by their seed statistics. */
enum { KIND_UNSET = 0, ROBUST, DRIFTING, DEPENDENT };
static const char *const KIND_NAME[] = {"unset", "rounding-robust", "drifting", "rounding-dependent"};
static double tol_run = NAN, tol_drift = NAN, tol_mean_se = NAN;

static size_t core_index(const char *c)
{
    for (size_t i = 0; i < nC; i++)
        if (!strcmp(cores[i], c)) return i;
    if (nC == MAX_CORES) pc_cli_die("more than %d core types", MAX_CORES);
    snprintf(cores[nC], sizeof cores[nC], "%s", c);
    return nC++;
}

static group_t *group(const char *column, const char *model)
{
    for (size_t i = 0; i < nG; i++)
        if (!strcmp(G[i].column, column) && !strcmp(G[i].model, model)) return &G[i];
    if (nG == MAX_GROUPS) pc_cli_die("more than %d column:model groups", MAX_GROUPS);
    group_t *g = &G[nG++];
    memset(g, 0, sizeof *g);
    snprintf(g->column, sizeof g->column, "%s", column);
    snprintf(g->model, sizeof g->model, "%s", model);
    for (size_t c = 0; c < MAX_CORES; c++)
        for (size_t s = 0; s < MAX_SEEDS; s++) g->idx[c][s] = -1;
    return g;
}

static const paper_t *paper(const char *model, const char *metric)
{
    for (size_t i = 0; i < nP; i++)
        if (!strcmp(P[i].model, model) && !strcmp(P[i].metric, metric)) return &P[i];
    return NULL;
}

static void read_paper(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char line[2048];
    size_t lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[10];
        if (pc_cli_split_tabs(line, f, 10) != 8)
            pc_cli_die("%s: line %zu: expected 8 tab-separated fields", path, lineno);
        if (!strcmp(f[2], "NA") || !strcmp(f[3], "NA")) continue; /* claims, annotations */
        if (nP == 64) pc_cli_die("%s: too many entries", path);
        snprintf(P[nP].model, sizeof P[nP].model, "%s", f[0]);
        snprintf(P[nP].metric, sizeof P[nP].metric, "%s", f[1]);
        P[nP].paper = pc_cli_double("paper value", f[2]);
        P[nP].tol = pc_cli_double("tolerance", f[3]);
        nP++;
    }
    fclose(fp);
}

static void read_runs(const char *path, char *walltime, size_t nw)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char *line = NULL;
    size_t cap = 0, len = 0, lineno = 0;
    int got;
    snprintf(walltime, nw, "NA");
    while ((got = pc_io_getline(fp, &line, &cap, &len)) == 1) {
        lineno++;
        if (line[0] == '#') {
            const char *k = "# make rounding wall time: ";
            if (!strncmp(line, k, strlen(k)))
                snprintf(walltime, nw, "%.*s", (int)strspn(line + strlen(k), "0123456789"), line + strlen(k));
            continue;
        }
        char *f[12];
        if (pc_cli_split_tabs(line, f, 12) != 10)
            pc_cli_die("%s: line %zu: expected 10 tab-separated fields", path, lineno);
        if (nR == MAX_RUNS) pc_cli_die("%s: more than %d runs", path, MAX_RUNS);
        run_t *r = &R[nR];
        snprintf(r->core, sizeof r->core, "%s", f[0]);
        snprintf(r->column, sizeof r->column, "%s", f[1]);
        snprintf(r->model, sizeof r->model, "%s", f[2]);
        r->seed = pc_cli_u64("seed", f[3]);
        snprintf(r->epochs, sizeof r->epochs, "%s", f[4]);
        snprintf(r->stop, sizeof r->stop, "%s", f[5]);
        for (int k = 0; k < 4; k++) r->m[k] = strcmp(f[6 + k], "NA") ? pc_cli_double("metric", f[6 + k]) : NAN;
        size_t c = core_index(r->core);
        group_t *g = group(r->column, r->model);
        size_t s = 0;
        while (s < g->ns && g->seeds[s] != r->seed) s++;
        if (s == g->ns) {
            if (g->ns == MAX_SEEDS) pc_cli_die("%s: more than %d seeds", path, MAX_SEEDS);
            g->seeds[g->ns++] = r->seed;
        }
        if (g->idx[c][s] >= 0)
            pc_cli_die("%s: line %zu: a second run of %s %s seed %llu under %s", path, lineno,
                       r->column, r->model, (unsigned long long)r->seed, r->core);
        g->idx[c][s] = (int)nR++;
    }
    if (got < 0) pc_cli_die("%s: read error", path);
    free(line);
    fclose(fp);
    /* Every group has every seed under every core. */
    for (size_t i = 0; i < nG; i++)
        for (size_t c = 0; c < nC; c++)
            for (size_t s = 0; s < G[i].ns; s++)
                if (G[i].idx[c][s] < 0)
                    pc_cli_die("%s: no run of %s %s seed %llu under %s", path, G[i].column,
                               G[i].model, (unsigned long long)G[i].seeds[s], cores[c]);
}

/* tolerance.tsv: "tolerance NAME VALUE REASON", "class COLUMN:MODEL KIND
 * REASON" and "files PREFIX COLUMN:MODEL REASON" rows (files: the result files
 * of a class or derived from it, for make verify; not read here).  Every
 * measured group must have a stated class. */
static void read_tolerance(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char line[4096];
    size_t lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[6];
        size_t n = pc_cli_split_tabs(line, f, 6);
        if (n != 4) pc_cli_die("%s: line %zu: expected 4 tab-separated fields", path, lineno);
        if (!strcmp(f[0], "tolerance")) {
            double v = pc_cli_double("tolerance", f[2]);
            if (!strcmp(f[1], "run")) tol_run = v;
            else if (!strcmp(f[1], "drift")) tol_drift = v;
            else if (!strcmp(f[1], "mean_se")) tol_mean_se = v;
            else pc_cli_die("%s: line %zu: unknown tolerance '%s'", path, lineno, f[1]);
        } else if (!strcmp(f[0], "class")) {
            char *c = strchr(f[1], ':');
            if (!c) pc_cli_die("%s: line %zu: '%s' is not COLUMN:MODEL", path, lineno, f[1]);
            *c = '\0';
            int kind = 0;
            for (int k = ROBUST; k <= DEPENDENT; k++)
                if (!strcmp(f[2], KIND_NAME[k])) kind = k;
            if (!kind) pc_cli_die("%s: line %zu: class '%s' is none of rounding-robust, drifting, rounding-dependent", path, lineno, f[2]);
            for (size_t i = 0; i < nG; i++)
                if (!strcmp(G[i].column, f[1]) && !strcmp(G[i].model, c + 1)) {
                    G[i].kind = kind;
                    snprintf(G[i].reason, sizeof G[i].reason, "%s", f[3]);
                }
        } else if (strcmp(f[0], "files")) {
            pc_cli_die("%s: line %zu: kind '%s' is none of tolerance, class, files", path, lineno, f[0]);
        }
    }
    fclose(fp);
    if (isnan(tol_run) || isnan(tol_drift) || isnan(tol_mean_se))
        pc_cli_die("%s: needs the tolerances run, drift and mean_se", path);
    for (size_t i = 0; i < nG; i++)
        if (!G[i].kind && strcmp(G[i].model, "selection"))
            pc_cli_die("%s: no class stated for %s:%s", path, G[i].column, G[i].model);
}

/* A group as the report names it: "the principled BP", "the exact-Jacobian
 * Elman-LM" (the extra row). */
static void glabel(const group_t *g, char *out, size_t n)
{
    if (!strcmp(g->column, "extra") && !strcmp(g->model, "Elman-LM-exact"))
        snprintf(out, n, "the exact-Jacobian Elman-LM");
    else
        snprintf(out, n, "the %.15s %.31s", g->column, g->model);
}

/* "A", "A and B", "A, B and C": append item k of n to the list in buf. */
static void list_add(char *buf, size_t size, const char *item, size_t k, size_t n)
{
    size_t q = strlen(buf);
    snprintf(buf + q, size - q, "%s%s", k == 0 ? "" : k + 1 == n ? " and " : ", ", item);
}

/* Letters-only stem of a group for macro names: principled BP -> PrinBp. */
static void gstem(const group_t *g, char *out, size_t n)
{
    const char *c = !strcmp(g->column, "principled") ? "Prin" : !strcmp(g->column, "calibrated") ? "Cal" : "Extra";
    const char *m = !strcmp(g->model, "BP") ? "Bp" : !strcmp(g->model, "Elman-LM") ? "Elman"
                  : !strcmp(g->model, "NARX-R") ? "Narx" : !strcmp(g->model, "Elman-LM-exact") ? "ElmanExact"
                  : !strcmp(g->model, "selection") ? "Select" : "Other";
    snprintf(out, n, "%s%s", c, m);
}

static double mean_of(const group_t *g, size_t c, int k)
{
    double v[MAX_SEEDS], mean, sd;
    for (size_t s = 0; s < g->ns; s++) v[s] = R[g->idx[c][s]].m[k];
    pc_stats_mean_sd(v, g->ns, &mean, &sd);
    return mean;
}

static double sd_of(const group_t *g, size_t c, int k)
{
    double v[MAX_SEEDS], mean, sd;
    for (size_t s = 0; s < g->ns; s++) v[s] = R[g->idx[c][s]].m[k];
    pc_stats_mean_sd(v, g->ns, &mean, &sd);
    return sd;
}

static const group_t *find_group(const char *column, const char *model)
{
    for (size_t i = 0; i < nG; i++)
        if (!strcmp(G[i].column, column) && !strcmp(G[i].model, model)) return &G[i];
    return NULL;
}

/* A list "A, B and C" of the core types. */
static void core_list(char *buf, size_t n)
{
    buf[0] = '\0';
    for (size_t c = 0; c < nC; c++) {
        size_t k = strlen(buf);
        snprintf(buf + k, n - k, "%s%s", c == 0 ? "" : c + 1 == nC ? " and " : ", ", cores[c]);
    }
}

static int cmd_report(int argc, char **argv)
{
    if (argc != 9)
        pc_cli_die("usage: rounding-sensitivity report PAPER.tsv RUNS.tsv TOLERANCE.tsv OUT.tsv CHANGES.tsv MACROS.tex ROWS.tex");
    char walltime[32];
    read_paper(argv[2]);
    read_runs(argv[3], walltime, sizeof walltime);
    read_tolerance(argv[4]);
    if (nC < 2) pc_cli_die("%s: runs of %zu core type(s); a comparison needs two or more", argv[3], nC);
    FILE *o = pc_cli_create(argv[5]), *ch = pc_cli_create(argv[6]), *mac = pc_cli_create(argv[7]),
         *rows = pc_cli_create(argv[8]);
    char cl[256];
    core_list(cl, sizeof cl);
    pc_io_provenance(o, "rounding-sensitivity");
    fprintf(o, "# Table 1 under the OpenBLAS core types %s (runs: %s)\n", cl, argv[3]);
    fprintf(o, "# max_mean_diff: the largest difference of the seed mean between two core types;\n"
               "# seed_sd: the smallest sample sd over the seeds under one core type; se: seed_sd *\n"
               "# sqrt(2/n_seeds), the standard error of the difference of two independent seed means;\n"
               "# allowed: what the contract allows max_mean_diff (tolerance.tsv); max_run_diff: the\n"
               "# largest difference of a single run between two core types (its seed); statuses: the\n"
               "# entry's judgement against the paper's tolerance under each core type\n");
    fprintf(o, "kind\tcolumn\tmodel\tmetric\tclass\tn_seeds\tpaper\ttol\tseed_sd\tse\tmax_mean_diff\t"
               "mean_diff_over_se\tallowed\tmax_run_diff\tmax_run_seed\tstatus_same\tstatuses\tmeans\n");
    pc_io_provenance(ch, "rounding-sensitivity");
    fprintf(ch, "# the single runs whose outcome changes between core types: the stop reason of the\n"
                "# fit (stop), its epoch count (epochs), the judgement of one of its metrics against\n"
                "# the paper's tolerance (judgement), or a metric moving by more than the run\n"
                "# tolerance (beyond_run_tolerance: %g for a rounding-robust class, %g otherwise);\n"
                "# an epoch count alone is listed but is no changed outcome; values per core type,\n"
                "# in the order %s\n", tol_run, tol_drift, cl);
    fprintf(ch, "column\tmodel\tseed\tchange\tstop\tepochs\ttrain_rmse\ttest_rmse\ttrain_r\ttest_r\n");
    fprintf(mac, "%% generated by experiments/rounding-sensitivity from %s\n", argv[3]);
    fprintf(rows, "%% generated by experiments/rounding-sensitivity: rows of the report's kernel table\n");

    int contract = 1;
    size_t n_entries = 0, n_same = 0, n_changed = 0, n_changed_stop = 0, n_changed_judge = 0;
    double worst_ratio = -1, worst_diff = 0, robust_max = 0, drift_max = 0;
    char worst_where[256] = "none", robust_where[256] = "none", drift_where[256] = "none";
    char dep_list[1024] = "", stable_list[1024] = "", dep_items[MAX_GROUPS][64], stable_items[MAX_GROUPS][64];
    size_t n_dep = 0, n_stable = 0;
    for (size_t gi = 0; gi < nG; gi++) {
        group_t *g = &G[gi];
        if (!strcmp(g->model, "selection")) continue;
        char st[32];
        gstem(g, st, sizeof st);
        double gmax = 0;
        size_t gchanged = 0, gstop = 0;
        /* Per entry: means, spreads, statuses. */
        for (int k = 0; k < 4; k++) {
            const paper_t *pp = strcmp(g->column, "extra") ? paper(g->model, METRICS[k]) : NULL;
            double lo = INFINITY, hi = -INFINITY, sdmin = INFINITY, rmax = 0;
            uint64_t rseed = 0;
            char statuses[256] = "", means[512] = "";
            int same = 1, first = -1;
            for (size_t c = 0; c < nC; c++) {
                double mu = mean_of(g, c, k), sd = sd_of(g, c, k);
                lo = fmin(lo, mu), hi = fmax(hi, mu), sdmin = fmin(sdmin, sd);
                size_t q = strlen(means);
                snprintf(means + q, sizeof means - q, "%s%s=%.6f", c ? "," : "", cores[c], mu);
                if (pp) {
                    int in = fabs(mu - pp->paper) <= pp->tol;
                    if (first < 0) first = in;
                    else if (in != first) same = 0;
                    q = strlen(statuses);
                    snprintf(statuses + q, sizeof statuses - q, "%s%s", c ? "," : "", in ? "reproduced" : "not reproduced");
                }
            }
            for (size_t s = 0; s < g->ns; s++) {
                double a = INFINITY, b = -INFINITY;
                for (size_t c = 0; c < nC; c++) {
                    double v = R[g->idx[c][s]].m[k];
                    a = fmin(a, v), b = fmax(b, v);
                }
                if (b - a > rmax) rmax = b - a, rseed = g->seeds[s];
            }
            gmax = fmax(gmax, rmax);
            /* se: the standard error of the difference of two seed means whose
             * runs were drawn independently -- what a rounding-dependent class
             * amounts to between two kernels.  Its seed means may differ by
             * tol_mean_se standard errors; a robust or drifting class's means
             * by no more than its single runs. */
            double d = hi - lo, se = sdmin * sqrt(2.0 / (double)g->ns);
            double ratio = se > 0 ? d / se : (d > 0 ? INFINITY : 0);
            double allowed = g->kind == ROBUST ? tol_run : g->kind == DRIFTING ? tol_drift : tol_mean_se * se;
            if (d > allowed) contract = 0;
            if (ratio > worst_ratio) {
                worst_ratio = ratio, worst_diff = d;
                char lab[64];
                glabel(g, lab, sizeof lab);
                snprintf(worst_where, sizeof worst_where, "%s %s", lab, METRIC_TEX[k]);
            }
            if (pp) {
                n_entries++;
                n_same += same;
                if (!same) contract = 0;
            }
            fprintf(o, "entry\t%s\t%s\t%s\t%s\t%zu\t", g->column, g->model, METRICS[k],
                    KIND_NAME[g->kind], g->ns);
            if (pp) fprintf(o, "%.4f\t%.2f", pp->paper, pp->tol); else fprintf(o, "NA\tNA");
            fprintf(o, "\t%.6f\t%.3g\t%.3g\t%.3g\t%.3g\t%.3g\t%llu\t%s\t%s\t%s\n", sdmin, se, d, ratio, allowed, rmax,
                    (unsigned long long)rseed, pp ? (same ? "yes" : "no") : "NA", pp ? statuses : "NA", means);
            char name[128];
#define MAC(suffix, ...) (snprintf(name, sizeof name, "Rs%s%s%s", st, METRIC_STEM[k], suffix), \
                          pc_io_macrof(mac, name, __VA_ARGS__))
            MAC("MeanDiff", "%.2g", d);
            MAC("MeanDiffSe", "%.2f", ratio);
            MAC("RunDiff", "%.2g", rmax);
            MAC("Sd", "%.4f", sdmin);
#undef MAC
            fprintf(rows, "%s & %s & %s & %.2g & %.4f & %.2f & %.2g & %s \\\\\n",
                    k == 0 ? g->column : "", k == 0 ? g->model : "", METRIC_TEX[k], d, sdmin, ratio,
                    rmax, pp ? (same ? "yes" : "\\textbf{no}") : "--");
        }
        size_t last = nG;
        while (last > 0 && !strcmp(G[last - 1].model, "selection")) last--;
        fprintf(rows, gi + 1 < last ? "\\midrule\n" : "\\bottomrule\n");
        /* Single runs whose outcome changes. */
        for (size_t s = 0; s < g->ns; s++) {
            const run_t *r0 = &R[g->idx[0][s]];
            int stop = 0, ep = 0, judge = 0, beyond = 0;
            for (size_t c = 1; c < nC; c++) {
                const run_t *r = &R[g->idx[c][s]];
                stop |= strcmp(r->stop, r0->stop) != 0;
                ep |= strcmp(r->epochs, r0->epochs) != 0;
                for (int k = 0; k < 4; k++) {
                    const paper_t *pp = strcmp(g->column, "extra") ? paper(g->model, METRICS[k]) : NULL;
                    if (pp && (fabs(r->m[k] - pp->paper) <= pp->tol) != (fabs(r0->m[k] - pp->paper) <= pp->tol))
                        judge = 1;
                    if (fabs(r->m[k] - r0->m[k]) > (g->kind == ROBUST ? tol_run : tol_drift)) beyond = 1;
                }
            }
            if (!(stop || ep || judge || beyond)) continue;
            /* An epoch count alone (the same stop reason) is reported, but only a
             * changed stop reason, judgement or a move beyond the run tolerance
             * counts as a changed outcome. */
            int changed = stop || judge || beyond;
            char what[128] = "";
            snprintf(what, sizeof what, "%s%s%s%s", stop ? "stop," : "", ep ? "epochs," : "",
                     judge ? "judgement," : "", beyond ? "beyond_run_tolerance," : "");
            what[strlen(what) - 1] = '\0';
            fprintf(ch, "%s\t%s\t%llu\t%s\t", g->column, g->model, (unsigned long long)g->seeds[s], what);
            for (size_t c = 0; c < nC; c++) fprintf(ch, "%s%s", c ? "/" : "", R[g->idx[c][s]].stop);
            fputc('\t', ch);
            for (size_t c = 0; c < nC; c++) fprintf(ch, "%s%s", c ? "/" : "", R[g->idx[c][s]].epochs);
            for (int k = 0; k < 4; k++) {
                fputc('\t', ch);
                for (size_t c = 0; c < nC; c++) fprintf(ch, "%s%.6f", c ? "/" : "", R[g->idx[c][s]].m[k]);
            }
            fputc('\n', ch);
            if (changed) {
                gchanged++, n_changed++;
                gstop += stop, n_changed_stop += stop, n_changed_judge += judge;
            }
        }
        /* A class stated rounding-robust must be: no changed outcome, every
         * single run within the run tolerance; a drifting one: no changed
         * stop reason, every single run within the drift tolerance. */
        if (g->kind == ROBUST) {
            if (gchanged || gmax > tol_run) contract = 0;
            if (gmax > robust_max) {
                robust_max = gmax;
                glabel(g, robust_where, sizeof robust_where);
            }
        } else if (g->kind == DRIFTING) {
            if (gstop || gmax > tol_drift) contract = 0;
            if (gmax > drift_max) {
                drift_max = gmax;
                glabel(g, drift_where, sizeof drift_where);
            }
        } else {
            glabel(g, dep_items[n_dep++], sizeof dep_items[0]);
        }
        if (gmax == 0) {
            glabel(g, stable_items[n_stable++], sizeof stable_items[0]);
        }
        char name[128];
        snprintf(name, sizeof name, "Rs%sNChanged", st);
        pc_io_macrof(mac, name, "%zu", gchanged);
        snprintf(name, sizeof name, "Rs%sNStop", st);
        pc_io_macrof(mac, name, "%zu", gstop);
        snprintf(name, sizeof name, "Rs%sNRuns", st);
        pc_io_macrof(mac, name, "%zu", g->ns);
        snprintf(name, sizeof name, "Rs%sMaxRunDiff", st);
        pc_io_macrof(mac, name, "%.2g", gmax);
        fprintf(o, "class\t%s\t%s\tNA\t%s\t%zu\tNA\tNA\tNA\tNA\tNA\tNA\tNA\t%.3g\tNA\tNA\t%zu runs change outcome\t%s\n",
                g->column, g->model, KIND_NAME[g->kind], g->ns, gmax, gchanged, g->reason);
    }
    /* The paper's ordering claims on the testing block, per column and core. */
    static const char *const cname[4] = {"test_r_narx_gt_elman", "test_r_elman_gt_bp",
                                         "test_rmse_narx_lt_elman", "test_rmse_elman_lt_bp"};
    size_t n_claims = 0, n_claims_same = 0;
    for (int col = 0; col < 2; col++) {
        const char *column = col ? "calibrated" : "principled";
        const group_t *b = find_group(column, "BP"), *e = find_group(column, "Elman-LM"),
                      *n = find_group(column, "NARX-R");
        if (!b || !e || !n) continue;
        for (int i = 0; i < 4; i++) {
            char statuses[256] = "";
            int first = -1, same = 1;
            for (size_t c = 0; c < nC; c++) {
                double vb = mean_of(b, c, i < 2 ? 3 : 1), ve = mean_of(e, c, i < 2 ? 3 : 1),
                       vn = mean_of(n, c, i < 2 ? 3 : 1);
                int holds = i == 0 ? vn > ve : i == 1 ? ve > vb : i == 2 ? vn < ve : ve < vb;
                if (first < 0) first = holds;
                else if (holds != first) same = 0;
                size_t q = strlen(statuses);
                snprintf(statuses + q, sizeof statuses - q, "%s%s", c ? "," : "", holds ? "holds" : "does not hold");
            }
            n_claims++;
            n_claims_same += same;
            if (!same) contract = 0;
            fprintf(o, "claim\t%s\tNA\t%s\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\t%s\t%s\tNA\n", column, cname[i],
                    same ? "yes" : "no", statuses);
        }
    }
    /* The selection's chosen settings. */
    const group_t *sel = find_group("principled", "selection");
    int sel_same = 1;
    if (sel)
        for (size_t c = 1; c < nC; c++)
            if (strcmp(R[sel->idx[c][0]].stop, R[sel->idx[0][0]].stop)) sel_same = 0;
    if (!sel_same) contract = 0;
    fprintf(o, "selection\tprincipled\tselection\tNA\tNA\t1\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\t%s\t%s\tNA\n",
            sel ? (sel_same ? "yes" : "no") : "NA", sel ? R[sel->idx[0][0]].stop : "NA");
    fprintf(o, "summary\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\tNA\t%s\tcontract holds\tNA\n",
            contract ? "yes" : "no");

    pc_io_macro(mac, "RsCores", cl);
    pc_io_macrof(mac, "RsNCores", "%zu", nC);
    pc_io_macrof(mac, "RsNRuns", "%zu", nR);
    pc_io_macrof(mac, "RsNEntries", "%zu", n_entries);
    pc_io_macrof(mac, "RsNEntriesSame", "%zu", n_same);
    pc_io_macrof(mac, "RsNClaims", "%zu", n_claims);
    pc_io_macrof(mac, "RsNClaimsSame", "%zu", n_claims_same);
    pc_io_macro(mac, "RsSelectSame", sel ? (sel_same ? "the same settings" : "different settings") : "--");
    pc_io_macrof(mac, "RsMaxMeanDiff", "%.2g", worst_diff);
    pc_io_macrof(mac, "RsMaxMeanDiffSe", "%.2f", worst_ratio);
    pc_io_macro(mac, "RsMaxMeanDiffWhere", worst_where);
    pc_io_macrof(mac, "RsTolMeanSe", "%g", tol_mean_se);
    pc_io_macrof(mac, "RsTolRun", "%g", tol_run);
    pc_io_macrof(mac, "RsTolDrift", "%g", tol_drift);
    pc_io_macrof(mac, "RsMaxRobustRunDiff", "%.2g", robust_max);
    pc_io_macro(mac, "RsMaxRobustRunDiffWhere", robust_where);
    pc_io_macrof(mac, "RsMaxDriftRunDiff", "%.2g", drift_max);
    pc_io_macro(mac, "RsMaxDriftRunDiffWhere", drift_where);
    pc_io_macrof(mac, "RsNChanged", "%zu", n_changed);
    pc_io_macrof(mac, "RsNChangedStop", "%zu", n_changed_stop);
    pc_io_macrof(mac, "RsNChangedJudgement", "%zu", n_changed_judge);
    for (size_t i = 0; i < n_dep; i++) list_add(dep_list, sizeof dep_list, dep_items[i], i, n_dep);
    for (size_t i = 0; i < n_stable; i++) list_add(stable_list, sizeof stable_list, stable_items[i], i, n_stable);
    pc_io_macro(mac, "RsDependentList", n_dep ? dep_list : "none");
    pc_io_macro(mac, "RsBitStableList", n_stable ? stable_list : "none");
    pc_io_macro(mac, "RsContractHolds", contract ? "yes" : "no");
    pc_io_macro(mac, "RsWallTime", walltime);
    pc_cli_finish();
    return 0;
}

int main(int argc, char **argv)
{
    pc_cli_init("rounding-sensitivity");
    if (argc >= 2 && !strcmp(argv[1], "collect")) return cmd_collect(argc, argv);
    if (argc >= 2 && !strcmp(argv[1], "report")) return cmd_report(argc, argv);
    pc_cli_die("usage: rounding-sensitivity collect|report ...");
}
