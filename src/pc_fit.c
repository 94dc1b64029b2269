/* pc_fit.c -- one-call fitting of the NARX-R, BP and Elman-LM models (see
 * pc_fit.h); a thin layer over pc_tdl, pc_sgdreg, pc_lm and pc_elman. */
#include "pc_fit.h"
#include "pc_err.h"
#include <cblas.h>
#include <stdlib.h>

/* LAPACK (OpenBLAS carries it): Cholesky solve of a symmetric positive
 * definite system. */
void dposv_(const char *uplo, const int *n, const int *nrhs, double *a, const int *lda,
            double *b, const int *ldb, int *info);

int pc_fit_narx_sgdreg(const pc_nn *net, const pc_tdl *tdl, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n_rows,
                       const pc_sgdreg_param *sp, double *w, double *curve)
{
    size_t ncol = pc_tdl_ncols(tdl);
    if (ncol != net->n_in || n_rows == 0) return PC_EINVAL;
    double *X = malloc(n_rows * ncol * sizeof *X), *d = malloc(n_rows * sizeof *d);
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(net->n_in, net->n_hid, n_rows);
    int rc = (!X || !d || !ws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = pc_tdl_build(tdl, u, y, n_series, t0, n_rows, X, d);
    if (rc == PC_OK) rc = pc_sgdreg_train(net, w, X, d, n_rows, sp, NULL, ws, curve);
    pc_sgdreg_workspace_free(ws);
    free(X);
    free(d);
    return rc;
}

int pc_fit_ff_lm(const pc_nn *net, const pc_tdl *tdl, const double *u, const double *y,
                 size_t n_series, size_t t0, size_t n_fit, size_t n_val,
                 const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    size_t ncol = pc_tdl_ncols(tdl), n = n_fit + n_val, P = pc_nn_nparam(net);
    if (ncol != net->n_in || n_fit == 0) return PC_EINVAL;
    double *X = malloc(n * ncol * sizeof *X), *d = malloc(n * sizeof *d);
    double *h1 = malloc(net->n_hid * sizeof *h1), *h2 = malloc(net->n_hid * sizeof *h2);
    pc_lm_workspace *ws = pc_lm_workspace_alloc(n_fit, P, n_val);
    int rc = (!X || !d || !h1 || !h2 || !ws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = pc_tdl_build(tdl, u, y, n_series, t0, n, X, d);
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

int pc_fit_elman_lm(const pc_elman *net, const double *u, const double *y, size_t n,
                    int mode, const pc_lm_param *lp, double *w, pc_lm_record *rec)
{
    size_t P = pc_elman_nparam(net);
    pc_elman_workspace *ews = pc_elman_workspace_alloc(net->n_hid, n);
    pc_lm_workspace *lws = pc_lm_workspace_alloc(n, P, 0);
    int rc = (!ews || !lws) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        pc_elman_lm_ctx ctx = {net, u, y, n, NULL, mode, ews};
        rc = pc_lm_train(pc_elman_lm_fn, &ctx, n, P, w, lp, NULL, NULL, 0, lws, rec);
    }
    pc_lm_workspace_free(lws);
    pc_elman_workspace_free(ews);
    return rc;
}

int pc_fit_arx_ls(const pc_tdl *tdl, const double *u, const double *y, size_t n_series,
                  size_t t0, size_t n_rows, double *beta)
{
    size_t nc = pc_tdl_ncols(tdl), p = nc + 1;
    if (n_rows < p) return PC_ESHORT;
    double *X = malloc(n_rows * nc * sizeof *X), *d = malloc(n_rows * sizeof *d),
           *A = malloc(p * p * sizeof *A), *Xi = malloc(n_rows * p * sizeof *Xi);
    int rc = (!X || !d || !A || !Xi) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = pc_tdl_build(tdl, u, y, n_series, t0, n_rows, X, d);
    if (rc == PC_OK) {
        for (size_t k = 0; k < n_rows; k++) { /* append the intercept column */
            for (size_t j = 0; j < nc; j++) Xi[k * p + j] = X[k * nc + j];
            Xi[k * p + nc] = 1.0;
        }
        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, (int)p, (int)n_rows, 1.0, Xi,
                    (int)p, 0.0, A, (int)p);
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)n_rows, (int)p, 1.0, Xi, (int)p, d, 1,
                    0.0, beta, 1);
        /* The row-major upper triangle is LAPACK's column-major lower one. */
        int n = (int)p, one = 1, info = 0;
        dposv_("L", &n, &one, A, &n, beta, &n, &info);
        if (info != 0) rc = PC_ENUMERIC;
    }
    free(X), free(d), free(A), free(Xi);
    return rc;
}

int pc_fit_arx_predict(const pc_tdl *tdl, const double *beta, const double *u,
                       const double *y, size_t n_series, size_t t0, size_t n, double *out)
{
    size_t nc = pc_tdl_ncols(tdl);
    if (t0 < pc_tdl_maxdelay(tdl) || t0 + n > n_series) return PC_ESHORT;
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
