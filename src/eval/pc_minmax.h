/* pc_minmax.h -- min-max scaling of the paper's eq. (13), x_scal =
 * (x - x_min) / (x_max - x_min), fitted on one or more series and applied or
 * inverted; every model sees its data through it. */
#ifndef PC_MINMAX_H
#define PC_MINMAX_H

#include <stddef.h>

/* Min-max scaling of eq. (13): x_scal = (x - min) / (max - min). */
typedef struct {
    double min; /* value mapped to 0 */
    double max; /* value mapped to 1 */
} pc_minmax;

/* Fit *m to the smallest and largest of x[0..n-1].  Returns 0, PC_EINVAL for
 * n == 0, or PC_ENUMERIC when all values are equal or one is not finite
 * (the scaling would divide by zero). */
int pc_minmax_fit(const double *x, size_t n, pc_minmax *m);

/* out[i] = (x[i] - m->min) / (m->max - m->min), each a correctly rounded
 * quotient: m->min maps to exactly 0, m->max to exactly 1, and every x in
 * [min, max] into [0, 1]; out may alias x. */
void pc_minmax_apply(const pc_minmax *m, const double *x, size_t n, double *out);

/* out[i] = m->min + x[i] * (m->max - m->min); the inverse of pc_minmax_apply. */
void pc_minmax_invert(const pc_minmax *m, const double *x, size_t n, double *out);

#endif
