/* pc_gn.c -- damped Gauss-Newton core (see pc_gn.h): J'J by cblas_dsyrk, one
 * tridiagonal reduction and eigendecomposition per epoch (dsytrd, dstevr), and
 * O(P^2) trial steps  dx = -Q Z (beta L + alpha + mu)^-1 Z' Q' g. */
#include "pc_gn.h"
#include "pc_err.h"
#include "pc_lapack.h"
#include <cblas.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct pc_gn_workspace {
    size_t n, p;     /* capacities */
    double *J;       /* N x P Jacobian at w (row-major) */
    double *r;       /* residuals at w */
    double *r_try;   /* residuals at the trial weights */
    double *A;       /* J'J (row-major upper = column-major lower), then dsytrd's
                        Householder reflectors */
    double *Z;       /* eigenvectors of T, column-major P x P */
    double *lam;     /* eigenvalues of J'J, ascending, clamped at 0 */
    double *d, *e;   /* diagonal and off-diagonal of T (dstevr overwrites them) */
    double *tau;     /* dsytrd's reflector scalars */
    double *g;       /* gradient beta J'r + alpha w */
    double *c;       /* Z' Q' g */
    double *s;       /* c ./ (beta lam + alpha + mu), then Z s, then the step */
    double *w_try;   /* trial weights */
    double *work;    /* LAPACK workspace */
    int *iwork, *isuppz;
    int lwork, liwork;
};

const char *pc_gn_stop_name(int stop)
{
    switch (stop) {
    case PC_GN_STOP_EPOCHS: return "epoch limit";
    case PC_GN_STOP_GOAL: return "goal";
    case PC_GN_STOP_MIN_GRAD: return "min_grad";
    case PC_GN_STOP_MU_MAX: return "mu_max";
    case PC_GN_STOP_HOOK: return "validation";
    case PC_GN_STOP_NONFINITE: return "non-finite Jacobian";
    case PC_GN_STOP_EIGEN: return "eigensolver failure";
    case PC_GN_STOP_ERROR: return "callback error";
    default: return "";
    }
}

/* n * m * size bytes, or 0 if that overflows. */
static size_t bytes(size_t n, size_t m, size_t size)
{
    if (m && n > SIZE_MAX / m) return 0;
    if (size && n * m > SIZE_MAX / size) return 0;
    return n * m * size;
}

pc_gn_workspace *pc_gn_workspace_alloc(size_t n, size_t p)
{
    if (n == 0 || p == 0 || p > INT_MAX / 20 || n > INT_MAX) return NULL;
    size_t bJ = bytes(n, p, sizeof(double)), bP = bytes(p, p, sizeof(double));
    if (!bJ || !bP) return NULL;
    pc_gn_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n = n;
    ws->p = p;
    /* Workspace sizes: dstevr needs 20P doubles and 10P ints; dsytrd and
     * dormtr (one right-hand side) answer a size query. */
    const int ip = (int)p, one = 1, query = -1;
    int info = 0, lw = 20 * ip;
    double q = 0.0, dummy = 0.0;
    dsytrd_("L", &ip, &dummy, &ip, &dummy, &dummy, &dummy, &q, &query, &info, 1);
    if (info == 0 && q > lw) {
        if (q > (double)INT_MAX) { free(ws); return NULL; }
        lw = (int)q;
    }
    dormtr_("L", "L", "T", &ip, &one, &dummy, &ip, &dummy, &dummy, &ip, &q, &query, &info,
            1, 1, 1);
    if (info == 0 && q > lw) {
        if (q > (double)INT_MAX) { free(ws); return NULL; }
        lw = (int)q;
    }
    ws->lwork = lw;
    ws->liwork = 10 * ip;
    ws->J = malloc(bJ);
    ws->r = malloc(n * sizeof(double));
    ws->r_try = malloc(n * sizeof(double));
    ws->A = malloc(bP);
    ws->Z = malloc(bP);
    ws->lam = malloc(p * sizeof(double));
    ws->d = malloc(p * sizeof(double));
    ws->e = malloc(p * sizeof(double));
    ws->tau = malloc(p * sizeof(double));
    ws->g = malloc(p * sizeof(double));
    ws->c = malloc(p * sizeof(double));
    ws->s = malloc(p * sizeof(double));
    ws->w_try = malloc(p * sizeof(double));
    ws->work = malloc((size_t)lw * sizeof(double));
    ws->iwork = malloc((size_t)ws->liwork * sizeof(int));
    ws->isuppz = malloc(2 * p * sizeof(int));
    if (!ws->J || !ws->r || !ws->r_try || !ws->A || !ws->Z || !ws->lam || !ws->d || !ws->e ||
        !ws->tau || !ws->g || !ws->c || !ws->s || !ws->w_try || !ws->work || !ws->iwork ||
        !ws->isuppz) {
        pc_gn_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_gn_workspace_free(pc_gn_workspace *ws)
{
    if (!ws) return;
    free(ws->J); free(ws->r); free(ws->r_try); free(ws->A); free(ws->Z); free(ws->lam);
    free(ws->d); free(ws->e); free(ws->tau); free(ws->g); free(ws->c); free(ws->s);
    free(ws->w_try); free(ws->work); free(ws->iwork); free(ws->isuppz);
    free(ws);
}

static double sumsq(const double *x, size_t n)
{
    double s = 0.0;
    for (size_t k = 0; k < n; k++) s += x[k] * x[k];
    return s;
}

static void put(pc_gn_record *rec, size_t e, double mse, double mu, double grad, size_t nrej)
{
    if (!rec) return;
    if (rec->mse) rec->mse[e] = mse;
    if (rec->mu) rec->mu[e] = mu;
    if (rec->grad) rec->grad[e] = grad;
    if (rec->n_reject) rec->n_reject[e] = nrej;
}

/* Eigendecomposition of the J'J in ws->A: fills ws->lam (clamped) and ws->Z,
 * leaves the reflectors in ws->A.  Returns 0, or a PC_GN_STOP_* reason. */
static int decompose(pc_gn_workspace *ws, int ip)
{
    int info = 0, m = 0, il = 0, iu = 0;
    double vl = 0.0, vu = 0.0, abstol = 0.0;
    dsytrd_("L", &ip, ws->A, &ip, ws->d, ws->e, ws->tau, ws->work, &ws->lwork, &info, 1);
    if (info != 0) return PC_GN_STOP_EIGEN;
    for (int i = 0; i < ip; i++)
        if (!isfinite(ws->d[i]) || (i + 1 < ip && !isfinite(ws->e[i]))) return PC_GN_STOP_NONFINITE;
    dstevr_("V", "A", &ip, ws->d, ws->e, &vl, &vu, &il, &iu, &abstol, &m, ws->lam, ws->Z, &ip,
            ws->isuppz, ws->work, &ws->lwork, ws->iwork, &ws->liwork, &info, 1, 1);
    if (info != 0 || m != ip) return PC_GN_STOP_EIGEN;
    for (int i = 0; i < ip; i++) {
        if (!isfinite(ws->lam[i])) return PC_GN_STOP_NONFINITE;
        if (ws->lam[i] < 0.0) ws->lam[i] = 0.0;
    }
    return 0;
}

int pc_gn_train(pc_gn_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_gn_param *par, double beta, double alpha, pc_gn_hook hook,
                void *hctx, pc_gn_workspace *ws, pc_gn_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0) return PC_EINVAL;
    if (ws->n < n || ws->p < p) return PC_EINVAL;
    if (!(par->mu0 > 0.0) || !(par->mu_dec > 0.0 && par->mu_dec < 1.0) ||
        !(par->mu_inc > 1.0) || !(par->mu_max >= par->mu0) || !(par->mu_min >= 0.0) ||
        !(par->min_grad >= 0.0) || isnan(par->goal) || !(beta > 0.0) || !(alpha >= 0.0))
        return PC_EINVAL;
    const int ip = (int)p, one = 1;
    if (rec) {
        rec->n_epochs = 0;
        rec->stop = 0;
    }
    double mu = par->mu0;
    int rc = fn(ctx, w, ws->r, ws->J);
    if (rc != 0) {
        if (rec) rec->stop = PC_GN_STOP_ERROR;
        return rc;
    }
    double sse = sumsq(ws->r, n), ssw = sumsq(w, p);
    if (!isfinite(sse) || !isfinite(ssw)) {
        if (rec) rec->stop = PC_GN_STOP_NONFINITE;
        return PC_ENUMERIC;
    }
    size_t epoch = 0, nrej = 0;
    int have_J = 1, accepted = 0, stop = 0, recorded = 0;
    const double *eig = NULL;
    for (;;) {
        if (!have_J) {
            if ((rc = fn(ctx, w, ws->r, ws->J)) != 0) { stop = PC_GN_STOP_ERROR; break; }
            have_J = 1;
        }
        int hstop = 0;
        if (hook) {
            pc_gn_state st = {epoch, w, n, p, sse, ssw, mu, accepted, eig};
            if ((rc = hook(hctx, &st, &beta, &alpha, &hstop)) != 0) { stop = PC_GN_STOP_ERROR; break; }
        }
        const double perf = beta * sse + alpha * ssw;
        /* g = beta J'r + alpha w: half the gradient of F */
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)n, ip, beta, ws->J, ip, ws->r, 1, 0.0,
                    ws->g, 1);
        if (alpha != 0.0) cblas_daxpy(ip, alpha, w, 1, ws->g, 1);
        const double gnorm = cblas_dnrm2(ip, ws->g, 1);
        put(rec, epoch, sse / (double)n, mu, gnorm, nrej);
        recorded = 1;
        if (!isfinite(gnorm)) stop = PC_GN_STOP_NONFINITE;
        else if (par->goal >= 0.0 && sse / (double)n <= par->goal) stop = PC_GN_STOP_GOAL;
        else if (epoch >= par->epochs) stop = PC_GN_STOP_EPOCHS;
        else if (gnorm <= par->min_grad) stop = PC_GN_STOP_MIN_GRAD;
        else if (mu >= par->mu_max) stop = PC_GN_STOP_MU_MAX;
        else if (hstop) stop = PC_GN_STOP_HOOK;
        if (stop) break;

        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, ip, (int)n, 1.0, ws->J, ip, 0.0,
                    ws->A, ip);
        if ((stop = decompose(ws, ip)) != 0) break;
        eig = ws->lam;
        /* c = Z' Q' g */
        int info = 0;
        memcpy(ws->s, ws->g, p * sizeof(double));
        dormtr_("L", "L", "T", &ip, &one, ws->A, &ip, ws->tau, ws->s, &ip, ws->work,
                &ws->lwork, &info, 1, 1, 1);
        cblas_dgemv(CblasColMajor, CblasTrans, ip, ip, 1.0, ws->Z, ip, ws->s, 1, 0.0, ws->c, 1);
        nrej = 0;
        accepted = 0;
        while (mu <= par->mu_max) {
            for (size_t i = 0; i < p; i++) ws->g[i] = ws->c[i] / (beta * ws->lam[i] + alpha + mu);
            cblas_dgemv(CblasColMajor, CblasNoTrans, ip, ip, 1.0, ws->Z, ip, ws->g, 1, 0.0, ws->s, 1);
            dormtr_("L", "L", "N", &ip, &one, ws->A, &ip, ws->tau, ws->s, &ip, ws->work,
                    &ws->lwork, &info, 1, 1, 1);
            for (size_t i = 0; i < p; i++) ws->w_try[i] = w[i] - ws->s[i];
            if ((rc = fn(ctx, ws->w_try, ws->r_try, NULL)) != 0) { stop = PC_GN_STOP_ERROR; break; }
            const double sse2 = sumsq(ws->r_try, n), ssw2 = sumsq(ws->w_try, p);
            if (beta * sse2 + alpha * ssw2 < perf) { /* false for NaN */
                memcpy(w, ws->w_try, p * sizeof *w);
                double *t = ws->r; ws->r = ws->r_try; ws->r_try = t;
                sse = sse2;
                ssw = ssw2;
                mu *= par->mu_dec;
                if (mu < par->mu_min) mu = par->mu_min;
                have_J = 0;
                accepted = 1;
                break;
            }
            mu *= par->mu_inc;
            nrej++;
        }
        if (stop) break;
        epoch++;
        recorded = 0;
    }
    /* An error before the state after the last completed epoch was recorded:
     * record it, without the gradient that was not computed. */
    if (!recorded) put(rec, epoch, sse / (double)n, mu, NAN, nrej);
    if (rec) {
        rec->n_epochs = epoch;
        rec->stop = stop;
    }
    return stop == PC_GN_STOP_ERROR ? rc : PC_OK;
}
