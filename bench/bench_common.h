/* bench_common.h -- shared pieces of the benchmarks: a monotonic clock and the
 * synthetic NARX-R workload of the paper's size (45 input and 45 feedback delays,
 * 1300 samples -> 1255 training rows of 91 columns) drawn from pc_rng, so every
 * benchmark times the same work.  Header-only; include once per program. */
#ifndef BENCH_COMMON_H
#define BENCH_COMMON_H

#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 199309L
#endif
#include <stdlib.h>
#include <time.h>
#include "pc_rng.h"
#include "pc_tdl.h"

/* Seconds on the monotonic clock. */
static double bench_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

enum { BENCH_NS = 1300, BENCH_R = 45, BENCH_Q = 45 };

/* u uniform in [0,1); y a damped second-order response to u plus noise, clipped
 * to [0,1] -- only the arithmetic matters here, the numbers merely need to be
 * ordinary. */
static void bench_series(double *u, double *y, size_t n, uint64_t seed)
{
    pc_rng r;
    pc_rng_seed(&r, seed);
    double y1 = 0.5, y2 = 0.5;
    for (size_t t = 0; t < n; t++) {
        u[t] = pc_rng_uniform(&r);
        double v = 0.5 + 1.2 * (y1 - 0.5) - 0.5 * (y2 - 0.5) + 0.2 * (u[t] - 0.5) +
                   0.02 * pc_rng_gauss(&r);
        v = v < 0 ? 0 : (v > 1 ? 1 : v);
        y[t] = v;
        y2 = y1;
        y1 = v;
    }
}

/* NARX-R regressor rows (n_rows x 91) and targets for the paper's sizes;
 * returns the number of rows (1255) or 0 on failure. X and d are malloc'ed. */
__attribute__((unused)) static size_t bench_narx_rows(double **X, double **d, double **u_out, double **y_out)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, BENCH_R, BENCH_Q);
    const size_t t0 = pc_tdl_maxdelay(&tdl), n = BENCH_NS - t0, nc = pc_tdl_ncols(&tdl);
    double *u = malloc(BENCH_NS * sizeof *u), *y = malloc(BENCH_NS * sizeof *y);
    *X = malloc(n * nc * sizeof **X);
    *d = malloc(n * sizeof **d);
    if (!u || !y || !*X || !*d) return 0;
    bench_series(u, y, BENCH_NS, 2013);
    if (pc_tdl_build(&tdl, u, y, BENCH_NS, t0, n, *X, *d)) return 0;
    if (u_out) *u_out = u; else free(u);
    if (y_out) *y_out = y; else free(y);
    return n;
}

#endif
