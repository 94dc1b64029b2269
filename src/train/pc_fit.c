/* pc_fit.c -- one-call fitting of the NARX-R, BP and Elman-LM models, the
 * linear ARX baseline and free-run training (see pc_fit.h); a thin layer over
 * pc_tdl, pc_narx, pc_sgdreg, pc_lm and pc_elman. */
#include "pc_fit.h"
#include "pc_err.h"
#include "pc_lapack.h"
#include "pc_size.h"
#include <float.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>


/* n * m doubles fit in a size_t. */
static int fits(size_t n, size_t m) { return m == 0 || pc_size_prod(n, m, sizeof(double)) != 0; }

size_t pc_fit_segments_total(const pc_narx_segment *seg, size_t n_seg)
{
    size_t N = 0;
    for (size_t s = 0; s < n_seg; s++) {
        if (seg[s].n > SIZE_MAX - N) return 0;
        N += seg[s].n;
    }
    return N;
}

/* Series-parallel rows X (N x ncols) and targets d of every segment, in order. */
static int build_rows(const pc_tdl *tdl, const pc_narx_segment *seg, size_t n_seg,
                      double *X, double *d)
{
    const size_t nc = pc_tdl_ncols(tdl);
    size_t off = 0;
    for (size_t s = 0; s < n_seg; s++) {
        int rc = pc_tdl_build(tdl, seg[s].u, seg[s].y, seg[s].n_series, seg[s].t0, seg[s].n,
                              X + off * nc, d + off);
        if (rc) return rc;
        off += seg[s].n;
    }
    return PC_OK;
}

/* The segments are usable: at least one, each with targets; total N > 0. */
static int check_segments(const pc_narx_segment *seg, size_t n_seg, size_t *N)
{
    if (!seg || n_seg == 0) return PC_EINVAL;
    for (size_t s = 0; s < n_seg; s++)
        if (seg[s].n == 0 || !seg[s].u || !seg[s].y) return PC_EINVAL;
    *N = pc_fit_segments_total(seg, n_seg);
    return *N ? PC_OK : PC_ENOMEM;
}

int pc_fit_narx_sgdreg_segments(const pc_nn *net, const pc_tdl *tdl,
                                const pc_narx_segment *seg, size_t n_seg,
                                const pc_sgdreg_param *sp, pc_rng *rng, double *w,
                                double *curve)
{
    size_t ncol = pc_tdl_ncols(tdl), n_rows;
    if (ncol != net->n_in) return PC_EINVAL;
    int rc = check_segments(seg, n_seg, &n_rows);
    if (rc) return rc;
    if (!fits(n_rows, ncol)) return PC_ENOMEM;
    double *X = malloc(n_rows * ncol * sizeof *X), *d = malloc(n_rows * sizeof *d);
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(net->n_in, net->n_hid, n_rows);
    rc = (!X || !d || !ws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = build_rows(tdl, seg, n_seg, X, d);
    if (rc == PC_OK) rc = pc_sgdreg_train(net, w, X, d, n_rows, sp, rng, ws, curve);
    pc_sgdreg_workspace_free(ws);
    free(X);
    free(d);
    return rc;
}

int pc_fit_narx_sgdreg(const pc_nn *net, const pc_tdl *tdl, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n_rows,
                       const pc_sgdreg_param *sp, pc_rng *rng, double *w, double *curve)
{
    pc_narx_segment s = {u, y, n_series, t0, n_rows};
    return pc_fit_narx_sgdreg_segments(net, tdl, &s, 1, sp, rng, w, curve);
}

int pc_fit_ff_lm_segments(const pc_nn *net, const pc_tdl *tdl, const pc_narx_segment *seg,
                          size_t n_seg, size_t n_val, const pc_lm_param *lp, double *w,
                          pc_lm_record *rec)
{
    size_t ncol = pc_tdl_ncols(tdl), n, P = pc_nn_nparam(net);
    if (ncol != net->n_in) return PC_EINVAL;
    int rc = check_segments(seg, n_seg, &n);
    if (rc) return rc;
    if (n_val >= n) return PC_EINVAL;
    if (!fits(n, ncol)) return PC_ENOMEM;
    const size_t n_fit = n - n_val;
    double *X = malloc(n * ncol * sizeof *X), *d = malloc(n * sizeof *d);
    double *h1 = malloc(net->n_hid * sizeof *h1), *h2 = malloc(net->n_hid * sizeof *h2);
    pc_lm_workspace *ws = pc_lm_workspace_alloc(n_fit, P, n_val);
    rc = (!X || !d || !h1 || !h2 || !ws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = build_rows(tdl, seg, n_seg, X, d);
    if (rc == PC_OK) {
        pc_nn_lm_ctx fit = {net, X, d, n_fit, h1};
        pc_nn_lm_ctx val = {net, X + n_fit * ncol, d + n_fit, n_val, h2};
        rc = pc_lm_train(pc_nn_lm_fn, &fit, n_fit, P, w, lp, n_val ? pc_nn_lm_fn : NULL,
                         n_val ? &val : NULL, n_val, ws, rec);
    }
    pc_lm_workspace_free(ws);
    free(X), free(d), free(h1), free(h2);
    return rc;
}

int pc_fit_ff_lm(const pc_nn *net, const pc_tdl *tdl, const double *u, const double *y,
                 size_t n_series, size_t t0, size_t n_fit, size_t n_val,
                 const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    if (n_fit == 0) return PC_EINVAL;
    pc_narx_segment s = {u, y, n_series, t0, n_fit + n_val};
    return pc_fit_ff_lm_segments(net, tdl, &s, 1, n_val, lp, w, rec);
}

/* Several Elman sequences, each from h = 0, residuals concatenated. */
typedef struct {
    const pc_elman *net;
    const pc_narx_segment *seg;
    size_t n_seg;
    int mode;
    pc_elman_workspace *ws;
} elman_multi;

static int elman_multi_fn(void *ctx, const double *w, double *r, double *J)
{
    const elman_multi *c = ctx;
    const size_t P = pc_elman_nparam(c->net);
    size_t off = 0;
    for (size_t s = 0; s < c->n_seg; s++) {
        const pc_narx_segment *g = &c->seg[s];
        int rc = pc_elman_residual_jacobian(c->net, w, g->u + g->t0, g->y + g->t0, g->n, NULL,
                                            c->mode, c->ws, r + off, J ? J + off * P : NULL);
        if (rc) return rc;
        off += g->n;
    }
    return PC_OK;
}

int pc_fit_elman_lm_segments(const pc_elman *net, const pc_narx_segment *seg, size_t n_seg,
                             int mode, const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    size_t n, nmax = 0, P = pc_elman_nparam(net);
    int rc = check_segments(seg, n_seg, &n);
    if (rc) return rc;
    for (size_t s = 0; s < n_seg; s++) {
        if (seg[s].t0 > seg[s].n_series || seg[s].n > seg[s].n_series - seg[s].t0)
            return PC_ESHORT;
        if (seg[s].n > nmax) nmax = seg[s].n;
    }
    pc_elman_workspace *ews = pc_elman_workspace_alloc(net->n_hid, nmax);
    pc_lm_workspace *lws = pc_lm_workspace_alloc(n, P, 0);
    rc = (!ews || !lws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        elman_multi ctx = {net, seg, n_seg, mode, ews};
        rc = pc_lm_train(elman_multi_fn, &ctx, n, P, w, lp, NULL, NULL, 0, lws, rec);
    }
    pc_lm_workspace_free(lws);
    pc_elman_workspace_free(ews);
    return rc;
}

int pc_fit_elman_lm(const pc_elman *net, const double *u, const double *y, size_t n,
                    int mode, const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    pc_narx_segment s = {u, y, n, 0, n};
    return pc_fit_elman_lm_segments(net, &s, 1, mode, lp, w, rec);
}

int pc_fit_elman_readout_segments(const pc_elman *net, const pc_narx_segment *seg,
                                  size_t n_seg, double *w)
{
    size_t n;
    int rc = check_segments(seg, n_seg, &n);
    if (rc) return rc;
    const size_t nh = net->n_hid, p = nh + 1, P = pc_elman_nparam(net);
    if (n < p) return PC_ESHORT;
    if (!fits(n, p)) return PC_ENOMEM;
    double *X = malloc(n * p * sizeof *X), *d = malloc(n * sizeof *d),
           *hp = malloc(nh * sizeof *hp), *h = malloc(nh * sizeof *h), *beta = malloc(p * sizeof *beta);
    rc = (!X || !d || !hp || !h || !beta) ? PC_ENOMEM : PC_OK;
    size_t k = 0;
    for (size_t s = 0; rc == PC_OK && s < n_seg; s++) {
        if (seg[s].t0 > seg[s].n_series || seg[s].n > seg[s].n_series - seg[s].t0) { rc = PC_ESHORT; break; }
        memset(hp, 0, nh * sizeof *hp);
        for (size_t t = seg[s].t0; t < seg[s].t0 + seg[s].n; t++, k++) {
            pc_elman_step(net, w, seg[s].u[t], hp, h);
            memcpy(X + k * p, h, nh * sizeof *h);
            X[k * p + nh] = 1.0;
            d[k] = seg[s].y[t];
            memcpy(hp, h, nh * sizeof *h);
        }
    }
    if (rc == PC_OK) rc = pc_fit_ls(X, n, p, d, beta);
    if (rc == PC_OK) memcpy(w + P - p, beta, p * sizeof *beta);
    free(X), free(d), free(hp), free(h), free(beta);
    return rc;
}

int pc_fit_elman_readout(const pc_elman *net, const double *u, const double *y, size_t n,
                         double *w)
{
    pc_narx_segment s = {u, y, n, 0, n};
    return pc_fit_elman_readout_segments(net, &s, 1, w);
}

int pc_fit_arx_ls_segments(const pc_tdl *tdl, const pc_narx_segment *seg, size_t n_seg,
                           double *beta)
{
    size_t nc = pc_tdl_ncols(tdl), p = nc + 1, n_rows;
    int rc = check_segments(seg, n_seg, &n_rows);
    if (rc) return rc;
    if (n_rows < p) return PC_ESHORT;
    if (!fits(n_rows, p)) return PC_ENOMEM;
    double *X = malloc(n_rows * nc * sizeof *X), *d = malloc(n_rows * sizeof *d),
           *Xi = malloc(n_rows * p * sizeof *Xi);
    rc = (!X || !d || !Xi) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = build_rows(tdl, seg, n_seg, X, d);
    if (rc == PC_OK) {
        for (size_t k = 0; k < n_rows; k++) { /* append the intercept column */
            memcpy(Xi + k * p, X + k * nc, nc * sizeof *X);
            Xi[k * p + nc] = 1.0;
        }
        rc = pc_fit_ls(Xi, n_rows, p, d, beta);
    }
    free(X), free(d), free(Xi);
    return rc;
}

int pc_fit_arx_ls(const pc_tdl *tdl, const double *u, const double *y, size_t n_series,
                  size_t t0, size_t n_rows, double *beta)
{
    if (n_rows == 0) return PC_ESHORT;
    pc_narx_segment s = {u, y, n_series, t0, n_rows};
    return pc_fit_arx_ls_segments(tdl, &s, 1, beta);
}

int pc_fit_segments_split(const pc_narx_segment *seg, size_t n_seg, double fit_fraction,
                          pc_narx_segment *fit, pc_narx_segment *val)
{
    if (!seg || !fit || !val || !(fit_fraction > 0.0 && fit_fraction < 1.0)) return PC_EINVAL;
    for (size_t s = 0; s < n_seg; s++) {
        const size_t nf = (size_t)(fit_fraction * (double)seg[s].n);
        if (nf == 0 || nf >= seg[s].n) return PC_ESHORT;
        fit[s] = seg[s];
        fit[s].n = nf;
        val[s] = seg[s];
        val[s].t0 = seg[s].t0 + nf;
        val[s].n = seg[s].n - nf;
    }
    return PC_OK;
}

int pc_fit_freerun_lm(const pc_narx_predictor *pred, const pc_tdl *tdl,
                      const pc_narx_segment *seg, size_t n_seg, const pc_narx_segment *val,
                      size_t n_val, const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    size_t n, nv = 0, nmax = 0;
    if (!pred || !tdl || !lp || !w || pred->n_in != pc_tdl_ncols(tdl)) return PC_EINVAL;
    int rc = check_segments(seg, n_seg, &n);
    if (rc == PC_OK && n_val) rc = check_segments(val, n_val, &nv);
    if (rc) return rc;
    for (size_t s = 0; s < n_seg; s++)
        if (seg[s].n > nmax) nmax = seg[s].n;
    for (size_t s = 0; s < n_val; s++)
        if (val[s].n > nmax) nmax = val[s].n;
    const size_t P = pred->n_param;
    double *work = malloc(pc_narx_jac_worklen(pred) * sizeof *work);
    double *out = malloc(nmax * sizeof *out);
    pc_lm_workspace *ws = pc_lm_workspace_alloc(n, P, nv);
    rc = (!work || !out || !ws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        /* The two contexts share the scratch: LM calls them one at a time. */
        pc_narx_freerun_ctx ctx = {pred, tdl, seg, n_seg, work, out};
        pc_narx_freerun_ctx vctx = {pred, tdl, val, n_val, work, out};
        rc = pc_lm_train(pc_narx_freerun_lm_fn, &ctx, n, P, w, lp,
                         n_val ? pc_narx_freerun_lm_fn : NULL, n_val ? &vctx : NULL, nv, ws, rec);
    }
    pc_lm_workspace_free(ws);
    free(work);
    free(out);
    return rc;
}

int pc_fit_arx_predict(const pc_tdl *tdl, const double *beta, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n, double *out)
{
    size_t nc = pc_tdl_ncols(tdl);
    if (t0 < pc_tdl_maxdelay(tdl) || t0 > n_series || n > n_series - t0) return PC_ESHORT;
    double *row = malloc(nc * sizeof *row);
    if (!row) return PC_ENOMEM;
    for (size_t k = 0; k < n; k++) {
        pc_tdl_row(tdl, u, y, t0 + k, row);
        double s = beta[nc];
        for (size_t j = 0; j < nc; j++) s += beta[j] * row[j];
        out[k] = s;
    }
    free(row);
    return PC_OK;
}

int pc_fit_ls(const double *X, size_t n, size_t p, const double *d, double *beta)
{
    if (!X || !d || !beta || p == 0) return PC_EINVAL;
    if (n < p) return PC_ESHORT;
    if (p > INT_MAX || n > INT_MAX || !fits(n, p)) return PC_ENOMEM;
    /* The row-major n x p X is LAPACK's column-major p x n X': dgels with
     * TRANS = 'T' solves min ||X b - d|| by the LQ factorisation X' = L Q
     * (that is, X = Q' L', the QR factorisation of X), never forming X'X,
     * whose condition is the square of X's. */
    const int ip = (int)p, in = (int)n, one = 1, query = -1;
    int info = 0;
    double q = 0.0, dummy = 0.0;
    dgels_("T", &ip, &in, &one, &dummy, &ip, &dummy, &in, &q, &query, &info, 1);
    if (info != 0 || q > (double)INT_MAX) return PC_ENOMEM;
    int lwork = (int)q > 3 * ip ? (int)q : 3 * ip; /* dtrcon below needs 3p */
    double *A = malloc(n * p * sizeof *A), *b = malloc(n * sizeof *b),
           *work = malloc((size_t)lwork * sizeof *work);
    int *iwork = malloc(p * sizeof *iwork);
    int rc = (!A || !b || !work || !iwork) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        memcpy(A, X, n * p * sizeof *A);
        memcpy(b, d, n * sizeof *b);
        dgels_("T", &ip, &in, &one, A, &ip, b, &in, work, &lwork, &info, 1);
        /* info > 0: an exactly zero diagonal of L (rank deficient); below
         * that, X is rank deficient to working precision when L's reciprocal
         * condition number is under p eps: the solution would be rounding
         * noise along the collinear direction. */
        double rcond = 0.0;
        /* the factor: L of X' = L Q for n > p; R of X' = Q R when square */
        if (info == 0)
            dtrcon_("1", n > p ? "L" : "U", "N", &ip, A, &ip, &rcond, work, iwork, &info, 1, 1, 1);
        if (info != 0 || !(rcond >= (double)p * DBL_EPSILON)) rc = PC_ENUMERIC;
        else memcpy(beta, b, p * sizeof *beta);
    }
    free(A), free(b), free(work), free(iwork);
    return rc;
}
