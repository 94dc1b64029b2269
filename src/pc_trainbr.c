/* pc_trainbr.c -- Bayesian-regularised Levenberg-Marquardt (trainbr; Foresee &
 * Hagan 1997): the LM step on beta*E_D + alpha*E_W and the MacKay update of
 * alpha, beta from the effective number of parameters, with dsyrk and LAPACK
 * Cholesky (dpotrf/dpotrs for the step, dpotri for the trace of the inverse). */
#include "pc_trainbr.h"
#include "pc_err.h"
#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* LAPACK prototypes; trailing size_t = gfortran's hidden character length. */
void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);
void dpotrs_(const char *uplo, const int *n, const int *nrhs, const double *a,
             const int *lda, double *b, const int *ldb, int *info, size_t uplo_len);
void dpotri_(const char *uplo, const int *n, double *a, const int *lda, int *info,
             size_t uplo_len);

struct pc_trainbr_workspace {
    size_t n, p;          /* capacities */
    double *J, *r, *r_try; /* Jacobian N x P and residuals */
    double *JtJ, *A;      /* P x P: J'J (upper, row-major) and the factored matrix */
    double *g, *dx, *w_try; /* gradient beta J'r + alpha w, step, trial w */
};

void pc_trainbr_param_default(pc_trainbr_param *p)
{
    p->epochs = 1000;
    p->mu0 = 0.005;
    p->mu_dec = 0.1;
    p->mu_inc = 10.0;
    p->mu_max = 1e10;
    p->mu_min = 1e-20;
    p->min_grad = 1e-7;
}

pc_trainbr_workspace *pc_trainbr_workspace_alloc(size_t n, size_t p)
{
    if (n == 0 || p == 0) return NULL;
    pc_trainbr_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n = n;
    ws->p = p;
    ws->J = malloc(n * p * sizeof(double));
    ws->r = malloc(n * sizeof(double));
    ws->r_try = malloc(n * sizeof(double));
    ws->JtJ = malloc(p * p * sizeof(double));
    ws->A = malloc(p * p * sizeof(double));
    ws->g = malloc(p * sizeof(double));
    ws->dx = malloc(p * sizeof(double));
    ws->w_try = malloc(p * sizeof(double));
    if (!ws->J || !ws->r || !ws->r_try || !ws->JtJ || !ws->A || !ws->g || !ws->dx ||
        !ws->w_try) {
        pc_trainbr_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_trainbr_workspace_free(pc_trainbr_workspace *ws)
{
    if (!ws) return;
    free(ws->J); free(ws->r); free(ws->r_try); free(ws->JtJ); free(ws->A);
    free(ws->g); free(ws->dx); free(ws->w_try);
    free(ws);
}

static double sumsq(const double *v, size_t n)
{
    double s = 0.0;
    for (size_t k = 0; k < n; k++) s += v[k] * v[k];
    return s;
}

/* A = beta*JtJ + shift*I in the lower-column-major (= upper-row-major) triangle. */
static void damped(const double *JtJ, double beta, double shift, size_t p, double *A)
{
    for (size_t i = 0; i < p * p; i++) A[i] = beta * JtJ[i];
    for (size_t i = 0; i < p; i++) A[i * p + i] += shift;
}

static void put(pc_trainbr_record *rec, size_t e, double sse, double ssw, double gam,
                double al, double be, double mu)
{
    if (!rec) return;
    if (rec->sse) rec->sse[e] = sse;
    if (rec->ssw) rec->ssw[e] = ssw;
    if (rec->gamma_eff) rec->gamma_eff[e] = gam;
    if (rec->alpha) rec->alpha[e] = al;
    if (rec->beta) rec->beta[e] = be;
    if (rec->mu) rec->mu[e] = mu;
}

int pc_trainbr_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                     const pc_trainbr_param *par, pc_trainbr_workspace *ws,
                     pc_trainbr_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0 || ws->n < n || ws->p < p)
        return PC_EINVAL;
    if (!(par->mu0 > 0.0) || !(par->mu_dec > 0.0 && par->mu_dec < 1.0) ||
        !(par->mu_inc > 1.0) || !(par->mu_max >= par->mu0) || !(par->mu_min >= 0.0) ||
        !(par->min_grad >= 0.0))
        return PC_EINVAL;
    if ((size_t)(int)p != p) return PC_EINVAL;
    const int ip = (int)p, one = 1;
    int rc;
    if ((rc = fn(ctx, w, ws->r, ws->J)) != 0) return rc;
    double sse = sumsq(ws->r, n), ssw = sumsq(w, p);
    if (!isfinite(sse)) return PC_ENUMERIC;
    double gam = (double)p;
    double alpha = ssw == 0.0 ? 1.0 : gam / (2.0 * ssw);
    double beta = ((double)n - gam) / (2.0 * sse);
    if (!(beta > 0.0) || !isfinite(beta)) beta = 1.0;
    double perf = beta * sse + alpha * ssw, mu = par->mu0;
    put(rec, 0, sse, ssw, gam, alpha, beta, mu);
    size_t epoch = 0;
    int stop = 0, have_J = 1;
    for (;;) {
        if (!have_J && (rc = fn(ctx, w, ws->r, ws->J)) != 0) return rc;
        have_J = 1;
        /* g = beta J'r + alpha w: half the gradient of F */
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)n, ip, beta, ws->J, ip, ws->r, 1, 0.0,
                    ws->g, 1);
        for (size_t i = 0; i < p; i++) ws->g[i] += alpha * w[i];
        double gnorm = cblas_dnrm2(ip, ws->g, 1);
        if (epoch >= par->epochs) stop = PC_LM_STOP_EPOCHS;
        else if (gnorm < par->min_grad) stop = PC_LM_STOP_MIN_GRAD;
        else if (mu > par->mu_max) stop = PC_LM_STOP_MU_MAX;
        if (stop) break;
        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, ip, (int)n, 1.0, ws->J, ip, 0.0,
                    ws->JtJ, ip);
        double sse2 = sse, ssw2 = ssw;
        while (mu <= par->mu_max) {
            damped(ws->JtJ, beta, mu + alpha, p, ws->A);
            int info = 0;
            dpotrf_("L", &ip, ws->A, &ip, &info, 1);
            double perf2 = INFINITY;
            if (info == 0) {
                for (size_t i = 0; i < p; i++) ws->dx[i] = -ws->g[i];
                dpotrs_("L", &ip, &one, ws->A, &ip, ws->dx, &ip, &info, 1);
                if (info == 0) {
                    for (size_t i = 0; i < p; i++) ws->w_try[i] = w[i] + ws->dx[i];
                    if ((rc = fn(ctx, ws->w_try, ws->r_try, NULL)) != 0) return rc;
                    sse2 = sumsq(ws->r_try, n);
                    ssw2 = sumsq(ws->w_try, p);
                    perf2 = beta * sse2 + alpha * ssw2;
                }
            }
            if (perf2 < perf) {
                memcpy(w, ws->w_try, p * sizeof *w);
                double *t = ws->r; ws->r = ws->r_try; ws->r_try = t;
                sse = sse2;
                ssw = ssw2;
                perf = perf2;
                mu *= par->mu_dec;
                if (mu < par->mu_min) mu = par->mu_min;
                have_J = 0;
                break;
            }
            mu *= par->mu_inc;
        }
        epoch++;
        if (mu <= par->mu_max) {
            /* gamma_eff from the Hessian at the epoch's starting weights */
            damped(ws->JtJ, beta, alpha, p, ws->A);
            int info = 0;
            dpotrf_("L", &ip, ws->A, &ip, &info, 1);
            if (info == 0) dpotri_("L", &ip, ws->A, &ip, &info, 1);
            if (info != 0) return PC_ENUMERIC;
            double tr = 0.0;
            for (size_t i = 0; i < p; i++) tr += ws->A[i * p + i];
            gam = (double)p - alpha * tr;
            alpha = ssw == 0.0 ? 1.0 : gam / (2.0 * ssw);
            beta = ((double)n - gam) / (2.0 * sse);
            if (!(beta > 0.0) || !isfinite(beta)) beta = 1.0;
            perf = beta * sse + alpha * ssw;
        }
        put(rec, epoch, sse, ssw, gam, alpha, beta, mu);
    }
    if (rec) {
        rec->n_epochs = epoch;
        rec->stop = stop;
    }
    return PC_OK;
}
