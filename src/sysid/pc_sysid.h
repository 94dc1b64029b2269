/* pc_sysid.h -- the impulse response from an input (the catenary
 * irregularity u) to an output (the contact force Fc) that also carries a
 * periodic part (the force the periodic stiffness k(t) of eq. (1) excites), by
 * each estimator of the package on one set of statistics (pc_fir.h):
 *   - the least-squares FIR (the baseline),
 *   - the TC-regularised FIR by maximum marginal likelihood (pc_tc.h),
 *   - the output-error model B/F started from it, orders by BIC (pc_oe.h),
 * and what a user reads off them: the criterion's choice between the
 * regularised FIR and the output-error model, and the share of the output's
 * variance the input causes with an interval.
 *
 * The criterion estimates each model's prediction error on the estimation
 * record by generalised cross-validation (Craven & Wahba, Numerische
 * Mathematik 31, 1979; Golub, Heath & Wahba, Technometrics 21, 1979):
 * GCV = n_eff RSS / (n_eff - k)^2, the closed-form approximation of the
 * leave-one-out prediction error of a linear smoother, with k the trace of its
 * hat matrix (the regularised FIR's effective number of parameters; Hastie,
 * Tibshirani & Friedman, The Elements of Statistical Learning, 2009, sec. 7.6
 * and 7.10) or n_par for the output-error model (its linearisation).  For an
 * exogenous input the expected prediction error of a response estimate is the
 * noise variance plus its error in the input's metric, (h - h_true)' S
 * (h - h_true) / n, so the criterion ranks what a user wants from the
 * response.  BIC, n_eff log(RSS / n_eff) + k log(n_eff), is reported beside
 * it and still orders the output-error model (pc_oe.h).
 *
 * The variance share is s(h) = h'Sh / y'y: the variance over the targets of
 * the response to the (centred) input, sum_k h_k u_{t-k}, over the variance of
 * the (centred) output.  Its interval is the central `level` range of s over
 * draws of h: for the regularised FIR from its posterior with the
 * hyper-parameters integrated out (their Laplace approximation, pc_tc.h:
 * n_hyper draws of the hyper-parameters and of sigma^2, n_draw / n_hyper
 * responses given each), or with n_hyper = 0 at their estimate (empirical
 * Bayes); for the least squares and the output-error model from the Gaussian
 * approximation of its sampling distribution (sigma^2 A^{-1}; linearised, J
 * cov(theta) J', the Gauss-Newton covariance through the delta method).  With
 * W a factor of a fixed covariance, s(h + Wz) = (h'Sh + 2 (W'Sh)'z +
 * z'W'SWz) / y'y, and in the eigenbasis of W'SW each draw costs O(rank)
 * (eigenvalues below 1e-12 of the trace are dropped; they change s by less
 * than that). */
#ifndef PC_SYSID_H
#define PC_SYSID_H

#include <stddef.h>
#include <stdint.h>
#include "pc_fir.h"
#include "pc_oe.h"
#include "pc_rng.h"
#include "pc_tc.h"

/* The estimators, indices of the arrays of pc_sysid_result. */
enum { PC_SYSID_FIR_LS = 0, PC_SYSID_TC = 1, PC_SYSID_OE = 2, PC_SYSID_N = 3 };

/* Name of an estimator ("fir-ls", "tc", "oe"). */
const char *pc_sysid_name(int which);

/* Options. */
typedef struct {
    size_t lags;         /* q: lags of the regularised FIR and the output-error window,
                            and the length of every response array (<= st->p) */
    size_t ls_lags;      /* lags of the least-squares FIR (<= lags; 0: not fitted) */
    int kernel;          /* PC_TC_KERNEL_* of the regularised FIR */
    int zero_gain;       /* 1: sum of the lags = 0 (regularised FIR) and B(1) = 0 (output error) */
    size_t oe_max_nf;    /* largest denominator order of the output-error search (0: none) */
    size_t n_draw;       /* posterior draws of the variance share (0: no interval) */
    size_t n_hyper;      /* regularised FIR: draws of its hyper-parameters from their Laplace
                            approximation (pc_tc_laplace), n_draw / n_hyper responses each;
                            0: the hyper-parameters held at their estimate (empirical Bayes) */
    double level;        /* the interval's level, in (0, 1) */
    uint64_t seed;       /* the draws' seed (streams PC_STREAM_SHARE + estimator) */
} pc_sysid_options;

/* The defaults: 200 lags, least squares on 50, kernel AUTO, no zero gain,
 * output error up to nf = 6, 2000 draws over 40 hyper-parameter draws, level
 * 0.95, seed 1. */
void pc_sysid_options_default(pc_sysid_options *o);

/* A variance share with its interval. */
typedef struct {
    double point;  /* s at the estimate */
    double lower;  /* the interval's lower end (NAN without draws) */
    double upper;  /* its upper end */
} pc_sysid_share;

/* Everything the estimators give. */
typedef struct {
    size_t q;                        /* lags of every array */
    int have[PC_SYSID_N];            /* 1: the estimator was fitted */
    int err[PC_SYSID_N];             /* its error code when it was not (0 when not asked) */
    double *h[PC_SYSID_N];           /* q values each (least squares: zero beyond ls_lags) */
    double *sd[PC_SYSID_N];          /* q values each: standard deviation per lag */
    pc_sysid_share share[PC_SYSID_N];
    double rss[PC_SYSID_N];          /* residual sum of squares on the statistics */
    double k[PC_SYSID_N];            /* parameters the criterion counts (TC: the df) */
    double bic[PC_SYSID_N];          /* n_eff log(rss / n_eff) + k log(n_eff) */
    double gcv[PC_SYSID_N];          /* n_eff log(n_eff rss / (n_eff - k)^2), the criterion */
    double ls_sigma2;                /* least squares: the noise variance */
    pc_tc_result tc;                 /* the regularised FIR's hyper-parameters */
    pc_tc_laplace_t tc_laplace;      /* their Laplace approximation (dim 0 when not formed) */
    pc_oe_model oe;                  /* the output-error model, orders chosen by BIC */
    int choice;                      /* PC_SYSID_TC or PC_SYSID_OE: the smaller gcv */
} pc_sysid_result;

/* Allocate the arrays of *r for q lags.  Returns 0, PC_EINVAL or PC_ENOMEM
 * (*r then empty). */
int pc_sysid_result_init(pc_sysid_result *r, size_t q);

/* Release the arrays; a zeroed struct is fine. */
void pc_sysid_result_free(pc_sysid_result *r);

/* Run the estimators on st (st->p >= o->lags).  Returns 0 when the
 * regularised FIR was fitted (the least squares and the output-error model
 * may have failed numerically: have[], err[]); else PC_EINVAL (bad options:
 * lags 0 or above st->p, ls_lags above lags, level outside (0, 1)), PC_ENOMEM
 * (any estimator ran out of memory) or pc_tc_fit's error, with have[] all 0. */
int pc_sysid_estimate(const pc_fir_stats *st, const pc_sysid_options *o, pc_sysid_result *r);

/* The variance share of h (q lags) and its interval from n_draw draws of
 * h + W z, W q x rank (row-major), z ~ N(0, I) from rng.  W NULL or n_draw 0:
 * the point alone.  Returns 0, PC_EINVAL, PC_ENUMERIC (y'y = 0 or the
 * eigensolver failed) or PC_ENOMEM. */
int pc_sysid_share_draws(const pc_fir_stats *st, size_t q, const double *h, const double *W,
                         size_t rank, size_t n_draw, double level, pc_rng *rng,
                         pc_sysid_share *out);

/* The frequency response sum_k h_k exp(-i 2 pi nu k) of an FIR at nu cycles
 * per sample. */
void pc_sysid_fir_freqresp(const double *h, size_t q, double nu, double *re, double *im);

/* The decay the warm-up rule asks of a response (2 %): the decay of the
 * slowest mode of the paper's pantograph (1.13 Hz, damping ratio 0.29) after
 * the fixed 2 s warm-up the package used before the rule, 1.6 %. */
#define PC_SYSID_WARMUP_DECAY 0.02

/* The warm-up a record that starts from rest (such as pcsim's, which starts
 * from the static equilibrium) needs before its first target: the start
 * transient is the free response of the dynamics from the initial state, and
 * it decays with them.  From the estimate `which` of r (PC_SYSID_TC: its q
 * lags; PC_SYSID_OE: the model's response over `horizon` samples, at least
 * q), the number of samples after which the magnitude of the response beyond
 * lag 0 (the direct feed-through has no memory) stays below `decay` times its
 * largest value there; 1 when it is zero beyond lag 0.  The caller takes the
 * larger of this and its lags, fits again, and may repeat once.  Writes *n;
 * returns 0, PC_EINVAL (NULL pointers, an estimator not fitted, decay not in
 * (0, 1), horizon below q) or PC_ENOMEM. */
int pc_sysid_warmup(const pc_sysid_result *r, int which, double decay, size_t horizon, size_t *n);

#endif
