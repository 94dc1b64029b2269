/* pc_stats.h -- the statistics the report's comparisons over seeds rest on:
 * mean and sample standard deviation, and for paired differences d_i (one
 * per seed) the two-sided sign test and the two-sided paired t test. */
#ifndef PC_STATS_H
#define PC_STATS_H

#include <stddef.h>

/* Mean and sample standard deviation (n - 1 in the denominator; 0 for n = 1)
 * of x[0..n-1].  PC_EINVAL for n = 0 or NULL pointers. */
int pc_stats_mean_sd(const double *x, size_t n, double *mean, double *sd);

/* Paired comparison of n differences d[i] = a[i] - b[i]. */
typedef struct {
    size_t n;          /* pairs */
    size_t n_pos;      /* differences > 0 */
    size_t n_neg;      /* differences < 0 (ties, = 0, are dropped by the sign test) */
    double mean, sd;   /* of the differences */
    double t;          /* paired t statistic mean / (sd / sqrt(n)); 0 if sd = 0 and mean = 0 */
    double p_t;        /* two-sided p of t with n - 1 degrees of freedom */
    double p_sign;     /* two-sided exact binomial p of n_pos among n_pos + n_neg */
} pc_stats_paired;

/* Fill *s from the differences d[0..n-1].  PC_EINVAL for n < 2 or NULL
 * pointers, PC_ENUMERIC for a non-finite difference. */
int pc_stats_paired_test(const double *d, size_t n, pc_stats_paired *s);

/* Two-sided p-value of Student's t with nu > 0 degrees of freedom:
 * P(|T| >= |t|) = I_{nu/(nu+t^2)}(nu/2, 1/2), the regularised incomplete beta
 * function evaluated by its continued fraction (relative accuracy ~1e-12). */
double pc_stats_t_p2(double t, double nu);

#endif
