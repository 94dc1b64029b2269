/* pc_fft.c -- DFT of any length: iterative radix-2 (Cooley-Tukey, decimation
 * in time) for powers of two, Bluestein's chirp-z identity
 * jk = (j^2 + k^2 - (k - j)^2) / 2 otherwise, which turns a length-n DFT
 * into a circular convolution computed by power-of-two transforms.  Twiddles
 * and chirps come from cos/sin of exactly reduced arguments (k^2 mod 2n in
 * integers), never from recurrences, so the error stays near the rounding of
 * the sums (tests/test_fft.c checks it against a direct DFT). */
#include "pc_fft.h"
#include "pc_err.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

struct pc_fft {
    size_t n;      /* transform length */
    size_t m;      /* power-of-two length of the inner transforms (n itself when n is one) */
    double *tw;    /* m/2 twiddles exp(-2 pi i k / m), interleaved */
    double *chirp; /* Bluestein only: n values exp(-pi i k^2 / n), interleaved */
    double *bhat;  /* Bluestein only: the transform of the chirp filter, m values */
    double *work;  /* Bluestein: m values of scratch; band-pass: n more */
};

static int is_pow2(size_t n) { return n && !(n & (n - 1)); }

/* In-place radix-2 transform of length m (a power of two); sign -1 forward,
 * +1 backward (conjugate twiddles). */
static void fft2(size_t m, const double *tw, double *z, int sign)
{
    for (size_t i = 1, j = 0; i < m; i++) {
        size_t bit = m >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) {
            double t = z[2 * i];
            z[2 * i] = z[2 * j], z[2 * j] = t;
            t = z[2 * i + 1];
            z[2 * i + 1] = z[2 * j + 1], z[2 * j + 1] = t;
        }
    }
    /* Butterflies of one twiddle w on (a, b): a, b <- a + w b, a - w b. */
#define BFLY(A, B, WR, WI)                                                  \
    do {                                                                    \
        double br_ = (B)[0] * (WR) - (B)[1] * (WI), bi_ = (B)[0] * (WI) + (B)[1] * (WR); \
        (B)[0] = (A)[0] - br_, (B)[1] = (A)[1] - bi_;                       \
        (A)[0] += br_, (A)[1] += bi_;                                       \
    } while (0)
    for (size_t len = 2; len <= m; len <<= 1) {
        size_t half = len / 2, step = m / len;
        if (half < 32) { /* few twiddles, many groups: each twiddle loaded once */
            for (size_t k = 0; k < half; k++) {
                double wr = tw[2 * k * step], wi = sign < 0 ? tw[2 * k * step + 1]
                                                            : -tw[2 * k * step + 1];
                for (size_t i = k; i < m; i += len) BFLY(z + 2 * i, z + 2 * (i + half), wr, wi);
            }
        } else { /* long groups: walk each contiguously */
            for (size_t i = 0; i < m; i += len)
                for (size_t k = 0; k < half; k++) {
                    double wr = tw[2 * k * step], wi = sign < 0 ? tw[2 * k * step + 1]
                                                                : -tw[2 * k * step + 1];
                    BFLY(z + 2 * (i + k), z + 2 * (i + k + half), wr, wi);
                }
        }
    }
#undef BFLY
}

void pc_fft_free(pc_fft *f)
{
    if (!f) return;
    free(f->tw);
    free(f->chirp);
    free(f->bhat);
    free(f->work);
    free(f);
}

pc_fft *pc_fft_alloc(size_t n)
{
    /* n^2 mod 2n must fit in 64 bits: n below 2^31 (far beyond any record). */
    if (n == 0 || n > ((size_t)1 << 31)) return NULL;
    pc_fft *f = calloc(1, sizeof *f);
    if (!f) return NULL;
    f->n = n;
    size_t m = n;
    if (!is_pow2(n)) {
        m = 1;
        while (m < 2 * n - 1) m <<= 1;
    }
    f->m = m;
    f->tw = malloc((m / 2 + 1) * 2 * sizeof *f->tw);
    f->work = malloc(2 * (m + n) * sizeof *f->work);
    if (!f->tw || !f->work) goto fail;
    for (size_t k = 0; k < m / 2 + 1; k++) {
        f->tw[2 * k] = cos(2.0 * PI * (double)k / (double)m);
        f->tw[2 * k + 1] = -sin(2.0 * PI * (double)k / (double)m);
    }
    if (m != n) {
        f->chirp = malloc(2 * n * sizeof *f->chirp);
        f->bhat = calloc(2 * m, sizeof *f->bhat);
        if (!f->chirp || !f->bhat) goto fail;
        for (size_t k = 0; k < n; k++) {
            uint64_t r = ((uint64_t)k * (uint64_t)k) % (2 * (uint64_t)n);
            double a = PI * (double)r / (double)n;
            f->chirp[2 * k] = cos(a);
            f->chirp[2 * k + 1] = -sin(a);
        }
        /* b_j = conj(chirp_|j|) on the circle of length m. */
        for (size_t k = 0; k < n; k++) {
            f->bhat[2 * k] = f->chirp[2 * k];
            f->bhat[2 * k + 1] = -f->chirp[2 * k + 1];
            if (k) {
                f->bhat[2 * (m - k)] = f->chirp[2 * k];
                f->bhat[2 * (m - k) + 1] = -f->chirp[2 * k + 1];
            }
        }
        fft2(m, f->tw, f->bhat, -1);
    }
    return f;
fail:
    pc_fft_free(f);
    return NULL;
}

size_t pc_fft_size(const pc_fft *f) { return f->n; }

/* Bluestein forward transform of length n through transforms of length m. */
static void bluestein(pc_fft *f, double *z)
{
    const size_t n = f->n, m = f->m;
    double *a = f->work;
    memset(a, 0, 2 * m * sizeof *a);
    for (size_t j = 0; j < n; j++) {
        double cr = f->chirp[2 * j], ci = f->chirp[2 * j + 1];
        a[2 * j] = z[2 * j] * cr - z[2 * j + 1] * ci;
        a[2 * j + 1] = z[2 * j] * ci + z[2 * j + 1] * cr;
    }
    fft2(m, f->tw, a, -1);
    for (size_t k = 0; k < m; k++) {
        double br = f->bhat[2 * k], bi = f->bhat[2 * k + 1];
        double ar = a[2 * k], ai = a[2 * k + 1];
        a[2 * k] = ar * br - ai * bi;
        a[2 * k + 1] = ar * bi + ai * br;
    }
    fft2(m, f->tw, a, +1);
    const double s = 1.0 / (double)m;
    for (size_t k = 0; k < n; k++) {
        double cr = f->chirp[2 * k], ci = f->chirp[2 * k + 1];
        double ar = a[2 * k] * s, ai = a[2 * k + 1] * s;
        z[2 * k] = ar * cr - ai * ci;
        z[2 * k + 1] = ar * ci + ai * cr;
    }
}

void pc_fft_forward(pc_fft *f, double *z)
{
    if (f->m == f->n) fft2(f->n, f->tw, z, -1);
    else bluestein(f, z);
}

void pc_fft_backward(pc_fft *f, double *z)
{
    if (f->m == f->n) {
        fft2(f->n, f->tw, z, +1);
        return;
    }
    /* backward(z) = conj(forward(conj(z))). */
    for (size_t j = 0; j < f->n; j++) z[2 * j + 1] = -z[2 * j + 1];
    bluestein(f, z);
    for (size_t j = 0; j < f->n; j++) z[2 * j + 1] = -z[2 * j + 1];
}

int pc_fft_bandpass(pc_fft *f, const double *x, double rate_hz, double f_lo, double f_hi,
                    double *y)
{
    if (!(rate_hz > 0) || !isfinite(rate_hz) || !(f_lo >= 0) || !isfinite(f_lo) ||
        !(f_hi >= f_lo) || isnan(f_hi))
        return PC_EINVAL;
    const size_t n = f->n;
    double *z = f->work + 2 * f->m;
    for (size_t j = 0; j < n; j++) z[2 * j] = x[j], z[2 * j + 1] = 0.0;
    pc_fft_forward(f, z);
    for (size_t k = 0; k < n; k++) {
        double fk = (double)(k <= n - k ? k : n - k) * rate_hz / (double)n;
        if (fk < f_lo || fk > f_hi) z[2 * k] = z[2 * k + 1] = 0.0;
    }
    pc_fft_backward(f, z);
    for (size_t j = 0; j < n; j++) y[j] = z[2 * j] / (double)n;
    return PC_OK;
}
