/* pc_narx.h -- NARX model of eq. (5): a pc_nn network fed by a pc_tdl regressor
 * (input window plus fed-back outputs).  One-step-ahead prediction (series-
 * parallel: measured y fed back, as in training and for the paper's Table 1) and
 * free-run simulation (parallel / closed loop: the model's own outputs fed back).
 * For series-parallel training use pc_tdl_build + the pc_nn / trainer routines;
 * the Jacobian of the one-step-ahead prediction is pc_nn_residual_jacobian on
 * those rows. */
#ifndef PC_NARX_H
#define PC_NARX_H

#include <stddef.h>
#include "pc_nn.h"
#include "pc_tdl.h"

/* One-step-ahead predictions out[k] for targets t = t0+k, k < n, of series u, y
 * (length n_series), with the measured y in the feedback taps.  `row` is scratch
 * of pc_tdl_ncols doubles.  PC_EINVAL on NULL pointers, n = 0 or a net whose
 * n_in differs from the regressor width; PC_ESHORT if the targets do not fit. */
int pc_narx_predict(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y, size_t n_series, size_t t0,
                    size_t n, double *row, double *out);

/* Free-run simulation out[k] = yhat(t0+k), k < n: the feedback taps read the
 * given history y_init(t) for t < t0 and the model's own outputs yhat for t >= t0,
 * so yhat(t) = net(u(t-in_first..t-in_last), yhat-or-history(t-1..t-Q)).
 * y_init needs indices t0-fb_last .. t0-1 (it may be the measured series; later
 * entries are never read).  Same errors as pc_narx_predict. */
int pc_narx_freerun(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y_init, size_t n_series,
                    size_t t0, size_t n, double *row, double *out);

#endif
