/* pc_narx.h -- one-step predictors y(t) = g(x(t); w) on a tapped-delay-line
 * regressor x(t) (pc_tdl: inputs u(t-in_first..t-in_last), fed-back outputs
 * y(t-1..t-Q)) and the three ways of running them, one routine for all:
 *   - one-step-ahead (series-parallel; the measured y in every feedback tap;
 *     the paper's training and Table 1, eq. 5);
 *   - k-step-ahead: y(t) predicted from the measured outputs up to t-K, the
 *     chain of own predictions started at max(t0, t-K+1);
 *   - free run (parallel, closed loop, simulation): the model's own outputs fed
 *     back from the first target t0 on, the taps before t0 reading the measured
 *     history (MATLAB's closeloop, SysIdentPy's "infinity" steps);
 * and the exact derivatives of the free run w.r.t. the parameters by forward
 * sensitivities through the fed-back outputs (real-time recurrent learning):
 *   dyhat(t)/dw = dg/dw + sum_{q: t-q >= t0} dg/dx_{y(t-q)} dyhat(t-q)/dw,
 * the Jacobian of free-run (simulation-error) training.
 * Two predictors implement the interface: the NARX network of eq. (5) (pc_nn on
 * the regressor) and the linear ARX model (intercept last).  For series-parallel
 * training use pc_tdl_build + the pc_nn / trainer routines (pc_fit.h). */
#ifndef PC_NARX_H
#define PC_NARX_H

#include <stddef.h>
#include "pc_nn.h"
#include "pc_tdl.h"

/* A one-step predictor.  The callbacks must give the same y for the same w and
 * x (eval and grad are the same arithmetic), so that a free run and its
 * Jacobian agree to the last bit. */
typedef struct pc_narx_predictor {
    size_t n_in;      /* regressor width (pc_tdl_ncols of the delay line used) */
    size_t n_param;   /* number of parameters P */
    size_t n_scratch; /* doubles of scratch `grad` needs */
    /* y = g(x; w). */
    double (*eval)(const struct pc_narx_predictor *p, const double *w, const double *x);
    /* y = g(x; w), gw[P] = dg/dw and gx[n_in] = dg/dx (each may be NULL). */
    double (*grad)(const struct pc_narx_predictor *p, const double *w, const double *x,
                   double *scratch, double *gw, double *gx);
    const void *model; /* the predictor's shape (the pc_nn for NARX; unused by ARX) */
} pc_narx_predictor;

/* The NARX network: g = pc_nn_forward(net, w, x) with w in pc_nn's layout;
 * `net` must outlive *p.  PC_EINVAL on NULL pointers. */
int pc_narx_predictor_nn(pc_narx_predictor *p, const pc_nn *net);

/* The linear ARX model on tdl's regressor: g = beta[nc] + sum_j beta[j] x[j]
 * (nc = pc_tdl_ncols(tdl), P = nc + 1, the coefficient layout of pc_fit_arx_ls,
 * the sum taken in that order as pc_fit_arx_predict does).  PC_EINVAL on NULL. */
int pc_narx_predictor_arx(pc_narx_predictor *p, const pc_tdl *tdl);

/* Horizon of pc_narx_simulate that means the free run (an infinite horizon). */
#define PC_NARX_FREERUN 0

/* Doubles of work pc_narx_simulate needs for `horizon` over n targets: the
 * regressor row, plus the chain of min(horizon, n) predictions for
 * 1 < horizon < n. */
size_t pc_narx_sim_worklen(const pc_narx_predictor *p, size_t horizon, size_t n);

/* Predictions out[k] of y(t0+k), k < n, from the series u and y (length
 * n_series): horizon 1 one-step-ahead, K > 1 K-step-ahead, PC_NARX_FREERUN (or
 * any K >= n, the same numbers) the free run.  Feedback taps before the chain
 * start read y (measured), so y needs indices up to t0+n-1 for horizon 1 and
 * only the history t0-Q .. t0-1 for the free run.  `work` holds
 * pc_narx_sim_worklen doubles.  PC_EINVAL on NULL pointers, n = 0, or a
 * predictor whose n_in differs from the delay line's width; PC_ESHORT if
 * t0 < the largest delay or t0 + n > n_series. */
int pc_narx_simulate(const pc_narx_predictor *p, const double *w, const pc_tdl *tdl,
                     const double *u, const double *y, size_t n_series, size_t t0,
                     size_t n, size_t horizon, double *work, double *out);

/* Doubles of work pc_narx_freerun_jacobian needs: two regressor-wide vectors
 * and the predictor's scratch. */
size_t pc_narx_jac_worklen(const pc_narx_predictor *p);

/* The free run out[k] (identical to pc_narx_simulate with PC_NARX_FREERUN) and
 * its Jacobian J (row-major n x P, J[k*P + p] = d out[k] / d w_p, through every
 * fed-back output; the measured history before t0 is a constant).  Cost
 * n (grad + Q P).  `work` holds pc_narx_jac_worklen doubles.  Errors as
 * pc_narx_simulate (J must not be NULL). */
int pc_narx_freerun_jacobian(const pc_narx_predictor *p, const double *w,
                             const pc_tdl *tdl, const double *u, const double *y,
                             size_t n_series, size_t t0, size_t n, double *work,
                             double *out, double *J);

/* A stretch of targets of one record: targets t0 .. t0+n-1 of the series u, y
 * (length n_series); the samples before t0 are the delay lines' warm-up (and
 * the free run's initial history). */
typedef struct {
    const double *u;   /* input, n_series samples */
    const double *y;   /* measured output, n_series samples */
    size_t n_series;   /* length of u and y */
    size_t t0;         /* first target (0-based), >= the largest delay */
    size_t n;          /* number of targets */
} pc_narx_segment;

/* Context for pc_narx_freerun_lm_fn: free-run residuals concatenated over
 * segments, each simulated from its own measured history. */
typedef struct {
    const pc_narx_predictor *pred; /* the predictor */
    const pc_tdl *tdl;             /* its delay line */
    const pc_narx_segment *seg;    /* n_seg segments */
    size_t n_seg;
    double *work;                  /* pc_narx_jac_worklen(pred) doubles */
    double *out;                   /* scratch for the longest segment's free run */
} pc_narx_freerun_ctx;

/* pc_lm_fn-compatible callback (ctx is a pc_narx_freerun_ctx *): residuals
 * r = yhat - y of the free runs of all segments in order (sum of the n's
 * entries) and, if J is not NULL, their Jacobian (pc_narx_freerun_jacobian per
 * segment).  Returns 0 or an error of pc_narx_simulate. */
int pc_narx_freerun_lm_fn(void *ctx, const double *w, double *r, double *J);

/* One-step-ahead predictions out[k] for targets t = t0+k, k < n, of series u, y
 * (length n_series), with the measured y in the feedback taps: pc_narx_simulate
 * with the network and horizon 1.  `row` is scratch of pc_tdl_ncols doubles.
 * PC_EINVAL on NULL pointers, n = 0 or a net whose n_in differs from the
 * regressor width; PC_ESHORT if the targets do not fit. */
int pc_narx_predict(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y, size_t n_series, size_t t0,
                    size_t n, double *row, double *out);

/* Free-run simulation out[k] = yhat(t0+k), k < n: the feedback taps read the
 * given history y_init(t) for t < t0 and the model's own outputs yhat for t >= t0,
 * so yhat(t) = net(u(t-in_first..t-in_last), yhat-or-history(t-1..t-Q)):
 * pc_narx_simulate with the network and PC_NARX_FREERUN.  y_init needs indices
 * t0-fb_last .. t0-1 (it may be the measured series; later entries are never
 * read).  Same errors as pc_narx_predict. */
int pc_narx_freerun(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y_init, size_t n_series,
                    size_t t0, size_t n, double *row, double *out);

#endif
