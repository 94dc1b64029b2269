/* test_strd.c -- pc_lm_train (trainlm's rules on the Gauss-Newton core) on the
 * NIST StRD nonlinear least-squares suite (tests/data/strd/, see its README):
 * 26 problems from both of NIST's starting points, Nelson left out (its model
 * is log y, not y).  A problem is solved when every parameter agrees with
 * NIST's certified value to 4 significant digits, the log relative error
 * LRE = -log10(|b - c| / |c|) >= 4, the usual score for this suite (MINPACK
 * reaches it on 51 of the 52 pairs; it misses MGH10 from start 1).  One PASS or
 * FAIL line per problem and start with the smallest LRE, and the total.
 *
 * Settings: trainlm's defaults but for the epoch limit and min_grad 0, so that
 * a run ends only when no damping up to mu_max lowers the SSE, i.e. at the
 * minimum to working precision.  The epoch limit is 100000: MGH10 from start 1
 * creeps along a curved valley (its parameters differ by eight orders of
 * magnitude) and needs about 48500 steps; every other run ends within 2000.  The models and their Jacobians are
 * written out by hand below, one function each, from the model lines of the
 * data files. */
#include "pc_err.h"
#include "pc_io.h"
#include "pc_lm.h"
#include "pc_test.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXP 9
#define MAXN 300
#define DIGITS 4.0

typedef struct {
    size_t n, p;
    double x[MAXN], y[MAXN];
    double start[2][MAXP], cert[MAXP];
} problem;

/* f(x; b) and, when g is not NULL, its gradient in b. */
typedef double (*model_fn)(double x, const double *b, double *g);

static const double PI = 3.141592653589793238462643383279;

static double misra1a(double x, const double *b, double *g)
{
    double e = exp(-b[1] * x);
    if (g) g[0] = 1 - e, g[1] = b[0] * x * e;
    return b[0] * (1 - e);
}
static double chwirut(double x, const double *b, double *g)
{
    double e = exp(-b[0] * x), q = b[1] + b[2] * x, f = e / q;
    if (g) g[0] = -x * f, g[1] = -f / q, g[2] = -x * f / q;
    return f;
}
static double danwood(double x, const double *b, double *g)
{
    double f = b[0] * pow(x, b[1]);
    if (g) g[0] = pow(x, b[1]), g[1] = f * log(x);
    return f;
}
static double gauss(double x, const double *b, double *g)
{
    double e1 = exp(-b[1] * x);
    double u2 = (x - b[3]) / b[4], e2 = exp(-u2 * u2);
    double u3 = (x - b[6]) / b[7], e3 = exp(-u3 * u3);
    if (g) {
        g[0] = e1, g[1] = -b[0] * x * e1;
        g[2] = e2, g[3] = b[2] * e2 * 2 * u2 / b[4], g[4] = b[2] * e2 * 2 * u2 * u2 / b[4];
        g[5] = e3, g[6] = b[5] * e3 * 2 * u3 / b[7], g[7] = b[5] * e3 * 2 * u3 * u3 / b[7];
    }
    return b[0] * e1 + b[2] * e2 + b[5] * e3;
}
static double lanczos(double x, const double *b, double *g)
{
    double e1 = exp(-b[1] * x), e2 = exp(-b[3] * x), e3 = exp(-b[5] * x);
    if (g) {
        g[0] = e1, g[1] = -b[0] * x * e1;
        g[2] = e2, g[3] = -b[2] * x * e2;
        g[4] = e3, g[5] = -b[4] * x * e3;
    }
    return b[0] * e1 + b[2] * e2 + b[4] * e3;
}
static double misra1b(double x, const double *b, double *g)
{
    double q = 1 + b[1] * x / 2, q2 = pow(q, -2);
    if (g) g[0] = 1 - q2, g[1] = b[0] * x * pow(q, -3);
    return b[0] * (1 - q2);
}
static double kirby2(double x, const double *b, double *g)
{
    double num = b[0] + b[1] * x + b[2] * x * x, den = 1 + b[3] * x + b[4] * x * x;
    double f = num / den;
    if (g) g[0] = 1 / den, g[1] = x / den, g[2] = x * x / den, g[3] = -f * x / den,
           g[4] = -f * x * x / den;
    return f;
}
static double rational3(double x, const double *b, double *g) /* Hahn1, Thurber */
{
    double x2 = x * x, x3 = x2 * x;
    double num = b[0] + b[1] * x + b[2] * x2 + b[3] * x3, den = 1 + b[4] * x + b[5] * x2 + b[6] * x3;
    double f = num / den;
    if (g) g[0] = 1 / den, g[1] = x / den, g[2] = x2 / den, g[3] = x3 / den, g[4] = -f * x / den,
           g[5] = -f * x2 / den, g[6] = -f * x3 / den;
    return f;
}
static double mgh17(double x, const double *b, double *g)
{
    double e4 = exp(-x * b[3]), e5 = exp(-x * b[4]);
    if (g) g[0] = 1, g[1] = e4, g[2] = e5, g[3] = -b[1] * x * e4, g[4] = -b[2] * x * e5;
    return b[0] + b[1] * e4 + b[2] * e5;
}
static double misra1c(double x, const double *b, double *g)
{
    double q = 1 + 2 * b[1] * x;
    if (g) g[0] = 1 - 1 / sqrt(q), g[1] = b[0] * x * pow(q, -1.5);
    return b[0] * (1 - 1 / sqrt(q));
}
static double misra1d(double x, const double *b, double *g)
{
    double q = 1 + b[1] * x;
    if (g) g[0] = b[1] * x / q, g[1] = b[0] * x / (q * q);
    return b[0] * b[1] * x / q;
}
static double roszman1(double x, const double *b, double *g)
{
    double v = b[2] / (x - b[3]);
    if (g) {
        double k = 1 / (PI * (1 + v * v));
        g[0] = 1, g[1] = -x, g[2] = -k / (x - b[3]), g[3] = -k * b[2] / ((x - b[3]) * (x - b[3]));
    }
    return b[0] - b[1] * x - atan(v) / PI;
}
static double enso(double x, const double *b, double *g)
{
    double a = 2 * PI * x / 12, a4 = 2 * PI * x / b[3], a7 = 2 * PI * x / b[6];
    if (g) {
        g[0] = 1, g[1] = cos(a), g[2] = sin(a);
        g[3] = (b[4] * sin(a4) - b[5] * cos(a4)) * a4 / b[3];
        g[4] = cos(a4), g[5] = sin(a4);
        g[6] = (b[7] * sin(a7) - b[8] * cos(a7)) * a7 / b[6];
        g[7] = cos(a7), g[8] = sin(a7);
    }
    return b[0] + b[1] * cos(a) + b[2] * sin(a) + b[4] * cos(a4) + b[5] * sin(a4) +
           b[7] * cos(a7) + b[8] * sin(a7);
}
static double mgh09(double x, const double *b, double *g)
{
    double num = b[0] * (x * x + x * b[1]), den = x * x + x * b[2] + b[3], f = num / den;
    if (g) g[0] = (x * x + x * b[1]) / den, g[1] = b[0] * x / den, g[2] = -f * x / den, g[3] = -f / den;
    return f;
}
static double thurber(double x, const double *b, double *g) { return rational3(x, b, g); }
static double boxbod(double x, const double *b, double *g) { return misra1a(x, b, g); }
static double rat42(double x, const double *b, double *g)
{
    double e = exp(b[1] - b[2] * x), f = b[0] / (1 + e);
    if (g) g[0] = 1 / (1 + e), g[1] = -f * e / (1 + e), g[2] = f * x * e / (1 + e);
    return f;
}
static double mgh10(double x, const double *b, double *g)
{
    double e = exp(b[1] / (x + b[2])), f = b[0] * e;
    if (g) g[0] = e, g[1] = f / (x + b[2]), g[2] = -f * b[1] / ((x + b[2]) * (x + b[2]));
    return f;
}
static double eckerle4(double x, const double *b, double *g)
{
    double u = (x - b[2]) / b[1], e = exp(-0.5 * u * u), f = b[0] / b[1] * e;
    if (g) g[0] = e / b[1], g[1] = f * (u * u - 1) / b[1], g[2] = f * u / b[1];
    return f;
}
static double rat43(double x, const double *b, double *g)
{
    double e = exp(b[1] - b[2] * x), q = 1 + e, f = b[0] / pow(q, 1 / b[3]);
    if (g) {
        g[0] = f / b[0];
        g[1] = -f * e / (b[3] * q);
        g[2] = f * x * e / (b[3] * q);
        g[3] = f * log(q) / (b[3] * b[3]);
    }
    return f;
}
static double bennett5(double x, const double *b, double *g)
{
    double q = b[1] + x, f = b[0] * pow(q, -1 / b[2]);
    if (g) g[0] = f / b[0], g[1] = -f / (b[2] * q), g[2] = f * log(q) / (b[2] * b[2]);
    return f;
}

static const struct {
    const char *name;
    model_fn f;
} PROBLEMS[] = {
    {"Misra1a", misra1a},   {"Chwirut2", chwirut},  {"Chwirut1", chwirut},  {"Lanczos3", lanczos},
    {"Gauss1", gauss},      {"Gauss2", gauss},      {"DanWood", danwood},   {"Misra1b", misra1b},
    {"Kirby2", kirby2},     {"Hahn1", rational3},   {"MGH17", mgh17},       {"Lanczos1", lanczos},
    {"Lanczos2", lanczos},  {"Gauss3", gauss},      {"Misra1c", misra1c},   {"Misra1d", misra1d},
    {"Roszman1", roszman1}, {"ENSO", enso},         {"MGH09", mgh09},       {"Thurber", thurber},
    {"BoxBOD", boxbod},     {"Rat42", rat42},       {"MGH10", mgh10},       {"Eckerle4", eckerle4},
    {"Rat43", rat43},       {"Bennett5", bennett5},
};

/* Read NIST's .dat format: "  bK = START1 START2 CERTIFIED SD" lines, then
 * the data after the last line that starts with "Data:", two numbers a row
 * (y, x).  Returns 0 or a message in why. */
static int read_problem(const char *path, problem *pr, char *why, size_t n)
{
    FILE *fp = fopen(path, "r");
    if (!fp) { snprintf(why, n, "%.300s: cannot open", path); return -1; }
    char line[512];
    int in_data = 0, lineno = 0, data_lines = 0;
    memset(pr, 0, sizeof *pr);
    while (fgets(line, sizeof line, fp)) {
        lineno++;
        char t[5][64];
        if (strncmp(line, "Data:", 5) == 0) {
            /* The header's "Data: 1 Response (y)" block comes first; the
             * table's own header line names the columns. */
            in_data = strstr(line, " y ") != NULL || strstr(line, " y\t") != NULL;
            pr->n = 0;
            continue;
        }
        if (in_data) {
            double y, x;
            if (sscanf(line, "%63s %63s", t[0], t[1]) != 2) continue;
            if (pc_parse_double(t[0], &y) || pc_parse_double(t[1], &x) || pr->n == MAXN) {
                snprintf(why, n, "%.300s: line %d: not a data row", path, lineno);
                fclose(fp);
                return -1;
            }
            pr->y[pr->n] = y, pr->x[pr->n] = x, pr->n++, data_lines++;
            continue;
        }
        char bname[16], eq[4];
        if (sscanf(line, " %15s %3s %63s %63s %63s %63s", bname, eq, t[0], t[1], t[2], t[3]) == 6 &&
            bname[0] == 'b' && strcmp(eq, "=") == 0) {
            int k = atoi(bname + 1) - 1;
            if (k < 0 || k >= MAXP || pc_parse_double(t[0], &pr->start[0][k]) ||
                pc_parse_double(t[1], &pr->start[1][k]) || pc_parse_double(t[2], &pr->cert[k])) {
                snprintf(why, n, "%.300s: line %d: not a parameter line", path, lineno);
                fclose(fp);
                return -1;
            }
            if ((size_t)k + 1 > pr->p) pr->p = (size_t)k + 1;
        }
    }
    fclose(fp);
    if (pr->p == 0 || data_lines == 0) { snprintf(why, n, "%.300s: no parameters or no data", path); return -1; }
    return 0;
}

typedef struct {
    const problem *pr;
    model_fn f;
} ctx_t;

static int lm_fn(void *c, const double *w, double *r, double *J)
{
    const ctx_t *ct = c;
    const problem *pr = ct->pr;
    for (size_t k = 0; k < pr->n; k++)
        r[k] = ct->f(pr->x[k], w, J ? J + k * pr->p : NULL) - pr->y[k];
    return PC_OK;
}

/* The hand-written gradient against central differences at a point b, over
 * every data row: the largest error of g_i b_i relative to the row's scale
 * max(|f|, max_j |g_j b_j|) (a relative error per entry would fail on entries
 * that are rounding noise, like exp(-u^2) far from a Gaussian's centre).  The
 * differences' own error (step 1e-6 |b_i|: truncation and rounding) stays near
 * 1e-8 for these smooth models, so 1e-5 separates a wrong derivative from a
 * right one. */
static double grad_check(const problem *pr, model_fn f, const double *b)
{
    double worst = 0.0, g[MAXP], bp[MAXP], bm[MAXP];
    for (size_t k = 0; k < pr->n; k++) {
        double scale = fabs(f(pr->x[k], b, g));
        for (size_t i = 0; i < pr->p; i++)
            if (fabs(g[i] * b[i]) > scale) scale = fabs(g[i] * b[i]);
        for (size_t i = 0; i < pr->p; i++) {
            memcpy(bp, b, sizeof bp);
            memcpy(bm, b, sizeof bm);
            double h = 1e-6 * (fabs(b[i]) > 0 ? fabs(b[i]) : 1.0);
            bp[i] += h, bm[i] -= h;
            double fd = (f(pr->x[k], bp, NULL) - f(pr->x[k], bm, NULL)) / (bp[i] - bm[i]);
            double e = scale > 0.0 ? fabs((fd - g[i]) * b[i]) / scale : 0.0;
            if (!(e <= worst)) worst = e;
        }
    }
    return worst;
}

/* Smallest log relative error of the parameters (capped at 15 digits). */
static double min_lre(const double *b, const double *c, size_t p)
{
    double m = 15.0;
    for (size_t i = 0; i < p; i++) {
        double re = fabs(b[i] - c[i]) / fabs(c[i]);
        double lre = re == 0.0 ? 15.0 : -log10(re);
        if (!(lre < m)) lre = isnan(lre) ? 0.0 : m;
        if (lre < m) m = lre;
    }
    return m;
}

int main(void)
{
    const size_t np = sizeof PROBLEMS / sizeof PROBLEMS[0];
    size_t solved = 0, runs = 0;
    pc_lm_param par;
    pc_lm_param_default(&par);
    par.epochs = 100000;
    par.min_grad = 0.0;
    for (size_t i = 0; i < np; i++) {
        char path[256], why[512];
        problem pr;
        snprintf(path, sizeof path, "tests/data/strd/%s.dat", PROBLEMS[i].name);
        if (read_problem(path, &pr, why, sizeof why)) {
            pc_test_ok(0, "strd_read_%s %s", PROBLEMS[i].name, why);
            continue;
        }
        double ge = grad_check(&pr, PROBLEMS[i].f, pr.cert);
        pc_test_ok(ge <= 1e-5, "strd_gradient_%s got=%.2g want<=1e-5 (central differences at the "
                   "certified values)", PROBLEMS[i].name, ge);
        pc_lm_workspace *ws = pc_lm_workspace_alloc(pr.n, pr.p, 0);
        for (int s = 0; s < 2; s++) {
            double w[MAXP];
            memcpy(w, pr.start[s], sizeof w);
            ctx_t c = {&pr, PROBLEMS[i].f};
            pc_lm_record rec = {0};
            int rc = pc_lm_train(lm_fn, &c, pr.n, pr.p, w, &par, NULL, NULL, 0, ws, &rec);
            double lre = min_lre(w, pr.cert, pr.p);
            int ok = rc == PC_OK && lre >= DIGITS;
            runs++;
            solved += ok;
            pc_test_ok(ok, "strd_%s_start%d got=%.1f want>=%.0f digits (epochs %zu, trials %zu, "
                       "failed factorisations %zu, stop %s)", PROBLEMS[i].name, s + 1, lre, DIGITS,
                       rec.n_epochs, rec.n_trials, rec.n_fail_total, pc_gn_stop_name(rec.stop));
        }
        pc_lm_workspace_free(ws);
    }
    pc_test_ok(solved == 2 * np && runs == 2 * np, "strd_suite got=%zu/%zu want=%zu", solved, runs,
               2 * np);
    return pc_test_summary();
}
