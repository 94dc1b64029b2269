/* table1-model-comparison -- Table 1 of the paper: RMSE (eq. 14) and R (eq. 15)
 * on the training and testing blocks for BP, Elman-LM and NARX-R, twice:
 *   principled: choices made on the training block (select-hyperparameters),
 *               the canonical single run and the spread over the seeds;
 *   calibrated: the settings calibrate-to-paper chose by looking at the testing
 *               block of seeds 1-5 (labelled so everywhere), over all seeds;
 * each against the paper's values and the per-entry tolerances of
 * paper-table1.tsv; plus extra rows, the paper's qualitative claims on both
 * columns, and paired comparisons over the seeds (sign test, paired t).
 * Writes the table, the report's macros and the report's table rows.
 * usage: table1-model-comparison PAPER.tsv OUT.tsv MACROS.tex ROWS.tex CANON SEEDS
 *          MODEL=TEMPLATE... [cal:MODEL=TEMPLATE...] [unsearched:SEEDS]
 *          [pair:MODEL_A:MODEL_B...] [range:TEMPLATE] [calrange:TEMPLATE]
 *   SEEDS: comma-separated list; TEMPLATE: metrics path with '@' for the seed;
 *   cal: the calibrated run of one of the paper's models;
 *   unsearched: the seeds (among SEEDS) the calibration search never saw; the
 *               calibrated entries are also scored on their mean alone;
 *   pair: paired differences A - B of the testing metrics over the seeds;
 *   range, calrange: the records (pcsim's columns) of the principled and the
 *               calibrated rows; the RMSEs are also given in newtons, each
 *               seed's normalised RMSE times its record's range of the noisy
 *               force (the scale of eq. 13).
 * Beside each mean: the median, and how many seeds lie within the tolerance
 * on their own (and above or below it), since a mean can be within while few
 * or no seeds are. */
#include "pc_cli.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_protocol.h"
#include "pc_records.h"
#include "pc_stats.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_MODELS 16
#define MAX_SEEDS 1000
#define MAX_ENTRIES 64
#define MAX_PAIRS 16

static const char *const METRICS[] = {"train_rmse", "test_rmse", "train_r", "test_r"};
static const char *const METRIC_TEX[] = {"Train.\\ RMSE", "Test.\\ RMSE", "Train.\\ $R$", "Test.\\ $R$"};
static const char *const METRIC_STEM[] = {"TrainRmse", "TestRmse", "TrainR", "TestR"};

typedef struct {
    char model[32], metric[32], expected[8], reason[512], cal_expected[8], cal_reason[512];
    double paper, tol;
} entry;

static entry E[MAX_ENTRIES];
static size_t nE;

static void read_paper(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) pc_cli_die("%s: cannot open", path);
    char line[2048];
    size_t lineno = 0;
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (nE == MAX_ENTRIES) pc_cli_die("%s: more than %d entries", path, MAX_ENTRIES);
        entry *e = &E[nE];
        char *f[10];
        if (pc_cli_split_tabs(line, f, 10) != 8)
            pc_cli_die("%s: line %zu: expected 8 tab-separated fields", path, lineno);
        snprintf(e->model, sizeof e->model, "%s", f[0]);
        snprintf(e->metric, sizeof e->metric, "%s", f[1]);
        e->paper = strcmp(f[2], "NA") ? pc_cli_double("paper value", f[2]) : NAN;
        e->tol = strcmp(f[3], "NA") ? pc_cli_double("tolerance", f[3]) : NAN;
        snprintf(e->expected, sizeof e->expected, "%s", f[4]);
        snprintf(e->reason, sizeof e->reason, "%s", f[5]);
        snprintf(e->cal_expected, sizeof e->cal_expected, "%s", f[6]);
        snprintf(e->cal_reason, sizeof e->cal_reason, "%s", f[7]);
        if (strcmp(e->expected, "yes") && strcmp(e->expected, "no"))
            pc_cli_die("%s: line %zu: expected must be yes or no", path, lineno);
        if (strcmp(e->cal_expected, "yes") && strcmp(e->cal_expected, "no") && strcmp(e->cal_expected, "NA"))
            pc_cli_die("%s: line %zu: calibrated_expected must be yes, no or NA", path, lineno);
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
        {"ARX-linear", "Arx"}, {"NARX-R-independent-u", "NarxIndep"}, {"Figure-4", "FigFour"},
        {"harmonic-time", "Harmonic"}, {"Elman-oscillator", "ElmanOsc"},
        {"Elman-oscillator-zero-input", "ElmanOscZero"}};
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (!strcmp(model, map[i].m)) { snprintf(out, n, "%s", map[i].s); return; }
    size_t k = 0; /* fallback: letters of the name, first of each word upper-case */
    int up = 1;
    for (const char *s = model; *s && k + 1 < n; s++) {
        if (!isalpha((unsigned char)*s)) { up = 1; continue; }
        out[k++] = (char)(up ? toupper((unsigned char)*s) : tolower((unsigned char)*s));
        up = 0;
    }
    out[k] = '\0';
}

/* A p-value for the text: two significant digits, powers of ten typeset. */
static void tex_p(char *buf, size_t n, double p)
{
    if (!(p > 0)) { snprintf(buf, n, "%s", p == 0 ? "0" : "--"); return; }
    if (p >= 1e-3) { snprintf(buf, n, "%.2g", p); return; }
    int e = (int)floor(log10(p));
    double m = p / pow(10.0, e);
    if (m >= 9.95) m /= 10.0, e++;
    snprintf(buf, n, "\\ensuremath{%.1f\\times10^{%d}}", m, e);
}

/* A number for a LaTeX table cell, with a true minus sign. */
static void tex_num(char *buf, size_t n, double v)
{
    if (v < 0) snprintf(buf, n, "$-$%.4f", -v);
    else snprintf(buf, n, "%.4f", v);
}

typedef struct {
    char name[32];
    double val[4][MAX_SEEDS];
    double single[4], mean[4], sd[4], lo[4], hi[4], median[4];
} model;

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double median(const double *v, size_t n)
{
    static double t[MAX_SEEDS];
    memcpy(t, v, n * sizeof *t);
    qsort(t, n, sizeof *t, cmp_double);
    return n % 2 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}

/* The range of the noisy force of each seed's record (newtons). */
static double range_p[MAX_SEEDS], range_c[MAX_SEEDS];
static int have_range_p, have_range_c;

static void read_ranges(double *r, const char *tmpl, const uint64_t *seeds, size_t ns)
{
    for (size_t s = 0; s < ns; s++) {
        char path[1024], err[512];
        pc_cli_template(tmpl, seeds[s], path, sizeof path);
        pc_record rec = {0};
        if (pc_record_read(path, "u_mm", "fc_noisy_N", &rec, err, sizeof err)) pc_cli_die("%s", err);
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < rec.n; i++) lo = fmin(lo, rec.y[i]), hi = fmax(hi, rec.y[i]);
        pc_record_free(&rec);
        if (!(hi > lo)) pc_cli_die("%s: the force is constant", path);
        r[s] = hi - lo;
    }
}

/* The mean over the seeds of metric k in newtons. */
static double mean_newton(const model *m, int k, const double *r, size_t ns)
{
    double s = 0;
    for (size_t i = 0; i < ns; i++) s += m->val[k][i] * r[i];
    return s / (double)ns;
}

/* How many seeds lie within the tolerance of e, above it and below it. */
static void seed_counts(const model *m, int k, const entry *e, size_t ns, size_t *in, size_t *above,
                        size_t *below)
{
    *in = *above = *below = 0;
    for (size_t i = 0; i < ns; i++) {
        double v = m->val[k][i];
        if (v > e->paper + e->tol) ++*above;
        else if (v < e->paper - e->tol) ++*below;
        else ++*in;
    }
}

static model M[MAX_MODELS], C[3]; /* principled/extra rows; calibrated BP, Elman-LM, NARX-R */
static int have_cal[3];
static int unsearched[MAX_SEEDS]; /* 1 where seeds[s] was never searched */
static size_t n_unsearched;

/* The mean of a calibrated metric over the unsearched seeds alone. */
static double unsearched_mean(const model *c, int k, size_t ns)
{
    double s = 0;
    for (size_t i = 0; i < ns; i++)
        if (unsearched[i]) s += c->val[k][i];
    return s / (double)n_unsearched;
}
static const char *const PAPER_MODELS[3] = {"BP", "Elman-LM", "NARX-R"};

static void read_model(model *m, const char *name, const char *tmpl, const uint64_t *seeds,
                       size_t ns, uint64_t canon)
{
    snprintf(m->name, sizeof m->name, "%s", name);
    for (size_t s = 0; s < ns; s++) {
        char path[1024], err[512];
        pc_cli_template(tmpl, seeds[s], path, sizeof path);
        pc_scores sc;
        if (pc_scores_read(path, &sc, err, sizeof err)) pc_cli_die("%s", err);
        double v[4] = {sc.train_rmse, sc.test_rmse, sc.train_r, sc.test_r};
        for (int k = 0; k < 4; k++) {
            m->val[k][s] = v[k];
            if (seeds[s] == canon) m->single[k] = v[k];
        }
    }
    for (int k = 0; k < 4; k++) {
        pc_stats_mean_sd(m->val[k], ns, &m->mean[k], &m->sd[k]);
        m->lo[k] = INFINITY, m->hi[k] = -INFINITY;
        for (size_t s = 0; s < ns; s++) m->lo[k] = fmin(m->lo[k], m->val[k][s]), m->hi[k] = fmax(m->hi[k], m->val[k][s]);
        m->median[k] = median(m->val[k], ns);
    }
}

static int within(const entry *e, double mean) { return fabs(mean - e->paper) <= e->tol; }

int main(int argc, char **argv)
{
    pc_cli_init("table1-model-comparison");
    if (argc < 8)
        pc_cli_die("usage: table1-model-comparison PAPER.tsv OUT.tsv MACROS.tex ROWS.tex CANON "
                   "SEEDS MODEL=TEMPLATE... [cal:MODEL=TEMPLATE...] [pair:A:B...]");
    read_paper(argv[1]);
    uint64_t canon = pc_cli_u64("CANON", argv[5]);
    static uint64_t seeds[MAX_SEEDS];
    size_t ns = pc_cli_seed_list("SEEDS", argv[6], seeds, MAX_SEEDS);
    int have_canon = 0;
    for (size_t i = 0; i < ns; i++) have_canon |= seeds[i] == canon;
    if (!have_canon) pc_cli_die("SEEDS must contain the canonical seed %llu", (unsigned long long)canon);

    size_t nm = 0, np = 0;
    char pairs[MAX_PAIRS][2][32];
    for (int a = 7; a < argc; a++) {
        if (!strncmp(argv[a], "pair:", 5)) {
            const char *p = argv[a] + 5, *c = strchr(p, ':');
            if (!c || np == MAX_PAIRS) pc_cli_die("'%s' is not pair:MODEL_A:MODEL_B", argv[a]);
            snprintf(pairs[np][0], 32, "%.*s", (int)(c - p), p);
            snprintf(pairs[np][1], 32, "%s", c + 1);
            np++;
            continue;
        }
        if (!strncmp(argv[a], "range:", 6)) {
            read_ranges(range_p, argv[a] + 6, seeds, ns);
            have_range_p = 1;
            continue;
        }
        if (!strncmp(argv[a], "calrange:", 9)) {
            read_ranges(range_c, argv[a] + 9, seeds, ns);
            have_range_c = 1;
            continue;
        }
        if (!strncmp(argv[a], "unsearched:", 11)) {
            static uint64_t us[MAX_SEEDS];
            if (!argv[a][11]) continue; /* every seed was searched */
            size_t nus = pc_cli_seed_list("unsearched", argv[a] + 11, us, MAX_SEEDS);
            for (size_t i = 0; i < nus; i++) {
                size_t j = 0;
                while (j < ns && seeds[j] != us[i]) j++;
                if (j == ns) pc_cli_die("unsearched: seed %llu is not in SEEDS", (unsigned long long)us[i]);
                if (!unsearched[j]) unsearched[j] = 1, n_unsearched++;
            }
            continue;
        }
        int cal = !strncmp(argv[a], "cal:", 4);
        const char *spec = cal ? argv[a] + 4 : argv[a];
        char *eq = strchr(spec, '=');
        if (!eq) pc_cli_die("'%s' is not MODEL=TEMPLATE", argv[a]);
        char name[32];
        snprintf(name, sizeof name, "%.*s", (int)(eq - spec), spec);
        if (cal) {
            int k = -1;
            for (int i = 0; i < 3; i++)
                if (!strcmp(name, PAPER_MODELS[i])) k = i;
            if (k < 0) pc_cli_die("cal:%s: only BP, Elman-LM and NARX-R have a calibrated run", name);
            read_model(&C[k], name, eq + 1, seeds, ns, canon);
            have_cal[k] = 1;
        } else {
            if (nm == MAX_MODELS) pc_cli_die("more than %d models", MAX_MODELS);
            read_model(&M[nm++], name, eq + 1, seeds, ns, canon);
        }
    }

    FILE *o = pc_cli_create(argv[2]), *om = pc_cli_create(argv[3]), *orow = pc_cli_create(argv[4]);
    pc_io_provenance(o, "table1-model-comparison");
    fprintf(o, "# paper values and tolerances: %s (tolerance applied to the seed mean)\n", argv[1]);
    fprintf(o, "# canonical seed: %llu; seeds: %s\n", (unsigned long long)canon, argv[6]);
    fprintf(o, "# metrics on the normalised scale; *_sd is the sample standard deviation\n");
    fprintf(o, "# calibrated_*: the CALIBRATED reading (settings chosen by looking at the testing block\n"
               "# of the search seeds, experiments/calibrate-to-paper), over all the seeds above;\n"
               "# calibrated_unsearched_*: the same over the seeds the search never saw, alone\n");
    fprintf(o, "model\tmetric\tpaper\tsingle_run\tseed_mean\tseed_sd\tseed_min\tseed_max\tn_seeds\tstatus\t"
               "calibrated_mean\tcalibrated_sd\tcalibrated_n_seeds\tcalibrated_status\t"
               "calibrated_unsearched_mean\tcalibrated_unsearched_n_seeds\tcalibrated_unsearched_status\t"
               "seed_median\tn_seeds_within\tcalibrated_median\tcalibrated_n_seeds_within\n");
    fprintf(om, "%% generated by experiments/table1-model-comparison\n");
    fprintf(orow, "%% generated by experiments/table1-model-comparison: rows of the report's Table 1\n");
    int nrepro = 0, nnot = 0, ncal = 0, ncal_not = 0, nuns = 0, nuns_not = 0;
    for (size_t m = 0; m < nm; m++) {
        char st[32];
        stem(M[m].name, st, sizeof st);
        int pk = -1;
        for (int i = 0; i < 3; i++)
            if (!strcmp(M[m].name, PAPER_MODELS[i])) pk = i;
        for (int k = 0; k < 4; k++) {
            const entry *e = find(M[m].name, METRICS[k]);
            if (e && isnan(e->tol)) e = NULL;
            char status[600] = "extra: no paper value", cstatus[600] = "NA";
            int in = 0, cin = 0, has_cal = e && pk >= 0 && have_cal[pk];
            if (e) {
                in = within(e, M[m].mean[k]);
                if (in) snprintf(status, sizeof status, "reproduced");
                else snprintf(status, sizeof status, "not reproduced: %s",
                              strcmp(e->expected, "yes") ? "seed mean outside the tolerance" : e->reason);
                in ? nrepro++ : nnot++;
            }
            if (has_cal) {
                cin = within(e, C[pk].mean[k]);
                if (cin) snprintf(cstatus, sizeof cstatus, "reproduced");
                else snprintf(cstatus, sizeof cstatus, "not reproduced: %s",
                              strcmp(e->cal_expected, "yes") ? "seed mean outside the tolerance" : e->cal_reason);
                cin ? ncal++ : ncal_not++;
            }
            fprintf(o, "%s\t%s\t", M[m].name, METRICS[k]);
            if (e) fprintf(o, "%.4f", e->paper); else fprintf(o, "NA");
            fprintf(o, "\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%zu\t%s", M[m].single[k], M[m].mean[k], M[m].sd[k],
                    M[m].lo[k], M[m].hi[k], ns, status);
            if (has_cal) fprintf(o, "\t%.6f\t%.6f\t%zu\t%s", C[pk].mean[k], C[pk].sd[k], ns, cstatus);
            else fprintf(o, "\tNA\tNA\tNA\tNA");
            int uin = 0;
            double um = NAN;
            if (has_cal && n_unsearched) {
                um = unsearched_mean(&C[pk], k, ns);
                uin = within(e, um);
                uin ? nuns++ : nuns_not++;
                fprintf(o, "\t%.6f\t%zu\t%s", um, n_unsearched, uin ? "reproduced" : "not reproduced");
            } else fprintf(o, "\tNA\tNA\tNA");
            size_t pin = 0, pab = 0, pbe = 0, cin_n = 0, cab = 0, cbe = 0;
            if (e) seed_counts(&M[m], k, e, ns, &pin, &pab, &pbe);
            if (has_cal) seed_counts(&C[pk], k, e, ns, &cin_n, &cab, &cbe);
            fprintf(o, "\t%.6f\t", M[m].median[k]);
            if (e) fprintf(o, "%zu", pin); else fprintf(o, "NA");
            if (has_cal) fprintf(o, "\t%.6f\t%zu\n", C[pk].median[k], cin_n);
            else fprintf(o, "\tNA\tNA\n");
            char name[96];
#define MAC(suffix, ...) (snprintf(name, sizeof name, "TabOne%s%s%s", st, METRIC_STEM[k], suffix), \
                          pc_io_macrof(om, name, __VA_ARGS__))
            MAC("Single", "%.4f", M[m].single[k]);
            MAC("Mean", "%.4f", M[m].mean[k]);
            MAC("Sd", "%.4f", M[m].sd[k]);
            MAC("Min", "%.4f", M[m].lo[k]);
            MAC("Max", "%.4f", M[m].hi[k]);
            MAC("N", "%zu", ns);
            MAC("Median", "%.4f", M[m].median[k]);
            if (k < 2 && have_range_p) MAC("MeanN", "%.1f", mean_newton(&M[m], k, range_p, ns));
            if (e) {
                MAC("Paper", "%.4f", e->paper);
                MAC("Tol", "%.2f", e->tol);
                MAC("Status", "%s", in ? "reproduced" : "not reproduced");
                MAC("NWithin", "%zu", pin);
                MAC("NAboveTol", "%zu", pab);
                MAC("NBelowTol", "%zu", pbe);
                size_t reach = 0; /* seeds at or beyond the paper's value */
                for (size_t i = 0; i < ns; i++) reach += k < 2 ? M[m].val[k][i] <= e->paper : M[m].val[k][i] >= e->paper;
                MAC("NReachPaper", "%zu", reach);
            }
            if (has_cal) {
                /* the canonical seed's calibrated run: the one its figures draw */
                MAC("CalSingle", "%.4f", C[pk].single[k]);
                MAC("CalMean", "%.4f", C[pk].mean[k]);
                MAC("CalSd", "%.4f", C[pk].sd[k]);
                MAC("CalMin", "%.4f", C[pk].lo[k]);
                MAC("CalMax", "%.4f", C[pk].hi[k]);
                MAC("CalMedian", "%.4f", C[pk].median[k]);
                MAC("CalStatus", "%s", cin ? "reproduced" : "not reproduced");
                MAC("CalNWithin", "%zu", cin_n);
                MAC("CalNAboveTol", "%zu", cab);
                MAC("CalNBelowTol", "%zu", cbe);
                MAC("CalMedianStatus", "%s", within(e, C[pk].median[k]) ? "within" : "outside");
                if (k < 2 && have_range_c) MAC("CalMeanN", "%.1f", mean_newton(&C[pk], k, range_c, ns));
                /* The calibrated seeds above the tolerance band: their range. */
                double alo = INFINITY, ahi = -INFINITY;
                for (size_t i = 0; i < ns; i++)
                    if (C[pk].val[k][i] > e->paper + e->tol)
                        alo = fmin(alo, C[pk].val[k][i]), ahi = fmax(ahi, C[pk].val[k][i]);
                if (cab) {
                    MAC("CalAboveTolMin", "%.2f", alo);
                    MAC("CalAboveTolMax", "%.2f", ahi);
                }
            }
            if (e) MAC("MedianStatus", "%s", within(e, M[m].median[k]) ? "within" : "outside");
            if (!isnan(um)) {
                MAC("CalUnsMean", "%.4f", um);
                MAC("CalUnsStatus", "%s", uin ? "reproduced" : "not reproduced");
            }
#undef MAC
            char paper_s[32] = "--", tol_s[32] = "--", single_s[32], mean_s[32], cal_s[64] = "--";
            char med_s[32], cmed_s[32] = "--", rep_s[48] = "", crep_s[48] = "";
            tex_num(med_s, sizeof med_s, M[m].median[k]);
            if (has_cal) tex_num(cmed_s, sizeof cmed_s, C[pk].median[k]);
            if (e) snprintf(rep_s, sizeof rep_s, "%s (%zu)", in ? "yes" : "\\textbf{no}", pin);
            if (has_cal) snprintf(crep_s, sizeof crep_s, "%s (%zu)", cin ? "yes" : "\\textbf{no}", cin_n);
            if (e) {
                snprintf(paper_s, sizeof paper_s, "%.4f", e->paper);
                snprintf(tol_s, sizeof tol_s, "$\\pm$%.2f", e->tol);
            }
            tex_num(single_s, sizeof single_s, M[m].single[k]);
            tex_num(mean_s, sizeof mean_s, M[m].mean[k]);
            if (has_cal) {
                char cm[32];
                tex_num(cm, sizeof cm, C[pk].mean[k]);
                snprintf(cal_s, sizeof cal_s, "%s $\\pm$ %.4f", cm, C[pk].sd[k]);
            }
            fprintf(orow, "%s & %s & %s & %s & %s $\\pm$ %.4f & %s & %s & %s & %s & %s & %s \\\\\n",
                    k == 0 ? M[m].name : "", METRIC_TEX[k], paper_s, single_s, mean_s, M[m].sd[k], med_s,
                    rep_s, cal_s, cmed_s, crep_s, tol_s);
        }
        /* Seeds on which all four entries lie within their tolerances at
         * once (the paper's models only). */
        if (pk >= 0) {
            const entry *ek[4];
            int ok = 1;
            for (int k = 0; k < 4; k++) ok &= (ek[k] = find(M[m].name, METRICS[k])) != NULL && !isnan(ek[k]->tol);
            if (ok) {
                size_t np_all = 0, nc_all = 0;
                for (size_t i = 0; i < ns; i++) {
                    int a = 1, c = have_cal[pk];
                    for (int k = 0; k < 4; k++) {
                        a &= fabs(M[m].val[k][i] - ek[k]->paper) <= ek[k]->tol;
                        if (have_cal[pk]) c &= fabs(C[pk].val[k][i] - ek[k]->paper) <= ek[k]->tol;
                    }
                    np_all += a, nc_all += c;
                }
                char name[96];
                size_t pe = 0, ce = 0; /* entries reproduced on the seed mean */
                for (int k = 0; k < 4; k++) {
                    pe += within(ek[k], M[m].mean[k]);
                    if (have_cal[pk]) ce += within(ek[k], C[pk].mean[k]);
                }
                snprintf(name, sizeof name, "TabOne%sNEntriesReproduced", st);
                pc_io_macrof(om, name, "%zu", pe);
                if (have_cal[pk]) {
                    snprintf(name, sizeof name, "TabOne%sCalNEntriesReproduced", st);
                    pc_io_macrof(om, name, "%zu", ce);
                }
                snprintf(name, sizeof name, "TabOne%sNSeedsAllWithin", st);
                pc_io_macrof(om, name, "%zu", np_all);
                if (have_cal[pk]) {
                    snprintf(name, sizeof name, "TabOne%sCalNSeedsAllWithin", st);
                    pc_io_macrof(om, name, "%zu", nc_all);
                }
            }
        }
        /* The closing rule is written here, not after \input in the report:
         * a rule right after an \input inside a tabular is a misplaced
         * \noalign. */
        fprintf(orow, m + 1 < nm ? "\\midrule\n" : "\\bottomrule\n");
    }
    /* The paper's qualitative claims on the testing block, across seed means,
     * on both readings. */
    int ib = -1, ie = -1, in = -1;
    for (size_t m = 0; m < nm; m++) {
        if (!strcmp(M[m].name, "BP")) ib = (int)m;
        if (!strcmp(M[m].name, "Elman-LM")) ie = (int)m;
        if (!strcmp(M[m].name, "NARX-R")) in = (int)m;
    }
    if (ib >= 0 && ie >= 0 && in >= 0) {
        static const char *const cname[] = {"test_r_narx_gt_elman", "test_r_elman_gt_bp",
                                            "test_rmse_narx_lt_elman", "test_rmse_elman_lt_bp"};
        static const char *const cstem[] = {"RNarxElman", "RElmanBp", "RmseNarxElman", "RmseElmanBp"};
        const double *pm[3] = {M[ib].mean, M[ie].mean, M[in].mean};
        const double *cm[3] = {C[0].mean, C[1].mean, C[2].mean};
        int all_cal = have_cal[0] && have_cal[1] && have_cal[2];
        for (int i = 0; i < 4; i++) {
            const double *const *v = pm;
            int holds[2];
            for (int r = 0; r < 2; r++) {
                v = r ? cm : pm;
                holds[r] = i == 0 ? v[2][3] > v[1][3] : i == 1 ? v[1][3] > v[0][3]
                         : i == 2 ? v[2][1] < v[1][1] : v[1][1] < v[0][1];
            }
            const entry *e = find("claim", cname[i]);
            const char *exp_p = e ? e->expected : "no", *exp_c = e ? e->cal_expected : "no";
            fprintf(o, "claim\t%s\tNA\tNA\tNA\tNA\tNA\tNA\t%zu\t%s", cname[i], ns,
                    holds[0] ? "reproduced"
                             : (!strcmp(exp_p, "yes") ? "not reproduced: expected deviation" : "not reproduced: ordering reversed"));
            if (all_cal)
                fprintf(o, "\tNA\tNA\t%zu\t%s", ns,
                        holds[1] ? "reproduced"
                                 : (!strcmp(exp_c, "yes") ? "not reproduced: expected deviation" : "not reproduced: ordering reversed"));
            else fprintf(o, "\tNA\tNA\tNA\tNA");
            fprintf(o, "\tNA\tNA\tNA\n");
            char name[64];
            snprintf(name, sizeof name, "TabOneClaim%s", cstem[i]);
            pc_io_macro(om, name, holds[0] ? "holds" : "does not hold");
            if (all_cal) {
                snprintf(name, sizeof name, "TabOneCalClaim%s", cstem[i]);
                pc_io_macro(om, name, holds[1] ? "holds" : "does not hold");
            }
        }
    }
    /* The paper's other published values (regression-line annotations of
     * Figures 8-9, the force range of Figure 4): rows without a tolerance,
     * typeset in the report from this same file as Paper<Model><Metric>, the
     * metric in camel case ("train_fit_r" -> "TrainFitR"). */
    for (size_t i = 0; i < nE; i++) {
        if (!isnan(E[i].tol) || !strcmp(E[i].model, "claim")) continue;
        char st[32], cmc[64], name[128];
        stem(E[i].model, st, sizeof st);
        size_t k = 0;
        int up = 1;
        for (const char *s = E[i].metric; *s && k + 1 < sizeof cmc; s++) {
            if (*s == '_') { up = 1; continue; }
            cmc[k++] = (char)(up ? toupper((unsigned char)*s) : *s);
            up = 0;
        }
        cmc[k] = '\0';
        snprintf(name, sizeof name, "Paper%s%s", st, cmc);
        pc_io_macrof(om, name, "%g", E[i].paper);
    }
    /* Paired by seed: A minus B on the testing block, with the number of seeds
     * in which A is the better of the two (lower RMSE, higher R), the two-sided
     * sign test and the two-sided paired t test. */
    for (size_t q = 0; q < np; q++) {
        int ja = -1, jb = -1;
        for (size_t m = 0; m < nm; m++) {
            if (!strcmp(M[m].name, pairs[q][0])) ja = (int)m;
            if (!strcmp(M[m].name, pairs[q][1])) jb = (int)m;
        }
        if (ja < 0 || jb < 0) pc_cli_die("pair:%s:%s: no such model", pairs[q][0], pairs[q][1]);
        char sa[32], sb[32];
        stem(pairs[q][0], sa, sizeof sa);
        stem(pairs[q][1], sb, sizeof sb);
        for (int k = 1; k <= 3; k += 2) { /* 1 = test_rmse, 3 = test_r */
            static double d[MAX_SEEDS];
            for (size_t i = 0; i < ns; i++) d[i] = M[ja].val[k][i] - M[jb].val[k][i];
            pc_stats_paired ps;
            if (pc_stats_paired_test(d, ns, &ps)) pc_cli_die("pair:%s:%s: paired test failed", pairs[q][0], pairs[q][1]);
            size_t wins = k == 1 ? ps.n_neg : ps.n_pos;
            char name[128];
#define PMAC(suffix, ...) (snprintf(name, sizeof name, "TabOnePair%s%s%s%s", sa, sb, METRIC_STEM[k], suffix), \
                           pc_io_macrof(om, name, __VA_ARGS__))
            PMAC("Mean", "$%+.4f$", ps.mean); /* math mode: a true minus sign */
            PMAC("Sd", "%.4f", ps.sd);
            PMAC("Wins", "%zu", wins);
            char pb[64];
            tex_p(pb, sizeof pb, ps.p_sign);
            PMAC("PSign", "%s", pb);
            tex_p(pb, sizeof pb, ps.p_t);
            PMAC("PT", "%s", pb);
            PMAC("T", "%.2f", ps.t);
#undef PMAC
        }
    }
    const entry *ptr = find("NARX-R", "train_rmse"), *pte = find("NARX-R", "test_rmse");
    if (ptr && pte) pc_io_macrof(om, "PaperNarxRmseRatio", "%.2f", pte->paper / ptr->paper);
    pc_io_macrof(om, "TabOneNEntries", "%d", nrepro + nnot);
    pc_io_macrof(om, "TabOneNReproduced", "%d", nrepro);
    pc_io_macrof(om, "TabOneNNotReproduced", "%d", nnot);
    pc_io_macrof(om, "TabOneNCalReproduced", "%d", ncal);
    pc_io_macrof(om, "TabOneNCalNotReproduced", "%d", ncal_not);
    pc_io_macrof(om, "TabOneNSeeds", "%zu", ns);
    pc_io_macrof(om, "TabOneNUnsearchedSeeds", "%zu", n_unsearched);
    pc_io_macrof(om, "TabOneNCalUnsReproduced", "%d", nuns);
    pc_io_macrof(om, "TabOneNCalUnsNotReproduced", "%d", nuns_not);
    pc_io_macrof(om, "TabOneCanonicalSeed", "%llu", (unsigned long long)canon);
    pc_cli_finish();
    return 0;
}
