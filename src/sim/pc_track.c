/* pc_track.c -- irregularity along the track: natural cubic splines through
 * given points or through a spectral-representation synthesis (Shinozuka and
 * Jan 1972) evaluated exactly on a grid by one inverse DFT.  See pc_track.h
 * for the definitions; tests/test_track.c measures the interpolation error. */
#include "pc_track.h"
#include "pc_err.h"
#include "pc_fft.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* Largest grid (points over one repeat length, or knots over a range). */
#define MAX_GRID ((size_t)1 << 28)

/* Relative slack when deciding which grid frequencies k / P fall in the band,
 * so that a band edge that is a grid frequency in exact arithmetic (P / lmax
 * an integer) counts as inside despite rounding. */
#define BAND_SLACK 1e-12

void pc_track_free(pc_track *t)
{
    if (!t) return;
    free(t->x);
    free(t->u);
    free(t->m2);
    memset(t, 0, sizeof *t);
}

void pc_track_comps_free(pc_track_comps *c)
{
    if (!c) return;
    free(c->freq);
    free(c->amp);
    free(c->phase);
    memset(c, 0, sizeof *c);
}

/* Natural-spline second derivatives of the knots already in t (Thomas
 * algorithm on the tridiagonal system; scratch of n doubles). */
static int spline_fit(pc_track *t)
{
    const size_t n = t->n;
    double *c = malloc(n * sizeof *c);
    if (!c) return PC_ENOMEM;
    double *m = t->m2;
    m[0] = m[n - 1] = 0.0;
    c[0] = 0.0;
    /* Forward sweep: row i is h0 M_{i-1} + 2 (h0 + h1) M_i + h1 M_{i+1} = r_i;
     * c holds the eliminated super-diagonal, m the eliminated right side. */
    for (size_t i = 1; i + 1 < n; i++) {
        double h0 = t->x[i] - t->x[i - 1], h1 = t->x[i + 1] - t->x[i];
        double r = 6.0 * ((t->u[i + 1] - t->u[i]) / h1 - (t->u[i] - t->u[i - 1]) / h0);
        double d = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / d;
        m[i] = (r - h0 * m[i - 1]) / d;
    }
    for (size_t i = n - 1; i-- > 1;) m[i] -= c[i] * m[i + 1];
    free(c);
    return PC_OK;
}

static int track_alloc(pc_track *t, size_t n)
{
    memset(t, 0, sizeof *t);
    t->x = malloc(n * sizeof *t->x);
    t->u = malloc(n * sizeof *t->u);
    t->m2 = malloc(n * sizeof *t->m2);
    if (!t->x || !t->u || !t->m2) {
        pc_track_free(t);
        return PC_ENOMEM;
    }
    t->n = n;
    return PC_OK;
}

int pc_track_from_points(const double *x, const double *u, size_t n, pc_track *t, char *err,
                         size_t errlen)
{
    memset(t, 0, sizeof *t);
    if (n < 2) {
        pc_err_set(err, errlen, "a track needs at least 2 points, got %zu", n);
        return PC_EINVAL;
    }
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(u[i])) {
            pc_err_set(err, errlen, "point %zu is not finite", i);
            return PC_EINVAL;
        }
        if (i && !(x[i] > x[i - 1])) {
            pc_err_set(err, errlen, "x is not strictly increasing at point %zu (x = %.10g after %.10g)",
                       i, x[i], x[i - 1]);
            return PC_EINVAL;
        }
    }
    int rc = track_alloc(t, n);
    if (rc) {
        pc_err_set(err, errlen, "out of memory for %zu track points", n);
        return rc;
    }
    memcpy(t->x, x, n * sizeof *x);
    memcpy(t->u, u, n * sizeof *u);
    if ((rc = spline_fit(t)) != PC_OK) {
        pc_track_free(t);
        pc_err_set(err, errlen, "out of memory for %zu track points", n);
    }
    return rc;
}

/* The band's grid indices k_lo..k_hi (k / P within [1/lmax, 1/lmin]). */
static void band_index(const pc_track_spec *s, double *klo, double *khi)
{
    *klo = ceil(s->period_m / s->lmax_m * (1.0 - BAND_SLACK));
    *khi = floor(s->period_m / s->lmin_m * (1.0 + BAND_SLACK));
}

int pc_track_spec_check(const pc_track_spec *s, const char **why)
{
    const char *w = NULL;
    if (!isfinite(s->lmin_m) || !(s->lmin_m > 0)) w = "shortest wavelength lmin must be positive";
    else if (!isfinite(s->lmax_m) || !(s->lmax_m > s->lmin_m))
        w = "longest wavelength lmax must be greater than lmin";
    else if (!isfinite(s->rms_m) || !(s->rms_m >= 0)) w = "RMS must not be negative";
    else if (s->slope != PC_TRACK_FLAT && s->slope != PC_TRACK_N2) w = "unknown spectrum slope";
    else if (!isfinite(s->period_m) || !(s->period_m >= s->lmax_m))
        w = "repeat length must be at least lmax";
    else if (!isfinite(s->dx_m) || !(s->dx_m > 0) || !(s->dx_m <= s->lmin_m / 4))
        w = "grid spacing must be positive and at most lmin/4";
    else if (s->period_m / s->dx_m > (double)MAX_GRID / 2)
        w = "repeat length / grid spacing gives more than 2^27 grid points";
    if (!w) {
        double klo, khi;
        band_index(s, &klo, &khi);
        if (khi < klo || khi < 1) w = "repeat length puts no component in the wavelength band";
    }
    if (why) *why = w;
    return w ? PC_EINVAL : PC_OK;
}

int pc_track_synth(const pc_track_spec *s, pc_rng *r, double xa, double xb, pc_track *t,
                   pc_track_comps *comps)
{
    memset(t, 0, sizeof *t);
    if (comps) memset(comps, 0, sizeof *comps);
    if (pc_track_spec_check(s, NULL) != PC_OK || !isfinite(xa) || !isfinite(xb) || xb < xa)
        return PC_EINVAL;
    const double P = s->period_m;
    /* A power of two at least P / dx_m: the spacing stays within the target
     * and the synthesis is one radix-2 transform. */
    size_t M = 1;
    while ((double)M < ceil(P / s->dx_m)) M <<= 1;
    const double dx = P / (double)M;
    double klo_d, khi_d;
    band_index(s, &klo_d, &khi_d);
    if (klo_d < 1) klo_d = 1; /* no mean: the band starts above n = 0 */
    const size_t klo = (size_t)klo_d, khi = (size_t)khi_d, nc = khi - klo + 1;
    /* Knot index range, in grid steps from x = 0. */
    const double ia = floor(xa / dx) - PC_TRACK_MARGIN, ib = ceil(xb / dx) + PC_TRACK_MARGIN;
    if (ib - ia + 1 > (double)MAX_GRID) return PC_EINVAL;
    const size_t nk = (size_t)(ib - ia) + 1;

    double *freq = malloc(nc * sizeof *freq), *amp = malloc(nc * sizeof *amp),
           *phase = malloc(nc * sizeof *phase), *z = calloc(2 * M, sizeof *z);
    pc_fft *f = pc_fft_alloc(M);
    int rc = PC_ENOMEM;
    if (!freq || !amp || !phase || !z || !f) goto out;
    if ((rc = track_alloc(t, nk)) != PC_OK) goto out;
    /* Deterministic amplitudes from S(n_k), scaled to sum a^2/2 = rms^2. */
    double ssum = 0.0;
    for (size_t j = 0; j < nc; j++) {
        freq[j] = (double)(klo + j) / P;
        amp[j] = s->slope == PC_TRACK_N2 ? 1.0 / (freq[j] * freq[j]) : 1.0;
        ssum += amp[j];
    }
    for (size_t j = 0; j < nc; j++) {
        amp[j] = s->rms_m * sqrt(2.0 * amp[j] / ssum);
        phase[j] = 2.0 * PI * pc_rng_uniform(r);
        z[2 * (klo + j)] = amp[j] * cos(phase[j]);
        z[2 * (klo + j) + 1] = amp[j] * sin(phase[j]);
    }
    /* u(i dx) = Re sum_k a_k exp(i (2 pi k i / M + phi_k)); khi < M/2 because
     * dx <= lmin/4, so no component folds. */
    pc_fft_backward(f, z);
    const long long i0 = (long long)ia, Ml = (long long)M;
    for (size_t j = 0; j < nk; j++) {
        long long i = i0 + (long long)j, w = ((i % Ml) + Ml) % Ml;
        t->x[j] = (double)i * dx;
        t->u[j] = z[2 * w];
    }
    t->uniform = 1;
    t->dx = dx;
    if ((rc = spline_fit(t)) != PC_OK) goto out;
    if (comps) {
        comps->n = nc, comps->freq = freq, comps->amp = amp, comps->phase = phase;
        freq = amp = phase = NULL;
    }
out:
    if (rc) pc_track_free(t);
    free(freq);
    free(amp);
    free(phase);
    free(z);
    pc_fft_free(f);
    return rc;
}

double pc_track_eval(const pc_track *t, double x, size_t *hint)
{
    const size_t n = t->n;
    size_t j;
    if (t->uniform) {
        double q = floor((x - t->x[0]) / t->dx);
        j = q < 0 ? 0 : q > (double)(n - 2) ? n - 2 : (size_t)q;
    } else {
        j = hint && *hint < n - 1 ? *hint : 0;
        if (!(x >= t->x[j] && x <= t->x[j + 1])) {
            if (j + 2 < n && x >= t->x[j + 1] && x <= t->x[j + 2]) {
                j++;
            } else { /* binary search for x_j <= x < x_{j+1}, clamped */
                size_t lo = 0, hi = n - 1;
                while (hi - lo > 1) {
                    size_t mid = lo + (hi - lo) / 2;
                    if (t->x[mid] <= x) lo = mid;
                    else hi = mid;
                }
                j = lo;
            }
        }
    }
    if (hint) *hint = j;
    const double h = t->x[j + 1] - t->x[j];
    const double a = (t->x[j + 1] - x) / h, b = 1.0 - a;
    return a * t->u[j] + b * t->u[j + 1] +
           ((a * a * a - a) * t->m2[j] + (b * b * b - b) * t->m2[j + 1]) * (h * h) / 6.0;
}

int pc_track_covers(const pc_track *t, double xa, double xb)
{
    return t->n >= 2 && xa >= t->x[0] && xb <= t->x[t->n - 1] && xa <= xb;
}

double pc_track_comps_eval(const pc_track_comps *c, double x)
{
    double s = 0.0;
    for (size_t k = 0; k < c->n; k++) s += c->amp[k] * cos(2.0 * PI * c->freq[k] * x + c->phase[k]);
    return s;
}
