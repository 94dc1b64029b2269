/* pc_data.c -- irregularity draw, force-noise overlay and min-max scaling of
 * the paper's section 4.1 and eq. (13). */
#include "pc_data.h"
#include "pc_err.h"
#include <math.h>

int pc_data_irregularity(pc_rng *r, double amplitude, size_t n, double *u)
{
    if (!(amplitude >= 0) || !isfinite(amplitude)) return PC_EINVAL;
    for (size_t i = 0; i < n; i++) u[i] = pc_rng_uniform_range(r, -amplitude, amplitude);
    return PC_OK;
}

int pc_data_add_noise(pc_rng *r, double level, pc_noise_form form,
                      const double *fc, size_t n, double *out)
{
    if (!(level >= 0) || !isfinite(level) || n == 0) return PC_EINVAL;
    if (form != PC_NOISE_RELATIVE && form != PC_NOISE_MEAN) return PC_EINVAL;
    if (level == 0) {
        for (size_t i = 0; i < n; i++) out[i] = fc[i];
        return PC_OK;
    }
    double mean_abs = 0.0;
    if (form == PC_NOISE_MEAN) {
        for (size_t i = 0; i < n; i++) mean_abs += fabs(fc[i]);
        mean_abs /= (double)n;
    }
    for (size_t i = 0; i < n; i++) {
        double sigma = level * (form == PC_NOISE_RELATIVE ? fabs(fc[i]) : mean_abs);
        out[i] = fc[i] + sigma * pc_rng_gauss(r);
    }
    return PC_OK;
}

int pc_minmax_fit(const double *x, size_t n, pc_minmax *m)
{
    if (n == 0) return PC_EINVAL;
    double lo = x[0], hi = x[0];
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i])) return PC_ENUMERIC;
        if (x[i] < lo) lo = x[i];
        if (x[i] > hi) hi = x[i];
    }
    if (!(hi > lo)) return PC_ENUMERIC;
    m->min = lo;
    m->max = hi;
    return PC_OK;
}

void pc_minmax_apply(const pc_minmax *m, const double *x, size_t n, double *out)
{
    double s = 1.0 / (m->max - m->min);
    for (size_t i = 0; i < n; i++) out[i] = (x[i] - m->min) * s;
}

void pc_minmax_invert(const pc_minmax *m, const double *x, size_t n, double *out)
{
    double w = m->max - m->min;
    for (size_t i = 0; i < n; i++) out[i] = m->min + x[i] * w;
}
