/* pc_oe.h -- the output-error model y_t = [B(q)/F(q)] u_t + (periodic part) +
 * e_t, with B(q) = b_0 + b_1 q^-1 + ... + b_{nb-1} q^-(nb-1) (lag 0 included:
 * the direct feed-through) and F(q) = 1 + f_1 q^-1 + ... + f_nf q^-nf (Ljung,
 * System Identification, 2nd ed., 1999, sec. 4.2), fitted on the statistics of
 * pc_fir.h: with g(theta) the model's impulse response over the window of q
 * lags, the output-error criterion over the targets is
 *     V(theta) = y'Qy - 2 b'g + g'Ag,
 * exact up to the part of the model's response beyond q lags (reported as
 * `tail`), and with the periodic part estimated jointly.  Start: a rational
 * fit to an FIR estimate (Prony's least squares on F, then Steiglitz-McBride
 * iterations on the impulse response), then Levenberg-Marquardt (Marquardt's
 * diagonal scaling) on V with the exact Jacobian of g; a step that would make
 * F unstable is rejected (Schur-Cohn test), an unstable start is reflected
 * into the unit circle (MATLAB's polystab).  An optional zero static gain
 * B(1) = 0 removes one coefficient (b_{nb-1} = -(b_0 + ... + b_{nb-2})).
 * Orders are chosen by the Bayesian information criterion
 *     BIC = n_eff log(V / n_eff) + n_par log(n_eff). */
#ifndef PC_OE_H
#define PC_OE_H

#include <stddef.h>
#include "pc_fir.h"

/* Largest nb and nf. */
#define PC_OE_MAX_ORDER 12

/* A fitted model. */
typedef struct {
    size_t nb, nf;     /* numerator coefficients b_0 .. b_{nb-1}; denominator order */
    int zero_gain;     /* 1: B(1) = 0 imposed */
    size_t n_par;      /* free parameters: nb + nf, one fewer with zero_gain */
    double b[PC_OE_MAX_ORDER];     /* numerator */
    double f[PC_OE_MAX_ORDER + 1]; /* denominator, f[0] = 1 */
    double V;          /* output-error criterion at the estimate */
    double sigma2;     /* noise variance V / (n_eff - n_par) */
    double bic;        /* n_eff log(V / n_eff) + n_par log(n_eff) */
    double tail;       /* share of the energy of the model's impulse response beyond the q
                          lags of the window (the part V does not see) */
    size_t iterations; /* Levenberg-Marquardt iterations */
    int stable;        /* 1: every pole inside the unit circle */
} pc_oe_model;

/* Fit orders (nb, nf) on the first q lags of the statistics, started from the
 * FIR estimate g0[q] (e.g. pc_tc_fit's).  Returns 0; PC_EINVAL (NULL
 * pointers, nb = 0, nb or nf above PC_OE_MAX_ORDER, nf = 0 with zero gain and
 * nb = 1, q > st->p, q <= nb + nf: a window too short for the orders);
 * PC_ESHORT (n_eff <= n_par); PC_ENUMERIC (no stable start could be made, or
 * the criterion is not finite at the start); PC_ENOMEM. */
int pc_oe_fit(const pc_fir_stats *st, size_t q, const double *g0, size_t nb, size_t nf,
              int zero_gain, pc_oe_model *m);

/* Fit nf = 1 .. max_nf with nb = nf and nb = nf + 1 and keep the smallest BIC
 * in *best.  bic (may be NULL) receives the BIC of every candidate, 2 per nf in
 * that order (NAN for a candidate that failed).  Returns 0 if any candidate was
 * fitted, else the first candidate's error; PC_EINVAL for max_nf = 0 or above
 * PC_OE_MAX_ORDER - 1. */
int pc_oe_select(const pc_fir_stats *st, size_t q, const double *g0, size_t max_nf,
                 int zero_gain, pc_oe_model *best, double *bic);

/* The impulse response g[0..n-1] of B/F. */
void pc_oe_impulse(const pc_oe_model *m, size_t n, double *g);

/* The frequency response B/F at nu cycles per sample (f_hz / rate_hz). */
void pc_oe_freqresp(const pc_oe_model *m, double nu, double *re, double *im);

/* A factor W (q x n_par, row-major) of the covariance of the impulse response
 * over q lags by linearisation: cov(g) = J cov(theta) J', cov(theta) = sigma2
 * (J'AJ)^{-1}, W = J chol(cov(theta)).  Returns 0, PC_EINVAL, PC_ENUMERIC
 * (J'AJ singular) or PC_ENOMEM. */
int pc_oe_factor(const pc_oe_model *m, const pc_fir_stats *st, size_t q, double *W);

/* 1 if every root of z^n + f_1 z^(n-1) + ... + f_n lies strictly inside the
 * unit circle (Schur-Cohn step-down test). */
int pc_oe_stable(const double *f, size_t nf);

/* The poles (roots of z^nf + f_1 z^(nf-1) + ... + f_nf) into re[nf], im[nf]
 * (LAPACK dgeev of the companion matrix).  Returns 0, PC_ENUMERIC or PC_ENOMEM. */
int pc_oe_poles(const pc_oe_model *m, double *re, double *im);

#endif
