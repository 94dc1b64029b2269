/* pc_tc.h -- the regularised FIR with the TC ("tuned-correlated", first-order
 * stable-spline) kernel, the default of MATLAB's impulseest (Pillonetto & De
 * Nicolao, Automatica 2010; Chen, Ohlsson & Ljung, Automatica 2012): the
 * impulse response h (q lags) of the regression of pc_fir.h gets the Gaussian
 * prior h ~ N(0, c P), P_ij = lambda^max(i,j), the noise is N(0, sigma^2), and
 * the hyper-parameters (c, lambda, sigma^2) maximise the marginal likelihood of
 * the output after the periodic part is removed (exact, through the
 * Frisch-Waugh-Lovell projection, for a flat prior on the periodic
 * coefficients).  The estimate is the posterior mean; the posterior gives
 * pointwise bands.
 *
 * Computation, on the q x q statistics only (no pass over the data): P = U D U'
 * exactly, with U the upper-triangular matrix of ones and D diagonal (h_i =
 * sum_{l >= i} w_l with independent w_l of variance lambda^l (1 - lambda), the
 * last lambda^(q-1)); so L'AL for L = U D^(1/2) is a diagonal scaling of U'AU,
 * formed once by prefix sums.  sigma^2 is profiled out (its optimum is
 * closed-form), and each value of the profiled criterion
 *     n_eff log(r / n_eff) + log det M,   M = I + (c / sigma^2) L'AL,
 *     r = y'Qy - (c / sigma^2) beta' M^{-1} beta,  beta = L'b,
 * costs one Cholesky factorisation of M (whose eigenvalues are >= 1, so it
 * never fails).  The optimum is found by a coarse grid then a box-bounded
 * quasi-Newton (BFGS, central-difference gradients, backtracking line search)
 * in (log(c / sigma^2), log(-log lambda)), within the box of pc_tc_result's
 * at_bound.
 *
 * Options: zero static gain (sum of the lags = 0, a conditioning of the prior:
 * the posterior mean and every posterior draw then sum to zero), and a free
 * lag 0 (h_0 independent of the other lags, with variance c eta, eta a third
 * hyper-parameter; the direct feed-through of an output such as a contact
 * force, which jumps at lag 0), which PC_TC_KERNEL_AUTO keeps only if it raises
 * the maximised marginal likelihood. */
#ifndef PC_TC_H
#define PC_TC_H

#include <stddef.h>
#include "pc_fir.h"
#include "pc_rng.h"

/* Kernels. */
enum {
    PC_TC_KERNEL_TC = 0,    /* TC on every lag */
    PC_TC_KERNEL_FREE0 = 1, /* lag 0 free (variance c eta, uncorrelated), TC on lags 1.. */
    PC_TC_KERNEL_AUTO = 2   /* both; the larger maximised marginal likelihood wins */
};

/* Options of a fit. */
typedef struct {
    int kernel;    /* PC_TC_KERNEL_* */
    int zero_gain; /* 1: impose sum_k h_k = 0 (needs q >= 2) */
} pc_tc_options;

/* The result of a fit. */
typedef struct {
    int kernel;          /* kernel of the estimate (PC_TC_KERNEL_TC or _FREE0) */
    double c;            /* prior scale */
    double lambda;       /* prior decay per lag, in (0, 1) */
    double eta;          /* FREE0: var(h_0) / c; 1 for TC */
    double sigma2;       /* noise variance (its closed-form optimum) */
    double neg2ll;       /* -2 log marginal likelihood at the optimum, with the
                            n_eff log(2 pi) constant */
    double neg2ll_tc;    /* the optimum of the TC kernel (NAN if not fitted) */
    double neg2ll_free0; /* the optimum of the FREE0 kernel (NAN if not fitted) */
    double df;           /* effective number of parameters: trace of the hat matrix */
    double rss;          /* residual sum of squares of the estimate */
    size_t n_eval;       /* marginal-likelihood evaluations, all kernels */
    int at_bound;        /* 1 if the optimum lies on the search box: log(c/sigma^2) within
                            [log(1/mean diag A) - 25, + 30], lambda within
                            [exp(-5), exp(-1e-4)], eta within [e^-15, e^15] */
} pc_tc_result;

/* Fit the first q <= st->p lags.  Writes the posterior mean to h[q], and when
 * not NULL the posterior standard deviation of each lag to sd[q] and a factor
 * W (q x q, row-major) of the posterior covariance W W'.  Returns 0; PC_EINVAL
 * (NULL pointers, q = 0 or > p, an unknown kernel, zero_gain with q < 2);
 * PC_ESHORT (n_eff < 1); PC_ENUMERIC (the statistics are not finite, or the
 * output is fitted exactly at every hyper-parameter: no noise to estimate);
 * PC_ENOMEM. */
int pc_tc_fit(const pc_fir_stats *st, size_t q, const pc_tc_options *opt, pc_tc_result *res,
              double *h, double *sd, double *W);

/* The posterior at given hyper-parameters instead of their optimum: the
 * signal-to-noise ratio gamma = c / sigma^2 > 0, lambda in (0, 1), eta > 0
 * (FREE0 only), sigma^2 at its closed-form optimum given those; h, sd, W and
 * every field of *res as pc_tc_fit (at_bound 0, n_eval 0).  Returns 0,
 * PC_EINVAL (also for PC_TC_KERNEL_AUTO), PC_ENUMERIC or PC_ENOMEM. */
int pc_tc_posterior(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, double gamma,
                    double lambda, double eta, pc_tc_result *res, double *h, double *sd, double *W);

/* The variance share's quadratic form (pc_sysid.h) in the coordinates of the
 * factor W that pc_tc_fit returned with res for the estimate h: X = W'SW
 * (q x q, row-major) and a = W'Sh, with S the statistics' lagged input
 * products, formed from the prior's structure (prefix sums and two triangular
 * solves) instead of dense products with W.  zero_gain as in the fit.
 * Returns 0, PC_EINVAL, PC_ENUMERIC or PC_ENOMEM. */
int pc_tc_share_form(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                     const double *h, double *X, double *a);

/* -2 log marginal likelihood (with its constant) of the statistics at the
 * hyper-parameters c > 0, lambda in (0, 1), eta > 0 (FREE0 only; ignored
 * otherwise) and sigma2 > 0, for kernel PC_TC_KERNEL_TC or _FREE0: the
 * function pc_tc_fit maximises, exposed for tests and grids.  Returns 0,
 * PC_EINVAL or PC_ENOMEM. */
int pc_tc_neg2ll(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, double c,
                 double lambda, double eta, double sigma2, double *value);

/* The profiled criterion pc_tc_fit minimises and its analytic gradient, at
 * the optimiser's coordinates x = (log(c / sigma^2) - log(q / trace A_q),
 * log(-log lambda), and for FREE0 log eta): *f and g[2] (FREE0: g[3]).  For
 * tests and diagnostics.  Returns 0, PC_EINVAL, PC_ENUMERIC (undefined there)
 * or PC_ENOMEM. */
int pc_tc_profile(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, const double *x,
                  double *f, double *g);

/* The Laplace approximation of the hyper-parameters' posterior.  With a flat
 * prior on the coordinates x = (log(c / sigma^2) - ref, log(-log lambda),
 * and for FREE0 log eta) of pc_tc_profile and Jeffreys' prior 1 / sigma^2 on
 * the noise variance, integrating sigma^2 out gives p(x | y) proportional to
 * exp(-f(x) / 2) with f the profiled criterion pc_tc_fit minimises (n_eff log
 * r + log det M is -2 log of that integral up to a constant).  Its Gaussian
 * approximation at the optimum has the precision half f's Hessian
 * (MacKay, Neural Computation 1992, the evidence framework's error bars on the
 * hyper-parameters; Rasmussen & Williams, Gaussian Processes for Machine
 * Learning, 2006, sec. 5.4), formed by central differences of the analytic
 * gradient.  FREE0's log eta is held at its optimum: its marginal likelihood
 * is one-sided, steep below the optimum (a lag-0 prior too narrow for h_0)
 * and flat above it (every wider prior gives h_0 the same posterior, the
 * zero-gain constraint tying it to the other lags), so no Gaussian describes
 * it and the flat side changes the posterior of h little (measured on the
 * response-estimation records: importance sampling over all three
 * coordinates gave intervals like these).  (log gamma, log tau) are drawn
 * from their Gaussian given log eta; a direction of curvature below 0.01
 * (posterior sd above 10) or negative (an optimum on the search box) is held
 * too.  What the approximation leaves out: the tails of the marginal
 * likelihood beyond the Gaussian (in log tau it has a shoulder towards lambda
 * = 1 on short records). */
typedef struct {
    size_t dim;     /* coordinates: 2 (TC) or 3 (FREE0) */
    double x[3];    /* the optimum */
    double L[9];    /* dim x dim, row-major: draws x = x_hat + L z, z ~ N(0, I) */
    double sd[3];   /* the approximation's sd of each coordinate */
    size_t n_held;  /* directions held at the optimum */
} pc_tc_laplace_t;

/* The Laplace approximation at the hyper-parameters of res (pc_tc_fit's,
 * with its kernel; zero_gain as in the fit).  Returns 0, PC_EINVAL,
 * PC_ENUMERIC (the gradient is undefined next to the optimum) or PC_ENOMEM. */
int pc_tc_laplace(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                  pc_tc_laplace_t *lp);

/* Receives n draws of the impulse response, H n x q row-major (a draw per
 * row; valid during the call only). */
typedef void (*pc_tc_sink)(void *arg, const double *H, size_t n);

/* n_draw draws of the impulse response from its posterior, handed to sink in
 * blocks.  lp NULL or n_hyper 0: at the hyper-parameters of res and sigma^2 =
 * r / n_eff (empirical Bayes, the posterior pc_tc_fit's bands describe), one
 * block.  Else the hyper-parameters drawn n_hyper times from lp (clipped to
 * pc_tc_result's search box), sigma^2 given each from its posterior r /
 * chi^2(n_eff), and a block of n_draw / n_hyper responses given both.
 * Returns 0, PC_EINVAL (also lp of another dimension than res's kernel),
 * PC_ENUMERIC or PC_ENOMEM. */
int pc_tc_sample(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                 const pc_tc_laplace_t *lp, size_t n_hyper, size_t n_draw, pc_rng *rng,
                 pc_tc_sink sink, void *arg);

#endif
