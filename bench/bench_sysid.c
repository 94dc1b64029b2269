/* bench_sysid -- cost of one response fit (src/sysid/pc_sysid.h) on a record of the
 * paper's kind: 200 lags, the 69 periodic regressors of the paper's catenary
 * (34 harmonics of 0.5787 Hz up to 20 Hz and the constant), 2 s warm-up, at
 * 2000 samples (the paper's 20 s) and 60000 (600 s).  Lines:
 *   sysid_stats_dense_N_ms       the statistics from the dense regressor matrix
 *                                [X Z y] and one dsyrk, O(N (p + m)^2)
 *   sysid_stats_structured_N_ms  the same statistics by lagged products, sliding
 *                                windows and closed-form harmonic sums, O(N (p + m))
 *   sysid_stats_agree_N          max |dense - structured| / max |dense| over A and b
 *   sysid_fit_N_ms               the whole fit: structured statistics, least
 *                                squares, TC (kernel by marginal likelihood, zero
 *                                gain), output error up to nf = 6 by BIC, the three
 *                                variance-share intervals (2000 draws each)
 * Best of several repetitions (the least disturbed on a shared machine). */
#include "bench_common.h"
#include "pc_fir.h"
#include "pc_harmonic.h"
#include "pc_rng.h"
#include "pc_sysid.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { LAGS = 200, WARMUP = 200 };

/* u uniform +-0.5 mm; y = a damped lobe after a lag-0 gain, a periodic part
 * and noise: only the arithmetic matters. */
static void record(double *u, double *y, size_t n)
{
    pc_rng r;
    pc_rng_seed(&r, 11);
    for (size_t t = 0; t < n; t++) u[t] = pc_rng_uniform_range(&r, -0.5, 0.5);
    for (size_t t = 0; t < n; t++) {
        double v = 90 + 6 * cos(2 * 3.141592653589793 * 1.157 * (double)t / 100) + 4.5 * pc_rng_gauss(&r);
        for (size_t k = 0; k < 150 && k <= t; k++)
            v += (k == 0 ? 1.8 : -0.15 * exp(-0.02 * (double)k) * sin(0.07 * (double)k)) * u[t - k];
        y[t] = v;
    }
}

int main(void)
{
    const double f0 = 250 / 3.6 / 120; /* v / lcm(L, L1) */
    double f[64];
    size_t nf;
    if (pc_harmonic_freqs(&f0, 1, 20, 100, f, 64, &nf)) return 1;
    static const size_t NS[2] = {2000, 60000};
    for (int c = 0; c < 2; c++) {
        const size_t n = NS[c];
        const int reps = n > 10000 ? 3 : 10;
        double *u = malloc(n * sizeof *u), *y = malloc(n * sizeof *y);
        pc_fir_stats a, b;
        pc_sysid_result res;
        if (!u || !y || pc_fir_stats_init(&a, LAGS) || pc_fir_stats_init(&b, LAGS) ||
            pc_sysid_result_init(&res, LAGS))
            return 1;
        record(u, y, n);
        double best_d = 1e30, best_s = 1e30, best_f = 1e30;
        for (int k = 0; k < reps; k++) {
            double t0 = bench_now();
            if (pc_fir_stats_dense(u, y, n, WARMUP, f, nf, 100, PC_FIR_JOINT, &a)) return 1;
            double t1 = bench_now();
            if (pc_fir_stats_compute(u, y, n, WARMUP, f, nf, 100, PC_FIR_JOINT, &b)) return 1;
            double t2 = bench_now();
            best_d = fmin(best_d, t1 - t0), best_s = fmin(best_s, t2 - t1);
        }
        double dmax = 0, amax = 0;
        for (size_t i = 0; i < LAGS * LAGS; i++)
            dmax = fmax(dmax, fabs(a.A[i] - b.A[i])), amax = fmax(amax, fabs(a.A[i]));
        for (size_t i = 0; i < LAGS; i++)
            dmax = fmax(dmax, fabs(a.b[i] - b.b[i])), amax = fmax(amax, fabs(a.b[i]));
        pc_sysid_options o;
        pc_sysid_options_default(&o);
        o.zero_gain = 1;
        for (int k = 0; k < reps; k++) {
            double t0 = bench_now();
            if (pc_fir_stats_compute(u, y, n, WARMUP, f, nf, 100, PC_FIR_JOINT, &b)) return 1;
            if (pc_sysid_estimate(&b, &o, &res)) return 1;
            best_f = fmin(best_f, bench_now() - t0);
        }
        printf("bench sysid_stats_dense_%zu_ms %.2f ms\n", n, 1e3 * best_d);
        printf("bench sysid_stats_structured_%zu_ms %.2f ms\n", n, 1e3 * best_s);
        printf("bench sysid_stats_agree_%zu %.1e 1\n", n, dmax / amax);
        printf("bench sysid_fit_%zu_ms %.1f ms\n", n, 1e3 * best_f);
        pc_fir_stats_free(&a), pc_fir_stats_free(&b);
        pc_sysid_result_free(&res);
        free(u), free(y);
    }
    return 0;
}
