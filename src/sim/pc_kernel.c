/* pc_kernel.c -- the simulator's linear time-varying response to the
 * irregularity (the ground truth the correlation analysis is scored
 * against): the kernel at each span phase by superposition on the
 * two-sided model of eqs. (1)-(4), its phase average and spread, the share
 * of a force increment the average explains.  See pc_kernel.h. */
#include "pc_kernel.h"
#include "pc_err.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

int pc_kernel_plan(const pc_sim_params *p, double rate_hz, size_t n_uniform,
                   size_t max_phases, pc_kernel_phases *ph)
{
    if (!(rate_hz > 0) || !isfinite(rate_hz)) return PC_EINVAL;
    double T;
    if (pc_sim_stiffness_period(p, &T) != PC_OK) return PC_EINVAL;
    ph->period_s = T;
    if (n_uniform == 0) {
        unsigned long num, den;
        if (pc_sim_rational(T * rate_hz, 1e-9, PC_SIM_RATIO_MAX * 100UL, &num, &den) == PC_OK &&
            den <= PC_SIM_RATIO_MAX && num <= max_phases) {
            ph->n = num;
            ph->on_grid = 1;
            ph->n_periods = den;
            return PC_OK;
        }
        n_uniform = (size_t)ceil(T * rate_hz);
    }
    ph->n = n_uniform;
    ph->on_grid = 0;
    ph->n_periods = 1;
    return PC_OK;
}

double pc_kernel_phase_time(const pc_kernel_phases *ph, double rate_hz, size_t j)
{
    return ph->on_grid ? (double)j / rate_hz : (double)j * ph->period_s / (double)ph->n;
}

void pc_kernel_free(pc_kernel *k)
{
    if (!k) return;
    free(k->t0);
    free(k->mean);
    free(k->sd);
    free(k->min);
    free(k->max);
    free(k->full);
    memset(k, 0, sizeof *k);
}

int pc_kernel_at(const pc_sim_params *p, double t0, double rate_hz, unsigned substeps,
                 size_t n_lags, double *h, double *work)
{
    if (n_lags == 0) return PC_EINVAL;
    memset(work, 0, n_lags * sizeof *work);
    work[0] = 1e-3; /* 1 mm over the first sample: dF in N is then N/mm */
    return pc_sim_deviation(p, t0, work, n_lags, rate_hz, substeps, h);
}

/* Welford's running mean and variance, with extremes, per lag. */
static void accumulate(pc_kernel *k, const double *h, size_t count)
{
    for (size_t l = 0; l < k->n_lags; l++) {
        double d = h[l] - k->mean[l];
        k->mean[l] += d / (double)count;
        k->sd[l] += d * (h[l] - k->mean[l]);
        if (h[l] < k->min[l]) k->min[l] = h[l];
        if (h[l] > k->max[l]) k->max[l] = h[l];
    }
}

int pc_kernel_compute(const pc_sim_params *p, const pc_kernel_phases *ph, double rate_hz,
                      unsigned substeps, size_t n_lags, int keep_full, pc_kernel *k)
{
    memset(k, 0, sizeof *k);
    if (ph->n == 0 || n_lags == 0 || substeps == 0 || !(rate_hz > 0) || !isfinite(rate_hz))
        return PC_EINVAL;
    if (pc_sim_params_check(p, NULL) != PC_OK) return PC_EINVAL;
    const size_t np = ph->n, nl = n_lags;
    if (keep_full && np > (size_t)-1 / sizeof(double) / nl) return PC_ENOMEM;
    k->n_phases = np, k->n_lags = nl, k->rate_hz = rate_hz;
    k->t0 = malloc(np * sizeof *k->t0);
    k->mean = calloc(nl, sizeof *k->mean);
    k->sd = calloc(nl, sizeof *k->sd);
    k->min = malloc(nl * sizeof *k->min);
    k->max = malloc(nl * sizeof *k->max);
    if (keep_full) k->full = malloc(np * nl * sizeof *k->full);
    double *h = malloc(nl * sizeof *h), *work = malloc(nl * sizeof *work);
    double *maps = NULL, *kt = NULL; /* on the grid: 42 values per phase, k(t_j) */
    int rc = PC_ENOMEM;
    if (!k->t0 || !k->mean || !k->sd || !k->min || !k->max || (keep_full && !k->full) || !h ||
        !work)
        goto fail;
    for (size_t l = 0; l < nl; l++) k->min[l] = INFINITY, k->max[l] = -INFINITY;
    for (size_t j = 0; j < np; j++) k->t0[j] = pc_kernel_phase_time(ph, rate_hz, j);
    if (ph->on_grid) {
        maps = malloc(np * 42 * sizeof *maps);
        kt = malloc(np * sizeof *kt);
        if (!maps || !kt) goto fail;
        for (size_t j = 0; j < np; j++) {
            rc = pc_sim_sample_map(p, k->t0[j], rate_hz, substeps, maps + 42 * j,
                                   maps + 42 * j + 36);
            if (rc) goto fail;
            kt[j] = pc_sim_stiffness(p, k->t0[j]);
        }
    }
    for (size_t j = 0; j < np; j++) {
        if (ph->on_grid) {
            /* h[0] = k(t_j) * 1 mm; then the state after the pulse is Gamma_j
             * (per m) and u = 0: x <- Phi_{j+l} x, h[l] = k(t_{j+l}) x_1. */
            double x[6], y[6];
            h[0] = kt[j] * 1e-3;
            for (int i = 0; i < 6; i++) x[i] = maps[42 * j + 36 + i] * 1e-3;
            for (size_t l = 1; l < nl; l++) {
                size_t c = (j + l) % np;
                h[l] = kt[c] * x[0];
                const double *Phi = maps + 42 * c;
                for (int i = 0; i < 6; i++) {
                    double s = 0.0;
                    for (int q = 0; q < 6; q++) s += Phi[i * 6 + q] * x[q];
                    y[i] = s;
                }
                memcpy(x, y, sizeof x);
            }
        } else {
            rc = pc_kernel_at(p, k->t0[j], rate_hz, substeps, nl, h, work);
            if (rc) goto fail;
        }
        for (size_t l = 0; l < nl; l++)
            if (!isfinite(h[l])) {
                rc = PC_ENUMERIC;
                goto fail;
            }
        if (keep_full) memcpy(k->full + j * nl, h, nl * sizeof *h);
        accumulate(k, h, j + 1);
    }
    for (size_t l = 0; l < nl; l++) k->sd[l] = sqrt(k->sd[l] / (double)np);
    free(h), free(work), free(maps), free(kt);
    return PC_OK;
fail:
    free(h), free(work), free(maps), free(kt);
    pc_kernel_free(k);
    return rc;
}

void pc_kernel_convolve(const double *h, size_t n_lags, const double *u, size_t n, double *y)
{
    for (size_t i = 0; i < n; i++) {
        double s = 0.0;
        size_t lmax = i < n_lags - 1 ? i : n_lags - 1;
        for (size_t l = 0; l <= lmax; l++) s += h[l] * u[i - l];
        y[i] = s;
    }
}

int pc_kernel_explained(const double *h, size_t n_lags, const double *u_mm, const double *dF,
                        size_t n, size_t skip, double *scratch, double *share)
{
    if (n_lags == 0 || skip >= n) return PC_EINVAL;
    pc_kernel_convolve(h, n_lags, u_mm, n, scratch);
    double se = 0.0, st = 0.0;
    for (size_t i = skip; i < n; i++) {
        double e = dF[i] - scratch[i];
        se += e * e;
        st += dF[i] * dF[i];
    }
    if (!(st > 0)) return PC_ENUMERIC;
    *share = 1.0 - se / st;
    return PC_OK;
}

void pc_kernel_dtft(const double *h, size_t n_lags, double rate_hz, double f_hz, double *re,
                    double *im)
{
    double sr = 0.0, si = 0.0, w = 2.0 * PI * f_hz / rate_hz;
    for (size_t l = 0; l < n_lags; l++) {
        sr += h[l] * cos(w * (double)l);
        si -= h[l] * sin(w * (double)l);
    }
    *re = sr;
    *im = si;
}
