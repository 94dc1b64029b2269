/* pc_track.h -- an irregularity given along the track, u(x) in metres as a
 * function of the position x (m), which the pantograph samples at
 * x = x0 + v t at every RK4 stage (pc_sim_run_ex).  The paper draws its
 * irregularity per output sample (pc_data_irregularity), which ties it to the
 * sampling rate; a track irregularity is what a line has.
 *
 * Two sources:
 *   - points (x_m, u) given by the user, joined by a natural cubic spline;
 *   - a band-limited Gaussian process synthesised by the spectral
 *     representation (Shinozuka M., Jan C.-M., "Digital simulation of random
 *     processes and its applications", J. Sound Vib. 25(1), 1972, 111-128):
 *     u(x) = sum_k a_k cos(2 pi n_k x + phi_k), n_k = k / P on the grid of
 *     the repeat length P inside the band [1/lmax, 1/lmin] of spatial
 *     frequency n = 1/lambda, deterministic amplitudes a_k = sqrt(2 S(n_k) dn)
 *     (dn = 1/P) from the one-sided spectrum S (flat or proportional to
 *     n^-2), scaled so that sum_k a_k^2 / 2 = rms^2, and independent phases
 *     phi_k uniform on [0, 2 pi).  Over one repeat length the RMS of u is
 *     exactly rms, and the variance of any time-invariant linear response to
 *     it is exactly sum_k (a_k^2/2) |H(v n_k)|^2 whatever the phases, so a
 *     prediction from a frequency response has no sampling error.  The sum is
 *     evaluated exactly (one inverse DFT, pc_fft.h) on a uniform grid of
 *     spacing about dx, and joined by a natural cubic spline.
 * Spline: natural end conditions (zero second derivative at both ends); a
 * synthesised track extends PC_TRACK_MARGIN knots beyond the range asked
 * for, so the end conditions do not reach into it (their influence falls by
 * 2 - sqrt(3) = 0.27 per knot). */
#ifndef PC_TRACK_H
#define PC_TRACK_H

#include <stddef.h>
#include "pc_rng.h"

/* Knots a synthesised track carries beyond each end of the range asked for. */
#define PC_TRACK_MARGIN 24

/* A cubic spline u(x) through knots (x_i, u_i). */
typedef struct {
    size_t n;      /* number of knots (>= 2) */
    double *x;     /* knot positions (m), strictly increasing */
    double *u;     /* values at the knots (m) */
    double *m2;    /* second derivatives of the spline at the knots (1/m) */
    int uniform;   /* 1 when x_i = x_0 + i dx (constant-time lookup), else 0 */
    double dx;     /* the spacing when uniform (m) */
} pc_track;

/* Shape of the one-sided spectrum S(n) of spatial frequency n = 1/lambda. */
typedef enum {
    PC_TRACK_FLAT = 0, /* S constant over the band */
    PC_TRACK_N2 = 1    /* S proportional to n^-2 (displacement falling with n) */
} pc_track_slope;

/* What to synthesise. */
typedef struct {
    double lmin_m;        /* shortest wavelength of the band (m), > 0 */
    double lmax_m;        /* longest wavelength of the band (m), > lmin_m */
    pc_track_slope slope; /* spectrum shape over the band */
    double rms_m;         /* RMS of u over one repeat length (m), >= 0 */
    double period_m;      /* repeat length P (m): components on n_k = k / P;
                             at least lmax_m, so that the band holds a component */
    double dx_m;          /* grid spacing target (m), at most lmin_m / 4; the
                             grid is P / M with M the power of two at or above
                             P / dx_m (so the spacing is at most dx_m) */
} pc_track_spec;

/* The spectral components of a synthesised track. */
typedef struct {
    size_t n;       /* number of components */
    double *freq;   /* spatial frequencies n_k (1/m), ascending */
    double *amp;    /* amplitudes a_k (m) */
    double *phase;  /* phases phi_k (rad) */
} pc_track_comps;

/* Check a specification; returns 0 or PC_EINVAL with *why (if not NULL) set
 * to a static sentence naming the field: a non-finite or non-positive
 * wavelength, lmin >= lmax, a negative RMS, a repeat length below lmax or
 * one that puts no component in the band, a grid spacing above lmin / 4, an
 * unknown slope, or a grid of more than 2^27 points. */
int pc_track_spec_check(const pc_track_spec *s, const char **why);

/* Synthesise the track of `s` with phases drawn from r (in order of
 * increasing frequency, one pc_rng_uniform each), on a uniform grid covering
 * [xa, xb] (m, xa <= xb, any values: the process repeats with period P) plus
 * PC_TRACK_MARGIN knots each side.  Fills *t (caller frees with
 * pc_track_free) and, if comps is not NULL, *comps (pc_track_comps_free).
 * Returns 0, PC_EINVAL (pc_track_spec_check, or a non-finite or reversed
 * range) or PC_ENOMEM; on failure *t and *comps are empty. */
int pc_track_synth(const pc_track_spec *s, pc_rng *r, double xa, double xb, pc_track *t,
                   pc_track_comps *comps);

/* The spline through n points (x[i], u[i]), copied.  Returns 0; PC_EINVAL for
 * n < 2, a non-finite value, or x not strictly increasing, with one line in
 * err naming the first offending index (0-based) ("x is not strictly
 * increasing at point 7 (x = 3.5 after 3.5)"); PC_ENOMEM.  On failure *t is
 * empty. */
int pc_track_from_points(const double *x, const double *u, size_t n, pc_track *t, char *err,
                         size_t errlen);

/* The spline at x.  *hint (may be NULL) is the interval of the last call,
 * used as a first guess so that monotone sweeps cost O(1) on any knots;
 * outside [x_0, x_{n-1}] the end cubic is extended (callers check the range
 * with pc_track_covers first). */
double pc_track_eval(const pc_track *t, double x, size_t *hint);

/* 1 when [xa, xb] lies within the knots, else 0. */
int pc_track_covers(const pc_track *t, double xa, double xb);

/* Release a track's memory; a zeroed one is fine. */
void pc_track_free(pc_track *t);

/* Release components' memory; a zeroed one is fine. */
void pc_track_comps_free(pc_track_comps *c);

/* The value of the component sum at x, evaluated directly (for checks of the
 * interpolation). */
double pc_track_comps_eval(const pc_track_comps *c, double x);

#endif
