/* pc_harmonic.h -- the periodic regressors of a record: a constant and the
 * cosine and sine of every harmonic of one or more fundamental frequencies up
 * to a largest frequency.  In the paper's model the catenary stiffness k(t) of
 * eq. (1) is periodic, with the span frequency v/L and the dropper frequency
 * v/L1 among its harmonics, so the force it excites with no irregularity is
 * periodic with the fundamental v / lcm(L, L1), one over the stiffness period
 * (0.5787 Hz at 250 km/h, 60 m and 8 m: 34 harmonics up to 20 Hz, 69
 * regressors with the constant).  The
 * estimators (pc_fir.h) remove these regressors from the output by least
 * squares, jointly with the impulse response or before it. */
#ifndef PC_HARMONIC_H
#define PC_HARMONIC_H

#include <stddef.h>

/* Number of regressors of n_f frequencies: the constant, then a cosine and a
 * sine per frequency. */
size_t pc_harmonic_nreg(size_t n_f);

/* Every harmonic j * fund_hz[i] (j = 1, 2, ...) of the n_fund fundamentals
 * that is at most fmax_hz and strictly below the Nyquist frequency rate_hz / 2
 * (a sine at the Nyquist frequency is zero at every sample), in ascending
 * order, with frequencies that coincide to a relative 1e-9 (the common
 * harmonics of two fundamentals) given once.  Writes up to cap of them to f_hz
 * (may be NULL with cap 0 to count) and the number there are to *n_f.
 * Returns 0; PC_EINVAL for NULL pointers, n_fund = 0 or a fundamental, fmax_hz
 * or rate_hz that is not finite and positive; PC_ESHORT when there are more
 * than cap (f_hz then holds the first cap). */
int pc_harmonic_freqs(const double *fund_hz, size_t n_fund, double fmax_hz, double rate_hz,
                      double *f_hz, size_t cap, size_t *n_f);

/* The regressors at sample t (time t / rate_hz): z[0] = 1, z[1 + 2i] =
 * cos(2 pi f_hz[i] t / rate_hz), z[2 + 2i] = the sine; pc_harmonic_nreg(n_f)
 * values. */
void pc_harmonic_eval(const double *f_hz, size_t n_f, double rate_hz, size_t t, double *z);

#endif
