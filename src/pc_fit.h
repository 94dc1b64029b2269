/* pc_fit.h -- the three models of the paper's section 4.2 fitted on a series
 * in one call each, so that the experiments, the hyper-parameter selection and
 * a user's own data go through exactly the same code:
 *   NARX-R  : pc_nn on pc_tdl rows (input 0..R, feedback 1..Q), eqs. (9)-(12);
 *   BP      : pc_nn on an input window, Levenberg-Marquardt with early stopping;
 *   Elman-LM: pc_elman, Levenberg-Marquardt, static or exact Jacobian.
 * Each routine allocates its scratch once, before training, and frees it. */
#ifndef PC_FIT_H
#define PC_FIT_H

#include <stddef.h>
#include "pc_elman.h"
#include "pc_lm.h"
#include "pc_nn.h"
#include "pc_sgdreg.h"
#include "pc_tdl.h"

/* Train the NARX network (net, tdl; w holds the initial weights and receives
 * the trained ones) on the targets t0 .. t0+n_rows-1 of the series u, y of
 * length n_series, with the measured y in the feedback taps (series-parallel).
 * rng (the sample-order stream, PC_STREAM_NARX_ORDER) is needed only when
 * sp->shuffle is set.  curve (may be NULL) receives the training RMSE after
 * each epoch.  Returns 0, PC_ENOMEM, or an error of pc_tdl_build /
 * pc_sgdreg_train. */
int pc_fit_narx_sgdreg(const pc_nn *net, const pc_tdl *tdl, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n_rows,
                       const pc_sgdreg_param *sp, pc_rng *rng, double *w, double *curve);

/* Train a feed-forward network (net, tdl; no feedback or with measured
 * feedback) by Levenberg-Marquardt on targets t0 .. t0+n_fit-1, with early
 * stopping on the following n_val targets when n_val > 0.  rec as pc_lm_train
 * (may be NULL).  Returns 0, PC_ENOMEM, or an error of pc_tdl_build /
 * pc_lm_train. */
int pc_fit_ff_lm(const pc_nn *net, const pc_tdl *tdl, const double *u, const double *y,
                 size_t n_series, size_t t0, size_t n_fit, size_t n_val,
                 const pc_lm_param *lp, double *w, pc_lm_record *rec);

/* Train an Elman network by Levenberg-Marquardt on the sequence u[0..n-1] ->
 * y[0..n-1] from h(0) = 0, with the Jacobian `mode` (PC_ELMAN_JAC_STATIC or
 * PC_ELMAN_JAC_EXACT).  Returns 0, PC_ENOMEM or an error of pc_lm_train. */
int pc_fit_elman_lm(const pc_elman *net, const double *u, const double *y, size_t n,
                    int mode, const pc_lm_param *lp, double *w, pc_lm_record *rec);

/* Linear ARX on the same regressor rows (tdl, with an intercept as the last
 * coefficient): least squares on targets t0 .. t0+n_rows-1 through the normal
 * equations (cblas_dsyrk, LAPACK dposv); beta needs pc_tdl_ncols(tdl) + 1
 * entries.  Returns 0, PC_ENOMEM, PC_ENUMERIC (normal equations not positive
 * definite, e.g. a constant column) or an error of pc_tdl_build. */
int pc_fit_arx_ls(const pc_tdl *tdl, const double *u, const double *y, size_t n_series,
                  size_t t0, size_t n_rows, double *beta);

/* Ordinary least squares: beta[p] minimising ||X beta - d|| for the n x p
 * row-major X, through the normal equations (cblas_dsyrk, LAPACK dposv).
 * Returns 0, PC_EINVAL (NULL pointers, p == 0), PC_ESHORT (n < p), PC_ENOMEM,
 * or PC_ENUMERIC (X'X not positive definite: collinear or constant columns). */
int pc_fit_ls(const double *X, size_t n, size_t p, const double *d, double *beta);

/* One-step-ahead outputs of that ARX model for targets t0 .. t0+n-1. */
int pc_fit_arx_predict(const pc_tdl *tdl, const double *beta, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n, double *out);

#endif
