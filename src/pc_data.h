/* pc_data.h -- the data protocol of the paper's section 4.1: the random
 * irregularity input, the Gaussian measurement noise overlaid on the contact
 * force, and min-max normalisation (eq. 13) with its inverse. */
#ifndef PC_DATA_H
#define PC_DATA_H

#include <stddef.h>
#include "pc_rng.h"

/* How the force-noise standard deviation is formed from the noise level. */
typedef enum {
    PC_NOISE_RELATIVE = 0, /* sigma_i = level * |Fc_i| (instantaneous force; default) */
    PC_NOISE_MEAN = 1      /* sigma = level * mean(|Fc|) over the record */
} pc_noise_form;

/* Fill u[0..n-1] with i.i.d. uniform values on [-amplitude, +amplitude] (any
 * unit; the caller's).  Returns 0, or PC_EINVAL for a negative or non-finite
 * amplitude. */
int pc_data_irregularity(pc_rng *r, double amplitude, size_t n, double *u);

/* out[i] = fc[i] + sigma_i * N(0,1) with sigma_i as `form` says; `level` 0
 * copies fc unchanged (and draws nothing).  `out` may alias `fc`.  Returns 0,
 * or PC_EINVAL for a negative level, n == 0 or an unknown form. */
int pc_data_add_noise(pc_rng *r, double level, pc_noise_form form,
                      const double *fc, size_t n, double *out);

/* Min-max scaling of eq. (13): x_scal = (x - min) / (max - min). */
typedef struct {
    double min; /* value mapped to 0 */
    double max; /* value mapped to 1 */
} pc_minmax;

/* Fit *m to the smallest and largest of x[0..n-1].  Returns 0, PC_EINVAL for
 * n == 0, or PC_ENUMERIC when all values are equal or one is not finite
 * (the scaling would divide by zero). */
int pc_minmax_fit(const double *x, size_t n, pc_minmax *m);

/* out[i] = (x[i] - m->min) * s with s = 1 / (m->max - m->min) computed once
 * (a multiplication by the rounded reciprocal, not a division per value; the
 * two can differ in the last bit); out may alias x. */
void pc_minmax_apply(const pc_minmax *m, const double *x, size_t n, double *out);

/* out[i] = m->min + x[i] * (m->max - m->min); the inverse of pc_minmax_apply. */
void pc_minmax_invert(const pc_minmax *m, const double *x, size_t n, double *out);

#endif
