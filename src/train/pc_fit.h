/* pc_fit.h -- the three models of the paper's section 4.2 fitted on a series
 * in one call each, so that the experiments, the hyper-parameter selection and
 * a user's own data go through exactly the same code:
 *   NARX-R  : pc_nn on pc_tdl rows (input 0..R, feedback 1..Q), eqs. (9)-(12);
 *   BP      : pc_nn on an input window, Levenberg-Marquardt with early stopping;
 *   Elman-LM: pc_elman, Levenberg-Marquardt, static or exact Jacobian;
 * the linear ARX baseline; and free-run (simulation-error) training of a NARX
 * or ARX predictor by Levenberg-Marquardt.  Every model has a form on one
 * series and one on several records (pc_narx_segment: delay lines never cross
 * a record boundary); on one segment the two are the same arithmetic.
 * Each routine allocates its scratch once, before training, and frees it. */
#ifndef PC_FIT_H
#define PC_FIT_H

#include <stddef.h>
#include "pc_elman.h"
#include "pc_lm.h"
#include "pc_narx.h"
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
 * coefficient): least squares (pc_fit_ls, QR) on targets t0 .. t0+n_rows-1;
 * beta needs pc_tdl_ncols(tdl) + 1 entries.  Returns 0, PC_ENOMEM,
 * PC_ENUMERIC (the regressors are collinear to working precision, e.g. a
 * constant column besides the intercept) or an error of pc_tdl_build. */
int pc_fit_arx_ls(const pc_tdl *tdl, const double *u, const double *y, size_t n_series,
                  size_t t0, size_t n_rows, double *beta);

/* Ordinary least squares: beta[p] minimising ||X beta - d|| for the n x p
 * row-major X, by a QR factorisation of X (LAPACK dgels; X'X is never
 * formed, so the accuracy goes with X's condition number, not its square).
 * Returns 0, PC_EINVAL (NULL pointers, p == 0), PC_ESHORT (n < p), PC_ENOMEM,
 * or PC_ENUMERIC (X rank deficient to working precision: the triangular
 * factor's reciprocal condition number, dtrcon, below p * DBL_EPSILON; a
 * constant column besides an intercept, collinear columns), beta unchanged. */
int pc_fit_ls(const double *X, size_t n, size_t p, const double *d, double *beta);

/* One-step-ahead outputs of that ARX model for targets t0 .. t0+n-1. */
int pc_fit_arx_predict(const pc_tdl *tdl, const double *beta, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n, double *out);

/* ---- several records ---- */

/* Total number of targets of the segments, or 0 if it overflows. */
size_t pc_fit_segments_total(const pc_narx_segment *seg, size_t n_seg);

/* pc_fit_narx_sgdreg on the series-parallel rows of every segment, in order.
 * PC_EINVAL for no segments or a segment of no targets; PC_ESHORT if a
 * segment's targets do not fit its series or its delay lines. */
int pc_fit_narx_sgdreg_segments(const pc_nn *net, const pc_tdl *tdl,
                                const pc_narx_segment *seg, size_t n_seg,
                                const pc_sgdreg_param *sp, pc_rng *rng, double *w,
                                double *curve);

/* pc_fit_ff_lm on the rows of every segment in order, the last n_val rows of
 * the concatenation being the early-stopping validation tail (0: none). */
int pc_fit_ff_lm_segments(const pc_nn *net, const pc_tdl *tdl, const pc_narx_segment *seg,
                          size_t n_seg, size_t n_val, const pc_lm_param *lp, double *w,
                          pc_lm_record *rec);

/* pc_fit_arx_ls on the rows of every segment (one pc_fit_ls on them all). */
int pc_fit_arx_ls_segments(const pc_tdl *tdl, const pc_narx_segment *seg, size_t n_seg,
                           double *beta);

/* pc_fit_elman_lm on several sequences: segment s is the sequence
 * u[t0 .. t0+n-1] -> y[t0 .. t0+n-1], run from h = 0 at t0 (an Elman network
 * has no delay lines; samples before t0 are not used), the residuals
 * concatenated. */
int pc_fit_elman_lm_segments(const pc_elman *net, const pc_narx_segment *seg, size_t n_seg,
                             int mode, const pc_lm_param *lp, double *w, pc_lm_record *rec);

/* Least-squares output layer for an Elman network (a start for training,
 * fitted on training data only): with the hidden weights of w as they are, run
 * every segment from h = 0 at its t0, and set w_out and b_out (the last
 * n_hid + 1 parameters of w) to the least-squares fit of the targets on the
 * hidden states h(t) and 1 (pc_fit_ls).  The hidden weights are not changed.
 * Returns 0, PC_ENOMEM, PC_ESHORT (fewer samples than n_hid + 1), or
 * PC_ENUMERIC when the states are collinear (e.g. all zero), w unchanged then. */
int pc_fit_elman_readout_segments(const pc_elman *net, const pc_narx_segment *seg,
                                  size_t n_seg, double *w);

/* pc_fit_elman_readout_segments on one sequence u[0..n-1] -> y[0..n-1]. */
int pc_fit_elman_readout(const pc_elman *net, const double *u, const double *y, size_t n,
                         double *w);

/* Split every segment's targets in time order: the first floor(fit_fraction n)
 * into fit[s], the rest into val[s] (whose free run starts from the measured
 * history, i.e. the targets of fit[s] before it).  PC_EINVAL unless
 * 0 < fit_fraction < 1; PC_ESHORT if a part would be empty. */
int pc_fit_segments_split(const pc_narx_segment *seg, size_t n_seg, double fit_fraction,
                          pc_narx_segment *fit, pc_narx_segment *val);

/* Free-run training: minimise the sum over the segments `seg` of the squared
 * free-run errors (each segment simulated from its own measured history,
 * outputs fed back from its t0) by Levenberg-Marquardt (pc_lm_train), with
 * the exact Jacobian through the fed-back outputs (pc_narx_freerun_lm_fn).
 * With n_val > 0 validation segments `val`, trainlm's early stopping on their
 * free-run error (lp->max_fail) and the weights of the best validation epoch
 * are returned; without, the last accepted ones.  w holds the starting
 * parameters (e.g. a series-parallel fit).  LM accepts only steps that lower
 * the error and epoch 0 is a candidate for the best validation epoch, so the
 * result's free-run error on `seg` (and on `val`) is never above the start's.
 * rec as pc_lm_train (may be NULL; its observe callback sees each epoch).
 * Returns 0; PC_EINVAL; PC_ENOMEM; PC_ENUMERIC if the starting free run is not
 * finite (w unchanged); an error of pc_narx_simulate or pc_lm_train. */
int pc_fit_freerun_lm(const pc_narx_predictor *pred, const pc_tdl *tdl,
                      const pc_narx_segment *seg, size_t n_seg, const pc_narx_segment *val,
                      size_t n_val, const pc_lm_param *lp, double *w, pc_lm_record *rec);

#endif
