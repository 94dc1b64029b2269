/* pc_lm.c -- Levenberg-Marquardt as MATLAB's trainlm (SPEC 2.4): J'J through
 * cblas_dsyrk, the damped normal equations by LAPACK Cholesky, the mu schedule
 * and the stopping rules of trainlm, and its validation early stopping. */
#include "pc_lm.h"
#include "pc_err.h"
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* LAPACK (Fortran) prototypes; the trailing size_t is gfortran's hidden length
 * of the character argument (ignored by OpenBLAS's own C implementations). */
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a,
             const int *lda, double *b, const int *ldb, int *info, size_t uplo_len);

struct pc_lm_workspace {
    size_t n, p, n_val; /* capacities */
    double *J;          /* N x P Jacobian */
    double *r;          /* residuals at the current w */
    double *r_try;      /* residuals at the trial w */
    double *r_val;      /* validation residuals */
    double *JtJ;        /* P x P, upper triangle (row-major) from dsyrk */
    double *A;          /* JtJ + mu I, overwritten by its Cholesky factor */
    double *g;          /* J'r */
    double *dx;         /* step */
    double *w_try;      /* trial parameters */
    double *w_best;     /* parameters of the best validation epoch */
};

void pc_lm_param_default(pc_lm_param *p)
{
    p->epochs = 1000;
    p->goal = 0.0;
    p->mu0 = 0.001;
    p->mu_dec = 0.1;
    p->mu_inc = 10.0;
    p->mu_max = 1e10;
    p->mu_min = 1e-20;
    p->min_grad = 1e-7;
    p->max_fail = 6;
}

pc_lm_workspace *pc_lm_workspace_alloc(size_t n, size_t p, size_t n_val)
{
    if (n == 0 || p == 0) return NULL;
    pc_lm_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n = n;
    ws->p = p;
    ws->n_val = n_val;
    ws->J = malloc(n * p * sizeof(double));
    ws->r = malloc(n * sizeof(double));
    ws->r_try = malloc(n * sizeof(double));
    ws->r_val = malloc((n_val ? n_val : 1) * sizeof(double));
    ws->JtJ = malloc(p * p * sizeof(double));
    ws->A = malloc(p * p * sizeof(double));
    ws->g = malloc(p * sizeof(double));
    ws->dx = malloc(p * sizeof(double));
    ws->w_try = malloc(p * sizeof(double));
    ws->w_best = malloc(p * sizeof(double));
    if (!ws->J || !ws->r || !ws->r_try || !ws->r_val || !ws->JtJ || !ws->A || !ws->g ||
        !ws->dx || !ws->w_try || !ws->w_best) {
        pc_lm_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_lm_workspace_free(pc_lm_workspace *ws)
{
    if (!ws) return;
    free(ws->J); free(ws->r); free(ws->r_try); free(ws->r_val); free(ws->JtJ);
    free(ws->A); free(ws->g); free(ws->dx); free(ws->w_try); free(ws->w_best);
    free(ws);
}

static double sumsq(const double *r, size_t n)
{
    double s = 0.0;
    for (size_t k = 0; k < n; k++) s += r[k] * r[k];
    return s;
}

static void record(pc_lm_record *rec, size_t e, double mse, double mu, double gn,
                   double vmse, size_t nrej)
{
    if (!rec) return;
    if (rec->mse) rec->mse[e] = mse;
    if (rec->mu) rec->mu[e] = mu;
    if (rec->grad) rec->grad[e] = gn;
    if (rec->val_mse) rec->val_mse[e] = vmse;
    if (rec->n_reject) rec->n_reject[e] = nrej;
}

int pc_lm_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_lm_param *par, pc_lm_fn val_fn, void *val_ctx, size_t n_val,
                pc_lm_workspace *ws, pc_lm_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0) return PC_EINVAL;
    if (ws->n < n || ws->p < p || (val_fn && (n_val == 0 || ws->n_val < n_val)))
        return PC_EINVAL;
    if (!(par->mu0 > 0.0) || !(par->mu_dec > 0.0 && par->mu_dec < 1.0) ||
        !(par->mu_inc > 1.0) || !(par->mu_max >= par->mu0) || !(par->mu_min >= 0.0) ||
        !(par->min_grad >= 0.0) || !(par->goal >= 0.0))
        return PC_EINVAL;
    if ((size_t)(int)p != p) return PC_EINVAL; /* LAPACK takes int sizes */
    const int ip = (int)p, one = 1;
    double mu = par->mu0;
    int rc;

    /* Initial performance. */
    if ((rc = fn(ctx, w, ws->r, ws->J)) != 0) return rc;
    double perf = sumsq(ws->r, n) / (double)n;
    if (!isfinite(perf)) return PC_ENUMERIC;
    double vperf = NAN, best_vperf = INFINITY;
    size_t fail = 0, best_epoch = 0;
    if (val_fn) {
        if ((rc = val_fn(val_ctx, w, ws->r_val, NULL)) != 0) return rc;
        vperf = best_vperf = sumsq(ws->r_val, n_val) / (double)n_val;
        memcpy(ws->w_best, w, p * sizeof *w);
    }
    int stop = 0;
    size_t epoch = 0;
    int have_J = 1; /* J at the current w is in ws->J */
    for (;;) {
        if (!have_J && (rc = fn(ctx, w, ws->r, ws->J)) != 0) return rc;
        have_J = 1;
        /* g = J'r */
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)n, ip, 1.0, ws->J, ip, ws->r, 1,
                    0.0, ws->g, 1);
        double gnorm = cblas_dnrm2(ip, ws->g, 1);
        if (epoch == 0) record(rec, 0, perf, mu, gnorm, vperf, 0);
        else if (rec && rec->grad) rec->grad[epoch] = gnorm;
        /* trainlm's stopping tests, in its order, before each step */
        if (perf <= par->goal) stop = PC_LM_STOP_GOAL;
        else if (epoch >= par->epochs) stop = PC_LM_STOP_EPOCHS;
        else if (gnorm <= par->min_grad) stop = PC_LM_STOP_MIN_GRAD;
        else if (mu >= par->mu_max) stop = PC_LM_STOP_MU_MAX; /* trainlm: <=, >= */
        else if (val_fn && fail >= par->max_fail) stop = PC_LM_STOP_VAL_FAIL;
        if (stop) break;

        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, ip, (int)n, 1.0, ws->J, ip,
                    0.0, ws->JtJ, ip);
        size_t nrej = 0;
        while (mu <= par->mu_max) {
            /* Row-major upper triangle = column-major lower: LAPACK uplo 'L'. */
            memcpy(ws->A, ws->JtJ, p * p * sizeof(double));
            for (size_t i = 0; i < p; i++) ws->A[i * p + i] += mu;
            int info = 0;
            dpotrf_("L", &ip, ws->A, &ip, &info, 1);
            double perf2 = INFINITY;
            if (info == 0) {
                for (size_t i = 0; i < p; i++) ws->dx[i] = -ws->g[i];
                dpotrs_("L", &ip, &one, ws->A, &ip, ws->dx, &ip, &info, 1);
                if (info == 0) {
                    for (size_t i = 0; i < p; i++) ws->w_try[i] = w[i] + ws->dx[i];
                    if ((rc = fn(ctx, ws->w_try, ws->r_try, NULL)) != 0) return rc;
                    perf2 = sumsq(ws->r_try, n) / (double)n;
                }
            }
            if (perf2 < perf) { /* false for NaN: a non-finite trial is a rejection */
                memcpy(w, ws->w_try, p * sizeof *w);
                double *t = ws->r; ws->r = ws->r_try; ws->r_try = t;
                perf = perf2;
                mu *= par->mu_dec;
                if (mu < par->mu_min) mu = par->mu_min;
                have_J = 0;
                break;
            }
            mu *= par->mu_inc;
            nrej++;
        }
        epoch++;
        if (val_fn) {
            if ((rc = val_fn(val_ctx, w, ws->r_val, NULL)) != 0) return rc;
            vperf = sumsq(ws->r_val, n_val) / (double)n_val;
            if (vperf < best_vperf) {
                best_vperf = vperf;
                best_epoch = epoch;
                memcpy(ws->w_best, w, p * sizeof *w);
                fail = 0;
            } else if (vperf > best_vperf) {
                fail++;
            }
        } else {
            best_epoch = epoch;
        }
        record(rec, epoch, perf, mu, NAN, vperf, nrej);
    }
    if (val_fn) memcpy(w, ws->w_best, p * sizeof *w);
    if (rec) {
        rec->n_epochs = epoch;
        rec->best_epoch = val_fn ? best_epoch : epoch;
        rec->stop = stop;
    }
    return PC_OK;
}
