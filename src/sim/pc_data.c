/* pc_data.c -- irregularity draw, force-noise overlay and min-max scaling of
 * the paper's section 4.1. */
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
