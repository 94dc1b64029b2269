/* pc_gn.c -- damped Gauss-Newton core (see pc_gn.h): J'J by cblas_dsyrk once an
 * epoch, a Cholesky solve per trial (dpotrf, dpotrs), and for an epoch with
 * many rejected trials or a failed factorisation the reduced form J'J = Q T Q'
 * (dsytrd once, then dptsv and dormtr per trial). */
#include "pc_gn.h"
#include "pc_err.h"
#include "pc_lapack.h"
#include "pc_size.h"
#include <cblas.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

struct pc_gn_workspace {
    size_t n, p;     /* capacities */
    size_t p_cur;    /* P of the J'J in A (0: none yet) */
    double *J;       /* N x P Jacobian at w (row-major) */
    double *r;       /* residuals at w */
    double *r_try;   /* residuals at the trial weights */
    double *A;       /* J'J of the epoch's starting weights (row-major upper = column-
                        major lower), kept unchanged for the whole epoch and after */
    double *M;       /* a trial's beta A + (alpha + mu) I and its Cholesky factor; in
                        the reduced form dsytrd's reflectors of A; scratch of
                        pc_gn_trace_inverse */
    double *d, *e;   /* diagonal and off-diagonal of T (reduced form) */
    double *dt, *et; /* a trial's beta T + (alpha + mu) I, overwritten by dptsv */
    double *tau;     /* dsytrd's reflector scalars */
    double *g;       /* gradient beta J'r + alpha w */
    double *c;       /* Q'g (reduced form) */
    double *s;       /* the step */
    double *w_try;   /* trial weights */
    double *work;    /* LAPACK workspace (dsytrd, dormtr) */
    int lwork;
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
    case PC_GN_STOP_TRIALS: return "trial limit";
    case PC_GN_STOP_ERROR: return "callback error";
    case PC_GN_STOP_LAPACK: return "LAPACK argument error";
    default: return "";
    }
}

pc_gn_workspace *pc_gn_workspace_alloc(size_t n, size_t p)
{
    if (n == 0 || p == 0 || p > INT_MAX / 2 || n > INT_MAX) return NULL;
    size_t bJ = pc_size_prod(n, p, sizeof(double)), bP = pc_size_prod(p, p, sizeof(double));
    if (!bJ || !bP) return NULL;
    pc_gn_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n = n;
    ws->p = p;
    /* dsytrd and dormtr (one right-hand side) answer a size query. */
    const int ip = (int)p, one = 1, query = -1;
    int info = 0, lw = ip;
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
    ws->J = malloc(bJ);
    ws->r = malloc(n * sizeof(double));
    ws->r_try = malloc(n * sizeof(double));
    ws->A = malloc(bP);
    ws->M = malloc(bP);
    double **vec[] = {&ws->d, &ws->e, &ws->dt, &ws->et, &ws->tau, &ws->g, &ws->c, &ws->s,
                      &ws->w_try};
    int ok = ws->J && ws->r && ws->r_try && ws->A && ws->M;
    for (size_t i = 0; i < sizeof vec / sizeof vec[0]; i++)
        if (!(*vec[i] = malloc(p * sizeof(double)))) ok = 0;
    ws->work = malloc((size_t)lw * sizeof(double));
    if (!ok || !ws->work) {
        pc_gn_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_gn_workspace_free(pc_gn_workspace *ws)
{
    if (!ws) return;
    free(ws->J); free(ws->r); free(ws->r_try); free(ws->A); free(ws->M);
    free(ws->d); free(ws->e); free(ws->dt); free(ws->et); free(ws->tau); free(ws->g);
    free(ws->c); free(ws->s); free(ws->w_try); free(ws->work);
    free(ws);
}

static double sumsq(const double *x, size_t n)
{
    double s = 0.0;
    for (size_t k = 0; k < n; k++) s += x[k] * x[k];
    return s;
}

static void put(pc_gn_record *rec, size_t e, double mse, double mu, double grad, size_t nrej,
                size_t nfail)
{
    if (!rec) return;
    if (rec->mse) rec->mse[e] = mse;
    if (rec->mu) rec->mu[e] = mu;
    if (rec->grad) rec->grad[e] = grad;
    if (rec->n_reject) rec->n_reject[e] = nrej;
    if (rec->n_fail) rec->n_fail[e] = nfail;
}

/* M = beta A + shift I in the column-major lower triangle (the upper one is
 * never read). */
static void shifted(const pc_gn_workspace *ws, size_t p, double beta, double shift)
{
    for (size_t j = 0; j < p; j++) {
        const double *a = ws->A + j * p;
        double *m = ws->M + j * p;
        for (size_t i = j; i < p; i++) m[i] = beta * a[i];
        m[j] += shift;
    }
}

/* Outcome of computing one trial step. */
enum { STEP_OK = 0, STEP_FAILED = 1, STEP_LAPACK = 2 };

/* s = (beta A + shift I)^-1 g by Cholesky. */
static int chol_step(pc_gn_workspace *ws, int ip, double beta, double shift)
{
    const int one = 1;
    int info = 0;
    shifted(ws, (size_t)ip, beta, shift);
    dpotrf_("L", &ip, ws->M, &ip, &info, 1);
    if (info > 0) return STEP_FAILED;
    if (info < 0) return STEP_LAPACK;
    memcpy(ws->s, ws->g, (size_t)ip * sizeof(double));
    dpotrs_("L", &ip, &one, ws->M, &ip, ws->s, &ip, &info, 1);
    return info == 0 ? STEP_OK : STEP_LAPACK;
}

/* The reduced form of the epoch: A = Q T Q' (reflectors in M, T in d, e) and
 * c = Q'g. */
static int reduce(pc_gn_workspace *ws, int ip)
{
    const int one = 1;
    int info = 0;
    memcpy(ws->M, ws->A, (size_t)ip * (size_t)ip * sizeof(double));
    dsytrd_("L", &ip, ws->M, &ip, ws->d, ws->e, ws->tau, ws->work, &ws->lwork, &info, 1);
    if (info != 0) return STEP_LAPACK;
    memcpy(ws->c, ws->g, (size_t)ip * sizeof(double));
    dormtr_("L", "L", "T", &ip, &one, ws->M, &ip, ws->tau, ws->c, &ip, ws->work, &ws->lwork,
            &info, 1, 1, 1);
    return info == 0 ? STEP_OK : STEP_LAPACK;
}

/* s = Q (beta T + shift I)^-1 c, in O(P^2). */
static int tri_step(pc_gn_workspace *ws, int ip, double beta, double shift)
{
    const int one = 1;
    int info = 0;
    for (int i = 0; i < ip; i++) ws->dt[i] = beta * ws->d[i] + shift;
    for (int i = 0; i + 1 < ip; i++) ws->et[i] = beta * ws->e[i];
    memcpy(ws->s, ws->c, (size_t)ip * sizeof(double));
    dptsv_(&ip, &one, ws->dt, ws->et, ws->s, &ip, &info);
    if (info > 0) return STEP_FAILED;
    if (info < 0) return STEP_LAPACK;
    dormtr_("L", "L", "N", &ip, &one, ws->M, &ip, ws->tau, ws->s, &ip, ws->work, &ws->lwork,
            &info, 1, 1, 1);
    return info == 0 ? STEP_OK : STEP_LAPACK;
}

int pc_gn_trace_inverse(const pc_gn_state *st, double beta, double alpha, double *tr)
{
    if (!st || !st->ws || !tr || st->epoch == 0 || !(beta > 0.0) || !(alpha >= 0.0))
        return PC_EINVAL;
    pc_gn_workspace *ws = st->ws;
    const size_t p = ws->p_cur;
    if (p == 0 || p != st->p) return PC_EINVAL;
    const int ip = (int)p;
    int info = 0;
    double t = 0.0;
    shifted(ws, p, beta, alpha);
    dpotrf_("L", &ip, ws->M, &ip, &info, 1);
    if (info == 0) dtrtri_("L", "N", &ip, ws->M, &ip, &info, 1, 1);
    if (info == 0) {
        /* (L L')^-1 = L^-T L^-1, whose trace is the sum of squares of L^-1 */
        for (size_t j = 0; j < p; j++)
            for (size_t i = j; i < p; i++) t += ws->M[j * p + i] * ws->M[j * p + i];
    } else {
        memcpy(ws->M, ws->A, p * p * sizeof(double));
        dsytrd_("L", &ip, ws->M, &ip, ws->d, ws->e, ws->tau, ws->work, &ws->lwork, &info, 1);
        if (info == 0) dsterf_(&ip, ws->d, ws->e, &info);
        if (info != 0) return PC_ENUMERIC;
        for (size_t i = 0; i < p; i++) t += 1.0 / (beta * (ws->d[i] > 0.0 ? ws->d[i] : 0.0) + alpha);
    }
    if (!isfinite(t)) return PC_ENUMERIC;
    *tr = t;
    return PC_OK;
}

int pc_gn_train(pc_gn_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_gn_param *par, double beta, double alpha, pc_gn_hook hook,
                void *hctx, pc_gn_workspace *ws, pc_gn_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0) return PC_EINVAL;
    if (ws->n < n || ws->p < p) return PC_EINVAL;
    if (!(par->mu0 > 0.0) || !(par->mu_dec > 0.0 && par->mu_dec < 1.0) ||
        !(par->mu_inc > 1.0) || !isfinite(par->mu_inc) || !(par->mu_max >= par->mu0) ||
        !isfinite(par->mu_max) || !(par->mu_min > 0.0) || !(par->min_grad >= 0.0) ||
        isnan(par->goal) || !(beta > 0.0) || !(alpha >= 0.0))
        return PC_EINVAL;
    const int ip = (int)p;
    if (rec) {
        rec->n_epochs = 0;
        rec->stop = 0;
        rec->n_trials = rec->n_fail_total = rec->n_reduced = 0;
    }
    ws->p_cur = 0;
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
    size_t epoch = 0, nrej = 0, nfail = 0, ntrials = 0, nfail_total = 0, nreduced = 0;
    int have_J = 1, accepted = 0, stop = 0, recorded = 0;
    for (;;) {
        if (!have_J) {
            if ((rc = fn(ctx, w, ws->r, ws->J)) != 0) { stop = PC_GN_STOP_ERROR; break; }
            have_J = 1;
        }
        int hstop = 0;
        if (hook) {
            pc_gn_state st = {epoch, w, n, p, sse, ssw, mu, accepted, ws};
            if ((rc = hook(hctx, &st, &beta, &alpha, &hstop)) != 0) { stop = PC_GN_STOP_ERROR; break; }
        }
        const double perf = beta * sse + alpha * ssw;
        /* g = beta J'r + alpha w: half the gradient of F */
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)n, ip, beta, ws->J, ip, ws->r, 1, 0.0,
                    ws->g, 1);
        if (alpha != 0.0) cblas_daxpy(ip, alpha, w, 1, ws->g, 1);
        const double gnorm = cblas_dnrm2(ip, ws->g, 1);
        put(rec, epoch, sse / (double)n, mu, gnorm, nrej, nfail);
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
        ws->p_cur = p;
        /* A finite diagonal bounds every entry (|a_ij| <= sqrt(a_ii a_jj)). */
        for (size_t i = 0; i < p; i++)
            if (!isfinite(ws->A[i * p + i])) stop = PC_GN_STOP_NONFINITE;
        if (stop) break;
        nrej = nfail = 0;
        accepted = 0;
        int reduced = 0, ready = 0; /* in the reduced form; its reduction done */
        size_t trials = 0;
        while (mu <= par->mu_max) {
            if (trials == PC_GN_MAX_TRIALS) { stop = PC_GN_STOP_TRIALS; break; }
            trials++;
            ntrials++;
            int how;
            if (!reduced) {
                how = chol_step(ws, ip, beta, alpha + mu);
            } else {
                how = ready ? STEP_OK : reduce(ws, ip);
                ready = 1;
                if (how == STEP_OK) how = tri_step(ws, ip, beta, alpha + mu);
            }
            if (how == STEP_LAPACK) { stop = PC_GN_STOP_LAPACK; break; }
            if (how == STEP_OK) {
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
            } else {
                nfail++;
                nfail_total++;
            }
            mu *= par->mu_inc;
            nrej++;
            if (!reduced && (how == STEP_FAILED || nrej >= PC_GN_CHOL_TRIALS)) {
                reduced = 1;
                nreduced++;
            }
        }
        if (stop == PC_GN_STOP_ERROR || stop == PC_GN_STOP_LAPACK) break;
        epoch++;
        recorded = 0;
        if (stop) break; /* the trial limit: the epoch is complete, unaccepted */
    }
    /* A stop before the state after the last completed epoch was recorded:
     * record it, without the gradient that was not computed. */
    if (!recorded) put(rec, epoch, sse / (double)n, mu, NAN, nrej, nfail);
    if (rec) {
        rec->n_epochs = epoch;
        rec->stop = stop;
        rec->n_trials = ntrials;
        rec->n_fail_total = nfail_total;
        rec->n_reduced = nreduced;
    }
    if (stop == PC_GN_STOP_ERROR) return rc;
    return stop == PC_GN_STOP_LAPACK ? PC_ENUMERIC : PC_OK;
}
