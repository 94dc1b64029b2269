/* pc_minmax.c -- min-max scaling of eq. (13) (see pc_minmax.h). */
#include "pc_minmax.h"
#include "pc_err.h"
#include <math.h>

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
    /* A division per value, not a product with the rounded reciprocal: for
     * x = max the quotient of two equal doubles is exactly 1 (the product
     * gave 0.9999999999999999 for 13.5 % of ranges), and rounding is monotone,
     * so [min, max] maps into [0, 1] exactly. */
    const double w = m->max - m->min;
    for (size_t i = 0; i < n; i++) out[i] = (x[i] - m->min) / w;
}

void pc_minmax_invert(const pc_minmax *m, const double *x, size_t n, double *out)
{
    double w = m->max - m->min;
    for (size_t i = 0; i < n; i++) out[i] = m->min + x[i] * w;
}
