/* pc_harmonic.c -- harmonic frequencies and regressors of a periodic part
 * (see pc_harmonic.h). */
#include "pc_harmonic.h"
#include "pc_err.h"
#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

size_t pc_harmonic_nreg(size_t n_f) { return 1 + 2 * n_f; }

static int pos(double x) { return isfinite(x) && x > 0; }

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

int pc_harmonic_freqs(const double *fund_hz, size_t n_fund, double fmax_hz, double rate_hz,
                      double *f_hz, size_t cap, size_t *n_f)
{
    if (!fund_hz || !n_f || n_fund == 0 || (cap && !f_hz) || !pos(fmax_hz) || !pos(rate_hz))
        return PC_EINVAL;
    for (size_t i = 0; i < n_fund; i++)
        if (!pos(fund_hz[i])) return PC_EINVAL;
    const double top = fmax_hz < 0.5 * rate_hz ? fmax_hz : 0.5 * rate_hz;
    /* Count every candidate, then sort and merge them in a scratch array. */
    size_t total = 0;
    for (size_t i = 0; i < n_fund; i++) {
        double c = floor(top / fund_hz[i]) + 1;
        if (c > 1e7) return PC_EINVAL; /* a fundamental far below the band: no sensible set */
        total += (size_t)c;
    }
    double *all = malloc((total ? total : 1) * sizeof *all);
    if (!all) return PC_ENOMEM;
    size_t k = 0;
    for (size_t i = 0; i < n_fund; i++)
        for (size_t j = 1;; j++) {
            double f = (double)j * fund_hz[i];
            /* A relative 1e-12 slack so that a harmonic meant to equal fmax
             * (20 Hz as 40 x 0.5) is not lost to the rounding of the product. */
            if (f > fmax_hz * (1 + 1e-12) || f >= 0.5 * rate_hz) break;
            all[k++] = f;
        }
    qsort(all, k, sizeof *all, cmp_double);
    size_t n = 0;
    for (size_t i = 0; i < k; i++) {
        if (n && all[i] - all[n - 1] <= 1e-9 * all[i]) continue;
        all[n++] = all[i];
    }
    for (size_t i = 0; i < n && i < cap; i++) f_hz[i] = all[i];
    free(all);
    *n_f = n;
    return n > cap ? PC_ESHORT : PC_OK;
}

void pc_harmonic_eval(const double *f_hz, size_t n_f, double rate_hz, size_t t, double *z)
{
    z[0] = 1.0;
    for (size_t i = 0; i < n_f; i++) {
        /* The phase reduced modulo one cycle in exact integer-times-frequency
         * arithmetic would need f as a fraction; fmod of the product in
         * cycles keeps the argument of cos/sin below 2 pi. */
        double cyc = fmod(f_hz[i] / rate_hz * (double)t, 1.0);
        z[1 + 2 * i] = cos(2 * M_PI * cyc);
        z[2 + 2 * i] = sin(2 * M_PI * cyc);
    }
}
