/* pc_stats.c -- mean/sd, the sign test and the paired t test (see pc_stats.h). */
#include "pc_stats.h"
#include "pc_err.h"
#include <math.h>

int pc_stats_mean_sd(const double *x, size_t n, double *mean, double *sd)
{
    if (!x || !mean || !sd || n == 0) return PC_EINVAL;
    double s = 0.0;
    for (size_t i = 0; i < n; i++) s += x[i];
    double m = s / (double)n, q = 0.0;
    for (size_t i = 0; i < n; i++) q += (x[i] - m) * (x[i] - m);
    *mean = m;
    *sd = n > 1 ? sqrt(q / (double)(n - 1)) : 0.0;
    return PC_OK;
}

/* Continued fraction of the incomplete beta function (modified Lentz). */
static double beta_cf(double a, double b, double x)
{
    const double tiny = 1e-300, eps = 1e-15;
    double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
    if (fabs(d) < tiny) d = tiny;
    d = 1.0 / d;
    double h = d;
    for (int m = 1; m <= 1000; m++) {
        double m2 = 2.0 * m;
        double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
        d = 1.0 + num * d;
        if (fabs(d) < tiny) d = tiny;
        c = 1.0 + num / c;
        if (fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        h *= d * c;
        num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
        d = 1.0 + num * d;
        if (fabs(d) < tiny) d = tiny;
        c = 1.0 + num / c;
        if (fabs(c) < tiny) c = tiny;
        d = 1.0 / d;
        double del = d * c;
        h *= del;
        if (fabs(del - 1.0) < eps) break;
    }
    return h;
}

/* Regularised incomplete beta I_x(a, b). */
static double ibeta(double a, double b, double x)
{
    if (x <= 0.0) return 0.0;
    if (x >= 1.0) return 1.0;
    double lbt = lgamma(a + b) - lgamma(a) - lgamma(b) + a * log(x) + b * log1p(-x);
    if (x < (a + 1.0) / (a + b + 2.0)) return exp(lbt) * beta_cf(a, b, x) / a;
    return 1.0 - exp(lbt) * beta_cf(b, a, 1.0 - x) / b;
}

double pc_stats_t_p2(double t, double nu)
{
    if (!(nu > 0.0) || isnan(t)) return NAN;
    if (isinf(t)) return 0.0;
    return ibeta(0.5 * nu, 0.5, nu / (nu + t * t));
}

int pc_stats_paired_test(const double *d, size_t n, pc_stats_paired *s)
{
    if (!d || !s || n < 2) return PC_EINVAL;
    s->n = n;
    s->n_pos = s->n_neg = 0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(d[i])) return PC_ENUMERIC;
        s->n_pos += d[i] > 0.0;
        s->n_neg += d[i] < 0.0;
    }
    pc_stats_mean_sd(d, n, &s->mean, &s->sd);
    if (s->sd > 0.0) s->t = s->mean / (s->sd / sqrt((double)n));
    else s->t = s->mean == 0.0 ? 0.0 : copysign(INFINITY, s->mean);
    s->p_t = pc_stats_t_p2(s->t, (double)(n - 1));
    /* Exact two-sided binomial: 2 P(X <= min(k, m - k)), X ~ Bin(m, 1/2), capped at 1. */
    size_t m = s->n_pos + s->n_neg, k = s->n_pos < s->n_neg ? s->n_pos : s->n_neg;
    double tail = 0.0;
    for (size_t i = 0; i <= k && m > 0; i++)
        tail += exp(lgamma((double)m + 1.0) - lgamma((double)i + 1.0) - lgamma((double)(m - i) + 1.0) -
                    (double)m * log(2.0));
    s->p_sign = m == 0 ? 1.0 : fmin(1.0, 2.0 * tail);
    return PC_OK;
}
