/* pc_metrics.h -- the paper's comparison measures: RMSE (eq. 14), correlation
 * coefficient R (eq. 15), and the least-squares line yM = a*T + b of model output
 * on target printed on the regression figures (Figs. 8-9). */
#ifndef PC_METRICS_H
#define PC_METRICS_H

#include <stddef.h>

/* RMSE = sqrt(1/n sum (t_l - y_l)^2) of targets t and outputs y (eq. 14).
 * PC_EINVAL on NULL pointers or n = 0. */
int pc_metrics_rmse(const double *t, const double *y, size_t n, double *rmse);

/* Pearson correlation R of t and y (eq. 15), means removed in a first pass.
 * PC_EINVAL on NULL pointers or n < 2; PC_ENUMERIC if either has zero variance. */
int pc_metrics_r(const double *t, const double *y, size_t n, double *r);

/* Least-squares line y = a*t + b (slope a, intercept b) of outputs on targets.
 * PC_EINVAL on NULL pointers or n < 2; PC_ENUMERIC if t has zero variance. */
int pc_metrics_linfit(const double *t, const double *y, size_t n, double *a, double *b);

#endif
