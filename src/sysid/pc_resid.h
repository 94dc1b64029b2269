/* pc_resid.h -- correlation-based validity tests of a fitted model's residuals:
 * which correlation between the input and the output a model has left
 * unexplained.  A model that has captured the system leaves residuals e
 * uncorrelated with themselves and with (linear and nonlinear functions of)
 * the input.  Five tests of Billings and Voon (1986), "Correlation based model
 * validity tests for non-linear models", Int. J. Control 44(1) (also Billings,
 * "Nonlinear System Identification", Wiley 2013, section 5.3):
 *   ee    phi_ee(k)     = corr(e(t-k), e(t))              = 0 for k = 1..M
 *   ue    phi_ue(k)     = corr(u(t-k), e(t))              = 0 for k = -M..M
 *   u2e   phi_u2'e(k)   = corr(u2'(t-k), e(t))            = 0 for k = -M..M
 *   u2e2  phi_u2'e2(k)  = corr(u2'(t-k), e(t)^2)          = 0 for k = -M..M
 *   eeu   phi_e(eu)(k)  = corr(e(t), e(t-1-k) u(t-1-k))   = 0 for k = 0..M
 * with u2'(t) = (u(t) - mean u)^2 (the input's mean removed before squaring,
 * so that the tests do not depend on the input's offset or scaling); each
 * 95 % band is +-1.96/sqrt(N).  ee is also MATLAB resid's autocorrelation test
 * (lags 1..M, the same band).  And MATLAB resid's cross-correlation test:
 *   ccf   corr(u(t-k), e(t)) for k = -M..M, its 95 % band 1.96 sqrt(P/N)
 *         with P = sum_{j=-M..M} rho_u(j) rho_e(j) (Ljung, "System
 *         Identification", 2nd ed., 1999, section 16.6: the variance of the
 *         sample cross-correlation when e is independent of u but either may
 *         be coloured), so the band widens for coloured residuals.
 * Every correlation is normalised, the means of both series removed: corr(a,
 * b) = sum a'(t) b'(t) / sqrt(sum a'^2 sum b'^2), the sums over the pairs of
 * each record (a lag never pairs samples of two records), the means and the
 * sums of squares over all N samples. */
#ifndef PC_RESID_H
#define PC_RESID_H

#include <stddef.h>

/* The tests, in the order of the table above. */
enum { PC_RESID_EE, PC_RESID_UE, PC_RESID_U2E, PC_RESID_U2E2, PC_RESID_EEU, PC_RESID_CCF,
       PC_RESID_NTESTS };

/* One record's series: input u and residual e = y - yhat, n samples each. */
typedef struct {
    const double *u;
    const double *e;
    size_t n;
} pc_resid_series;

/* The outcome of one test. */
typedef struct {
    long lag_lo, lag_hi; /* the lags computed, lag_lo <= lag_hi */
    double band;         /* the 95 % band (the same at every lag) */
    double max;          /* the largest |correlation| over the lags (NAN if undefined) */
    long max_lag;        /* where it is */
    size_t outside;      /* number of lags whose |correlation| exceeds the band */
} pc_resid_test;

/* All tests of one set of residuals. */
typedef struct {
    size_t n;            /* samples pooled (N) */
    size_t lags;         /* M */
    pc_resid_test test[PC_RESID_NTESTS];
} pc_resid_result;

/* Short name of a test ("ee", "ue", "u2e", "u2e2", "eeu", "ccf"), or NULL. */
const char *pc_resid_name(int test);

/* Number of lags test `test` computes for M lags (M, 2M+1 or M+1). */
size_t pc_resid_nlags(int test, size_t lags);

/* Run every test with M = `lags` on the n_s records s[] (each record needs
 * more than `lags` + 1 samples; records that do not are skipped).  If
 * `curves` is not NULL, curves[k] (when not NULL) receives test k's
 * correlations at its lags lag_lo..lag_hi (pc_resid_nlags values).  Returns 0;
 * PC_EINVAL (NULL pointers, lags = 0); PC_ESHORT (no record long enough);
 * PC_ENOMEM.  A test whose series is constant (e.g. zero residuals) gets
 * max = NAN and outside = 0. */
int pc_resid_compute(const pc_resid_series *s, size_t n_s, size_t lags, pc_resid_result *r,
                     double *const *curves);

#endif
