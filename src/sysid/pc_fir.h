/* pc_fir.h -- finite-impulse-response (FIR) regression of an output on the
 * lagged input with a periodic part removed:
 *     y_t = sum_{k=0}^{p-1} h_k u_{t-k} + z_t' theta + e_t,     t = t0 .. n-1,
 * z_t the constant and the harmonic regressors of pc_harmonic.h.  Every
 * estimator of the response (least squares here, the regularised FIR of
 * pc_tc.h, the output-error model of pc_oe.h) needs the data only through the
 * sufficient statistics of this regression, which pc_fir_stats_compute forms
 * in O(N (p + m)) operations for N targets, p lags and m periodic regressors:
 * the lagged products of the input from one pass and sliding-window updates
 * (X'X), the harmonic cross terms Z'X from per-frequency sums rotated by the
 * lag, Z'Z in closed form; instead of the O(N (p + m)^2) of a dense regressor
 * matrix and dsyrk (pc_fir_stats_dense, kept as the reference).
 *
 * The periodic part is removed either jointly with the response (the
 * Frisch-Waugh-Lovell theorem: project the periodic regressors out of the
 * output and out of the lagged inputs; the exact least-squares and Gaussian
 * marginal-likelihood solution for a flat prior on theta) or sequentially (out
 * of the output only, the lagged inputs left as they are). */
#ifndef PC_FIR_H
#define PC_FIR_H

#include <stddef.h>

/* How the periodic part is removed. */
enum {
    PC_FIR_JOINT = 0,      /* from the output and the lagged inputs (exact) */
    PC_FIR_SEQUENTIAL = 1  /* from the output only, before the FIR is fitted */
};

/* The sufficient statistics of one or more records (pc_fir_stats_add).  With
 * X the N x p matrix of lagged centred inputs (row t: u_t - ubar, ..., u_{t-p+1}
 * - ubar), y the centred targets and Q the projection onto the complement of
 * the periodic regressors: */
typedef struct {
    size_t p;      /* lags 0 .. p-1 */
    size_t m;      /* periodic regressors removed per record (the constant and 2 per frequency) */
    size_t n;      /* targets, summed over the records */
    size_t n_eff;  /* n minus m per record: the dimension the noise lives in after the removal */
    size_t n_rec;  /* records summed */
    int mode;      /* PC_FIR_JOINT or PC_FIR_SEQUENTIAL */
    double *A;     /* p x p, row-major, symmetric: X'QX (joint) or X'X (sequential) */
    double *b;     /* p: X'Qy */
    double yy;     /* y'Qy: the output's sum of squares after the periodic part is removed */
    double *S;     /* p x p: X'X, the lagged products of the centred input (the numerator of
                      the variance share, pc_sysid.h) */
    double syy;    /* y'y: the centred output's sum of squares (its denominator) */
} pc_fir_stats;

/* Allocate the arrays of *st for p lags and zero everything (an empty sum).
 * Returns 0, PC_EINVAL (st NULL or p = 0) or PC_ENOMEM (*st then empty). */
int pc_fir_stats_init(pc_fir_stats *st, size_t p);

/* Release the arrays; a zeroed struct is fine. */
void pc_fir_stats_free(pc_fir_stats *st);

/* Statistics of the record u[0..n_series-1] -> y[0..n_series-1] over the
 * targets t0 .. n_series-1 into *st (initialised for p = st->p lags, whose
 * contents are replaced): the input is centred on its mean over the samples
 * used (t0-p+1 .. n_series-1), the output on its mean over the targets; the
 * periodic regressors are the constant and the n_f frequencies f_hz (Hz, at
 * the sampling rate rate_hz; pc_harmonic_freqs) with their phase counted from
 * sample 0; mode PC_FIR_JOINT or PC_FIR_SEQUENTIAL.  Returns 0; PC_EINVAL (NULL
 * pointers, n_f > 0 without a positive finite rate, an unknown mode);
 * PC_ESHORT (t0 < p - 1: the first target lacks its lags; no target; or no
 * more targets than periodic regressors); PC_ENUMERIC (a value of u or y in
 * the range used is not finite, or the periodic regressors are collinear on
 * the targets: two frequencies closer than about one over the record's
 * length, or a frequency at 0 or at the Nyquist frequency); PC_ENOMEM. */
int pc_fir_stats_compute(const double *u, const double *y, size_t n_series, size_t t0,
                         const double *f_hz, size_t n_f, double rate_hz, int mode,
                         pc_fir_stats *st);

/* The same statistics from the dense N x (p + m) regressor matrix and
 * cblas_dsyrk, O(N (p + m)^2): the reference the structured sums are tested
 * and benchmarked against.  Same arguments and return codes. */
int pc_fir_stats_dense(const double *u, const double *y, size_t n_series, size_t t0,
                       const double *f_hz, size_t n_f, double rate_hz, int mode,
                       pc_fir_stats *st);

/* Add the statistics of another record: *dst += *src (the same p and mode;
 * else PC_EINVAL).  The records keep periodic parts of their own. */
int pc_fir_stats_add(pc_fir_stats *dst, const pc_fir_stats *src);

/* Least-squares FIR with the first q <= p lags: h[q] = A_q^{-1} b_q; the noise
 * variance *sigma2 = RSS / (n_eff - q) (may be NULL); W (q x q row-major, may
 * be NULL) a factor of the estimate's covariance sigma2 A_q^{-1} = W W'; sd
 * (q, may be NULL) the standard deviation of each lag.  Returns 0; PC_EINVAL;
 * PC_ESHORT (n_eff <= q: no degree of freedom left for the noise); PC_ENUMERIC
 * (A_q not positive definite: the input does not excite q lags); PC_ENOMEM. */
int pc_fir_ls(const pc_fir_stats *st, size_t q, double *h, double *sigma2, double *W,
              double *sd);

/* Residual sum of squares of the FIR h (q <= p lags, the rest zero) on the
 * statistics: yy - 2 b'h + h'Ah. */
double pc_fir_rss(const pc_fir_stats *st, size_t q, const double *h);

#endif
