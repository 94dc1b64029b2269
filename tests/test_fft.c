/* test_fft.c -- the DFT of any length (src/base/pc_fft.c) against a direct DFT
 * summed in long double with exactly reduced arguments, the round trip, the
 * band-pass filter, and the error paths. */
#include "pc_err.h"
#include "pc_fft.h"
#include "pc_rng.h"
#include "pc_test.h"
#include <stdlib.h>
#include <string.h>

/* Rounding of an n-point FFT grows like eps log2(n) relative to the largest
 * coefficient (Bluestein: three transforms of the padded length, ~2e-15
 * measured up to n = 4099); 1e-13 leaves room for other compilers and is far
 * below what any wrong twiddle, index or chirp gives (order 1). */
#define FFT_TOL 1e-13

/* Direct DFT, sign -1 forward, +1 backward, j k reduced mod n in integers. */
static void dft(size_t n, const double *z, double *out, int sign)
{
    const long double pi = 3.141592653589793238462643383279502884L;
    for (size_t k = 0; k < n; k++) {
        long double sr = 0, si = 0;
        for (size_t j = 0; j < n; j++) {
            size_t r = (size_t)(((unsigned long long)j * k) % n);
            long double a = sign * 2 * pi * (long double)r / (long double)n;
            long double c = cosl(a), s = sinl(a);
            sr += z[2 * j] * c - z[2 * j + 1] * s;
            si += z[2 * j] * s + z[2 * j + 1] * c;
        }
        out[2 * k] = (double)sr;
        out[2 * k + 1] = (double)si;
    }
}

static double maxabs(size_t n, const double *z)
{
    double m = 0;
    for (size_t i = 0; i < 2 * n; i++) m = fmax(m, fabs(z[i]));
    return m;
}

static void test_against_dft(void)
{
    static const size_t sizes[] = {1,  2,  3,  4,  5,  6,  7,  8,   9,   12,  16,  17,
                                   31, 32, 97, 100, 128, 243, 1000, 1024, 2000, 4099};
    pc_rng r;
    pc_rng_seed(&r, 2385);
    double worst_f = 0, worst_b = 0, worst_rt = 0;
    size_t at_f = 0, at_b = 0, at_rt = 0;
    for (size_t s = 0; s < sizeof sizes / sizeof sizes[0]; s++) {
        size_t n = sizes[s];
        double *z = malloc(2 * n * sizeof *z), *w = malloc(2 * n * sizeof *w),
               *ref = malloc(2 * n * sizeof *ref);
        for (size_t i = 0; i < 2 * n; i++) z[i] = pc_rng_uniform_range(&r, -1.5, 2.385);
        pc_fft *f = pc_fft_alloc(n);
        if (!f || pc_fft_size(f) != n) {
            pc_test_ok(0, "fft_alloc n=%zu", n);
            continue;
        }
        memcpy(w, z, 2 * n * sizeof *w);
        pc_fft_forward(f, w);
        dft(n, z, ref, -1);
        double e = 0;
        for (size_t i = 0; i < 2 * n; i++) e = fmax(e, fabs(w[i] - ref[i]));
        e /= maxabs(n, ref);
        if (e > worst_f) worst_f = e, at_f = n;
        memcpy(w, z, 2 * n * sizeof *w);
        pc_fft_backward(f, w);
        dft(n, z, ref, +1);
        e = 0;
        for (size_t i = 0; i < 2 * n; i++) e = fmax(e, fabs(w[i] - ref[i]));
        e /= maxabs(n, ref);
        if (e > worst_b) worst_b = e, at_b = n;
        /* forward then backward = n times the input */
        memcpy(w, z, 2 * n * sizeof *w);
        pc_fft_forward(f, w);
        pc_fft_backward(f, w);
        e = 0;
        for (size_t i = 0; i < 2 * n; i++) e = fmax(e, fabs(w[i] / (double)n - z[i]));
        e /= maxabs(n, z);
        if (e > worst_rt) worst_rt = e, at_rt = n;
        pc_fft_free(f);
        free(z), free(w), free(ref);
    }
    pc_test_ok(worst_f <= FFT_TOL, "fft_forward_vs_direct_dft worst_rel=%.3g at n=%zu tol=%.0e",
               worst_f, at_f, FFT_TOL);
    pc_test_ok(worst_b <= FFT_TOL, "fft_backward_vs_direct_dft worst_rel=%.3g at n=%zu tol=%.0e",
               worst_b, at_b, FFT_TOL);
    pc_test_ok(worst_rt <= FFT_TOL, "fft_round_trip worst_rel=%.3g at n=%zu tol=%.0e", worst_rt,
               at_rt, FFT_TOL);
}

static void test_bandpass(void)
{
    /* Sinusoids on bins of a 1000-point record at 100 Hz (0.1 Hz bins): the
     * 0-20 Hz band keeps the mean, 3.7 and 20.0 Hz (an edge is kept) and drops
     * 20.1 and 45 Hz, exactly up to rounding. */
    const size_t n = 1000;
    const double rate = 100, pi = 3.14159265358979323846;
    double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y), *want = malloc(n * sizeof *want);
    for (size_t i = 0; i < n; i++) {
        double t = i / rate;
        double keep = 90 + 2.385 * cos(2 * pi * 3.7 * t + 0.3) + 1.5 * sin(2 * pi * 20.0 * t);
        want[i] = keep;
        x[i] = keep + 4.0 * cos(2 * pi * 20.1 * t) + 0.7 * sin(2 * pi * 45.0 * t - 1.0);
    }
    pc_fft *f = pc_fft_alloc(n);
    int rc = pc_fft_bandpass(f, x, rate, 0.0, 20.0, y);
    double e = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs(y[i] - want[i]));
    pc_test_ok(rc == PC_OK && e < 1e-10, "fft_bandpass_keeps_band_exactly max_err_N=%.3g tol=1e-10", e);
    /* A band-pass 3-21 Hz drops the mean as well. */
    rc = pc_fft_bandpass(f, x, rate, 3.0, 21.0, y);
    double m = 0;
    for (size_t i = 0; i < n; i++) m += y[i];
    pc_test_abs(m / n, 0.0, 1e-10, "fft_bandpass_drops_mean");
    /* in place */
    memcpy(y, x, n * sizeof *y);
    pc_fft_bandpass(f, y, rate, 0.0, 20.0, y);
    e = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs(y[i] - want[i]));
    pc_test_abs(e, 0.0, 1e-10, "fft_bandpass_in_place");
    pc_test_ok(pc_fft_bandpass(f, x, 0.0, 0, 20, y) == PC_EINVAL, "fft_bandpass_zero_rate_rejected");
    pc_test_ok(pc_fft_bandpass(f, x, rate, -1, 20, y) == PC_EINVAL, "fft_bandpass_negative_edge_rejected");
    pc_test_ok(pc_fft_bandpass(f, x, rate, 30, 20, y) == PC_EINVAL, "fft_bandpass_reversed_band_rejected");
    pc_test_ok(pc_fft_bandpass(f, x, rate, 0, NAN, y) == PC_EINVAL, "fft_bandpass_nan_edge_rejected");
    pc_fft_free(f);
    free(x), free(y), free(want);
}

static void test_errors(void)
{
    pc_test_ok(pc_fft_alloc(0) == NULL, "fft_alloc_zero_length_is_null");
    pc_fft_free(NULL);
    pc_test_ok(1, "fft_free_null_is_noop");
}

int main(void)
{
    test_against_dft();
    test_bandpass();
    test_errors();
    return pc_test_summary();
}
