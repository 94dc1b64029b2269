/* pc_sysid.c -- every response estimator on one set of statistics, the
 * criterion's choice and the variance share with its interval (see
 * pc_sysid.h). */
#include "pc_sysid.h"
#include "pc_err.h"
#include "pc_lapack.h"
#include "pc_stream.h"
#include <cblas.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

const char *pc_sysid_name(int which)
{
    switch (which) {
    case PC_SYSID_FIR_LS: return "fir-ls";
    case PC_SYSID_TC: return "tc";
    case PC_SYSID_OE: return "oe";
    default: return "";
    }
}

void pc_sysid_options_default(pc_sysid_options *o)
{
    o->lags = 200;
    o->ls_lags = 50;
    o->kernel = PC_TC_KERNEL_AUTO;
    o->zero_gain = 0;
    o->oe_max_nf = 6;
    o->n_draw = 2000;
    o->n_hyper = 40;
    o->level = 0.95;
    o->seed = 1;
}

int pc_sysid_result_init(pc_sysid_result *r, size_t q)
{
    if (!r) return PC_EINVAL;
    memset(r, 0, sizeof *r);
    if (q == 0) return PC_EINVAL;
    for (int k = 0; k < PC_SYSID_N; k++) {
        r->h[k] = calloc(q, sizeof(double));
        r->sd[k] = calloc(q, sizeof(double));
        if (!r->h[k] || !r->sd[k]) {
            pc_sysid_result_free(r);
            return PC_ENOMEM;
        }
    }
    r->q = q;
    return PC_OK;
}

void pc_sysid_result_free(pc_sysid_result *r)
{
    if (!r) return;
    for (int k = 0; k < PC_SYSID_N; k++) free(r->h[k]), free(r->sd[k]);
    memset(r, 0, sizeof *r);
}

void pc_sysid_fir_freqresp(const double *h, size_t q, double nu, double *re, double *im)
{
    double a = 0, b = 0;
    for (size_t k = 0; k < q; k++) {
        double ph = 2 * M_PI * fmod(nu * (double)k, 1.0);
        a += h[k] * cos(ph), b -= h[k] * sin(ph);
    }
    *re = a, *im = b;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Quantile of sorted x[n] at probability pr (linear interpolation between
 * order statistics, Hyndman & Fan's type 7). */
static double quantile(const double *x, size_t n, double pr)
{
    double pos = pr * (double)(n - 1);
    size_t i = (size_t)floor(pos);
    if (i + 1 >= n) return x[n - 1];
    double f = pos - (double)i;
    return x[i] + f * (x[i + 1] - x[i]);
}

/* The draws from the quadratic form: s = (c0 + 2 a'z + z'Xz) / syy, z ~ N(0,
 * I_r), in the eigenbasis of X (r x r, symmetric, destroyed): s = c0 +
 * sum_j (2 g_j z_j + lambda_j z_j^2), g = V'a.  The eigenpairs below 1e-6 of
 * the largest eigenvalue enter through their exact mean sum lambda_j and
 * their linear part as one Gaussian of variance 4 sum g_j^2; what that leaves
 * out, the variance 2 sum lambda_j^2 of their squares, is below 1e-10 of the
 * largest term's.  Fills out->lower and out->upper. */
static int share_quad(double c0, double *X, const double *a, size_t r, double syy, size_t n_draw,
                      double level, pc_rng *rng, pc_sysid_share *out)
{
    if (r > (size_t)INT_MAX / 8 || r > SIZE_MAX / sizeof(double) / (2 * r + 8)) return PC_ENOMEM;
    const size_t lw = 1 + 6 * r + 2 * r * r, liw = 3 + 5 * r;
    double *lam = malloc(r * sizeof *lam), *g = malloc(r * sizeof *g), *work = malloc(lw * sizeof *work);
    int *iwork = malloc(liw * sizeof *iwork);
    double *s = malloc(n_draw * sizeof *s);
    int rc = (!lam || !g || !work || !iwork || !s) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        int n = (int)r, ilw = (int)lw, iliw = (int)liw, info = 0;
        dsyevd_("V", "L", &n, X, &n, lam, work, &ilw, iwork, &iliw, &info, 1, 1);
        if (info != 0) rc = PC_ENUMERIC;
    }
    if (rc == PC_OK) {
        const double top = lam[r - 1] > 0 ? lam[r - 1] : 0; /* ascending */
        double mean_drop = 0, var_drop = 0;
        size_t m = 0;
        for (size_t j = 0; j < r; j++) {
            double t = 0;
            for (size_t i = 0; i < r; i++) t += X[i + j * r] * a[i]; /* g_j: column j of V */
            if (lam[j] > 1e-6 * top) lam[m] = lam[j], g[m] = t, m++;
            else mean_drop += lam[j], var_drop += 4 * t * t;
        }
        const double sd_drop = sqrt(var_drop);
        for (size_t k = 0; k < n_draw; k++) {
            double v = c0 + mean_drop + (sd_drop > 0 ? sd_drop * pc_rng_gauss(rng) : 0.0);
            for (size_t j = 0; j < m; j++) {
                double z = pc_rng_gauss(rng);
                v += (2 * g[j] + lam[j] * z) * z;
            }
            s[k] = v / syy;
        }
        qsort(s, n_draw, sizeof *s, cmp_double);
        out->lower = quantile(s, n_draw, 0.5 * (1 - level));
        out->upper = quantile(s, n_draw, 0.5 * (1 + level));
    }
    free(lam), free(g), free(work), free(iwork), free(s);
    return rc;
}

/* c0 = h'Sh over q lags. */
static double hSh(const pc_fir_stats *st, size_t q, const double *h, double *Sh)
{
    cblas_dsymv(CblasRowMajor, CblasUpper, (int)q, 1.0, st->S, (int)st->p, h, 1, 0.0, Sh, 1);
    double c0 = 0;
    for (size_t i = 0; i < q; i++) c0 += h[i] * Sh[i];
    return c0;
}

int pc_sysid_share_draws(const pc_fir_stats *st, size_t q, const double *h, const double *W,
                         size_t rank, size_t n_draw, double level, pc_rng *rng,
                         pc_sysid_share *out)
{
    if (!st || !st->S || !h || !out || q == 0 || q > st->p) return PC_EINVAL;
    if (W && n_draw && (!rng || rank == 0 || !(level > 0 && level < 1))) return PC_EINVAL;
    if (!(st->syy > 0)) return PC_ENUMERIC;
    if (q > (size_t)INT_MAX || rank > (size_t)INT_MAX || rank > SIZE_MAX / sizeof(double) / (rank > q ? rank : q))
        return PC_ENOMEM;
    const size_t r = rank;
    double *Sh = malloc(q * sizeof *Sh);
    if (!Sh) return PC_ENOMEM;
    const double c0 = hSh(st, q, h, Sh);
    out->point = c0 / st->syy;
    out->lower = out->upper = NAN;
    int rc = PC_OK;
    if (W && n_draw) {
        /* X = W'SW, a = W'Sh */
        double *Y = malloc(q * r * sizeof *Y), *X = malloc(r * r * sizeof *X), *a = malloc(r * sizeof *a);
        rc = (!Y || !X || !a) ? PC_ENOMEM : PC_OK;
        if (rc == PC_OK) {
            cblas_dsymm(CblasRowMajor, CblasLeft, CblasUpper, (int)q, (int)r, 1.0, st->S, (int)st->p,
                        W, (int)r, 0.0, Y, (int)r);
            cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)r, (int)r, (int)q, 1.0, W, (int)r,
                        Y, (int)r, 0.0, X, (int)r);
            cblas_dgemv(CblasRowMajor, CblasTrans, (int)q, (int)r, 1.0, W, (int)r, Sh, 1, 0.0, a, 1);
            rc = share_quad(c0, X, a, r, st->syy, n_draw, level, rng, out);
        }
        free(Y), free(X), free(a);
    }
    free(Sh);
    return rc;
}

/* The regularised FIR's share through pc_tc_share_form. */
static int share_tc(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                    const double *h, size_t n_draw, double level, pc_rng *rng, pc_sysid_share *out)
{
    if (!(st->syy > 0)) return PC_ENUMERIC;
    double *Sh = malloc(q * sizeof *Sh), *X = malloc(q * q * sizeof *X), *a = malloc(q * sizeof *a);
    int rc = (!Sh || !X || !a) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        const double c0 = hSh(st, q, h, Sh);
        out->point = c0 / st->syy;
        out->lower = out->upper = NAN;
        if (n_draw) {
            rc = pc_tc_share_form(st, q, zero_gain, res, h, X, a);
            if (rc == PC_OK) rc = share_quad(c0, X, a, q, st->syy, n_draw, level, rng, out);
        }
    }
    free(Sh), free(X), free(a);
    return rc;
}

/* The regularised FIR's share with the hyper-parameters integrated out
 * (pc_tc_laplace, pc_tc_sample): per block of draws, the shares h'Sh / y'y
 * from one symmetric product with S, and the sums of the per-lag moments. */
typedef struct {
    const pc_fir_stats *st;
    size_t q, n;       /* lags; draws so far */
    double *s;         /* the shares */
    double *T;         /* block x q scratch */
    double *m1, *m2;   /* q: sums of h and of h^2 over the draws */
    size_t block;
} share_sink;

static void share_block(void *arg, const double *H, size_t nb)
{
    share_sink *k = arg;
    const size_t q = k->q;
    cblas_dsymm(CblasRowMajor, CblasRight, CblasUpper, (int)nb, (int)q, 1.0, k->st->S, (int)k->st->p, H,
                (int)q, 0.0, k->T, (int)q);
    for (size_t j = 0; j < nb; j++) {
        double v = 0;
        const double *h = H + j * q, *t = k->T + j * q;
        for (size_t l = 0; l < q; l++) v += h[l] * t[l], k->m1[l] += h[l], k->m2[l] += h[l] * h[l];
        k->s[k->n++] = v / k->st->syy;
    }
}

/* The interval from n_draw draws over n_hyper hyper-parameter draws; sd[q]
 * (may be NULL) receives the draws' sd per lag. */
static int share_tc_hyper(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                          pc_tc_laplace_t *lp, size_t n_hyper, size_t n_draw, double level, pc_rng *rng,
                          pc_sysid_share *out, double *sd)
{
    if (!(st->syy > 0)) return PC_ENUMERIC;
    int rc = pc_tc_laplace(st, q, zero_gain, res, lp);
    if (rc) return rc;
    const size_t nh = n_hyper < n_draw ? n_hyper : n_draw, block = n_draw / nh + (n_draw % nh != 0);
    if (block > SIZE_MAX / sizeof(double) / q) return PC_ENOMEM;
    share_sink k = {st, q, 0, NULL, NULL, NULL, NULL, block};
    k.s = malloc(n_draw * sizeof *k.s), k.T = malloc(block * q * sizeof *k.T);
    k.m1 = calloc(q, sizeof *k.m1), k.m2 = calloc(q, sizeof *k.m2);
    rc = (!k.s || !k.T || !k.m1 || !k.m2) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = pc_tc_sample(st, q, zero_gain, res, lp, n_hyper, n_draw, rng, share_block, &k);
    if (rc == PC_OK && k.n == n_draw) {
        qsort(k.s, n_draw, sizeof *k.s, cmp_double);
        out->lower = quantile(k.s, n_draw, 0.5 * (1 - level));
        out->upper = quantile(k.s, n_draw, 0.5 * (1 + level));
        if (sd)
            for (size_t l = 0; l < q; l++) {
                const double m = k.m1[l] / (double)n_draw, v = k.m2[l] / (double)n_draw - m * m;
                sd[l] = n_draw > 1 && v > 0 ? sqrt(v * (double)n_draw / (double)(n_draw - 1)) : 0.0;
            }
    } else if (rc == PC_OK)
        rc = PC_ENUMERIC;
    free(k.s), free(k.T), free(k.m1), free(k.m2);
    return rc;
}

static double bic(double rss, double n_eff, double k)
{
    return n_eff * log(rss / n_eff) + k * log(n_eff);
}

/* Generalised cross-validation on the log scale, n_eff log(n_eff rss /
 * (n_eff - k)^2); +inf when k >= n_eff. */
static double gcv(double rss, double n_eff, double k)
{
    return k < n_eff ? n_eff * log(n_eff * rss / ((n_eff - k) * (n_eff - k))) : INFINITY;
}

static int estimate(const pc_fir_stats *st, const pc_sysid_options *o, pc_sysid_result *r);

int pc_sysid_estimate(const pc_fir_stats *st, const pc_sysid_options *o, pc_sysid_result *r)
{
    int rc = estimate(st, o, r);
    if (rc && r && r->h[0])
        for (int k = 0; k < PC_SYSID_N; k++) r->have[k] = 0;
    return rc;
}

static int estimate(const pc_fir_stats *st, const pc_sysid_options *o, pc_sysid_result *r)
{
    if (!st || !o || !r || !r->h[0] || r->q != o->lags) return PC_EINVAL;
    const size_t q = o->lags;
    if (q == 0 || q > st->p || o->ls_lags > q || !(o->level > 0 && o->level < 1)) return PC_EINVAL;
    if (q > SIZE_MAX / sizeof(double) / q) return PC_ENOMEM;
    for (int k = 0; k < PC_SYSID_N; k++) {
        r->have[k] = 0, r->err[k] = 0;
        r->rss[k] = r->k[k] = r->bic[k] = r->gcv[k] = NAN;
        r->share[k].point = r->share[k].lower = r->share[k].upper = NAN;
        memset(r->h[k], 0, q * sizeof(double));
        memset(r->sd[k], 0, q * sizeof(double));
    }
    const double ne = (double)st->n_eff;
    double *W = malloc(q * q * sizeof *W);
    if (!W) return PC_ENOMEM;
    pc_rng rng;
    /* Least squares. */
    if (o->ls_lags) {
        const size_t l = o->ls_lags;
        int rc = pc_fir_ls(st, l, r->h[PC_SYSID_FIR_LS], &r->ls_sigma2, W, r->sd[PC_SYSID_FIR_LS]);
        if (rc == PC_OK) {
            pc_rng_seed_stream(&rng, o->seed, PC_STREAM_SHARE + PC_SYSID_FIR_LS);
            rc = pc_sysid_share_draws(st, l, r->h[PC_SYSID_FIR_LS], W, l, o->n_draw, o->level, &rng,
                                      &r->share[PC_SYSID_FIR_LS]);
        }
        if (rc == PC_OK) {
            r->have[PC_SYSID_FIR_LS] = 1;
            r->rss[PC_SYSID_FIR_LS] = pc_fir_rss(st, l, r->h[PC_SYSID_FIR_LS]);
            r->k[PC_SYSID_FIR_LS] = (double)l;
            r->bic[PC_SYSID_FIR_LS] = bic(r->rss[PC_SYSID_FIR_LS], ne, (double)l);
            r->gcv[PC_SYSID_FIR_LS] = gcv(r->rss[PC_SYSID_FIR_LS], ne, (double)l);
        } else {
            r->err[PC_SYSID_FIR_LS] = rc;
            memset(r->h[PC_SYSID_FIR_LS], 0, q * sizeof(double));
            if (rc == PC_ENOMEM) {
                free(W);
                return rc;
            }
        }
    }
    /* The regularised FIR: required. */
    pc_tc_options to = {o->kernel, o->zero_gain};
    int rc = pc_tc_fit(st, q, &to, &r->tc, r->h[PC_SYSID_TC], r->sd[PC_SYSID_TC], NULL);
    memset(&r->tc_laplace, 0, sizeof r->tc_laplace);
    if (rc == PC_OK) {
        pc_rng_seed_stream(&rng, o->seed, PC_STREAM_SHARE + PC_SYSID_TC);
        rc = share_tc(st, q, o->zero_gain, &r->tc, r->h[PC_SYSID_TC], o->n_hyper ? 0 : o->n_draw, o->level,
                      &rng, &r->share[PC_SYSID_TC]);
        if (rc == PC_OK && o->n_draw && o->n_hyper)
            rc = share_tc_hyper(st, q, o->zero_gain, &r->tc, &r->tc_laplace, o->n_hyper, o->n_draw, o->level,
                                &rng, &r->share[PC_SYSID_TC], r->sd[PC_SYSID_TC]);
    }
    if (rc) {
        r->err[PC_SYSID_TC] = rc;
        free(W);
        return rc;
    }
    r->have[PC_SYSID_TC] = 1;
    r->rss[PC_SYSID_TC] = r->tc.rss;
    r->k[PC_SYSID_TC] = r->tc.df;
    r->bic[PC_SYSID_TC] = bic(r->tc.rss, ne, r->tc.df);
    r->gcv[PC_SYSID_TC] = gcv(r->tc.rss, ne, r->tc.df);
    r->choice = PC_SYSID_TC;
    /* Output error from the regularised FIR. */
    if (o->oe_max_nf) {
        int e = pc_oe_select(st, q, r->h[PC_SYSID_TC], o->oe_max_nf, o->zero_gain, &r->oe, NULL);
        if (e == PC_OK) e = pc_oe_factor(&r->oe, st, q, W);
        if (e == PC_OK) {
            double *g = r->h[PC_SYSID_OE];
            pc_oe_impulse(&r->oe, q, g);
            const size_t np = r->oe.n_par;
            for (size_t i = 0; i < q; i++) {
                double ss = 0;
                for (size_t j = 0; j < np; j++) ss += W[i * np + j] * W[i * np + j];
                r->sd[PC_SYSID_OE][i] = sqrt(ss);
            }
            pc_rng_seed_stream(&rng, o->seed, PC_STREAM_SHARE + PC_SYSID_OE);
            e = pc_sysid_share_draws(st, q, g, W, np, o->n_draw, o->level, &rng, &r->share[PC_SYSID_OE]);
        }
        if (e == PC_OK) {
            r->have[PC_SYSID_OE] = 1;
            r->rss[PC_SYSID_OE] = r->oe.V;
            r->k[PC_SYSID_OE] = (double)r->oe.n_par;
            r->bic[PC_SYSID_OE] = r->oe.bic;
            r->gcv[PC_SYSID_OE] = gcv(r->oe.V, ne, (double)r->oe.n_par);
            if (r->gcv[PC_SYSID_OE] < r->gcv[PC_SYSID_TC]) r->choice = PC_SYSID_OE;
        } else {
            r->err[PC_SYSID_OE] = e;
            memset(r->h[PC_SYSID_OE], 0, q * sizeof(double));
            memset(r->sd[PC_SYSID_OE], 0, q * sizeof(double));
            if (e == PC_ENOMEM) {
                free(W);
                return e;
            }
        }
    }
    free(W);
    return PC_OK;
}

int pc_sysid_warmup(const pc_sysid_result *r, int which, double decay, size_t horizon, size_t *n)
{
    if (!r || !n || (which != PC_SYSID_TC && which != PC_SYSID_OE) || !r->have[which] ||
        !(decay > 0 && decay < 1))
        return PC_EINVAL;
    const size_t q = r->q;
    const int oe = which == PC_SYSID_OE;
    if (oe && horizon < q) return PC_EINVAL;
    const size_t len = oe ? horizon : q;
    double *g = oe ? malloc(len * sizeof *g) : r->h[which];
    if (!g) return PC_ENOMEM;
    if (oe) pc_oe_impulse(&r->oe, len, g);
    double peak = 0;
    for (size_t k = 1; k < len; k++) peak = fmax(peak, fabs(g[k]));
    size_t last = 0;
    for (size_t k = 1; k < len; k++)
        if (peak > 0 && fabs(g[k]) >= decay * peak) last = k;
    if (oe) free(g);
    *n = last + 1;
    return PC_OK;
}
