/* pc_lti.h -- the closed form of the response to the irregularity: the
 * three-mass pantograph of eqs. (2)-(4) on a constant contact spring k
 * (normally the mean of eq. (1) over its period, pc_sim_mean_stiffness) as a
 * continuous linear time-invariant state-space model of the deviation from
 * the static solution,
 *     x' = A x + B u,   dFc = C x + D u,   x = (dz1, dz2, dz3, dz1', dz2', dz3'),
 * with u the irregularity (m) and dFc = k (dz1 + u) the contact-force
 * increment (N): C = (k, 0, ..., 0), D = k.  Its exact zero-order-hold
 * discretisation at a sampling rate (Phi = exp(A T), Gamma = int_0^T exp(A s)
 * ds B, from the exponential of the augmented matrix [[A, B], [0, 0]] T by
 * scaling and squaring), the impulse response to a one-sample pulse of 1 mm
 * (lag 0 = D, lag l = C Phi^(l-1) Gamma), the frequency responses of the
 * continuous model and of the discrete one, and the modes (natural
 * frequencies and damping ratios of the eigenvalues of A, LAPACK dgeev).
 * Responses are in N per mm of irregularity.  The time-varying model's
 * phase-averaged kernel (pc_kernel.h) is compared with this in the tests. */
#ifndef PC_LTI_H
#define PC_LTI_H

#include <stddef.h>
#include "pc_sim.h"

/* The continuous model. */
typedef struct {
    double k;       /* contact stiffness of the model (N/m) */
    double A[36];   /* state matrix, row-major 6 x 6 (rows: dz', dv') */
    double B[6];    /* input column for u in m (only B[3] = -k/m1 is non-zero) */
    double C[6];    /* output row, dFc = C x + D u (N per m of state) */
    double D;       /* direct feedthrough k (N per m of u) */
} pc_lti;

/* The model discretised with a zero-order hold on the input. */
typedef struct {
    double rate_hz;   /* sampling rate (Hz), T = 1 / rate_hz */
    double Phi[36];   /* exp(A T), row-major */
    double Gamma[6];  /* int_0^T exp(A s) ds B */
    double C[6];      /* output row, as the continuous model's */
    double D;         /* feedthrough, as the continuous model's */
} pc_lti_disc;

/* The model of parameters p on the constant stiffness k (N/m).  The
 * parameters' k0, a1..a5, L, L1 and v are not used. */
void pc_lti_model(const pc_sim_params *p, double k, pc_lti *s);

/* Largest matrix pc_lti_expm takes. */
#define PC_LTI_EXPM_MAX 8

/* E = exp(M) for the n x n row-major matrix M (n <= PC_LTI_EXPM_MAX): Taylor
 * series of M / 2^s, ||M / 2^s||_1 <= 1/2, summed until a term no longer
 * changes the sum, then squared s times.  Returns 0, or PC_EINVAL for n == 0,
 * n too large or a non-finite entry.  Allocates nothing. */
int pc_lti_expm(size_t n, const double *M, double *E);

/* The zero-order-hold discretisation of s at rate_hz.  Returns 0 or
 * PC_EINVAL (non-positive rate, non-finite model). */
int pc_lti_discretise(const pc_lti *s, double rate_hz, pc_lti_disc *d);

/* Impulse response of d to a one-sample pulse of 1 mm: h[0] = D/1000,
 * h[l] = C Phi^(l-1) Gamma / 1000 (N/mm), l = 0..nlags-1. */
void pc_lti_disc_impulse(const pc_lti_disc *d, size_t nlags, double *h);

/* Frequency response of the discrete model at f_hz (N/mm): D + C (z I -
 * Phi)^-1 Gamma with z = exp(2 pi i f / rate), the DTFT of the impulse
 * response.  Returns 0, or PC_ENUMERIC when z I - Phi is singular. */
int pc_lti_disc_freq(const pc_lti_disc *d, double f_hz, double *re, double *im);

/* Frequency response of the continuous model at f_hz (N/mm): D + C (i w I -
 * A)^-1 B, w = 2 pi f.  Returns 0 or PC_ENUMERIC (singular). */
int pc_lti_freq(const pc_lti *s, double f_hz, double *re, double *im);

/* Modes of the continuous model: the eigenvalues lambda of A with positive
 * imaginary part (one per oscillating mode), as natural frequency
 * f = |lambda| / (2 pi) (Hz) and damping ratio zeta = -Re(lambda) / |lambda|,
 * ascending in f, at most 3; *nmodes says how many (an overdamped mode has
 * real eigenvalues and is not counted).  The 6 eigenvalues themselves go to
 * ev_re, ev_im if they are not NULL.  Returns 0 or PC_ENUMERIC (dgeev
 * failed).  Allocates nothing. */
int pc_lti_modes(const pc_lti *s, size_t *nmodes, double f_hz[3], double zeta[3],
                 double ev_re[6], double ev_im[6]);

#endif
