/* pc_lti.c -- the pantograph on a constant spring as a 6-state LTI model:
 * eqs. (2)-(4) with k(t) replaced by a constant k and the uplift force F
 * removed (it only sets the static solution), its zero-order-hold
 * discretisation by the exponential of the augmented 7 x 7 matrix, impulse
 * and frequency responses, and the modes.  tests/test_truth.c checks it
 * against a fine RK4 of the same equations and the undamped frequencies of
 * pc_sim_natural_frequencies. */
#include "pc_lti.h"
#include "pc_err.h"
#include "pc_lapack.h"
#include <complex.h>
#include <math.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

void pc_lti_model(const pc_sim_params *p, double k, pc_lti *s)
{
    memset(s, 0, sizeof *s);
    s->k = k;
    double *A = s->A;
    for (int i = 0; i < 3; i++) A[i * 6 + 3 + i] = 1.0; /* dz' = dv */
    /* m1 dv1' = -k1 (z1 - z2) - c1 (v1 - v2) - k (z1 + u) */
    A[3 * 6 + 0] = -(p->k1 + k) / p->m1;
    A[3 * 6 + 1] = p->k1 / p->m1;
    A[3 * 6 + 3] = -p->c1 / p->m1;
    A[3 * 6 + 4] = p->c1 / p->m1;
    /* m2 dv2' = k1 (z1 - z2) + c1 (v1 - v2) - k2 (z2 - z3) - c2 (v2 - v3) */
    A[4 * 6 + 0] = p->k1 / p->m2;
    A[4 * 6 + 1] = -(p->k1 + p->k2) / p->m2;
    A[4 * 6 + 2] = p->k2 / p->m2;
    A[4 * 6 + 3] = p->c1 / p->m2;
    A[4 * 6 + 4] = -(p->c1 + p->c2) / p->m2;
    A[4 * 6 + 5] = p->c2 / p->m2;
    /* m3 dv3' = k2 (z2 - z3) + c2 (v2 - v3) - c3 v3 */
    A[5 * 6 + 1] = p->k2 / p->m3;
    A[5 * 6 + 2] = -p->k2 / p->m3;
    A[5 * 6 + 4] = p->c2 / p->m3;
    A[5 * 6 + 5] = -(p->c2 + p->c3) / p->m3;
    s->B[3] = -k / p->m1;
    s->C[0] = k;
    s->D = k;
}

static double norm1(size_t n, const double *M)
{
    double best = 0.0;
    for (size_t j = 0; j < n; j++) {
        double c = 0.0;
        for (size_t i = 0; i < n; i++) c += fabs(M[i * n + j]);
        if (c > best) best = c;
    }
    return best;
}

static void matmul(size_t n, const double *X, const double *Y, double *Z)
{
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) {
            double s = 0.0;
            for (size_t k = 0; k < n; k++) s += X[i * n + k] * Y[k * n + j];
            Z[i * n + j] = s;
        }
}

/* Taylor terms at most (with ||X|| <= 1/2, 30 terms reach 2^-30/30! ~ 1e-42). */
#define EXPM_TERMS 30

int pc_lti_expm(size_t n, const double *M, double *E)
{
    if (n == 0 || n > PC_LTI_EXPM_MAX) return PC_EINVAL;
    for (size_t i = 0; i < n * n; i++)
        if (!isfinite(M[i])) return PC_EINVAL;
    enum { NN = PC_LTI_EXPM_MAX * PC_LTI_EXPM_MAX };
    double X[NN], T[NN], W[NN];
    double nm = norm1(n, M);
    int s = 0;
    if (nm > 0.5) s = (int)ceil(log2(nm / 0.5));
    const double scale = ldexp(1.0, -s);
    for (size_t i = 0; i < n * n; i++) X[i] = M[i] * scale;
    /* E = I + X + X^2/2! + ...; T holds the current term. */
    for (size_t i = 0; i < n * n; i++) E[i] = T[i] = (i % (n + 1) == 0) ? 1.0 : 0.0;
    for (int k = 1; k <= EXPM_TERMS; k++) {
        matmul(n, T, X, W);
        int changed = 0;
        for (size_t i = 0; i < n * n; i++) {
            T[i] = W[i] / k;
            double e = E[i] + T[i];
            if (e != E[i]) changed = 1;
            E[i] = e;
        }
        if (!changed) break;
    }
    for (int q = 0; q < s; q++) {
        matmul(n, E, E, W);
        memcpy(E, W, n * n * sizeof *E);
    }
    return PC_OK;
}

int pc_lti_discretise(const pc_lti *s, double rate_hz, pc_lti_disc *d)
{
    if (!(rate_hz > 0) || !isfinite(rate_hz)) return PC_EINVAL;
    const double T = 1.0 / rate_hz;
    double M[49] = {0}, E[49];
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++) M[i * 7 + j] = s->A[i * 6 + j] * T;
        M[i * 7 + 6] = s->B[i] * T;
    }
    int rc = pc_lti_expm(7, M, E);
    if (rc) return rc;
    d->rate_hz = rate_hz;
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++) d->Phi[i * 6 + j] = E[i * 7 + j];
        d->Gamma[i] = E[i * 7 + 6];
        d->C[i] = s->C[i];
    }
    d->D = s->D;
    return PC_OK;
}

void pc_lti_disc_impulse(const pc_lti_disc *d, size_t nlags, double *h)
{
    if (nlags == 0) return;
    h[0] = d->D * 1e-3;
    double x[6], y[6];
    memcpy(x, d->Gamma, sizeof x);
    for (size_t l = 1; l < nlags; l++) {
        double s = 0.0;
        for (int i = 0; i < 6; i++) s += d->C[i] * x[i];
        h[l] = s * 1e-3;
        for (int i = 0; i < 6; i++) {
            double t = 0.0;
            for (int j = 0; j < 6; j++) t += d->Phi[i * 6 + j] * x[j];
            y[i] = t;
        }
        memcpy(x, y, sizeof x);
    }
}

/* Solve the complex 6 x 6 system M y = b in place (partial pivoting).
 * Returns 0 or PC_ENUMERIC for a zero pivot. */
static int csolve6(double complex M[36], double complex b[6])
{
    for (int c = 0; c < 6; c++) {
        int piv = c;
        for (int r = c + 1; r < 6; r++)
            if (cabs(M[r * 6 + c]) > cabs(M[piv * 6 + c])) piv = r;
        if (cabs(M[piv * 6 + c]) == 0.0) return PC_ENUMERIC;
        if (piv != c) {
            for (int j = 0; j < 6; j++) {
                double complex t = M[c * 6 + j];
                M[c * 6 + j] = M[piv * 6 + j], M[piv * 6 + j] = t;
            }
            double complex t = b[c];
            b[c] = b[piv], b[piv] = t;
        }
        for (int r = c + 1; r < 6; r++) {
            double complex f = M[r * 6 + c] / M[c * 6 + c];
            for (int j = c; j < 6; j++) M[r * 6 + j] -= f * M[c * 6 + j];
            b[r] -= f * b[c];
        }
    }
    for (int c = 5; c >= 0; c--) {
        double complex s = b[c];
        for (int j = c + 1; j < 6; j++) s -= M[c * 6 + j] * b[j];
        b[c] = s / M[c * 6 + c];
    }
    return PC_OK;
}

/* D + C (z I - X)^-1 y in N/mm. */
static int resolvent(const double X[36], const double y[6], const double C[6], double D,
                     double complex z, double *re, double *im)
{
    double complex M[36], b[6];
    for (int i = 0; i < 6; i++) {
        for (int j = 0; j < 6; j++) M[i * 6 + j] = (i == j ? z : 0.0) - X[i * 6 + j];
        b[i] = y[i];
    }
    int rc = csolve6(M, b);
    if (rc) return rc;
    double complex H = D;
    for (int i = 0; i < 6; i++) H += C[i] * b[i];
    *re = creal(H) * 1e-3;
    *im = cimag(H) * 1e-3;
    return PC_OK;
}

int pc_lti_disc_freq(const pc_lti_disc *d, double f_hz, double *re, double *im)
{
    double complex z = cexp(I * 2.0 * PI * f_hz / d->rate_hz);
    return resolvent(d->Phi, d->Gamma, d->C, d->D, z, re, im);
}

int pc_lti_freq(const pc_lti *s, double f_hz, double *re, double *im)
{
    return resolvent(s->A, s->B, s->C, s->D, I * 2.0 * PI * f_hz, re, im);
}

int pc_lti_modes(const pc_lti *s, size_t *nmodes, double f_hz[3], double zeta[3],
                 double ev_re[6], double ev_im[6])
{
    /* dgeev reads column-major: the row-major A is A', whose eigenvalues are A's. */
    double a[36], wr[6], wi[6], work[64], dummy = 0.0;
    memcpy(a, s->A, sizeof a);
    int n = 6, one = 1, lwork = 64, info = 0;
    dgeev_("N", "N", &n, a, &n, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info, 1, 1);
    if (info != 0) return PC_ENUMERIC;
    size_t m = 0;
    for (int i = 0; i < 6; i++) {
        if (ev_re) ev_re[i] = wr[i];
        if (ev_im) ev_im[i] = wi[i];
        if (wi[i] > 0 && m < 3) {
            double mag = hypot(wr[i], wi[i]);
            f_hz[m] = mag / (2.0 * PI);
            zeta[m] = -wr[i] / mag;
            m++;
        }
    }
    for (size_t i = 0; i + 1 < m; i++) /* ascending in f */
        for (size_t j = i + 1; j < m; j++)
            if (f_hz[j] < f_hz[i]) {
                double t = f_hz[i];
                f_hz[i] = f_hz[j], f_hz[j] = t;
                t = zeta[i], zeta[i] = zeta[j], zeta[j] = t;
            }
    *nmodes = m;
    return PC_OK;
}
