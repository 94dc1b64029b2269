/* pc_metrics.h -- the paper's comparison measures: RMSE (eq. 14), correlation
 * coefficient R (eq. 15), and the least-squares line yM = a*T + b of model output
 * on target printed on the regression figures (Figs. 8-9); and the fit
 * percentage of system identification (MATLAB's compare). */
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

/* Fit percentage 100 (1 - ||t - y|| / ||t - mean(t)||) (2-norms), as MATLAB's
 * compare prints it: 100 for a perfect model, 0 for the constant mean(t),
 * negative for worse.  PC_EINVAL on NULL pointers or n = 0; PC_ENUMERIC if t
 * is constant. */
int pc_metrics_fit_pct(const double *t, const double *y, size_t n, double *fit);

/* The summary a system-identification user reads, of outputs y against
 * targets t given on a normalised scale whose unit is `range` output units
 * (the max - min of a min-max scaling, eq. 13). */
typedef struct {
    double rmse;    /* RMSE in the output's unit: nrmse * range */
    double nrmse;   /* RMSE on the normalised scale (eq. 14 as Table 1) */
    double r;       /* R (eq. 15); NAN when t or y is constant */
    double fit_pct; /* pc_metrics_fit_pct; NAN when t is constant */
    size_t n;       /* number of targets */
} pc_metrics_summary;

/* Fill *s for n >= 1 targets (r needs n >= 2, else NAN).  Values that cannot
 * be computed are NAN, so that a caller reports them rather than stops;
 * PC_EINVAL on NULL pointers or n = 0, else 0. */
int pc_metrics_summarise(const double *t, const double *y, size_t n, double range,
                         pc_metrics_summary *s);

#endif
