/* pc_fft.h -- the discrete Fourier transform of any length n: an iterative
 * radix-2 transform when n is a power of two, Bluestein's chirp-z algorithm
 * (through a power-of-two transform of at least 2n - 1 points) otherwise.
 * Used for the 0-20 Hz band-limited contact force (EN 50317 practice: the
 * statistics of the force low-passed at 20 Hz) and for synthesising an
 * irregularity along the track (pc_track.h); a library module so that the
 * estimation side can use it too.
 *
 * Complex sequences are interleaved: z[2j] is the real part of element j,
 * z[2j+1] its imaginary part.  A plan holds the twiddle factors and its own
 * scratch, so one plan must not be used by two threads at once. */
#ifndef PC_FFT_H
#define PC_FFT_H

#include <stddef.h>

/* A transform plan for one length (opaque). */
typedef struct pc_fft pc_fft;

/* A plan for length n (n >= 1).  Returns NULL for n == 0, a length whose
 * scratch would not fit in a size_t, or when memory runs out. */
pc_fft *pc_fft_alloc(size_t n);

/* Release a plan; pc_fft_free(NULL) is a no-op. */
void pc_fft_free(pc_fft *f);

/* The length the plan was made for. */
size_t pc_fft_size(const pc_fft *f);

/* In place, z (2n doubles): Z_k = sum_j z_j exp(-2 pi i j k / n). */
void pc_fft_forward(pc_fft *f, double *z);

/* In place, z (2n doubles): z_j = sum_k Z_k exp(+2 pi i j k / n), without
 * the 1/n factor (forward then backward multiplies by n). */
void pc_fft_backward(pc_fft *f, double *z);

/* Zero-phase brick-wall band-pass of the real sequence x (n = the plan's
 * length, sampled at rate_hz) into y: the DFT of x with every bin whose
 * frequency |f| (the bin k counts as min(k, n - k) rate/n) lies outside
 * [f_lo, f_hi] set to zero, transformed back.  f_lo = 0 keeps the mean (a
 * low-pass); a bin exactly on an edge is kept.  The filter is circular: a
 * record whose ends do not join leaks near them, so callers filter a longer
 * stretch and keep its interior.  y may alias x.  Returns 0, or PC_EINVAL for
 * a non-positive rate, a negative or non-finite edge or f_lo > f_hi. */
int pc_fft_bandpass(pc_fft *f, const double *x, double rate_hz, double f_lo, double f_hi,
                    double *y);

#endif
