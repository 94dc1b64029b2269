/* pc_tdl.c -- tapped delay lines (the z^-1 chains of the paper's Fig. 3) that turn
 * the series u and y into the regressor rows of eq. (5). */
#include "pc_tdl.h"
#include "pc_err.h"
#include <stdint.h>

int pc_tdl_init(pc_tdl *tdl, size_t in_first, size_t in_last, size_t fb_last)
{
    if (!tdl || in_first > in_last) return PC_EINVAL;
    /* pc_tdl_ncols = in_last - in_first + 1 + fb_last must not wrap around. */
    if (fb_last > SIZE_MAX - 1 || in_last - in_first > SIZE_MAX - 1 - fb_last) return PC_EINVAL;
    tdl->in_first = in_first;
    tdl->in_last = in_last;
    tdl->fb_last = fb_last;
    return PC_OK;
}

size_t pc_tdl_ncols(const pc_tdl *tdl)
{
    return tdl->in_last - tdl->in_first + 1 + tdl->fb_last;
}

size_t pc_tdl_maxdelay(const pc_tdl *tdl)
{
    return tdl->in_last > tdl->fb_last ? tdl->in_last : tdl->fb_last;
}

void pc_tdl_row(const pc_tdl *tdl, const double *u, const double *y, size_t t,
                double *x)
{
    size_t c = 0;
    for (size_t r = tdl->in_first; r <= tdl->in_last; r++) x[c++] = u[t - r];
    for (size_t q = 1; q <= tdl->fb_last; q++) x[c++] = y[t - q];
}

void pc_tdl_row_fed(const pc_tdl *tdl, const double *u, const double *y,
                    const double *y_fed, size_t t_fed, size_t t, double *x)
{
    size_t c = 0;
    for (size_t r = tdl->in_first; r <= tdl->in_last; r++) x[c++] = u[t - r];
    for (size_t q = 1; q <= tdl->fb_last; q++)
        x[c++] = q + t_fed <= t ? y_fed[t - q - t_fed] : y[t - q];
}

int pc_tdl_build(const pc_tdl *tdl, const double *u, const double *y,
                 size_t n_series, size_t t0, size_t n_rows, double *X, double *d)
{
    if (!tdl || !u || !X || n_rows == 0 || ((tdl->fb_last > 0 || d) && !y))
        return PC_EINVAL;
    if (t0 < pc_tdl_maxdelay(tdl) || t0 > n_series || n_rows > n_series - t0)
        return PC_ESHORT;
    const size_t nc = pc_tdl_ncols(tdl);
    for (size_t k = 0; k < n_rows; k++) {
        pc_tdl_row(tdl, u, y, t0 + k, X + k * nc);
        if (d) d[k] = y[t0 + k];
    }
    return PC_OK;
}
