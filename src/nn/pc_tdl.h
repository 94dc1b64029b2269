/* pc_tdl.h -- tapped delay lines: regressor rows from an input series u and an
 * output series y.  Input delays in_first..in_last (0..R as eq. (5), or NK..NK+R
 * with a dead time of NK samples, MATLAB's nk) and feedback delays 1..fb_last
 * (Q); fb_last = 0 gives the BP regressor (input window only), fb_last > 0 the
 * NARX regressor of eq. (5).
 *
 * Column order of a row for target time t (0-based sample index):
 *   u(t-in_first), u(t-in_first-1), ..., u(t-in_last),   then
 *   y(t-1), y(t-2), ..., y(t-fb_last)
 * i.e. inputs first, each block by increasing delay. */
#ifndef PC_TDL_H
#define PC_TDL_H

#include <stddef.h>

/* Delay structure of a regressor. */
typedef struct {
    size_t in_first; /* smallest input delay: 0 (u(t) used), or the dead time */
    size_t in_last;  /* largest input delay R (>= in_first) */
    size_t fb_last;  /* largest output-feedback delay Q; 0 = no feedback */
} pc_tdl;

/* Fill `tdl`; PC_EINVAL if in_first > in_last or the width would overflow. */
int pc_tdl_init(pc_tdl *tdl, size_t in_first, size_t in_last, size_t fb_last);

/* Number of regressor columns: (in_last - in_first + 1) + fb_last. */
size_t pc_tdl_ncols(const pc_tdl *tdl);

/* Largest delay max(in_last, fb_last): the first usable target index. */
size_t pc_tdl_maxdelay(const pc_tdl *tdl);

/* Regressor row x[ncols] for target t from u and y (y may be NULL when
 * fb_last = 0).  No checks: the caller guarantees t >= maxdelay. */
void pc_tdl_row(const pc_tdl *tdl, const double *u, const double *y, size_t t,
                double *x);

/* Regressor row x[ncols] for target t whose feedback taps read the model's
 * own outputs from time t_fed on: y(t-q) is y_fed[t-q-t_fed] when t-q >= t_fed
 * and the measured y[t-q] before (the chains of k-step and free-run
 * prediction).  The input taps read u as pc_tdl_row does.  No checks: the
 * caller guarantees t >= maxdelay and t_fed <= t. */
void pc_tdl_row_fed(const pc_tdl *tdl, const double *u, const double *y,
                    const double *y_fed, size_t t_fed, size_t t, double *x);

/* Rows for the n_rows targets t = t0 .. t0+n_rows-1 of series of length n_series:
 * X (row-major n_rows x ncols) and, if d is not NULL, targets d[k] = y(t0+k).
 * PC_EINVAL on NULL u, on NULL y when fb_last > 0 or d != NULL, or n_rows = 0;
 * PC_ESHORT if t0 < maxdelay or t0 + n_rows > n_series. */
int pc_tdl_build(const pc_tdl *tdl, const double *u, const double *y,
                 size_t n_series, size_t t0, size_t n_rows, double *X, double *d);

#endif
