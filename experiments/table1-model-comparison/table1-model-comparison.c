/* table1-model-comparison -- Table 1 of the paper: RMSE (eq. 14) and R (eq. 15)
 * on the training and testing blocks for BP, Elman-LM and NARX-R, as the single
 * canonical run and as the spread over independent seeds, against the paper's
 * values and the per-entry tolerances of paper-table1.tsv; plus extra rows
 * (Elman-LM with the exact Jacobian, NARX-R in free run).  Writes the table,
 * the report's macros and the report's table rows.
 * usage: table1-model-comparison PAPER.tsv OUT.tsv MACROS.tex ROWS.tex CANON SEEDS
 *          MODEL=TEMPLATE...
 *   SEEDS: comma-separated list; TEMPLATE: metrics path with '@' for the seed. */
#include "pc_protocol.h"
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include <ctype.h>
#include <math.h>
#include <string.h>
#include <stdlib.h>
#include <stdio.h>

#define MAX_MODELS 8
#define MAX_SEEDS 1000
#define MAX_ENTRIES 64

static const char *const METRICS[] = {"train_rmse", "test_rmse", "train_r", "test_r"};
static const char *const METRIC_TEX[] = {"Training RMSE", "Testing RMSE", "Training $R$",
                                         "Testing $R$"};

typedef struct {
    char model[32], metric[32], expected[8], reason[512];
    double paper, tol;
} entry;

static entry E[MAX_ENTRIES];
static size_t nE;

static void read_paper(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char line[1024];
    size_t lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (nE == MAX_ENTRIES) pc_cli_die("%s: more than %d entries", path, MAX_ENTRIES);
        entry *e = &E[nE];
        char paper[32], tol[32];
        line[strcspn(line, "\n")] = '\0';
        char *f[6];
        int nf = 0;
        for (char *s = line; nf < 6;) {
            f[nf++] = s;
            char *t = strchr(s, '\t');
            if (!t) break;
            *t = '\0';
            s = t + 1;
        }
        if (nf != 6) pc_cli_die("%s: line %zu: expected 6 tab-separated fields", path, lineno);
        snprintf(e->model, sizeof e->model, "%s", f[0]);
        snprintf(e->metric, sizeof e->metric, "%s", f[1]);
        snprintf(paper, sizeof paper, "%s", f[2]);
        snprintf(tol, sizeof tol, "%s", f[3]);
        snprintf(e->expected, sizeof e->expected, "%s", f[4]);
        snprintf(e->reason, sizeof e->reason, "%s", f[5]);
        e->paper = strcmp(paper, "NA") ? pc_cli_double("paper value", paper) : NAN;
        e->tol = strcmp(tol, "NA") ? pc_cli_double("tolerance", tol) : NAN;
        if (strcmp(e->expected, "yes") && strcmp(e->expected, "no"))
            pc_cli_die("%s: line %zu: expected must be yes or no", path, lineno);
        nE++;
    }
    fclose(fp);
}

static const entry *find(const char *model, const char *metric)
{
    for (size_t i = 0; i < nE; i++)
        if (!strcmp(E[i].model, model) && !strcmp(E[i].metric, metric)) return &E[i];
    return NULL;
}

/* Letters-only macro stem of a model name: "NARX-R-freerun" -> "NarxFreerun". */
static void stem(const char *model, char *out, size_t n)
{
    static const struct { const char *m, *s; } map[] = {
        {"BP", "Bp"}, {"Elman-LM", "Elman"}, {"NARX-R", "Narx"},
        {"Elman-LM-exact", "ElmanExact"}, {"NARX-R-freerun", "NarxFreerun"},
        {"ARX-linear", "Arx"}, {"NARX-R-independent-u", "NarxIndep"}, {"Figure-4", "FigFour"}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(model, map[i].m)) { snprintf(out, n, "%s", map[i].s); return; }
    size_t k = 0; /* fallback: letters of the name, first of each word upper-case */
    int up = 1;
    for (const char *s = model; *s && k + 1 < n; s++) {
        if (!isalpha((unsigned char)*s)) { up = 1; continue; }
        out[k++] = up ? toupper((unsigned char)*s) : tolower((unsigned char)*s);
        up = 0;
    }
    out[k] = '\0';
}

static const char *const METRIC_STEM[] = {"TrainRmse", "TestRmse", "TrainR", "TestR"};

/* A number for a LaTeX table cell, with a true minus sign. */
static void tex_num(char *buf, size_t n, double v)
{
    if (v < 0) snprintf(buf, n, "$-$%.4f", -v);
    else snprintf(buf, n, "%.4f", v);
}

int main(int argc, char **argv)
{
    pc_cli_init("table1-model-comparison");
    if (argc < 8)
        pc_cli_die("usage: table1-model-comparison PAPER.tsv OUT.tsv MACROS.tex ROWS.tex CANON "
                   "SEEDS MODEL=TEMPLATE...");
    read_paper(argv[1]);
    uint64_t canon = pc_cli_u64("CANON", argv[5]);
    uint64_t seeds[MAX_SEEDS];
    size_t ns = 0;
    char seedbuf[8192];
    snprintf(seedbuf, sizeof seedbuf, "%s", argv[6]);
    for (char *t = strtok(seedbuf, ","); t; t = strtok(NULL, ",")) {
        if (ns == MAX_SEEDS) pc_cli_die("SEEDS: more than %d seeds", MAX_SEEDS);
        seeds[ns++] = pc_cli_u64("SEEDS", t);
    }
    int have_canon = 0;
    for (size_t i = 0; i < ns; i++) have_canon |= seeds[i] == canon;
    if (!have_canon) pc_cli_die("SEEDS must contain the canonical seed %llu", (unsigned long long)canon);

    size_t nm = 0;
    char models[MAX_MODELS][32];
    double val[MAX_MODELS][4][MAX_SEEDS], single[MAX_MODELS][4];
    for (int a = 7; a < argc; a++) {
        char *eq = strchr(argv[a], '=');
        if (!eq || nm == MAX_MODELS) pc_cli_die("'%s' is not MODEL=TEMPLATE", argv[a]);
        snprintf(models[nm], sizeof models[nm], "%.*s", (int)(eq - argv[a]), argv[a]);
        const char *tmpl = eq + 1, *at = strchr(tmpl, '@');
        if (!at) pc_cli_die("template '%s' has no '@' for the seed", tmpl);
        for (size_t s = 0; s < ns; s++) {
            char path[1024], err[512];
            snprintf(path, sizeof path, "%.*s%llu%s", (int)(at - tmpl), tmpl,
                     (unsigned long long)seeds[s], at + 1);
            pc_scores sc;
            if (pc_scores_read(path, &sc, err, sizeof err)) pc_cli_die("%s", err);
            double v[4] = {sc.train_rmse, sc.test_rmse, sc.train_r, sc.test_r};
            for (int k = 0; k < 4; k++) {
                val[nm][k][s] = v[k];
                if (seeds[s] == canon) single[nm][k] = v[k];
            }
        }
        nm++;
    }

    FILE *fp, *om_fp, *orow_fp;
    fp = pc_cli_create(argv[2]);
    om_fp = pc_cli_create(argv[3]);
    orow_fp = pc_cli_create(argv[4]);
    pc_io_provenance(fp, "table1-model-comparison");
    fprintf(fp, "# paper values and tolerances: %s (tolerance applied to the seed mean)\n", argv[1]);
    fprintf(fp, "# canonical seed: %llu; seeds: %s\n", (unsigned long long)canon, argv[6]);
    fprintf(fp, "# metrics on the normalised scale; seed_sd is the sample standard deviation\n");
    fprintf(fp, "model\tmetric\tpaper\tsingle_run\tseed_mean\tseed_sd\tseed_min\tseed_max\tn_seeds\tstatus\n");
    fprintf(om_fp, "%% generated by experiments/table1-model-comparison\n");
    fprintf(orow_fp, "%% generated by experiments/table1-model-comparison: rows of the report's Table 1\n");
    double mean[MAX_MODELS][4];
    int nrepro = 0, nnot = 0;
    for (size_t m = 0; m < nm; m++) {
        char st[32];
        stem(models[m], st, sizeof st);
        for (int k = 0; k < 4; k++) {
            double s = 0, q = 0, lo = INFINITY, hi = -INFINITY;
            for (size_t i = 0; i < ns; i++) {
                double x = val[m][k][i];
                s += x;
                lo = fmin(lo, x), hi = fmax(hi, x);
            }
            double mu = s / ns;
            for (size_t i = 0; i < ns; i++) q += (val[m][k][i] - mu) * (val[m][k][i] - mu);
            double sd = ns > 1 ? sqrt(q / (ns - 1)) : NAN;
            mean[m][k] = mu;
            const entry *e = find(models[m], METRICS[k]);
            char status[600];
            int within = 0;
            if (!e) {
                snprintf(status, sizeof status, "extra: no paper value");
            } else {
                within = fabs(mu - e->paper) <= e->tol;
                if (within) snprintf(status, sizeof status, "reproduced");
                else snprintf(status, sizeof status, "not reproduced: %s",
                              strcmp(e->expected, "yes") ? "seed mean outside the tolerance" : e->reason);
                within ? nrepro++ : nnot++;
            }
            fprintf(fp, "%s\t%s\t", models[m], METRICS[k]);
            if (e) fprintf(fp, "%.4f", e->paper); else fprintf(fp, "NA");
            fprintf(fp, "\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%zu\t%s\n", single[m][k], mu, sd, lo,
                    hi, ns, status);
            char name[96];
#define MAC(suffix, ...) (snprintf(name, sizeof name, "TabOne%s%s%s", st, METRIC_STEM[k], suffix), \
                          pc_io_macrof(om_fp, name, __VA_ARGS__))
            MAC("Single", "%.4f", single[m][k]);
            MAC("Mean", "%.4f", mu);
            MAC("Sd", "%.4f", sd);
            MAC("Min", "%.4f", lo);
            MAC("Max", "%.4f", hi);
            MAC("N", "%zu", ns);
            if (e) {
                MAC("Paper", "%.4f", e->paper);
                MAC("Tol", "%.2f", e->tol);
                MAC("Status", "%s", within ? "reproduced" : "not reproduced");
            }
#undef MAC
            char paper_s[32] = "--", tol_s[32] = "--";
            if (e) {
                snprintf(paper_s, sizeof paper_s, "%.4f", e->paper);
                snprintf(tol_s, sizeof tol_s, "$\\pm$%.2f", e->tol);
            }
            char single_s[32], mean_s[32];
            tex_num(single_s, sizeof single_s, single[m][k]);
            tex_num(mean_s, sizeof mean_s, mu);
            fprintf(orow_fp, "%s & %s & %s & %s & %s $\\pm$ %.4f & %s & %s \\\\\n",
                    k == 0 ? models[m] : "", METRIC_TEX[k], paper_s, single_s, mean_s, sd, tol_s,
                    e ? (within ? "reproduced" : "\\textbf{not reproduced}") : "extra");
        }
        /* The closing rule is written here, not after \input in the report:
         * a rule right after an \input inside a tabular is a misplaced
         * \noalign. */
        fprintf(orow_fp, m + 1 < nm ? "\\midrule\n" : "\\bottomrule\n");
    }
    /* The paper's qualitative claims on the testing block, across seed means. */
    int ib = -1, ie = -1, in = -1;
    for (size_t m = 0; m < nm; m++) {
        if (!strcmp(models[m], "BP")) ib = (int)m;
        if (!strcmp(models[m], "Elman-LM")) ie = (int)m;
        if (!strcmp(models[m], "NARX-R")) in = (int)m;
    }
    if (ib >= 0 && ie >= 0 && in >= 0) {
        struct { const char *name; int holds; } c[] = {
            {"test_r_narx_gt_elman", mean[in][3] > mean[ie][3]},
            {"test_r_elman_gt_bp", mean[ie][3] > mean[ib][3]},
            {"test_rmse_narx_lt_elman", mean[in][1] < mean[ie][1]},
            {"test_rmse_elman_lt_bp", mean[ie][1] < mean[ib][1]}};
        static const char *const cstem[] = {"RNarxElman", "RElmanBp", "RmseNarxElman", "RmseElmanBp"};
        for (int i = 0; i < 4; i++) {
            const entry *e = find("claim", c[i].name);
            fprintf(fp, "claim\t%s\tNA\tNA\tNA\tNA\tNA\tNA\t%zu\t%s\n", c[i].name, ns,
                    c[i].holds ? "reproduced"
                               : (e && !strcmp(e->expected, "yes") ? "not reproduced: expected deviation"
                                                                   : "not reproduced: ordering reversed"));
            char name[64];
            snprintf(name, sizeof name, "TabOneClaim%s", cstem[i]);
            pc_io_macro(om_fp, name, c[i].holds ? "holds" : "does not hold");
        }
    }
    /* The paper's other published values (regression-line annotations of
     * Figures 8-9, the force range of Figure 4): rows without a tolerance,
     * typeset in the report from this same file as Paper<Model><Metric>, the
     * metric in camel case ("train_fit_r" -> "TrainFitR"). */
    for (size_t i = 0; i < nE; i++) {
        if (!isnan(E[i].tol) || !strcmp(E[i].model, "claim")) continue;
        char st[32], cm[64], name[128];
        stem(E[i].model, st, sizeof st);
        size_t k = 0;
        int up = 1;
        for (const char *s = E[i].metric; *s && k + 1 < sizeof cm; s++) {
            if (*s == '_') { up = 1; continue; }
            cm[k++] = up ? toupper((unsigned char)*s) : *s;
            up = 0;
        }
        cm[k] = '\0';
        snprintf(name, sizeof name, "Paper%s%s", st, cm);
        pc_io_macrof(om_fp, name, "%g", E[i].paper);
    }
    /* Paired by seed: NARX-R minus the linear ARX and minus NARX-R on an
     * independent input, on the testing block (mean, sd, and the number of
     * seeds in which NARX-R is the better of the two). */
    static const struct { const char *model, *stem; } pairs[] = {
        {"ARX-linear", "Arx"}, {"NARX-R-independent-u", "Indep"}};
    for (size_t q = 0; in >= 0 && q < sizeof pairs / sizeof pairs[0]; q++) {
        int jm = -1;
        for (size_t m = 0; m < nm; m++)
            if (!strcmp(models[m], pairs[q].model)) jm = (int)m;
        if (jm < 0) continue;
        for (int k = 1; k <= 3; k += 2) { /* 1 = test_rmse, 3 = test_r */
            double s = 0, s2 = 0;
            int wins = 0;
            for (size_t i = 0; i < ns; i++) {
                double dlt = val[in][k][i] - val[jm][k][i];
                s += dlt;
                wins += k == 1 ? dlt < 0 : dlt > 0;
            }
            double mu = s / ns;
            for (size_t i = 0; i < ns; i++) {
                double dlt = val[in][k][i] - val[jm][k][i] - mu;
                s2 += dlt * dlt;
            }
            char name[96];
            snprintf(name, sizeof name, "TabOnePair%s%sMean", pairs[q].stem, METRIC_STEM[k]);
            pc_io_macrof(om_fp, name, "$%+.4f$", mu); /* math mode: a true minus sign */
            snprintf(name, sizeof name, "TabOnePair%s%sSd", pairs[q].stem, METRIC_STEM[k]);
            pc_io_macrof(om_fp, name, "%.4f", ns > 1 ? sqrt(s2 / (ns - 1)) : NAN);
            snprintf(name, sizeof name, "TabOnePair%s%sWins", pairs[q].stem, METRIC_STEM[k]);
            pc_io_macrof(om_fp, name, "%d", wins);
        }
    }
    pc_io_macrof(om_fp, "TabOneNEntries", "%d", nrepro + nnot);
    pc_io_macrof(om_fp, "TabOneNReproduced", "%d", nrepro);
    pc_io_macrof(om_fp, "TabOneNNotReproduced", "%d", nnot);
    pc_io_macrof(om_fp, "TabOneNSeeds", "%zu", ns);
    pc_io_macrof(om_fp, "TabOneCanonicalSeed", "%llu", (unsigned long long)canon);
    pc_cli_finish();
    return 0;
}
