/* pc_narx.c -- NARX prediction of eq. (5) in its series-parallel (one-step-ahead)
 * and parallel (free-run, closed-loop) forms. */
#include "pc_narx.h"
#include "pc_err.h"

static int check(const pc_nn *net, const double *w, const pc_tdl *tdl,
                 const double *u, const double *y, size_t n_series, size_t t0,
                 size_t n, const double *row, const double *out)
{
    if (!net || !w || !tdl || !u || !row || !out || n == 0) return PC_EINVAL;
    if (tdl->fb_last > 0 && !y) return PC_EINVAL;
    if (net->n_in != pc_tdl_ncols(tdl)) return PC_EINVAL;
    if (t0 < pc_tdl_maxdelay(tdl) || t0 > n_series || n > n_series - t0) return PC_ESHORT;
    return PC_OK;
}

int pc_narx_predict(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y, size_t n_series, size_t t0,
                    size_t n, double *row, double *out)
{
    int rc = check(net, w, tdl, u, y, n_series, t0, n, row, out);
    if (rc) return rc;
    for (size_t k = 0; k < n; k++) {
        pc_tdl_row(tdl, u, y, t0 + k, row);
        out[k] = pc_nn_forward(net, w, row, NULL);
    }
    return PC_OK;
}

int pc_narx_freerun(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y_init, size_t n_series,
                    size_t t0, size_t n, double *row, double *out)
{
    int rc = check(net, w, tdl, u, y_init, n_series, t0, n, row, out);
    if (rc) return rc;
    const size_t nu = tdl->in_last - tdl->in_first + 1;
    for (size_t k = 0; k < n; k++) {
        const size_t t = t0 + k;
        size_t c = 0;
        for (size_t r = tdl->in_first; r <= tdl->in_last; r++) row[c++] = u[t - r];
        for (size_t q = 1; q <= tdl->fb_last; q++)
            row[nu + q - 1] = (q <= k) ? out[k - q] : y_init[t - q];
        out[k] = pc_nn_forward(net, w, row, NULL);
    }
    return PC_OK;
}
