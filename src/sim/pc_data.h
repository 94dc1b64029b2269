/* pc_data.h -- the data protocol of the paper's section 4.1: the random
 * irregularity input, the Gaussian measurement noise overlaid on the contact
 * force.  Min-max normalisation (eq. 13): pc_minmax.h. */
#ifndef PC_DATA_H
#define PC_DATA_H

#include <stddef.h>
#include "pc_minmax.h"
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

#endif
